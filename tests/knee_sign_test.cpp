// --knee-flexion-sign (§13.2): a knee in gait2392's convention (flexion negative) read by saying
// so, never by a guess: the default refuses it naming the option, `negative` negates the knee
// angle and moment on reading (the same sweep as the file in the program's sign), and a file
// already flexion positive read as `negative` is refused too. OpenSim's subject01 (unlicensed
// shared data) reads and sweeps with the split triceps.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "exotendon/api/Inputs.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/Units.h"
#include "exotendon/gait/StrideKnee.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/StorageFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/output/SummaryTables.h"
#include "support/FolderContents.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

using test::AppRun;
using test::quote;
using test::readText;
using test::runApp;
using test::TempDir;

/// `file` (an OpenSim Storage file) written to `copy` with its column `column` negated
void writeNegatedStorage(const std::string& file, const std::string& column,
                         const std::string& copy) {
    Table t = readTable(file);
    for (double& v : t.columns.at(t.columnIndex(column))) v = -v;
    std::vector<const std::vector<double>*> columns;
    for (const std::vector<double>& c : t.columns) columns.push_back(&c);
    writeStorage(copy, t.name, t.labels, columns, t.inDegrees.value_or(false));
}

/// the stride CSV `file` written to `copy` with its knee_angle and knee_moment cells negated
/// (as text: a sign added or removed, so the values read back are the negated bits)
void writeNegatedKneeCsv(const std::string& file, const std::string& copy) {
    std::istringstream in(readText(file));
    std::ofstream out(copy);
    std::vector<std::size_t> knee;  // the indices of the knee columns, from the label line
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::stringstream split(line);
        for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
        if (line.empty() || line[0] == '#') {
            out << line << "\n";
            continue;
        }
        if (knee.empty()) {
            for (std::size_t j = 0; j < cells.size(); ++j)
                if (cells[j] == "knee_angle" || cells[j] == "knee_moment") knee.push_back(j);
        } else {
            for (std::size_t j : knee)
                cells[j] = cells[j][0] == '-' ? cells[j].substr(1) : "-" + cells[j];
        }
        for (std::size_t j = 0; j < cells.size(); ++j) out << (j ? "," : "") << cells[j];
        out << "\n";
    }
}

/// the knee-sign copies of the Apache-2.0 Rajagopal2016 trial: knee_angle_r and its moment
/// negated (gait2392's convention)
struct NegatedTrial {
    std::string kinematics, moments;
    explicit NegatedTrial(const TempDir& tmp)
        : kinematics(tmp / "coordinates_negated.sto"), moments(tmp / "id_negated.sto") {
        writeNegatedStorage(test::rajagopal("coordinates.sto"), "knee_angle_r", kinematics);
        writeNegatedStorage(test::rajagopal("id_walk.sto"), "knee_angle_r_moment", moments);
    }
};

TEST(KneeFlexionSign, TheDefaultRefusesAFlexionNegativeKneeNamingTheOption) {
    TempDir tmp("exotendon-knee-sign");
    const NegatedTrial negated(tmp);
    TrialColumns c;
    const Trial refused = loadTrial(negated.kinematics, negated.moments, c);
    EXPECT_TRUE(refused.kneeAngle.empty());
    EXPECT_NE(refused.kneeMissing.find("flexion negative (gait2392's convention)"),
              std::string::npos)
        << refused.kneeMissing;
    EXPECT_NE(refused.kneeMissing.find("give {kneeFlexionSign} negative"), std::string::npos)
        << refused.kneeMissing;
    c.kneeSign = KneeFlexionSign::Negative;
    const Trial read = loadTrial(negated.kinematics, negated.moments, c);
    const Trial original =
        loadTrial(test::rajagopal("coordinates.sto"), test::rajagopal("id_walk.sto"), {});
    ASSERT_TRUE(read.kneeMissing.empty()) << read.kneeMissing;
    EXPECT_EQ(read.kneeAngle, original.kneeAngle);  // negated twice: the same bits
    EXPECT_EQ(read.kneeMoment, original.kneeMoment);
    // a file already flexion positive read as negative is refused, not taken
    const Trial twice =
        loadTrial(test::rajagopal("coordinates.sto"), test::rajagopal("id_walk.sto"), c);
    EXPECT_TRUE(twice.kneeAngle.empty());
    EXPECT_NE(twice.kneeMissing.find("the file is flexion positive already"), std::string::npos)
        << twice.kneeMissing;
    EXPECT_THROW(parseKneeFlexionSign("flexion"), SettingError);
}

TEST(KneeFlexionSign, AHandMadeFileInBothSignsGivesTheSameSweep) {
    TempDir tmp("exotendon-knee-sign");
    const NegatedTrial negated(tmp);
    const std::string split =
        " --heel-strikes 0.48,1.61 --stiffness 0,0.5 --triceps split --knee-compensation "
        "constant --no-plots --out ";
    const AppRun plain =
        runApp("sweep --kinematics " + quote(test::rajagopal("coordinates.sto")) + " --moments " +
               quote(test::rajagopal("id_walk.sto")) + split + quote(tmp / "plain"));
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    const std::string trial =
        " --kinematics " + quote(negated.kinematics) + " --moments " + quote(negated.moments);
    const AppRun flipped =
        runApp("sweep" + trial + " --knee-flexion-sign negative" + split + quote(tmp / "flipped"));
    ASSERT_EQ(flipped.exitCode, 0) << flipped.output;
    EXPECT_EQ(test::folderContents(tmp / "plain/series"),
              test::folderContents(tmp / "flipped/series"));
    EXPECT_EQ(readText(tmp / "plain/summary.csv"), readText(tmp / "flipped/summary.csv"));
    const AppRun refused = runApp("sweep" + trial + split + quote(tmp / "refused"));
    EXPECT_EQ(refused.exitCode, 2) << refused.output;
    EXPECT_NE(refused.output.find("give --knee-flexion-sign negative"), std::string::npos)
        << refused.output;
    // a stride CSV the same way
    const std::string csv = tmp / "stride_negated.csv";
    writeNegatedKneeCsv(test::sourceFile("data/default_stride.csv"), csv);
    const std::string periodic = " --periodic --stiffness 0,0.5 --triceps split --no-plots --out ";
    const AppRun a = runApp("sweep --stride " + quote(test::sourceFile("data/default_stride.csv")) +
                            periodic + quote(tmp / "a"));
    const AppRun b = runApp("sweep --stride " + quote(csv) + " --knee-flexion-sign negative" +
                            periodic + quote(tmp / "b"));
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_EQ(readText(tmp / "a/summary.csv"), readText(tmp / "b/summary.csv"));
    EXPECT_EQ(test::folderContents(tmp / "a/series"), test::folderContents(tmp / "b/series"));
}

TEST(KneeFlexionSign, Subject01ReadsAndSweepsWithSplit) {
    const std::string d = test::sharedRaw(test::kSubject01);
    const std::string ik = d + "subject01_walk_IK.mot", id = d + "subject01_walk_ID.sto";
    EXOTENDON_REQUIRE_UNLICENSED(ik, id);
    TrialColumns c;
    c.kneeSign = KneeFlexionSign::Negative;
    const Trial trial = loadTrial(ik, id, c);
    ASSERT_TRUE(trial.kneeMissing.empty()) << trial.kneeMissing;
    const Table kin = readTable(ik);  // in degrees (inDegrees=yes), flexion negative
    const std::size_t i = 100;        // a sample by hand: the file's value negated
    ASSERT_NEAR(trial.time[i], kin.time()[i], 1e-12);
    EXPECT_DOUBLE_EQ(trial.kneeAngle[i], -units::fromDegrees(kin.column("knee_angle_r")[i]));
    const double peak = *std::max_element(trial.kneeAngle.begin(), trial.kneeAngle.end());
    EXPECT_NEAR(units::toDegrees(peak), 69.4, 0.05);  // swing flexion, now positive
    TempDir tmp("exotendon-knee-sign");
    const AppRun run = runApp(
        "sweep --triceps split --knee-flexion-sign negative --knee-compensation constant "
        "--kinematics " +
        quote(ik) + " --moments " + quote(id) +
        " --heel-strikes 0.6182,1.8522 --stiffness 0,0.5,1 --no-plots --out " + quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Table s = readCsv(tmp / "out/summary.csv", unknownableSummaryColumns());
    ASSERT_TRUE(s.hasColumn("w_comp_knee_J"));
    EXPECT_EQ(s.column("w_comp_knee_J")[0], 0);  // K_EXO = 0
    EXPECT_NE(s.column("w_comp_knee_J")[2], 0);
}

TEST(KneeFlexionSign, EveryCommandThatTakesTricepsTakesIt) {
    for (const char* command : {"sweep", "batch", "validate", "uncertainty", "design", "forward"}) {
        const AppRun help = runApp(std::string(command) + " --help");
        EXPECT_NE(help.output.find("--knee-flexion-sign"), std::string::npos) << command;
        EXPECT_NE(help.output.find("--triceps"), std::string::npos) << command;
    }
    // design and forward read the knee with the sign given: a flexion-negative stride CSV is
    // refused by default, naming the option, and runs with `negative`
    TempDir tmp("exotendon-knee-sign");
    const std::string csv = tmp / "stride_negated.csv";
    writeNegatedKneeCsv(test::sourceFile("data/default_stride.csv"), csv);
    const std::string stride = " --periodic --triceps split --stride " + quote(csv);
    for (const std::string& command :
         {std::string("design --map k=0:0.5:1 --no-plots"), std::string("forward --stiffness 0")}) {
        const AppRun refused = runApp(command + stride + " --out " + quote(tmp / "refused"));
        EXPECT_EQ(refused.exitCode, 2) << command << "\n" << refused.output;
        EXPECT_NE(refused.output.find("give --knee-flexion-sign negative"), std::string::npos)
            << command << "\n"
            << refused.output;
        const AppRun read = runApp(command + stride + " --knee-flexion-sign negative --out " +
                                   quote(tmp / (command.substr(0, command.find(' ')))));
        EXPECT_EQ(read.exitCode, 0) << command << "\n" << read.output;
    }
}

}  // namespace
}  // namespace exotendon
