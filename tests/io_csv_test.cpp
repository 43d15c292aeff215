#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "exotendon/io/CsvFile.h"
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
    EXPECT_THROW(writeCsv(path, {"time", "a,b"}, {&time, &time}), std::invalid_argument);
    EXPECT_THROW(writeCsv(path, {"time"}, {&time}, {"two\nlines"}), std::invalid_argument);
    EXPECT_THROW(writeCsv((dir / "missing" / "x.csv").string(), {"time"}, {&time}), InputError);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace exotendon
