#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "exotendon/io/AtomicDirectory.h"

namespace exotendon {
namespace {

namespace fs = std::filesystem;

fs::path freshDir() {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir = fs::temp_directory_path() /
                         ("exotendon_io_atomic_" + test + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// names of the entries of `dir`
std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(IoAtomicDirectory, CommitCreatesTheTargetAndItsParents) {
    const fs::path base = freshDir();
    const fs::path target = base / "results" / "sweep";
    {
        AtomicDirectory out(target);
        EXPECT_EQ(out.target(), target);
        EXPECT_TRUE(fs::is_directory(out.path()));
        EXPECT_EQ(
            out.path().filename().string().rfind("sweep.tmp-" + std::to_string(getpid()) + "-", 0),
            0u);
        EXPECT_EQ(out.path().parent_path(), target.parent_path());
        writeText(out.file("summary.csv"), "new");
        EXPECT_FALSE(fs::exists(target));  // nothing visible before commit
        out.commit();
        EXPECT_TRUE(out.committed());
        EXPECT_TRUE(out.warnings().empty()) << out.warnings().front();
        EXPECT_THROW(out.commit(), std::logic_error);
    }
    EXPECT_EQ(readText(target / "summary.csv"), "new");
    EXPECT_EQ(entries(base / "results"), std::vector<std::string>{"sweep"});
    fs::remove_all(base);
}

/// a result folder as a previous run leaves it: files and a manifest listing them
void makeResult(const fs::path& target, const std::vector<std::string>& files,
                AtomicDirectory::Spec spec = {}) {
    AtomicDirectory out(target, std::move(spec));
    for (const std::string& f : files) {
        fs::create_directories((out.path() / f).parent_path());
        writeText(out.file(f), "old " + f);
    }
    out.commit();
}

TEST(IoAtomicDirectory, CommitReplacesAnOldResultWhole) {
    const fs::path base = freshDir();
    const fs::path target = base / "out";
    makeResult(target, {"summary.csv", "old_only.csv", "old_sub/x.sto"});
    EXPECT_EQ(entries(target), (std::vector<std::string>{AtomicDirectory::kManifest, "old_only.csv",
                                                         "old_sub", "summary.csv"}));
    {
        AtomicDirectory out(target.string() + "/");  // a trailing slash names the same folder
        EXPECT_EQ(out.target(), target);
        writeText(out.file("summary.csv"), "new");
        out.commit();
    }
    EXPECT_EQ(entries(target),
              (std::vector<std::string>{AtomicDirectory::kManifest, "summary.csv"}));
    EXPECT_EQ(readText(target / "summary.csv"), "new");
    EXPECT_EQ(entries(base), std::vector<std::string>{"out"});  // no .tmp- or .old- left
    fs::remove_all(base);
}

TEST(IoAtomicDirectory, ManifestNamesProgramCommandAndFiles) {
    const fs::path base = freshDir();
    makeResult(base / "out", {"b.csv", "series/a.sto"},
               {"sweep", "exotendon sweep --out out", {}, {"figures"}, false});
    const std::string m = readText(base / "out" / AtomicDirectory::kManifest);
    for (const char* s : {"\"program\": \"exotendon\"", "\"kind\": \"sweep\"",
                          "\"command\": \"exotendon sweep --out out\"", "\"b.csv\"",
                          "\"series/a.sto\"", "\"added_later\"", "\"version\""})
        EXPECT_NE(m.find(s), std::string::npos) << s << " not in\n" << m;
    fs::remove_all(base);
}

TEST(IoAtomicDirectory, NoCommitLeavesNeitherTempNorTarget) {
    const fs::path base = freshDir();
    try {
        AtomicDirectory out(base / "new");
        writeText(out.file("half.csv"), "half-written");
        throw std::runtime_error("simulation failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_TRUE(entries(base).empty());

    // an existing result survives a failed run untouched
    makeResult(base / "kept", {"summary.csv"});
    {
        AtomicDirectory out(base / "kept");
        writeText(out.file("summary.csv"), "new");
    }
    EXPECT_EQ(entries(base), std::vector<std::string>{"kept"});
    EXPECT_EQ(readText(base / "kept" / "summary.csv"), "old summary.csv");
    fs::remove_all(base);
}

// Why (issue 18): `--out .` in a folder of the user's deleted the folder's files.
TEST(IoAtomicDirectory, RefusesAFolderItDidNotWriteAndChangesNothing) {
    const fs::path base = freshDir();
    const fs::path thesis = base / "thesis";
    fs::create_directories(thesis / "chapters");
    writeText(thesis / "thesis.tex", "my thesis");
    writeText(thesis / "chapters" / "one.tex", "chapter");
    try {
        AtomicDirectory out(thesis);
        FAIL() << "a folder of the user's was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), thesis.string());
        const std::string what = e.what();
        EXPECT_NE(what.find("refusing to replace"), std::string::npos) << what;
        EXPECT_NE(what.find("'chapters'"), std::string::npos) << what;  // the first, sorted
    }
    EXPECT_THROW(AtomicDirectory::check(thesis, {}), InputError);
    EXPECT_EQ(readText(thesis / "thesis.tex"), "my thesis");
    EXPECT_EQ(readText(thesis / "chapters" / "one.tex"), "chapter");
    EXPECT_EQ(entries(base), std::vector<std::string>{"thesis"});

    // An empty folder is fine.
    fs::create_directories(base / "empty");
    EXPECT_NO_THROW(AtomicDirectory::check(base / "empty", {}));
    fs::remove_all(base);
}

TEST(IoAtomicDirectory, RefusesAResultWithAFileAddedByTheUser) {
    const fs::path base = freshDir();
    const fs::path target = base / "out";
    makeResult(target, {"summary.csv", "series/a.csv"}, {"sweep", "", {}, {"figures"}, false});
    // what a later step adds and records is owned, and so are the plot script's temporary names
    fs::create_directories(target / "figures" / "deep");
    writeText(target / "figures" / "a.png", "png");
    writeText(target / "figures" / "deep" / "b.svg", "svg");
    AtomicDirectory::recordAdditions(target, {"figures"});
    fs::create_directories(target / ".figures.tmp-12");
    EXPECT_NO_THROW(AtomicDirectory::check(target, {}));
    EXPECT_EQ(AtomicDirectory::firstUnrecordedAddition(target, {"figures"}), "");
    // a file of the user's inside figures/ is foreign (Why: it was deleted with the figures), as
    // is a folder of the user's there or one only named like the later step's temporary folders
    for (const fs::path& mine : {fs::path("figures/poster.svg"), fs::path("figures/mine/keep.txt"),
                                 fs::path("figures.backup/old.png")}) {
        fs::create_directories((target / mine).parent_path());
        writeText(target / mine, "mine");
        const std::string named =
            mine.parent_path() == "figures" ? mine.generic_string() : mine.parent_path().string();
        try {
            AtomicDirectory out(target);
            FAIL() << mine << " of the user's was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("'" + named + "'"), std::string::npos) << e.what();
        }
        if (named.rfind("figures/", 0) == 0) {
            EXPECT_EQ(AtomicDirectory::firstUnrecordedAddition(target, {"figures"}), named);
        }
        EXPECT_EQ(readText(target / mine), "mine");
        fs::remove_all(target / named);
    }
    EXPECT_NO_THROW(AtomicDirectory::check(target, {}));
    writeText(target / "series" / "notes.txt", "mine");
    try {
        AtomicDirectory out(target);
        FAIL() << "a result with a file of the user's was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'series/notes.txt'"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readText(target / "series" / "notes.txt"), "mine");
    EXPECT_EQ(entries(base), std::vector<std::string>{"out"});
    fs::remove_all(base);
}

// Writes a new summary.csv into `target` in place (file by file, as where no sibling can be
// made) and expects the result to hold it and the manifest only.
void commitSummaryInPlace(const fs::path& target) {
    AtomicDirectory::Spec spec;
    spec.inPlace = true;
    {
        AtomicDirectory out(target, spec);
        writeText(out.file("summary.csv"), "new");
        out.commit();
    }
    EXPECT_EQ(entries(target),
              (std::vector<std::string>{AtomicDirectory::kManifest, "summary.csv"}));
}

// Written file by file (a mount point), the old result's recorded figures and their record go
// with it; its figures folder goes only once empty.
TEST(IoAtomicDirectory, InPlaceCommitRemovesTheRecordedFiguresOnly) {
    const fs::path base = freshDir();
    const fs::path target = base / "out";
    makeResult(target, {"summary.csv"}, {"sweep", "", {}, {"figures", "report.html"}, false});
    fs::create_directories(target / "figures");
    writeText(target / "figures" / "a.svg", "svg");
    writeText(target / "report.html", "html");
    AtomicDirectory::recordAdditions(target, {"figures", "report.html"});
    commitSummaryInPlace(target);
    // the record removes only what it lists: a file added after it stays, with its folder
    fs::create_directories(target / "figures");
    writeText(target / "figures" / "a.svg", "svg");
    AtomicDirectory::recordAdditions(target, {"figures"});
    writeText(target / "figures" / "late.txt", "mine");
    AtomicDirectory::removeAdditions(target, {"figures"});
    EXPECT_EQ(entries(target / "figures"), std::vector<std::string>{"late.txt"});
    EXPECT_FALSE(fs::exists(target / AtomicDirectory::kAdditions));
    fs::remove_all(base);
}

// A result written before manifests existed (results/default of an earlier version) is still
// replaced, as long as it holds only the names exotendon writes.
TEST(IoAtomicDirectory, ALegacyResultWithoutManifestIsReplaced) {
    const fs::path base = freshDir();
    const fs::path target = base / "default";
    fs::create_directories(target / "series");
    fs::create_directories(target / "figures");
    writeText(target / "summary.json", "{\"program\": \"exotendon sweep\"}");
    writeText(target / "summary.csv", "old");
    writeText(target / "series" / "stride1_k0.000.csv", "old");
    writeText(target / "figures" / "a.png", "old");
    // its figures cannot be told from files of the user's (no record of the figures written):
    // they are refused too, until moved away
    try {
        AtomicDirectory::check(target, {});
        FAIL() << "an unrecorded figure was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("holds 'figures/a.png'"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("If this is a result of an earlier exotendon, which "
                                             "did not record the figures it wrote"),
                  std::string::npos)
            << e.what();
    }
    fs::remove(target / "figures" / "a.png");
    EXPECT_NO_THROW(AtomicDirectory::check(target, {}));
    writeText(target / "notes.txt", "mine");
    EXPECT_THROW(AtomicDirectory::check(target, {}), InputError);
    fs::remove(target / "notes.txt");
    // in place too (the known names removed, nothing else)
    commitSummaryInPlace(target);
    // another program's summary.json is not ours
    fs::create_directories(base / "other");
    writeText(base / "other" / "summary.json", "{\"program\": \"somebody else\"}");
    EXPECT_THROW(AtomicDirectory::check(base / "other", {}), InputError);
    fs::remove_all(base);
}

// Why (issue 18): with --out set to an input's folder the input itself was gone.
TEST(IoAtomicDirectory, RefusesAFolderThatContainsAnInput) {
    const fs::path base = freshDir();
    fs::create_directories(base / "data" / "deep");
    writeText(base / "data" / "deep" / "trial.sto", "input");
    for (const fs::path& out : {base / "data", base / "data" / "deep", base}) {
        AtomicDirectory::Spec spec;
        spec.inputs = {(base / "data" / "deep" / "trial.sto").string()};
        try {
            AtomicDirectory dir(out, spec);
            FAIL() << out << " holds the input and was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("contains the input file"), std::string::npos)
                << e.what();
        }
    }
    // a sibling folder is fine, and so is a folder whose name merely starts like the input's
    AtomicDirectory::Spec spec;
    spec.inputs = {(base / "data" / "deep" / "trial.sto").string()};
    EXPECT_NO_THROW(AtomicDirectory::check(base / "dat", spec));
    EXPECT_NO_THROW(AtomicDirectory::check(base / "data" / "dee", spec));
    EXPECT_EQ(readText(base / "data" / "deep" / "trial.sto"), "input");
    fs::remove_all(base);
}

// Why (issue 18): a symlinked --out was replaced by a real folder.
TEST(IoAtomicDirectory, ASymlinkWritesIntoItsTarget) {
    const fs::path base = freshDir();
    fs::create_directories(base / "real");
    fs::create_directory_symlink(base / "real", base / "link");
    {
        AtomicDirectory out(base / "link");
        EXPECT_EQ(out.target(), fs::canonical(base / "real"));
        writeText(out.file("summary.csv"), "new");
        out.commit();
    }
    EXPECT_TRUE(fs::is_symlink(base / "link"));
    EXPECT_EQ(readText(base / "real" / "summary.csv"), "new");
    EXPECT_EQ(entries(base), (std::vector<std::string>{"link", "real"}));
    // a link to nothing is refused
    fs::create_directory_symlink(base / "missing", base / "dangling");
    EXPECT_THROW(AtomicDirectory out(base / "dangling"), InputError);
    EXPECT_TRUE(fs::is_symlink(base / "dangling"));
    fs::remove_all(base);
}

// Why (issue 18): a mount point as --out always failed ("busy"). In place, file by file.
TEST(IoAtomicDirectory, InPlaceWritesFileByFileIntoTheTarget) {
    const fs::path base = freshDir();
    const fs::path target = base / "mnt";
    makeResult(target, {"summary.csv", "old_only.csv", "series/old.sto"});
    AtomicDirectory::Spec spec;
    spec.inPlace = true;
    {
        AtomicDirectory out(target, spec);
        EXPECT_TRUE(out.inPlace());
        EXPECT_EQ(out.path().parent_path(), target);  // staging inside the target
        fs::create_directories(out.path() / "series");
        writeText(out.file("summary.csv"), "new");
        writeText(out.file("series/new.sto"), "new");
        EXPECT_EQ(readText(target / "summary.csv"), "old summary.csv");  // not yet
        out.commit();
    }
    EXPECT_EQ(entries(target),
              (std::vector<std::string>{AtomicDirectory::kManifest, "series", "summary.csv"}));
    EXPECT_EQ(entries(target / "series"), std::vector<std::string>{"new.sto"});
    EXPECT_EQ(readText(target / "summary.csv"), "new");
    EXPECT_EQ(entries(base), std::vector<std::string>{"mnt"});
    // an unfinished in-place run leaves the old result
    {
        AtomicDirectory out(target, spec);
        writeText(out.file("summary.csv"), "unfinished");
    }
    EXPECT_EQ(entries(target),
              (std::vector<std::string>{AtomicDirectory::kManifest, "series", "summary.csv"}));
    EXPECT_EQ(readText(target / "summary.csv"), "new");
    fs::remove_all(base);
}

// Why (issue 18): of two runs on one --out the loser exited 2 or left an .old- folder.
TEST(IoAtomicDirectory, AConcurrentReplacementIsReportedAndLeavesNothing) {
    const fs::path base = freshDir();
    for (const bool existing : {false, true}) {
        const fs::path target = base / (existing ? "existing" : "absent");
        if (existing) makeResult(target, {"summary.csv"});
        {
            AtomicDirectory a(target), b(target);
            writeText(a.file("summary.csv"), "a");
            writeText(b.file("summary.csv"), "b");
            a.commit();
            EXPECT_THROW(b.commit(), ConcurrentWriteError);
        }
        EXPECT_EQ(readText(target / "summary.csv"), "a");
    }
    EXPECT_EQ(entries(base), (std::vector<std::string>{"absent", "existing"}));
    // in place too
    AtomicDirectory::Spec spec;
    spec.inPlace = true;
    {
        AtomicDirectory a(base / "existing", spec), b(base / "existing", spec);
        writeText(a.file("summary.csv"), "a2");
        writeText(b.file("summary.csv"), "b2");
        a.commit();
        EXPECT_THROW(b.commit(), ConcurrentWriteError);
    }
    EXPECT_EQ(readText(base / "existing" / "summary.csv"), "a2");
    EXPECT_EQ(entries(base / "existing"),
              (std::vector<std::string>{AtomicDirectory::kManifest, "summary.csv"}));
    fs::remove_all(base);
}

// Why (issue 18): a write-protected old result was replaced with a warning and left an .old-.
// Whether replacing `dir` is refused with an InputError; as root (which ignores write
// protection: CI runs as root) the check runs in a child process that has dropped to the
// unprivileged user `nobody`, owner of the folder.
bool refusesAsUser(const fs::path& base, const fs::path& dir) {
    if (::geteuid() != 0) {
        try {
            AtomicDirectory out(dir);
        } catch (const InputError&) {
            return true;
        }
        return false;
    }
    const uid_t nobody = 65534;
    for (const auto& e : fs::recursive_directory_iterator(base))
        if (::lchown(e.path().c_str(), nobody, nobody) != 0) return false;
    if (::lchown(base.c_str(), nobody, nobody) != 0) return false;
    const pid_t child = ::fork();
    if (child == 0) {
        if (::setgid(nobody) != 0 || ::setuid(nobody) != 0) ::_exit(3);
        try {
            AtomicDirectory out(dir);
        } catch (const InputError&) {
            ::_exit(0);
        } catch (...) {
            ::_exit(2);
        }
        ::_exit(1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST(IoAtomicDirectory, AWriteProtectedOldResultIsRefused) {
    const fs::path base = freshDir();
    makeResult(base / "out", {"series/a.csv"});
    fs::permissions(base / "out" / "series", fs::perms::owner_write, fs::perm_options::remove);
    EXPECT_TRUE(refusesAsUser(base, base / "out"));
    fs::permissions(base / "out" / "series", fs::perms::owner_write, fs::perm_options::add);
    EXPECT_FALSE(refusesAsUser(base, base / "out"));  // writable again: accepted
    EXPECT_EQ(entries(base), std::vector<std::string>{"out"});
    fs::remove_all(base);
}

TEST(IoAtomicDirectory, ErrorsNameTheFolder) {
    const fs::path base = freshDir();
    writeText(base / "file", "x");
    try {
        AtomicDirectory out(base / "file");
        FAIL() << "a file was accepted as the output folder";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (base / "file").string());
        EXPECT_NE(std::string(e.what()).find("not a folder"), std::string::npos);
    }
    try {
        AtomicDirectory out(base / "file" / "below");  // the parent is a file
        FAIL() << "a folder below a file was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (base / "file").string());
        EXPECT_NE(std::string(e.what()).find("cannot create"), std::string::npos);
    }
    EXPECT_EQ(entries(base), std::vector<std::string>{"file"});
    fs::remove_all(base);
}

}  // namespace
}  // namespace exotendon
