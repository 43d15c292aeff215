// Issue 18, "nothing lost": the real program never deletes what it did not write, names that
// cannot collide keep every series, an interrupted run leaves the previous result and no
// temporary folder, and concurrent runs on one --out never exit 2 nor leave a stray folder.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "support/FolderContents.h"
#include "support/Paths.h"
#include "support/RunApp.h"

extern char** environ;

namespace exotendon {
namespace {

namespace fs = std::filesystem;
using test::AppRun;
using test::folderContents;
using test::quote;
using test::runApp;
using test::TempDir;

const std::string kManifest = ".exotendon-manifest.json";

/// names of the entries of `dir`, sorted
std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
}

/// a folder of the user's: a thesis with a chapter folder
void makeUserFolder(const fs::path& dir) {
    fs::create_directories(dir / "chapters");
    writeText(dir / "thesis.tex", "\\documentclass{book}");
    writeText(dir / "chapters" / "one.tex", "chapter one");
}

// Why: `cd thesis/ && exotendon sweep --out .` deleted the folder's files; the same in
// calibrate and forward. Every refused --out leaves every file where it was.
TEST(AppOutputSafety, OutDotInAFolderOfTheUsersIsRefusedAndNothingIsLost) {
    TempDir tmp("exotendon-safety-dot");
    const fs::path thesis = tmp.path() / "thesis";
    makeUserFolder(thesis);
    const auto before = folderContents(thesis);
    for (const char* command :
         {"sweep --no-plots --stiffness 0,0.5", "forward --stiffness 0", "calibrate --no-plots"}) {
        const std::string shell = "cd " + quote(thesis.string()) + " && " + quote(EXOTENDON_APP) +
                                  " " + command + " --out . 2>&1";
        const AppRun run = test::runShell(shell);
        const std::string& output = run.output;
        SCOPED_TRACE(std::string(command) + ":\n" + output);
        EXPECT_EQ(run.exitCode, 2);
        EXPECT_NE(output.find(thesis.string() + ": refusing to replace this folder"),
                  std::string::npos);
        EXPECT_NE(output.find("'chapters'"), std::string::npos);  // the first foreign entry
        EXPECT_EQ(folderContents(thesis), before);
        EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"thesis"});
    }
}

// Why: with --out set to an input's folder the input itself was gone.
TEST(AppOutputSafety, OutHoldingAnInputIsRefused) {
    TempDir tmp("exotendon-safety-input");
    const fs::path data = tmp.path() / "data";
    fs::create_directories(data);
    fs::copy_file(test::sourceFile("data/default_stride.csv"), data / "stride.csv");
    fs::copy_file(test::sourceFile("models/baseline.json"), data / "model.json");
    const auto before = folderContents(data);
    for (const std::string& args :
         {"sweep --no-plots --stride " + quote((data / "stride.csv").string()) + " --out " +
              quote(data.string()),
          "sweep --no-plots --model " + quote((data / "model.json").string()) + " --out " +
              quote(tmp.path().string()),
          "calibrate --no-plots --stride " + quote((data / "stride.csv").string()) + " --out " +
              quote(data.string())}) {
        const AppRun run = runApp(args);
        SCOPED_TRACE(args + "\n" + run.output);
        EXPECT_EQ(run.exitCode, 2);
        EXPECT_NE(run.output.find("the output folder contains the input file"), std::string::npos);
        EXPECT_EQ(folderContents(data), before);
        EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"data"});
    }
}

// An own result is replaced; with a file of the user's added to it, it is refused; a symlinked
// --out writes into the folder it points to.
TEST(AppOutputSafety, OwnResultReplacedAddedFileKeptSymlinkFollowed) {
    TempDir tmp("exotendon-safety-own");
    const std::string out = tmp / "out";
    const std::string sweep = "sweep --no-plots --stiffness 0,0.5 --out ";
    ASSERT_EQ(runApp(sweep + quote(out)).exitCode, 0);
    ASSERT_TRUE(fs::is_regular_file(fs::path(out) / kManifest));
    const AppRun again = runApp(sweep + quote(out));
    EXPECT_EQ(again.exitCode, 0) << again.output;
    writeText(fs::path(out) / "series" / "my_notes.txt", "mine");
    const AppRun refused = runApp(sweep + quote(out));
    EXPECT_EQ(refused.exitCode, 2) << refused.output;
    EXPECT_NE(refused.output.find("'series/my_notes.txt'"), std::string::npos) << refused.output;
    EXPECT_EQ(test::readText(out + "/series/my_notes.txt"), "mine");

    fs::create_directories(tmp.path() / "real");
    fs::create_directory_symlink(tmp.path() / "real", tmp.path() / "link");
    const AppRun linked = runApp(sweep + quote(tmp / "link"));
    EXPECT_EQ(linked.exitCode, 0) << linked.output;
    EXPECT_TRUE(fs::is_symlink(tmp.path() / "link"));
    EXPECT_TRUE(fs::is_regular_file(tmp.path() / "real" / "summary.csv"));
    EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"link", "out", "real"}));
}

/// Starts the program with `args` (stdout and stderr to `log`); returns its pid.
pid_t spawnApp(const std::vector<std::string>& args, const std::string& log) {
    std::vector<std::string> all = {EXOTENDON_APP};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    if (posix_spawn(&pid, EXOTENDON_APP, &actions, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

/// entries of `dir` beside `name` that start with `name` + "." (temporary and old folders)
std::vector<std::string> strays(const fs::path& dir, const std::string& name) {
    std::vector<std::string> found;
    for (const std::string& e : entries(dir))
        if (e != name && e.rfind(name + ".", 0) == 0) found.push_back(e);
    return found;
}

// Why: Ctrl-C, SIGTERM or SIGHUP during a large write left a 450-640 MB <out>.tmp-PID-0 folder.
TEST(AppOutputSafety, SignalDuringALargeWriteLeavesThePreviousResultAndNoTemporaryFolder) {
    TempDir tmp("exotendon-safety-signal");
    const fs::path out = tmp.path() / "out";
    ASSERT_EQ(runApp("sweep --no-plots --stiffness 0,0.5 --out " + quote(out.string())).exitCode,
              0);
    const auto previous = folderContents(out);
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        SCOPED_TRACE("signal " + std::to_string(sig));
        const std::string log = tmp / "log.txt";
        const pid_t pid = spawnApp(
            {"sweep", "--no-plots", "--stiffness", "0:0.002:1", "--out", out.string()}, log);
        ASSERT_GT(pid, 0);
        // wait until the temporary folder holds some series files: the write is under way
        bool writing = false;
        const auto start = std::chrono::steady_clock::now();
        while (!writing && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
            for (const std::string& s : strays(tmp.path(), "out")) {
                std::error_code ec;
                std::size_t n = 0;
                for (auto it = fs::directory_iterator(tmp.path() / s / "series", ec);
                     !ec && it != fs::end(it); it.increment(ec))
                    ++n;
                writing = writing || n >= 40;
            }
            if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        ASSERT_TRUE(writing) << test::readText(log);
        ASSERT_EQ(::kill(pid, sig), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(pid, &status, 0), pid);
        const std::string output = test::readText(log);
        ASSERT_TRUE(WIFEXITED(status)) << output;
        EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << output;
        EXPECT_NE(output.find("interrupted by"), std::string::npos) << output;
        EXPECT_TRUE(strays(tmp.path(), "out").empty()) << output;
        EXPECT_TRUE(folderContents(out) == previous) << "the previous result changed";
    }
}

// Why: the old result was checked when the run started, but a file the user added to it while
// the run computed was removed with the old content after the swap. Now the old content is
// checked again after the swap and kept whole (a warning names where) when it holds such a file.
TEST(AppOutputSafety, AFileAddedWhileTheRunComputesIsKept) {
    TempDir tmp("exotendon-safety-late");
    const fs::path out = tmp.path() / "out";
    ASSERT_EQ(runApp("sweep --no-plots --stiffness 0,0.5 --out " + quote(out.string())).exitCode,
              0);
    const std::string log = tmp / "log.txt";
    const pid_t pid =
        spawnApp({"sweep", "--no-plots", "--stiffness", "0:0.002:1", "--out", out.string()}, log);
    ASSERT_GT(pid, 0);
    // once the new result is being written (its temporary folder is there) the check is past
    const auto start = std::chrono::steady_clock::now();
    while (strays(tmp.path(), "out").empty() &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_FALSE(strays(tmp.path(), "out").empty()) << test::readText(log);
    writeText(out / "notes.txt", "mine");
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const std::string output = test::readText(log);
    ASSERT_TRUE(WIFEXITED(status)) << output;
    EXPECT_EQ(WEXITSTATUS(status), 0) << output;
    EXPECT_NE(output.find("the old result was kept at "), std::string::npos) << output;
    EXPECT_NE(output.find("it holds 'notes.txt'"), std::string::npos) << output;
    const std::vector<std::string> kept = strays(tmp.path(), "out");
    ASSERT_EQ(kept.size(), 1u) << output;
    EXPECT_EQ(test::readText(tmp / (kept.front() + "/notes.txt")), "mine");
    EXPECT_FALSE(fs::exists(out / "notes.txt"));
    EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
}

// Why: two runs on one --out made the loser exit 2 ("bad input") in ~2 % of races and rarely
// left an .old-PID folder. Now: each exits 0 or 1 ("another run replaced ..."), one result is
// there whole, nothing beside it.
TEST(AppOutputSafety, ConcurrentWritersNeverExitTwoNorLeaveAStrayFolder) {
    TempDir tmp("exotendon-safety-race");
    const fs::path out = tmp.path() / "out";
    int replaced = 0;
    for (int race = 0; race < 20; ++race) {
        SCOPED_TRACE("race " + std::to_string(race));
        const std::vector<std::string> args = {"sweep",      "--no-plots", "--stiffness",
                                               "0:0.05:0.5", "--out",      out.string()};
        const pid_t a = spawnApp(args, tmp / "a.txt");
        const pid_t b = spawnApp(args, tmp / "b.txt");
        ASSERT_GT(a, 0);
        ASSERT_GT(b, 0);
        int sa = 0, sb = 0;
        ASSERT_EQ(::waitpid(a, &sa, 0), a);
        ASSERT_EQ(::waitpid(b, &sb, 0), b);
        const std::string logs = test::readText(tmp / "a.txt") + test::readText(tmp / "b.txt");
        ASSERT_TRUE(WIFEXITED(sa) && WIFEXITED(sb)) << logs;
        for (const int code : {WEXITSTATUS(sa), WEXITSTATUS(sb)}) {
            EXPECT_TRUE(code == 0 || code == 1) << logs;
            if (code == 1) {
                ++replaced;
                EXPECT_NE(logs.find("another run replaced"), std::string::npos) << logs;
            }
        }
        EXPECT_TRUE(WEXITSTATUS(sa) == 0 || WEXITSTATUS(sb) == 0) << logs;
        EXPECT_TRUE(strays(tmp.path(), "out").empty()) << logs;
        EXPECT_TRUE(fs::is_regular_file(out / kManifest));
        EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
    }
    std::cout << replaced << " of 40 runs found the folder replaced by the other\n";
}

/// Waits (up to 120 s) until the file `log` contains `text`.
bool waitForLog(const std::string& log, const std::string& text) {
    const auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        if (test::readText(log).find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

// Why: a file of the user's in a result's figures/ (poster_final.svg, figures/mine/keep.txt) was
// deleted without a word by `exotendon plot`, by a re-run of the sweep and by a batch resume:
// the manifest listed figures/ as a whole. Now only the figures the plot step recorded are the
// program's; anything else there is refused (exit 2, naming it) as a foreign file at the top is.
TEST(AppOutputSafety, AFileOfTheUsersInFiguresIsNeverDeleted) {
    TempDir tmp("exotendon-safety-figures");
    const fs::path out = tmp.path() / "t_q";
    const std::string sweep = "sweep --stiffness 0,0.5 --out " + quote(out.string());
    const AppRun first = runApp(sweep);
    ASSERT_EQ(first.exitCode, 0) << first.output;
    ASSERT_EQ(first.output.find("matplotlib is not available"), std::string::npos)
        << "the figures need Debian's python3-matplotlib (scripts/quickstart.sh installs it)";
    ASSERT_TRUE(fs::is_directory(out / "figures"));
    const auto figures = folderContents(out / "figures");
    ASSERT_FALSE(figures.empty());
    // the plot step recorded every figure it wrote, and the report
    const std::string record = test::readText((out / ".exotendon-additions.json").string());
    for (const auto& [name, bytes] : figures)
        EXPECT_NE(record.find("\"figures/" + name + "\""), std::string::npos) << name;
    EXPECT_NE(record.find("\"report.html\""), std::string::npos) << record;

    const std::vector<std::pair<std::string, std::string>> mine = {
        {"figures/poster_final.svg", "figures/poster_final.svg"},
        {"figures/mine/keep.txt", "figures/mine"}};  // the file, the entry named
    for (const auto& [file, named] : mine) {
        SCOPED_TRACE(file);
        fs::create_directories((out / file).parent_path());
        writeText(out / file, "mine");
        const auto before = folderContents(out, test::Folders::Listed);
        for (const std::string& args :
             {"plot " + quote(out.string()),
              "sweep --no-plots --stiffness 0,0.5 --out " + quote(out.string())}) {
            const AppRun run = runApp(args);
            SCOPED_TRACE(args + "\n" + run.output);
            EXPECT_EQ(run.exitCode, 2);
            EXPECT_NE(run.output.find("'" + named + "' is not one of the files exotendon wrote"),
                      std::string::npos);
            EXPECT_NE(run.output.find("Nothing was changed"), std::string::npos);
            EXPECT_EQ(test::readText((out / file).string()), "mine");
            EXPECT_TRUE(folderContents(out, test::Folders::Listed) == before);
        }
        fs::remove_all(out / named);
    }
    // without the user's files the figures are the program's again: redrawn, then replaced
    const AppRun plot = runApp("plot " + quote(out.string()));
    EXPECT_EQ(plot.exitCode, 0) << plot.output;
    EXPECT_TRUE(folderContents(out / "figures") == figures);
    const AppRun again = runApp("sweep --no-plots --stiffness 0,0.5 --out " + quote(out.string()));
    EXPECT_EQ(again.exitCode, 0) << again.output;
    EXPECT_FALSE(fs::exists(out / "figures"));
    EXPECT_FALSE(fs::exists(out / ".exotendon-additions.json"));

    // a batch folder: a file of the user's in its figures/ stops a resume, and stays
    writeText(tmp.path() / "m.csv", "id,resample\na,200\nb,150\n");
    const std::string batch =
        "batch " + quote(tmp / "m.csv") + " --stiffness 0,0.5,1 --out " + quote(tmp / "ob");
    const AppRun made = runApp(batch);
    ASSERT_EQ(made.exitCode, 0) << made.output;
    ASSERT_TRUE(fs::is_directory(tmp.path() / "ob" / "figures")) << made.output;
    writeText(tmp.path() / "ob" / "figures" / "poster_final.svg", "mine");
    const auto batchBefore = folderContents(tmp.path() / "ob", test::Folders::Listed);
    for (const std::string& args : {batch, batch + " --no-plots"}) {
        const AppRun run = runApp(args);
        SCOPED_TRACE(args + "\n" + run.output);
        EXPECT_EQ(run.exitCode, 2);
        EXPECT_NE(run.output.find("'figures/poster_final.svg' is not one of the files"),
                  std::string::npos);
        EXPECT_TRUE(folderContents(tmp.path() / "ob", test::Folders::Listed) == batchBefore);
    }
}

// Why: a batch resumed with other options and interrupted (Ctrl-C) left the earlier run's
// population.csv, population_curves.csv, failures.csv and figures beside trials of mixed grids
// and a manifest of the new command; `exotendon plot` drew the stale population (exit 0), and a
// --no-plots resume kept the old figures beside the new population. Now a run removes the
// earlier population and figures first: until it finishes the folder shows an unfinished batch.
TEST(AppOutputSafety, AnInterruptedBatchResumeLeavesNoStalePopulation) {
    TempDir tmp("exotendon-safety-resume");
    writeText(tmp.path() / "m.csv", "id,resample,mass\na,200,\nb,200,80\nc,200,62\nd,200,70\n");
    const fs::path out = tmp.path() / "ob";
    const std::string manifest = tmp / "m.csv";
    const AppRun first =
        runApp("batch " + quote(manifest) + " --stiffness 0,0.5,1 --out " + quote(out.string()));
    ASSERT_EQ(first.exitCode, 0) << first.output;
    ASSERT_EQ(first.output.find("matplotlib is not available"), std::string::npos)
        << "the figures need Debian's python3-matplotlib (scripts/quickstart.sh installs it)";
    const std::vector<std::string> population = {"population.csv", "population_curves.csv",
                                                 "failures.csv"};
    for (const std::string& f : population) ASSERT_TRUE(fs::is_regular_file(out / f)) << f;
    ASSERT_TRUE(fs::is_directory(out / "figures"));
    const std::string oldCurves = test::readText((out / "population_curves.csv").string());

    // a resume with another grid, interrupted once its first trial is done
    const std::string log = tmp / "log.txt";
    const pid_t pid = spawnApp(
        {"batch", manifest, "--out", out.string(), "--no-plots", "--stiffness", "0:0.002:1"}, log);
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(waitForLog(log, "trials run (")) << test::readText(log);
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const std::string output = test::readText(log);
    ASSERT_TRUE(WIFEXITED(status)) << output;
    ASSERT_EQ(WEXITSTATUS(status), 130) << output;
    EXPECT_NE(test::readText((out / kManifest).string()).find("0:0.002:1"), std::string::npos);
    for (const std::string& f : population) EXPECT_FALSE(fs::exists(out / f)) << f << output;
    EXPECT_FALSE(fs::exists(out / "figures")) << output;
    const AppRun plot = runApp("plot " + quote(out.string()));
    EXPECT_EQ(plot.exitCode, 2) << plot.output;
    EXPECT_NE(plot.output.find("the batch in this folder has not finished (it has no "
                               "population.csv"),
              std::string::npos)
        << plot.output;
    EXPECT_FALSE(fs::exists(out / "figures"));

    // the resume finished: the population of the new grid, and no figures under --no-plots
    const AppRun finished = runApp("batch " + quote(manifest) + " --stiffness 0,0.25,0.5,1 " +
                                   "--no-plots --out " + quote(out.string()));
    ASSERT_EQ(finished.exitCode, 0) << finished.output;
    for (const std::string& f : population) EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
    const std::string curves = test::readText((out / "population_curves.csv").string());
    EXPECT_NE(curves, oldCurves);
    EXPECT_NE(curves.find("\n0.25,"), std::string::npos) << curves;
    EXPECT_FALSE(fs::exists(out / "figures"));
    EXPECT_EQ(runApp("plot " + quote(out.string())).exitCode, 0);
    EXPECT_TRUE(fs::is_regular_file(out / "figures" / "population_curves.png"));
}

// Why: `exotendon uncertainty` wrote its default folder results/uncertainty inside the sweep's
// default result results/, after which a plain `exotendon sweep` was refused ("'uncertainty' is
// not one of the files ..."). Every default --out is now a sibling of the others.
TEST(AppOutputSafety, DefaultOutputFoldersDoNotNestInEachOther) {
    TempDir tmp("exotendon-safety-defaults");
    writeText(tmp.path() / "u.json",
              R"({"format": "exotendon-uncertainty-1", "seed": 7, "draws": 3, "parameters": )"
              R"({"muscle.max_isometric_force_N": {"distribution": "normal", "mean": 6000, )"
              R"("sd": 600, "min": 4500, "max": 7500}}})");
    const std::string cd = "cd " + quote(tmp.path().string()) + " && " + quote(EXOTENDON_APP);
    const std::vector<std::string> runs = {
        "sweep --no-plots --stiffness 0,0.5",
        "uncertainty u.json --no-plots --stiffness 0,0.5,1",
        "forward --stiffness 0",
        "sweep --no-plots --stiffness 0,0.5",  // the sweep's folder is still its own
        "uncertainty u.json --no-plots --stiffness 0,0.5,1",
    };
    for (const std::string& args : runs) {
        const AppRun run = test::runShell(cd + " " + args + " 2>&1");
        EXPECT_EQ(run.exitCode, 0) << args << "\n" << run.output;
    }
    EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"results", "results-forward",
                                                             "results-uncertainty", "u.json"}));
    EXPECT_FALSE(fs::exists(tmp.path() / "results" / "uncertainty"));
    EXPECT_TRUE(fs::is_regular_file(tmp.path() / "results-uncertainty" / "uncertainty.json"));
    EXPECT_TRUE(fs::is_regular_file(tmp.path() / "results" / "summary.json"));
}

// Why: /dev/zero, /dev/urandom or a FIFO as an input (or as --model) read forever or hung.
TEST(AppInputFiles, DevicesAndFifosAreRefusedAtOnce) {
    TempDir tmp("exotendon-safety-fifo");
    const std::string fifo = tmp / "trial.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& args :
         std::vector<std::string>{"sweep --stride /dev/zero", "sweep --model /dev/urandom",
                                  "sweep --stride " + quote(fifo), "forward --model " + quote(fifo),
                                  "calibrate --stride /dev/zero"}) {
        const auto start = std::chrono::steady_clock::now();
        // `timeout` turns a hang into exit 124 instead of a stuck test
        const std::string shell = "timeout 20 " + quote(EXOTENDON_APP) + " " + args + " --out " +
                                  quote(tmp / "out") + " 2>&1";
        const AppRun run = test::runShell(shell);
        const std::string& output = run.output;
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        SCOPED_TRACE(args + "\n" + output);
        EXPECT_EQ(run.exitCode, 2);
        EXPECT_NE(output.find("not a regular file"), std::string::npos);
        EXPECT_LT(seconds, 5.0);
        EXPECT_FALSE(fs::exists(tmp / "out"));
    }
}

// Why: --stiffness 0:0.00001:1 (inside the documented limit) reached 19.5 GB of a 23 GB machine.
TEST(AppMemoryBudget, TheFineGridIsRefusedQuicklyWithTheEstimate) {
    TempDir tmp("exotendon-safety-memory");
    const auto start = std::chrono::steady_clock::now();
    const AppRun run = runApp("sweep --no-plots --stiffness 0:0.00001:1 --max-memory 8G --out " +
                              quote(tmp / "out"));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("would need about 28.9 GB of memory"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("above the budget of 8.6 GB (--max-memory 8G)"), std::string::npos)
        << run.output;
    EXPECT_LT(seconds, 5.0);
    EXPECT_FALSE(fs::exists(tmp / "out"));
    // the same grid with a budget it fits is not refused by the estimate (a coarse one here)
    const AppRun small = runApp("sweep --no-plots --stiffness 0:0.25:1 --max-memory 200M --out " +
                                quote(tmp / "out"));
    EXPECT_EQ(small.exitCode, 0) << small.output;
}

// Why: std::bad_alloc surfaced as exit 1 with no file named. Now exit 4 naming the stage.
TEST(AppMemoryBudget, RunningOutOfMemoryExitsFourNamingTheStage) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit allows";
#endif
    TempDir tmp("exotendon-safety-oom");
    // 400 MB of address space: the program starts, the 2001-stiffness sweep does not fit
    const std::string shell = "sh -c " +
                              quote("ulimit -v 400000; exec " + quote(EXOTENDON_APP) +
                                    " sweep --no-plots --stiffness 0:0.0005:1 --max-memory 100G "
                                    "--out " +
                                    quote(tmp / "out")) +
                              " 2>&1";
    FILE* pipe = popen(shell.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        output.append(buffer, n);
    const int status = pclose(pipe);
    EXPECT_EQ(WEXITSTATUS(status), 4) << output;
    EXPECT_NE(output.find("error: out of memory while computing (sweep) from"), std::string::npos)
        << output;
    EXPECT_NE(output.find("default_stride.csv"), std::string::npos) << output;
    EXPECT_TRUE(entries(tmp.path()).empty()) << output;
}

}  // namespace
}  // namespace exotendon
