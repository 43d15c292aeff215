#include <gtest/gtest.h>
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
        EXPECT_TRUE(out.warnings().empty());
        EXPECT_THROW(out.commit(), std::logic_error);
    }
    EXPECT_EQ(readText(target / "summary.csv"), "new");
    EXPECT_EQ(entries(base / "results"), std::vector<std::string>{"sweep"});
    fs::remove_all(base);
}

TEST(IoAtomicDirectory, CommitReplacesAnOldFolderWhole) {
    const fs::path base = freshDir();
    const fs::path target = base / "out";
    fs::create_directories(target / "old_sub");
    writeText(target / "summary.csv", "old");
    writeText(target / "old_only.csv", "old");
    writeText(target / "old_sub" / "x.sto", "old");
    {
        AtomicDirectory out(target.string() + "/");  // a trailing slash names the same folder
        EXPECT_EQ(out.target(), target);
        writeText(out.file("summary.csv"), "new");
        out.commit();
    }
    EXPECT_EQ(entries(target), std::vector<std::string>{"summary.csv"});
    EXPECT_EQ(readText(target / "summary.csv"), "new");
    EXPECT_EQ(entries(base), std::vector<std::string>{"out"});  // no .tmp- or .old- left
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
    fs::create_directories(base / "kept");
    writeText(base / "kept" / "summary.csv", "old");
    {
        AtomicDirectory out(base / "kept");
        writeText(out.file("summary.csv"), "new");
    }
    EXPECT_EQ(entries(base), std::vector<std::string>{"kept"});
    EXPECT_EQ(readText(base / "kept" / "summary.csv"), "old");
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
