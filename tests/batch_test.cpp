// Batch runs (issue 16): the manifest parser names the line and column of every fault, the
// population statistics, shards, the record digest; and the real program: a bad row fails alone
// (failures.csv), serial = parallel = sharded + merged byte for byte, a re-run skips finished
// trials and redoes a corrupted one, foreign folders are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "exotendon/batch/BatchFolder.h"
#include "exotendon/batch/Manifest.h"
#include "exotendon/batch/Population.h"
#include "exotendon/core/Errors.h"
#include "support/CsvCells.h"
#include "support/FolderContents.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

namespace fs = std::filesystem;
using test::AppRun;
using test::folderContents;
using test::Folders;
using test::quote;
using test::runApp;
using test::TempDir;

void write(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

// ---- manifest -------------------------------------------------------------------------------

TEST(BatchManifest, WholeFileFaultsNameTheColumn) {
    EXPECT_NE(errorOf([] {
                  parseManifestText("stride,mass\n,70\n", "m.csv", "/");
              }).find("m.csv:1, column id: missing"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  parseManifestText("id,mas\na,70\n", "m.csv", "/");
              }).find("m.csv:1, column mas: unknown column"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  parseManifestText("id,mass,MASS\na,1,2\n", "m.csv", "/");
              }).find("column mass: the column appears twice"),
              std::string::npos);
    EXPECT_NE(errorOf([] { parseManifestText("# only a comment\n", "m.csv", "/"); }).find("empty"),
              std::string::npos);
    EXPECT_NE(errorOf([] { parseManifestText("id\n", "m.csv", "/"); }).find("no trial rows"),
              std::string::npos);
}

TEST(BatchManifest, RowFaultsNameLineAndColumnAndLeaveOtherRows) {
    TempDir tmp("exotendon-manifest");
    write(tmp / "s.csv", "x\n");
    const std::string text =
        "# comment line\n"
        "id,stride,mass,speed,resample,periodic,model\n"
        "good,s.csv,70,1.25,,,\n"
        "badmass,s.csv,abc,,,,\n"
        "nofile,missing.csv,,,,,\n"
        "short,s.csv,70\n"
        "good,s.csv,,,,,\n"
        "bad/id,,,,,,\n"
        "slow,,,0,,,\n"
        "res,,,,-1,,\n"
        "per,,,,,maybe,\n"
        "\n"
        "cal,,,,,,calibrate\n"
        "heavy,,2000,,,,\n"
        "GOOD,s.csv,,,,,\n"
        "good.done.json,s.csv,,,,,\n";
    const Manifest m = parseManifestText(text, "m.csv", tmp.path().string());
    ASSERT_EQ(m.rows.size(), 13u);
    EXPECT_EQ(m.rows[0].error, "");
    EXPECT_EQ(m.rows[0].line, 3u);
    EXPECT_EQ(m.rows[0].spec.stride, (tmp.path() / "s.csv").string());
    EXPECT_DOUBLE_EQ(m.rows[0].spec.mass, 70);
    EXPECT_DOUBLE_EQ(m.rows[0].spec.speed, 1.25);
    auto expectError = [&](std::size_t i, const std::string& where, const std::string& what) {
        EXPECT_NE(m.rows[i].error.find(where), std::string::npos) << m.rows[i].error;
        EXPECT_NE(m.rows[i].error.find(what), std::string::npos) << m.rows[i].error;
    };
    expectError(1, "m.csv:4, column mass", "'abc' is not a number");
    expectError(2, "m.csv:5, column stride", "no such file");
    expectError(3, "m.csv:6, column speed", "missing: the row has 3 cells");
    expectError(4, "m.csv:7, column id", "already the id of line 3");
    expectError(5, "m.csv:8, column id", "may hold only letters");
    expectError(6, "m.csv:9, column speed", "must be > 0");
    expectError(7, "m.csv:10, column resample", "not a whole number");
    expectError(8, "m.csv:11, column periodic", "not yes or no");
    EXPECT_EQ(m.rows[9].error, "");
    EXPECT_EQ(m.rows[9].line, 13u);
    EXPECT_TRUE(m.rows[9].spec.calibrate);
    expectError(10, "m.csv:14, column mass", "not plausible");
    // ids that name one folder on a case-insensitive file system, or a trial's record
    expectError(11, "m.csv:15, column id", "'GOOD' and 'good' (line 3) differ only in case");
    expectError(12, "m.csv:16, column id", "ends in '.done.json', the name of a trial's record");
}

TEST(BatchManifest, TrialInputCombinationsAreChecked) {
    TempDir tmp("exotendon-manifest");
    write(tmp / "k.mot", "x\n");
    write(tmp / "m.sto", "x\n");
    const Manifest m = parseManifestText(
        "id,stride,kinematics,moments,heel_strikes,periodic\n"
        "a,,k.mot,m.sto,,\n"            // no event source
        "b,,k.mot,,0.5;1.5,\n"          // no moments
        "c,,k.mot,m.sto,0.5;1.5,yes\n"  // two event sources
        "d,,k.mot,m.sto,1.5;0.5,\n"     // decreasing
        "e,,k.mot,m.sto,0.5;1.6,\n",    // fine
        "m.csv", tmp.path().string());
    EXPECT_NE(m.rows[0].error.find("m.csv:2, column grf: with kinematics/moments give exactly one"),
              std::string::npos)
        << m.rows[0].error;
    EXPECT_NE(m.rows[1].error.find("m.csv:3, column moments"), std::string::npos)
        << m.rows[1].error;
    EXPECT_NE(m.rows[2].error.find("m.csv:4, column heel_strikes: with kinematics"),
              std::string::npos)
        << m.rows[2].error;
    EXPECT_NE(m.rows[3].error.find("must increase"), std::string::npos) << m.rows[3].error;
    ASSERT_EQ(m.rows[4].error, "");
    EXPECT_EQ(m.rows[4].spec.heelStrikes, (std::vector<double>{0.5, 1.6}));
    EXPECT_EQ(trialCommand(m.rows[4].spec, "--stiffness 0:0.1:1"),
              "exotendon sweep --kinematics " + (tmp.path() / "k.mot").string() + " --moments " +
                  (tmp.path() / "m.sto").string() + " --heel-strikes 0.5,1.6 --stiffness 0:0.1:1");
}

TEST(BatchManifest, QuotedCells) {
    EXPECT_EQ(splitCsvLine(R"(a,"b,c","d""e", f )", "x", 1),
              (std::vector<std::string>{"a", "b,c", "d\"e", "f"}));
    EXPECT_THROW(splitCsvLine(R"(a,"b)", "x", 1), InputError);
    EXPECT_EQ(csvCell("a,b"), "\"a,b\"");
    EXPECT_EQ(csvCell("say \"x\""), "\"say \"\"x\"\"\"");
    EXPECT_EQ(shellWord("/a/b.csv"), "/a/b.csv");
    EXPECT_EQ(shellWord("it's here"), "'it'\\''s here'");
}

// ---- statistics, shards, digest ------------------------------------------------------------

TEST(BatchPopulation, StatisticsByHand) {
    // 1, 2, 3, 4: mean 2.5, SD √(5/3); quartiles at h = 0.75 and 2.25: 1.75 and 3.25
    const SampleStatistics s = describeSample({4, 1, 3, 2});
    EXPECT_EQ(s.n, 4u);
    EXPECT_DOUBLE_EQ(s.mean, 2.5);
    EXPECT_DOUBLE_EQ(s.sd, std::sqrt(5.0 / 3.0));
    EXPECT_DOUBLE_EQ(s.median, 2.5);
    EXPECT_DOUBLE_EQ(s.q1, 1.75);
    EXPECT_DOUBLE_EQ(s.q3, 3.25);
    EXPECT_DOUBLE_EQ(s.iqr, 1.5);
    const SampleStatistics one = describeSample({7});
    EXPECT_DOUBLE_EQ(one.sd, 0);
    EXPECT_DOUBLE_EQ(one.median, 7);
    EXPECT_DOUBLE_EQ(describeSample({1, 2, 3}).median, 2);
}

// Issue 31 (11): a trial swept without a walking speed has an empty (unknown) cost per distance
// in summary.csv; the population reads it back as unknown. An empty cell where summary.json
// gives a speed, or in a required column, is refused naming file, line and column.
TEST(BatchPopulation, ReadsAnUnknownCostPerDistanceBack) {
    TempDir tmp("exotendon-population");
    const auto trial = [&](const std::string& id, const char* speed, const std::string& rows) {
        fs::create_directories(tmp / id);
        write(tmp / (id + "/summary.json"),
              std::string("{\"inputs\": {\"speed_m_per_s\": ") + speed +
                  "}, \"strides\": [{\"baseline_conditions\": {\"met\": true}}], "
                  "\"sweet_spot\": {\"refined\": {\"percent_k_see\": 40, \"k_exo_N_per_mm\": "
                  "72, \"k_rot_Nm_per_rad\": 120, \"cost_relative_to_no_exo\": 0.9}, "
                  "\"parabolic_refinement\": true, \"at_grid_edge\": false}}");
        write(tmp / (id + "/summary.csv"),
              "k_frac,w_total_J,met_cost_J_per_kg_m,n_infeasible,n_passive_excess,n_strides,"
              "w_total_J_rel\n" +
                  rows);
        return (tmp.path() / id).string();
    };
    const std::string none = trial("none", "null", "0,70,,0,0,1,1\n0.5,63,,0,0,1,0.9\n");
    const TrialResult r = readTrialResult(none, "none", 2);
    EXPECT_LT(r.baselineCostPerDistance, 0);  // unknown: an empty cell of population.csv
    EXPECT_EQ(r.baselineCost, 70);
    const TrialResult given = readTrialResult(
        trial("given", "1.25", "0,70,0.61,0,0,1,1\n0.5,63,0.55,0,0,1,0.9\n"), "given", 3);
    EXPECT_EQ(given.baselineCostPerDistance, 0.61);
    const auto refused = [&](const std::string& dir, std::size_t line, const char* column) {
        try {
            readTrialResult(dir, "x", 4);
            ADD_FAILURE() << "accepted " << dir;
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), dir + "/summary.csv");
            EXPECT_EQ(e.line(), line);
            EXPECT_EQ(e.column(), column);
        }
    };
    refused(trial("speedless", "1.25", "0,70,,0,0,1,1\n0.5,63,,0,0,1,0.9\n"), 2,
            "met_cost_J_per_kg_m");
    refused(trial("required", "null", "0,70,,0,0,1,1\n0.5,,,0,0,1,0.9\n"), 3, "w_total_J");
}

TEST(BatchShard, PartsAreDisjointAndCoverEveryRow) {
    for (std::size_t n : {1u, 2u, 3u, 7u}) {
        for (std::size_t row = 0; row < 20; ++row) {
            int owners = 0;
            for (std::size_t i = 1; i <= n; ++i) owners += Shard{i, n}.owns(row);
            EXPECT_EQ(owners, 1) << row << " of " << n;
        }
    }
    const Shard s = parseShard("2/5", "--shard");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 5u);
    for (const char* bad : {"0/2", "3/2", "2", "a/b", "-1/2", "1/0"})
        EXPECT_NE(errorOf([&] { parseShard(bad, "--shard"); }).find("--shard"), std::string::npos)
            << bad;
    EXPECT_EQ(slurmShard("", "", "").count, 1u);
    EXPECT_EQ(slurmShard("0", "4", "0").index, 1u);
    EXPECT_EQ(slurmShard("4", "4", "1").index, 4u);
    EXPECT_EQ(slurmShard("3", "4", "").index, 4u);
    EXPECT_NE(errorOf([] { slurmShard("5", "4", "1"); }).find("SLURM_ARRAY_TASK_ID"),
              std::string::npos);
}

TEST(BatchRecord, Fnv1aKnownValues) {
    // the published FNV-1a 64 test vectors
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
    // the 8-lane digest, by its definition: lane k hashes bytes k, k + 8, …
    for (const std::string& text : {std::string(""), std::string("abc"),
                                    std::string("the quick brown fox jumps over the lazy dog")}) {
        std::string packed;
        for (std::size_t k = 0; k < 8; ++k) {
            std::string laneBytes;
            for (std::size_t i = k; i < text.size(); i += 8) laneBytes += text[i];
            const std::uint64_t lane = fnv1a64(laneBytes);
            for (int b = 0; b < 8; ++b) packed += static_cast<char>((lane >> (8 * b)) & 0xff);
        }
        EXPECT_EQ(fnv1a64Lanes(text), fnv1a64(packed)) << text;
    }
    EXPECT_NE(fnv1a64Lanes("ab"), fnv1a64Lanes("ba"));
}

// ---- the program ------------------------------------------------------------------------------

void expectSameFolders(const fs::path& a, const fs::path& b) {
    const auto sa = folderContents(a, Folders::Listed), sb = folderContents(b, Folders::Listed);
    ASSERT_EQ(sa.size(), sb.size()) << a << " vs " << b;
    for (const auto& [name, bytes] : sa) {
        ASSERT_TRUE(sb.count(name)) << name << " missing in " << b;
        EXPECT_TRUE(sb.at(name) == bytes) << name << " differs between " << a << " and " << b;
    }
}

/// A manifest of small trials over the embedded default stride and the Apache-2.0 trial.
std::string smallManifest(const TempDir& tmp) {
    const std::string raj = test::sourceFile("tests/data/rajagopal2016/");
    const std::string path = tmp / "manifest.csv";
    write(path,
          "id,kinematics,moments,heel_strikes,resample,mass,speed\n"
          "d70,,,,200,,1.25\n"
          "d60,,,,200,60,\n"
          "raj," +
              raj + "coordinates.sto," + raj +
              "id_walk.sto,0.45;1.4112,200,,1.25\n"
              "d85,,,,250,85,1.1\n"
              "d75,,,,150,75,\n");
    return path;
}

const std::string kFast = " --stiffness 0,0.25,0.5,0.75,1 --no-plots";

TEST(AppBatch, BadRowsFailAloneAndAreListed) {
    TempDir tmp("exotendon-batch");
    write(tmp / "manifest.csv",
          "id,stride,mass,resample\n"
          "ok,,,200\n"
          "badmass,,abc,200\n"
          "nofile,nowhere.csv,,200\n"
          "short,\n"
          "ok2,,80,200\n");
    const AppRun run = runApp("batch " + quote(tmp / "manifest.csv") + " --out " +
                              quote(tmp / "out") + kFast + " --jobs 2");
    EXPECT_EQ(run.exitCode, 6) << run.output;
    EXPECT_NE(run.output.find("2 trial(s) finished, 3 failed"), std::string::npos) << run.output;
    const std::string failures = test::readText(tmp / "out/failures.csv");
    const std::string m = (tmp.path() / "manifest.csv").string();
    EXPECT_NE(failures.find("3,badmass,\"" + m + ":3, column mass: 'abc' is not a number"),
              std::string::npos)
        << failures;
    EXPECT_NE(failures.find("4,nofile,\"" + m + ":4, column stride: no such file"),
              std::string::npos)
        << failures;
    EXPECT_NE(failures.find("5,short,\"" + m + ":5, column mass: missing"), std::string::npos)
        << failures;
    EXPECT_TRUE(fs::is_regular_file(tmp / "out/trials/ok/summary.json"));
    EXPECT_TRUE(fs::is_regular_file(tmp / "out/trials/ok2/summary.json"));
    EXPECT_FALSE(fs::exists(tmp / "out/trials/badmass"));
    const std::string population = test::readText(tmp / "out/population.csv");
    EXPECT_NE(population.find("\nok,2,"), std::string::npos) << population;
    EXPECT_NE(population.find("\nok2,6,"), std::string::npos) << population;
    EXPECT_NE(population.find("\n(n),,2,"), std::string::npos) << population;
}

TEST(AppBatch, DataErrorOfATrialNamesTheManifestRow) {
    TempDir tmp("exotendon-batch");
    write(tmp / "bad.csv", "time,ankle_angle,pf_moment\n0,0,0\n0.5,0,0\n0.4,0,0\n");
    write(tmp / "manifest.csv", "id,stride\nbad,bad.csv\nok,\n");
    const AppRun run =
        runApp("batch " + quote(tmp / "manifest.csv") + " --out " + quote(tmp / "out") + kFast);
    EXPECT_EQ(run.exitCode, 6) << run.output;
    const std::string failures = test::readText(tmp / "out/failures.csv");
    EXPECT_NE(failures.find("manifest.csv:2 (trial bad): " + (tmp.path() / "bad.csv").string()),
              std::string::npos)
        << failures;
    EXPECT_TRUE(fs::is_regular_file(tmp / "out/trials/ok/summary.json"));
}

TEST(AppBatch, PopulationMatchesTheTrialsSummaries) {
    TempDir tmp("exotendon-batch");
    const std::string manifest = smallManifest(tmp);
    const AppRun run = runApp("batch " + quote(manifest) + " --out " + quote(tmp / "out") + kFast);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    // each trial row repeats its summary.json's refined sweet spot; (mean) is their mean
    const std::vector<std::string> lines = [&] {
        std::vector<std::string> l;
        std::istringstream in(test::readText(tmp / "out/population.csv"));
        for (std::string s; std::getline(in, s);) l.push_back(s);
        return l;
    }();
    ASSERT_EQ(lines.size(), 1u + 5 + 7);
    double sum = 0;
    for (std::size_t i = 1; i <= 5; ++i) {
        const std::string id = lines[i].substr(0, lines[i].find(','));
        const nlohmann::json j =
            nlohmann::json::parse(test::readText(tmp / ("out/trials/" + id + "/summary.json")));
        const double pct = j["sweet_spot"]["refined"]["percent_k_see"].get<double>();
        std::vector<std::string> cells;
        std::istringstream row(lines[i]);
        for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
        EXPECT_DOUBLE_EQ(std::stod(cells[3]), pct) << id;
        EXPECT_DOUBLE_EQ(
            std::stod(cells[7]),
            100 * (1 - j["sweet_spot"]["refined"]["cost_relative_to_no_exo"].get<double>()));
        sum += pct;
    }
    EXPECT_EQ(lines[6].rfind("(n),,5,", 0), 0u) << lines[6];
    // Issue 31 (11): the trials without a speed (d60, d75) have an unknown cost per distance:
    // empty in their summary.csv and in population.csv, which counts the three known ones
    const std::vector<std::string> cot = test::csvColumnCells(
        test::readText(tmp / "out/population.csv"), "baseline_met_cost_J_per_kg_m");
    ASSERT_EQ(cot.size(), 5u + 7u);
    for (std::size_t i = 0; i < 5; ++i) {
        const std::string id = lines[i + 1].substr(0, lines[i + 1].find(','));
        if (id == "d60" || id == "d75")
            EXPECT_EQ(cot[i], "") << lines[i + 1];
        else
            EXPECT_GT(std::stod(cot[i]), 0.0) << lines[i + 1];
    }
    EXPECT_EQ(cot[5], "3") << lines[6];  // (n): the known ones
    for (const std::string id : {"d60", "d75", "d70"})
        for (const std::string& cell :
             test::csvColumnCells(test::readText(tmp / ("out/trials/" + id + "/summary.csv")),
                                  "met_cost_J_per_kg_m"))
            EXPECT_EQ(cell.empty(), id != "d70") << id << ": " << cell;
    std::istringstream mean(lines[7]);
    std::vector<std::string> cells;
    for (std::string c; std::getline(mean, c, ',');) cells.push_back(c);
    EXPECT_EQ(cells[0], "(mean)");
    EXPECT_NEAR(std::stod(cells[3]), sum / 5, 1e-12 * sum);
}

TEST(AppBatch, SerialParallelAndShardedMergedAreIdentical) {
    TempDir tmp("exotendon-batch");
    const std::string manifest = smallManifest(tmp);
    const std::string m = "batch " + quote(manifest) + kFast + " --out ";
    ASSERT_EQ(runApp(m + quote(tmp / "serial")).exitCode, 0);
    const AppRun parallel = runApp(m + quote(tmp / "parallel") + " --jobs 2");
    ASSERT_EQ(parallel.exitCode, 0) << parallel.output;
    EXPECT_NE(parallel.output.find("about"), std::string::npos) << parallel.output;  // time left
    expectSameFolders(tmp / "serial", tmp / "parallel");
    // three shards, one of them chosen by Slurm's variables
    ASSERT_EQ(runApp(m + quote(tmp / "s1") + " --shard 1/3").exitCode, 0);
    ASSERT_EQ(runApp(m + quote(tmp / "s2") + " --shard 2/3 --jobs 2").exitCode, 0);
    const AppRun slurm =
        test::runShell("SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=1 " +
                       quote(EXOTENDON_APP) + " " + m + quote(tmp / "s3") + " 2>&1");
    ASSERT_EQ(slurm.exitCode, 0) << slurm.output;
    EXPECT_NE(slurm.output.find("in shard 3/3"), std::string::npos) << slurm.output;
    EXPECT_TRUE(fs::exists(tmp / "s1/trials/d70"));
    EXPECT_TRUE(fs::exists(tmp / "s1/trials/d85"));
    EXPECT_FALSE(fs::exists(tmp / "s1/trials/d60"));
    // a missing part is refused
    const AppRun partial = runApp("merge " + quote(tmp / "s1") + " " + quote(tmp / "s2") +
                                  " --no-plots --out " + quote(tmp / "partial"));
    EXPECT_EQ(partial.exitCode, 2) << partial.output;
    EXPECT_NE(partial.output.find("3/3 not given"), std::string::npos) << partial.output;
    const AppRun inside =
        runApp("merge " + quote(tmp / "s1") + " " + quote(tmp / "s2") + " " + quote(tmp / "s3") +
               " --no-plots --out " + quote(tmp / "s1/merged"));
    EXPECT_EQ(inside.exitCode, 2) << inside.output;
    EXPECT_NE(inside.output.find("lies inside the folder to merge"), std::string::npos)
        << inside.output;
    EXPECT_FALSE(fs::exists(tmp / "s1/merged"));
    const AppRun merged = runApp("merge " + quote(tmp / "s3") + " " + quote(tmp / "s1") + " " +
                                 quote(tmp / "s2") + " --no-plots --out " + quote(tmp / "merged"));
    ASSERT_EQ(merged.exitCode, 0) << merged.output;
    expectSameFolders(tmp / "serial", tmp / "merged");
}

TEST(AppBatch, ResumeSkipsFinishedTrialsAndRedoesACorruptedOne) {
    TempDir tmp("exotendon-batch");
    const std::string manifest = smallManifest(tmp);
    const std::string m = "batch " + quote(manifest) + kFast + " --out " + quote(tmp / "out");
    ASSERT_EQ(runApp(m).exitCode, 0);
    const auto before = folderContents(tmp / "out", Folders::Listed);
    const fs::path kept = tmp.path() / "out/trials/d70/summary.csv";
    const auto keptTime = fs::last_write_time(kept);
    // corrupt one trial's file, delete another trial's series file
    {
        std::ofstream f(tmp / "out/trials/d60/summary.csv", std::ios::app);
        f << "1,2,3\n";
    }
    const fs::path series = *fs::directory_iterator(tmp.path() / "out/trials/raj/series");
    fs::remove(series);
    const AppRun again = runApp(m);
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_NE(again.output.find("2 to run on 1 thread(s), 3 finished before (verified)"),
              std::string::npos)
        << again.output;
    EXPECT_NE(again.output.find("d60 done"), std::string::npos) << again.output;
    EXPECT_NE(again.output.find("raj done"), std::string::npos) << again.output;
    EXPECT_EQ(again.output.find("d70 done"), std::string::npos) << again.output;
    EXPECT_EQ(fs::last_write_time(kept), keptTime);  // not rewritten
    EXPECT_TRUE(folderContents(tmp / "out", Folders::Listed) ==
                before);  // and everything as the first run wrote it
    // a third run has nothing to do
    const AppRun third = runApp(m);
    EXPECT_NE(third.output.find("0 to run"), std::string::npos) << third.output;
    // what a run killed without cleanup leaves (SIGKILL): a trial without its record and the
    // temporary folder of a process that is gone; the next run redoes the one, removes the other
    fs::remove(tmp.path() / "out/trials/d85.done.json");
    fs::create_directories(tmp.path() / "out/trials/d85.tmp-2147483600-3/series");
    write(tmp / "out/trials/d85.tmp-2147483600-3/series/stride1_k00_0.000.csv", "half\n");
    const AppRun fourth = runApp(m);
    ASSERT_EQ(fourth.exitCode, 0) << fourth.output;
    EXPECT_NE(fourth.output.find("1 to run"), std::string::npos) << fourth.output;
    EXPECT_TRUE(folderContents(tmp / "out", Folders::Listed) == before);
}

// Issue 31 (2): the record digested the outputs only, so a re-run after an input file changed
// said "1 finished before (verified)" and kept the old results. The record now holds the size and
// digest of every input file; a changed input redoes the trial, naming the file.
TEST(AppBatch, ResumeRedoesATrialWhoseInputFileChanged) {
    TempDir tmp("exotendon-batch");
    std::ifstream in(test::sourceFile("data/default_stride.csv"));
    std::string text, line, halved;
    while (std::getline(in, line)) text += line + "\n";
    const std::string stride = tmp / "stride.csv";
    write(stride, text);
    const std::string manifest = tmp / "manifest.csv";
    write(manifest, "id,stride,periodic,resample\ns1,stride.csv,yes,200\n");
    const std::string m = "batch " + quote(manifest) + kFast + " --out " + quote(tmp / "out");
    ASSERT_EQ(runApp(m).exitCode, 0);
    const nlohmann::json record =
        nlohmann::json::parse(std::ifstream(tmp.path() / "out/trials/s1.done.json"));
    ASSERT_TRUE(record.contains("inputs")) << record.dump(2);
    EXPECT_EQ(record["inputs"].size(), 1u);
    EXPECT_EQ(
        record["inputs"].value(stride, ""), std::to_string(text.size()) + ":" + [&] {
            char buf[17];
            std::snprintf(buf, sizeof buf, "%016llx",
                          static_cast<unsigned long long>(fnv1a64Lanes(text)));
            return std::string(buf);
        }());
    const auto population = [&] {
        std::ifstream f(tmp.path() / "out/population.csv");
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    const std::string before = population();
    // halve the moment column (the third, pf_moment) of every data row
    std::istringstream rows(text);
    while (std::getline(rows, line)) {
        const std::size_t b = line.find(','), c = line.find(',', b + 1);
        if (line.empty() || line[0] == '#' || line[0] == 't' || c == std::string::npos) {
            halved += line + "\n";
            continue;
        }
        const std::size_t end = std::min(line.find(',', c + 1), line.size());
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.12g", 0.5 * std::stod(line.substr(c + 1, end - c - 1)));
        halved += line.substr(0, c + 1) + buf + line.substr(end) + "\n";
    }
    write(stride, halved);
    const AppRun again = runApp(m);
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_NE(again.output.find("1 to run on 1 thread(s), 0 finished before"), std::string::npos)
        << again.output;
    EXPECT_NE(
        again.output.find("trial s1 (" + manifest + ":2) is run again: the input file " + stride +
                          " changed (" + std::to_string(text.size()) + " bytes, digest "),
        std::string::npos)
        << again.output;
    EXPECT_NE(population(), before);  // the population is that of the changed file
    // unchanged now: nothing to do
    const AppRun third = runApp(m);
    EXPECT_NE(third.output.find("0 to run"), std::string::npos) << third.output;
}

// Issue 31 (15): the sweep's model choices are on every command that sweeps (defined once,
// addSweepModelOptions); `uncertainty --compensation` and `batch --metabolics` were refused.
TEST(AppBatch, EveryCommandThatSweepsTakesTheModelChoices) {
    for (const char* command : {"sweep", "batch", "uncertainty", "design"}) {
        const AppRun help = runApp(std::string(command) + " --help");
        ASSERT_EQ(help.exitCode, 0) << help.output;
        for (const char* option :
             {"--metabolics", "--compensation", "--pf-share", "--passive-excess"})
            EXPECT_NE(help.output.find(option), std::string::npos) << command << " " << option;
    }
    TempDir tmp("exotendon-batch");
    const std::string manifest = tmp / "manifest.csv";
    write(manifest, "id,resample\nd,100\n");
    const AppRun run = runApp("batch " + quote(manifest) +
                              " --stiffness 0,0.5,1 --no-plots --metabolics umberger2010 "
                              "--compensation muscle --pf-share 0.3 --out " +
                              quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json record =
        nlohmann::json::parse(std::ifstream(tmp.path() / "out/trials/d.done.json"));
    const std::string command = record["command"];
    EXPECT_NE(command.find("--metabolics umberger2010 --compensation muscle --pf-share 0.3"),
              std::string::npos)
        << command;
    const nlohmann::json summary =
        nlohmann::json::parse(std::ifstream(tmp.path() / "out/trials/d/summary.json"));
    EXPECT_NE(summary.dump().find("umberger2010"), std::string::npos);
}

// Issue 31 (10): shards of a manifest that changed between their runs were told "another manifest
// or other options" with two identical commands; the message now says what differs.
TEST(AppBatch, MergeOfShardsOfAChangedManifestSaysWhatDiffers) {
    TempDir tmp("exotendon-batch");
    const std::string manifest = tmp / "manifest.csv";
    write(manifest, "id,resample\na,100\nb,100\n");
    const std::string m = "batch " + quote(manifest) + " --stiffness 0,0.5,1 --no-plots --out ";
    ASSERT_EQ(runApp(m + quote(tmp / "s1") + " --shard 1/2").exitCode, 0);
    write(manifest, "id,resample\na,100\nb,100\nc,100\n");
    ASSERT_EQ(runApp(m + quote(tmp / "s2") + " --shard 2/2").exitCode, 0);
    const AppRun merged = runApp("merge " + quote(tmp / "s1") + " " + quote(tmp / "s2") +
                                 " --no-plots --out " + quote(tmp / "merged"));
    EXPECT_EQ(merged.exitCode, 2) << merged.output;
    EXPECT_NE(merged.output.find("s2: ran on 3 rows of " + manifest + ", " + (tmp / "s1") +
                                 " on 2: the manifest changed between the shards' runs"),
              std::string::npos)
        << merged.output;
    EXPECT_FALSE(fs::exists(tmp / "merged"));
}

TEST(AppBatch, RefusesAFolderItDidNotWrite) {
    TempDir tmp("exotendon-batch");
    const std::string manifest = smallManifest(tmp);
    fs::create_directories(tmp / "thesis");
    write(tmp / "thesis/chapter1.tex", "precious\n");
    const AppRun run =
        runApp("batch " + quote(manifest) + kFast + " --out " + quote(tmp / "thesis"));
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("not an exotendon batch result"), std::string::npos) << run.output;
    EXPECT_EQ(test::readText(tmp / "thesis/chapter1.tex"), "precious\n");
    EXPECT_EQ(folderContents(tmp / "thesis", Folders::Listed).size(), 1u);
    // a batch folder with a foreign file in it
    ASSERT_EQ(runApp("batch " + quote(manifest) + kFast + " --out " + quote(tmp / "out")).exitCode,
              0);
    write(tmp / "out/trials/notes.txt", "mine\n");
    const AppRun again =
        runApp("batch " + quote(manifest) + kFast + " --out " + quote(tmp / "out"));
    EXPECT_EQ(again.exitCode, 2) << again.output;
    EXPECT_NE(again.output.find("'trials/notes.txt' is not one of the files"), std::string::npos)
        << again.output;
    EXPECT_EQ(test::readText(tmp / "out/trials/notes.txt"), "mine\n");
    fs::remove(tmp / "out/trials/notes.txt");
    // a file that only looks like a trial record is not one
    write(tmp / "out/trials/old.done.json", "{\"mine\": true}\n");
    const AppRun record =
        runApp("batch " + quote(manifest) + kFast + " --out " + quote(tmp / "out"));
    EXPECT_EQ(record.exitCode, 2) << record.output;
    EXPECT_NE(record.output.find("'trials/old.done.json' is not one of the files"),
              std::string::npos)
        << record.output;
    EXPECT_TRUE(fs::exists(tmp / "out/trials/old.done.json"));
    // a sweep result is not a batch folder either
    ASSERT_EQ(runApp("sweep --no-plots --stiffness 0,1 --out " + quote(tmp / "sweep")).exitCode, 0);
    const AppRun onSweep =
        runApp("batch " + quote(manifest) + kFast + " --out " + quote(tmp / "sweep"));
    EXPECT_EQ(onSweep.exitCode, 2) << onSweep.output;
    EXPECT_NE(onSweep.output.find("sweep result, not a batch"), std::string::npos)
        << onSweep.output;
    // an output folder holding the manifest
    const AppRun inside =
        runApp("batch " + quote(manifest) + kFast + " --out " + quote(tmp.path().string()));
    EXPECT_EQ(inside.exitCode, 2) << inside.output;
}

TEST(AppBatch, PopulationFiguresAreMadeAndReproducible) {
    TempDir tmp("exotendon-batch");
    write(tmp / "manifest.csv", "id,resample,mass\na,200,\nb,200,80\nc,200,62\n");
    const std::string m = "batch " + quote(tmp / "manifest.csv") +
                          " --stiffness 0,0.25,0.5,0.75,1 --svg --out " + quote(tmp / "out");
    const AppRun run = runApp(m);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("figures: "), std::string::npos) << run.output;
    const std::string curves = test::readText(tmp / "out/figures/population_curves.svg");
    for (const char* id :
         {"trial_curve_0", "trial_curve_1", "trial_curve_2", "mean_curve", "sd_curve"})
        EXPECT_NE(curves.find(std::string("id=\"") + id), std::string::npos) << id;
    EXPECT_EQ(curves.find("trial_curve_3"), std::string::npos);
    const std::string spots = test::readText(tmp / "out/figures/population_sweet_spot.svg");
    for (const char* id : {"trial_sweet_spot_percent_k_see_2", "mean_saving_percent",
                           "median_sweet_spot_k_rot_Nm_per_rad"})
        EXPECT_NE(spots.find(std::string("id=\"") + id), std::string::npos) << id;
    // a re-run resumes every trial and redraws the same bytes; the figures are the batch's own
    const AppRun again = runApp(m);
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_NE(again.output.find("0 to run"), std::string::npos) << again.output;
    EXPECT_EQ(test::readText(tmp / "out/figures/population_curves.svg"), curves);
    EXPECT_EQ(test::readText(tmp / "out/figures/population_sweet_spot.svg"), spots);
}

TEST(AppBatch, ExampleManifestRuns) {
    TempDir tmp("exotendon-batch");
    const AppRun run = runApp("batch " + quote(test::sourceFile("examples/manifest.csv")) +
                              " --no-plots --jobs 2 --out " + quote(tmp / "out"));
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("8 trial(s) finished, 0 failed"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace exotendon
