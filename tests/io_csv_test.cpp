#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "exotendon/io/CsvFile.h"
#include "exotendon/output/OutputFiles.h"
#include "support/Paths.h"
#include "support/ReaderChecks.h"

namespace exotendon {
namespace {

using test::contains;
using test::sameBits;

namespace fs = std::filesystem;

std::string data(const std::string& name) {
    return std::string(EXOTENDON_SOURCE_DIR) + "/tests/data/io/" + name;
}

fs::path freshDir() {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir =
        fs::temp_directory_path() / ("exotendon_io_csv_" + test + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(IoCsv, CommentsQuotedLabelsAndValues) {
    const Table t = readCsv(data("small.csv"));
    EXPECT_EQ(t.name, "small");
    EXPECT_EQ(t.comments, (std::vector<std::string>{"first comment", "second comment"}));
    EXPECT_EQ(t.labels, (std::vector<std::string>{"time_s", "angle_deg", "moment_Nm"}));
    EXPECT_FALSE(t.inDegrees.has_value());
    EXPECT_EQ(t.time(), (std::vector<double>{0, 0.01, 0.02}));
    EXPECT_EQ(t.column("angle_deg"), (std::vector<double>{1.5, 2.5, 3.5}));
    EXPECT_TRUE(t.warnings.empty());
}

TEST(IoCsv, RealGaitCycleFile) {
    EXOTENDON_REQUIRE_UNLICENSED(test::sharedRaw("moore-anklegaitmodel/T016_S08.csv"));
    const Table t = readCsv(test::sharedRaw("moore-anklegaitmodel/T016_S08.csv"));
    EXPECT_EQ(t.comments.size(), 1u);
    EXPECT_EQ(t.labels.front(), "percent_gait_cycle");
    EXPECT_EQ(t.columnCount(), 9u);
    EXPECT_EQ(t.rowCount(), 100u);
    EXPECT_EQ(t.time().back(), 0.99);
    EXPECT_EQ(t.column("Right_Ankle_PlantarFlexion_Angle_Mean").front(), -1.6014199917396195);
    EXPECT_EQ(t.column("RightBeltSpeed_Std").back(), 0.00458125090321842);
}

TEST(IoCsv, MalformedFilesGiveLineAndReason) {
    test::expectBadFiles(
        [](const std::string& p) { return readCsv(p); }, data,
        {
            {"ragged.csv", 3, "", "row has 2 values, expected 3"},
            {"non_numeric.csv", 3, "b", "'abc' is not a number"},
            {"inf.csv", 3, "a", "'inf' is not finite"},
            {"duplicate_time.csv", 4, "time", "duplicate time 1 on line 4 after 1 on line 3"},
            {"comment_only.csv", 0, "", "no label line"},
            {"empty.sto", 0, "", "file is empty"},
            {"missing.csv", 0, "", "cannot open file for reading"},
        });
}

TEST(IoCsv, WriteReadRoundTripIsBitwise) {
    const fs::path dir = freshDir();
    const std::string path = (dir / "out.csv").string();
    const std::vector<double> time = {0.0, 0.001, 0.1 + 0.2, 7.0};
    const std::vector<double> a = {-0.0, 5e-324, 1.0 / 3.0, -std::numeric_limits<double>::max()};
    writeCsv(path, {"time", "theta_rad"}, {&time, &a}, {"exotendon 0.1.0", "K_EXO = 10 kN/m"});
    const Table t = readCsv(path);
    EXPECT_EQ(t.comments, (std::vector<std::string>{"exotendon 0.1.0", "K_EXO = 10 kN/m"}));
    EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "theta_rad"}));
    ASSERT_EQ(t.rowCount(), time.size());
    for (std::size_t i = 0; i < time.size(); ++i) {
        EXPECT_TRUE(sameBits(t.columns[0][i], time[i])) << i;
        EXPECT_TRUE(sameBits(t.columns[1][i], a[i])) << i;
    }
    fs::remove_all(dir);
}

TEST(IoCsv, WriterRefusesNonFiniteValuesAndBadLabels) {
    const fs::path dir = freshDir();
    const std::string path = (dir / "bad.csv").string();
    const std::vector<double> time = {0, 1}, nan = {0, std::numeric_limits<double>::quiet_NaN()};
    try {
        writeCsv(path, {"time", "force_N"}, {&time, &nan});
        FAIL() << "NaN written";
    } catch (const NumericalError& e) {
        EXPECT_TRUE(contains(e.what(), "column 'force_N', row 2"));
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_THROW(writeCsv(path, {"time", "a,b"}, {&time, &time}), SettingError);
    EXPECT_THROW(writeCsv(path, {"time"}, {&time}, {"two\nlines"}), SettingError);
    EXPECT_THROW(writeCsv((dir / "missing" / "x.csv").string(), {"time"}, {&time}), InputError);
    fs::remove_all(dir);
}

// Issue 31 (11): an unknown value (the cost per distance without a walking speed) is an empty
// cell, written and read back only in a column declared so; an empty or non-finite cell
// anywhere else is still refused, by the writer naming column and row, by the reader naming
// file, line and column.
TEST(IoCsv, AnUnknownCellOnlyInAColumnDeclaredSo) {
    const fs::path dir = freshDir();
    const std::string path = (dir / "summary.csv").string();
    const std::vector<std::string> labels = {"k_frac", "w_total_J", "met_cost_J_per_kg_m"};
    const std::vector<std::string> unknownable = {"met_cost_J_per_kg_m"};
    writeNumberTable(path, labels, {{0, 70, kUnknownCell}, {0.5, 60.5, 2.25}}, unknownable);
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "k_frac,w_total_J,met_cost_J_per_kg_m\n0,70,\n0.5,60.5,2.25\n");
    const Table t = readCsv(path, unknownable);
    EXPECT_TRUE(isUnknownCell(t.column("met_cost_J_per_kg_m")[0]));
    EXPECT_EQ(t.column("met_cost_J_per_kg_m")[1], 2.25);
    EXPECT_EQ(t.column("w_total_J"), (std::vector<double>{70, 60.5}));
    // not declared: refused as before
    test::expectBadFiles(
        [](const std::string& p) { return readCsv(p); }, [&](const std::string&) { return path; },
        {{"summary.csv", 2, "met_cost_J_per_kg_m", "empty cell, expected a number"}});
    // an empty cell in a required column beside a declared one
    const std::string required = (dir / "required.csv").string();
    std::ofstream(required) << "k_frac,w_total_J,met_cost_J_per_kg_m\n0,70,\n0.5,,1\n";
    test::expectBadFiles([&](const std::string& p) { return readCsv(p, unknownable); },
                         [&](const std::string&) { return required; },
                         {{"required.csv", 3, "w_total_J", "empty cell, expected a number"}});
    // the first column (time, or the grid) is never unknown
    const std::string first = (dir / "first.csv").string();
    std::ofstream(first) << "k_frac,w_total_J\n0,70\n,60\n";
    test::expectBadFiles([&](const std::string& p) { return readCsv(p, {"k_frac"}); },
                         [&](const std::string&) { return first; },
                         {{"first.csv", 3, "k_frac", "empty cell, expected a number"}});
    // the writer: NaN where no unknown is declared is refused, nothing written
    const std::string refused = (dir / "refused.csv").string();
    try {
        writeNumberTable(refused, labels, {{0, kUnknownCell, 1}, {1, 2, 3}}, unknownable);
        FAIL() << "an unknown value written in w_total_J";
    } catch (const NumericalError& e) {
        EXPECT_TRUE(contains(e.what(), "column 'w_total_J', row 1")) << e.what();
    }
    EXPECT_THROW(writeNumberTable(refused, labels, {{0, 1, kUnknownCell}}), NumericalError);
    EXPECT_THROW(writeNumberTable(refused, labels,
                                  {{0, 1, std::numeric_limits<double>::infinity()}}, unknownable),
                 NumericalError);
    EXPECT_FALSE(fs::exists(refused));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace exotendon
