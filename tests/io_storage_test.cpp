#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "exotendon/io/CsvFile.h"
#include "exotendon/io/StorageFile.h"
#include "exotendon/io/Table.h"
#include "support/Paths.h"
#include "support/ReaderChecks.h"

namespace exotendon {
namespace {

using test::contains;
using test::sameBits;

namespace fs = std::filesystem;

/// unlicensed data, not in the repository (guard with EXOTENDON_REQUIRE_UNLICENSED)
std::string shared(const std::string& relative) { return test::sharedRaw(relative); }
std::string data(const std::string& name) {
    return std::string(EXOTENDON_SOURCE_DIR) + "/tests/data/io/" + name;
}

fs::path freshDir() {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir = fs::temp_directory_path() /
                         ("exotendon_io_storage_" + test + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

InputError storageError(const std::string& path) {
    return test::readerError([](const std::string& p) { return readStorage(p); }, path);
}

TEST(IoStorage, RajagopalCoordinates) {
    const std::string path = test::rajagopal("coordinates.sto");
    const Table t = readStorage(path);
    EXPECT_EQ(t.source, path);
    EXPECT_EQ(t.name, "Coordinates");
    EXPECT_EQ(t.rowCount(), 1350u);
    EXPECT_EQ(t.columnCount(), 32u);
    ASSERT_TRUE(t.inDegrees.has_value());
    EXPECT_FALSE(*t.inDegrees);
    EXPECT_EQ(t.headerValue("version"), "3");
    EXPECT_EQ(t.headerValue("DataType"), "double");
    EXPECT_EQ(t.time().front(), 0.45);
    EXPECT_EQ(t.time().back(), 1.799);
    const std::vector<double>& ankle = t.column("ankle_angle_r");
    EXPECT_EQ(&ankle, &t.column("/jointset/ankle_r/ankle_angle_r/value"));
    EXPECT_EQ(ankle.front(), 0.01940644824888225);
    EXPECT_EQ(ankle.back(), 0.1679172473393656);
    EXPECT_EQ(t.labels.back(), "/jointset/patellofemoral_l/knee_angle_l_beta/value");
    // the header says nColumns=40; the file has 32 columns: trust the data, warn
    ASSERT_EQ(t.warnings.size(), 1u);
    EXPECT_TRUE(contains(t.warnings[0], path));
    EXPECT_TRUE(contains(t.warnings[0], "nColumns=40"));
    EXPECT_TRUE(contains(t.warnings[0], "32 columns"));
}

TEST(IoStorage, RajagopalInverseDynamics) {
    const Table t = readStorage(test::rajagopal("id_walk.sto"));
    EXPECT_EQ(t.name, "Inverse Dynamics Generalized Forces");
    EXPECT_EQ(t.rowCount(), 1350u);
    EXPECT_EQ(t.columnCount(), 32u);
    EXPECT_EQ(t.inDegrees, false);
    EXPECT_EQ(t.time().front(), 0.45);
    EXPECT_EQ(t.time().back(), 1.799);
    EXPECT_EQ(t.column("ankle_angle_r_moment").front(), -4.72627768);
    EXPECT_EQ(t.column("ankle_angle_r_moment").back(), -49.44880918);
    EXPECT_TRUE(t.warnings.empty());
}

TEST(IoStorage, RajagopalGroundReactionForces) {
    const Table t = readStorage(test::rajagopal("grf_walk.mot"));
    EXPECT_EQ(t.name, "grf_walk");
    EXPECT_EQ(t.rowCount(), 4778u);
    EXPECT_EQ(t.columnCount(), 19u);
    EXPECT_EQ(t.inDegrees, false);
    EXPECT_EQ(t.time().front(), 0.0);
    EXPECT_EQ(t.time()[992], 0.496);
    EXPECT_EQ(t.column("ground_force_r_vy")[992], 901.5655207500857);
    EXPECT_EQ(t.time().back(), 2.3885);
    EXPECT_EQ(t.column("ground_force_r_px").back(), 243.4068869558712);
    EXPECT_TRUE(t.warnings.empty());
}

TEST(IoStorage, Subject01InverseKinematicsInDegrees) {
    EXOTENDON_REQUIRE_UNLICENSED(shared("osim-models-gait10dof18musc/subject01_walk_IK.mot"));
    const Table t = readStorage(shared("osim-models-gait10dof18musc/subject01_walk_IK.mot"));
    EXPECT_EQ(t.name, "Coordinates");
    EXPECT_EQ(t.rowCount(), 151u);
    EXPECT_EQ(t.columnCount(), 11u);
    EXPECT_EQ(t.inDegrees, true);
    EXPECT_EQ(t.time().front(), 0.0);
    EXPECT_EQ(t.time().back(), 2.5);
    EXPECT_NEAR((t.time().back() - t.time().front()) / (t.rowCount() - 1), 1.0 / 60.0, 1e-12);
    EXPECT_EQ(t.column("ankle_angle_r").front(), 12.81530059);
    EXPECT_EQ(t.column("ankle_angle_r").back(), 14.03940171);
    EXPECT_EQ(t.comments.size(), 2u);  // the free-text header lines
    EXPECT_TRUE(t.warnings.empty());
}

TEST(IoStorage, Subject01InverseDynamics) {
    EXOTENDON_REQUIRE_UNLICENSED(shared("osim-models-gait10dof18musc/subject01_walk_ID.sto"));
    const Table t = readStorage(shared("osim-models-gait10dof18musc/subject01_walk_ID.sto"));
    EXPECT_EQ(t.rowCount(), 151u);
    EXPECT_EQ(t.columnCount(), 11u);
    EXPECT_EQ(t.inDegrees, false);
    EXPECT_EQ(t.time().front(), -0.0000005);
    EXPECT_EQ(t.column("ankle_angle_r_moment").front(), -122.88720153);
    EXPECT_EQ(t.column("ankle_angle_r_moment").back(), -123.11402971);
}

TEST(IoStorage, Subject01GroundReactionForcesWithTrailingTabsInHeader) {
    EXOTENDON_REQUIRE_UNLICENSED(shared("osim-models-gait10dof18musc/subject01_walk_grf.mot"));
    const Table t = readStorage(shared("osim-models-gait10dof18musc/subject01_walk_grf.mot"));
    EXPECT_EQ(t.name, "subject01_walk1_grf.mot");  // trailing tabs trimmed
    EXPECT_EQ(t.rowCount(), 1501u);
    EXPECT_EQ(t.columnCount(), 19u);
    EXPECT_EQ(t.inDegrees, true);  // flagged, although it holds forces only (§1)
    EXPECT_NEAR((t.time().back() - t.time().front()) / (t.rowCount() - 1), 1.0 / 600.0, 1e-12);
    EXPECT_EQ(t.column("ground_force_vy").front(), 745.4661142);
    EXPECT_EQ(t.column("ground_force_vy").back(), 726.293838);
    EXPECT_EQ(t.column("1_ground_force_vy").front(), 20.49185173);
    EXPECT_EQ(t.column("1_ground_force_vy").back(), 172.6907879);
    EXPECT_TRUE(t.warnings.empty());
}

TEST(IoStorage, SmallFile) {
    const Table t = readStorage(data("small.sto"));
    EXPECT_EQ(t.name, "small");
    EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "angle", "moment"}));
    EXPECT_EQ(t.inDegrees, true);
    EXPECT_EQ(t.column("moment"), (std::vector<double>{-2, -3, -4}));
    EXPECT_EQ(t.time(), (std::vector<double>{0, 0.01, 0.02}));
    EXPECT_TRUE(t.warnings.empty());
}

TEST(IoStorage, CrlfWhitespaceSeparatedTrailingBlankLines) {
    const Table t = readStorage(data("crlf_spaces.sto"));
    EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "angle", "moment"}));
    EXPECT_EQ(t.rowCount(), 3u);
    EXPECT_EQ(t.inDegrees, false);
    EXPECT_EQ(t.column("moment").back(), 2.2);
}

TEST(IoStorage, HintsThatDisagreeGiveWarnings) {
    const Table t = readStorage(data("hints.sto"));
    EXPECT_EQ(t.rowCount(), 2u);
    EXPECT_FALSE(t.inDegrees.has_value());
    ASSERT_EQ(t.warnings.size(), 2u);
    EXPECT_TRUE(contains(t.warnings[0], "nRows=5") && contains(t.warnings[0], "2 data rows"));
    EXPECT_TRUE(contains(t.warnings[1], "nColumns=2") && contains(t.warnings[1], "3 columns"));
}

TEST(IoStorage, ColumnLookupByShortAndFullNames) {
    const Table t = readStorage(data("paths.sto"));
    // the coordinate name prefers /value over /speed, whatever the column order
    EXPECT_EQ(t.columnIndex("ankle_angle_r"), 2u);
    EXPECT_EQ(t.column("ankle_angle_r").front(), 1.0);
    EXPECT_EQ(t.columnIndex("/jointset/ankle_r/ankle_angle_r/speed"), 1u);
    EXPECT_EQ(t.columnIndex("ankle_angle_r/speed"), 1u);
    // only a speed: not the coordinate (a speed is not an angle), refused naming what there is
    try {
        t.columnIndex("knee_angle_r");
        ADD_FAILURE() << "a speed taken for the coordinate";
    } catch (const InputError& e) {
        EXPECT_TRUE(contains(e.what(), "no column 'knee_angle_r'")) << e.what();
        EXPECT_TRUE(contains(e.what(), "matches only /jointset/knee_r/knee_angle_r/speed"))
            << e.what();
    }
    EXPECT_EQ(t.columnIndex("/jointset/knee_r/knee_angle_r/speed"), 3u);  // asked for by name
    EXPECT_EQ(t.columnIndex("soleus_r"), 4u);  // a path ending in the name beats its children
    EXPECT_EQ(t.columnIndex("time"), 0u);
    EXPECT_TRUE(t.hasColumn("ankle_angle_r"));
    EXPECT_FALSE(t.hasColumn("Ankle_angle_r"));  // case-sensitive
    EXPECT_FALSE(t.hasColumn("hip_flexion_r"));  // a speed and an acceleration, no value
    try {
        t.columnIndex("hip_flexion_r");
        FAIL() << "a coordinate without a value column accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.column(), "hip_flexion_r");
        EXPECT_TRUE(contains(e.what(), "not the coordinate's value"));
        EXPECT_TRUE(contains(e.what(), "/jointset/hip_r/hip_flexion_r/speed"));
        EXPECT_TRUE(contains(e.what(), "/jointset/hip_r/hip_flexion_r/accel"));
    }
    EXOTENDON_REQUIRE_UNLICENSED(shared("osim-models-gait10dof18musc/subject01_walk_IK.mot"));
    const Table ik = readStorage(shared("osim-models-gait10dof18musc/subject01_walk_IK.mot"));
    EXPECT_EQ(ik.columnIndex("ankle_angle_r"), 6u);
}

TEST(IoStorage, ShortAndPathLabelOfOneCoordinateAreAmbiguous) {
    // A file with both `ankle_angle_r` and `/jointset/ankle_r/ankle_angle_r/value` is refused
    // for the short name rather than one of them picked; the full path label still selects.
    const Table t = parseStorageText(
        "both\ninDegrees=no\nendheader\ntime\tankle_angle_r\t/jointset/ankle_r/ankle_angle_r/"
        "value\n0\t0.1\t0.2\n1\t0.3\t0.4\n",
        "both.sto");
    EXPECT_FALSE(t.hasColumn("ankle_angle_r"));
    try {
        t.columnIndex("ankle_angle_r");
        ADD_FAILURE() << "ambiguous short name accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "both.sto");
        EXPECT_EQ(e.column(), "ankle_angle_r");
        EXPECT_TRUE(contains(e.what(), "is ambiguous")) << e.what();
        EXPECT_TRUE(contains(e.what(), "/jointset/ankle_r/ankle_angle_r/value")) << e.what();
        EXPECT_TRUE(contains(e.what(), "a short label and a full-path label")) << e.what();
    }
    EXPECT_EQ(t.columnIndex("/jointset/ankle_r/ankle_angle_r/value"), 2u);
}

TEST(IoStorage, MissingColumnListsTheColumns) {
    const Table t = readStorage(data("small.sto"));
    try {
        t.column("ankle_angle_r");
        FAIL() << "missing column accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), data("small.sto"));
        EXPECT_EQ(e.line(), 0u);
        EXPECT_EQ(e.column(), "ankle_angle_r");
        EXPECT_TRUE(contains(e.what(), "no column 'ankle_angle_r'"));
        EXPECT_TRUE(contains(e.what(), "time, angle, moment"));
    }
    Table wide;
    for (int j = 0; j < 50; ++j) wide.labels.push_back("c" + std::to_string(j));
    try {
        wide.columnIndex("x");
        FAIL() << "missing column accepted";
    } catch (const InputError& e) {
        EXPECT_TRUE(contains(e.what(), "c0, c1,"));
        EXPECT_TRUE(contains(e.what(), "c39, ..."));
        EXPECT_FALSE(contains(e.what(), "c40"));
        EXPECT_TRUE(contains(e.what(), "10 more, 50 columns in all"));
    }
}

TEST(IoStorage, MalformedFilesGiveLineAndReason) {
    test::expectBadFiles(
        [](const std::string& p) { return readStorage(p); }, data,
        {
            {"no_endheader.sto", 6, "", "no 'endheader' line"},
            {"no_labels.sto", 4, "", "no column label line"},
            {"ragged.sto", 6, "", "row has 2 values, expected 3"},
            {"non_numeric.sto", 7, "b", "'4x' is not a number"},
            {"nan.sto", 6, "a", "'nan' is not finite"},
            {"overflow.sto", 6, "a", "'1e999' is not finite"},
            {"decreasing.sto", 7, "time", "time decreases: 0.25 on line 7 after 0.5 on line 6"},
            {"duplicate_time.sto", 7, "time", "duplicate time 0.5 on line 7 after 0.5 on line 6"},
            {"empty.sto", 0, "", "file is empty"},
            {"does_not_exist.sto", 0, "", "cannot open file for reading"},
            {"one_row.sto", 5, "", "found 1 data row(s), at least 2"},
            {"duplicate_label.sto", 4, "a", "duplicate column label 'a' (columns 2 and 4)"},
        });
    EXPECT_TRUE(contains(storageError(data("")).what(), "is a folder"));
}

TEST(IoStorage, WriteReadRoundTripIsBitwise) {
    const fs::path dir = freshDir();
    const std::vector<double> time = {-1.5, 0.0, 0.1 + 0.2, 1.0 / 3.0, 1e9};
    const std::vector<double> a = {0.1, -0.0, 5e-324, std::numeric_limits<double>::max(),
                                   -std::numeric_limits<double>::min()};
    const std::vector<double> b = {std::acos(-1.0), -std::exp(1.0), 1e-300, 123456789.123456789,
                                   2.0 / 3.0};
    const std::string path = (dir / "out.sto").string();
    writeStorage(path, "round trip", {"time", "a", "/forceset/b"}, {&time, &a, &b}, true,
                 {{"exotendon_version", "0.1.0"}, {"K_EXO_N_per_m", "1e4"}});
    const Table t = readStorage(path);
    EXPECT_EQ(t.name, "round trip");
    EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "a", "/forceset/b"}));
    EXPECT_EQ(t.inDegrees, true);
    EXPECT_EQ(t.headerValue("version"), "1");
    EXPECT_EQ(t.headerValue("exotendon_version"), "0.1.0");
    EXPECT_EQ(t.headerValue("K_EXO_N_per_m"), "1e4");
    EXPECT_TRUE(t.warnings.empty());  // nRows and nColumns are right
    ASSERT_EQ(t.rowCount(), time.size());
    const std::vector<const std::vector<double>*> written = {&time, &a, &b};
    for (std::size_t j = 0; j < written.size(); ++j)
        for (std::size_t i = 0; i < time.size(); ++i)
            EXPECT_TRUE(sameBits(t.columns[j][i], (*written[j])[i]))
                << "column " << j << " row " << i;
    fs::remove_all(dir);
}

TEST(IoStorage, WriterRefusesNonFiniteValuesAndWritesNothing) {
    const fs::path dir = freshDir();
    const std::string path = (dir / "nan.sto").string();
    const std::vector<double> time = {0, 1, 2}, a = {1, 2, 3},
                              b = {1, 2, std::numeric_limits<double>::quiet_NaN()};
    try {
        writeStorage(path, "x", {"time", "a", "b"}, {&time, &a, &b});
        FAIL() << "NaN written";
    } catch (const NumericalError& e) {
        EXPECT_TRUE(contains(e.what(), "column 'b', row 3"));
    }
    EXPECT_FALSE(fs::exists(path));
    const std::vector<double> inf = {0, std::numeric_limits<double>::infinity(), 2};
    EXPECT_THROW(writeStorage(path, "x", {"time", "a"}, {&time, &inf}), NumericalError);
    EXPECT_THROW(writeStorage(path, "x", {"time", "a"}, {&time}), SettingError);
    EXPECT_THROW(writeStorage(path, "x", {"time", "a b"}, {&time, &a}), SettingError);
    EXPECT_THROW(writeStorage(path, "x", {"time", "a"}, {&time, &a}, false, {{"nRows", "3"}}),
                 SettingError);
    EXPECT_THROW(
        writeStorage((dir / "no" / "such" / "dir.sto").string(), "x", {"time", "a"}, {&time, &a}),
        InputError);
    fs::remove_all(dir);
}

TEST(IoStorage, ReadTableDispatches) {
    EXPECT_EQ(readTable(data("small.sto")).inDegrees, true);
    EXPECT_EQ(readTable(data("small.csv")).comments.size(), 2u);
    EXPECT_EQ(readTable(data("sniff_storage.dat")).name, "small");  // has endheader
    EXPECT_EQ(readTable(data("no_ext_csv.dat")).labels, (std::vector<std::string>{"time", "a"}));
}

}  // namespace
}  // namespace exotendon
