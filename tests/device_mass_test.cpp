// §13.4 Wearing the device (issue 29 item 3): W_dev by hand, 0 kg changing nothing, the option on
// every command that sweeps, and bad masses refused naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exotendon/core/Compensation.h"
#include "exotendon/core/Errors.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/output/SummaryTables.h"
#include "exotendon/sweep/Sweep.h"
#include "support/Paths.h"
#include "support/RunApp.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

using test::AppRun;
using test::quote;
using test::runApp;
using test::TempDir;

ModelParams calibratedModel() {
    return loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
}

SweepResult sweepWithMass(double massPerLeg) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    SweepOptions o;
    o.stiffnessFractions = {0, 0.3, 0.6};
    o.deviceMass = massPerLeg;
    return runSweep(model, p, {test::defaultStride()}, o);
}

TEST(DeviceMass, CostByHand) {
    // 0.5 kg a leg, the ankle's W_total(0) 70 J, PF share 0.27: the whole-body net cost of the
    // stride is 2·70/0.27 = 518.5185… J; 8 %/kg of the 1 kg worn is 41.4815 J, half of it a leg.
    EXPECT_NEAR(deviceMassWork(0.5, 70.0, 0.27), 0.08 * 1.0 * (2 * 70.0 / 0.27) / 2, 1e-12);
    EXPECT_NEAR(deviceMassWork(0.5, 70.0, 0.27), 20.74074074074074, 1e-10);
    EXPECT_EQ(deviceMassWork(0.0, 70.0, 0.27), 0.0);
    EXPECT_EQ(deviceMassWork(0.5, 70.0, 0.0), 0.0);
}

TEST(DeviceMass, InTheTotalAndTheWholeBodyEstimate) {
    const SweepResult none = sweepWithMass(0);
    const SweepResult worn = sweepWithMass(0.5);
    const std::vector<StrideSummary>& a = none.strides[0].summaries;
    const std::vector<StrideSummary>& b = worn.strides[0].summaries;
    ASSERT_EQ(a.size(), b.size());
    const double wDev = deviceMassWork(0.5, a[0].wTotal, kDefaultPfShare);
    EXPECT_GT(wDev, 0.0);
    for (std::size_t j = 0; j < a.size(); ++j) {
        EXPECT_EQ(b[j].wMet, a[j].wMet);  // the muscles do not change
        EXPECT_EQ(b[j].wDevice, wDev);    // the same at every stiffness
        EXPECT_DOUBLE_EQ(b[j].wTotal, a[j].wTotal + wDev);
        // the mean power: W_dev over the stride time (coefficient × mass × whole-body power)
        EXPECT_NEAR(b[j].metPower - a[j].metPower, wDev / b[j].strideDuration, 1e-9);
        // against normal walking: the whole-body estimate rises by 8 %/kg × 1 kg
        EXPECT_NEAR(b[j].wholeBodyChange, a[j].wholeBodyChange + 0.08, 1e-12);
    }
    EXPECT_NEAR(b[0].wholeBodyChange, 0.08, 1e-15);  // zero stiffness worn ≠ normal walking
    EXPECT_EQ(worn.sweetSpot.gridIndex, none.sweetSpot.gridIndex);  // a constant per stride
}

TEST(DeviceMass, RefusedOutsideItsRangeNamingTheOption) {
    for (double bad : {-0.1, 4.5, 500.0, std::nan("")}) {
        try {
            sweepWithMass(bad);
            ADD_FAILURE() << bad << " accepted";
        } catch (const SettingError& e) {
            EXPECT_EQ(e.parameter(), "deviceMass") << e.what();
        }
    }
}

TEST(DeviceMass, ZeroKgIsTheSameBitsAsNoOption) {
    TempDir tmp("exotendon-device-mass");
    const std::string grid = " --no-plots --stiffness 0:0.25:1 --out ";
    const AppRun plain = runApp("sweep" + grid + quote(tmp / "plain"));
    const AppRun zero = runApp("sweep --device-mass 0" + grid + quote(tmp / "zero"));
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    ASSERT_EQ(zero.exitCode, 0) << zero.output;
    for (const char* file : {"/summary.csv", "/strides.csv"})
        EXPECT_EQ(test::readText(tmp / "plain" + file), test::readText(tmp / "zero" + file))
            << file;
    EXPECT_EQ(readCsv(tmp / "zero/summary.csv", unknownableSummaryColumns()).column("w_device_J"),
              std::vector<double>(5, 0.0));
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// Each command that sweeps, run with --device-mass: refused when implausible, and 0.5 kg seen in
/// its record or its result.
class DeviceMassOnEveryCommand : public ::testing::TestWithParam<std::string> {};

std::string commandArguments(const std::string& command, const TempDir& tmp) {
    if (command == "uncertainty") {
        writeText(tmp / "u.json",
                  R"({"format": "exotendon-uncertainty-1", "seed": 7, "draws": 2,
                            "parameters": {"muscle.tendon_stiffness_N_per_m": {"distribution":
                            "lognormal", "median": 270000, "gsd": 1.3, "min": 190000,
                            "max": 800000}}})");
        return "uncertainty " + quote(tmp / "u.json") + " --stiffness 0:0.2:0.6";
    }
    if (command == "batch") {
        writeText(tmp / "m.csv",
                  "id,kinematics,moments,heel_strikes,resample,mass,speed\n"
                  "d70,,,,200,,1.25\n");
        return "batch " + quote(tmp / "m.csv") + " --stiffness 0:0.2:0.6";
    }
    if (command == "validate") return "validate --experiment collins2015";
    if (command == "design") return "design";
    return "sweep --stiffness 0:0.2:0.6";
}

TEST_P(DeviceMassOnEveryCommand, ReachesTheResultAndIsRefusedWhenImplausible) {
    TempDir tmp("exotendon-device-mass");
    const std::string args = commandArguments(GetParam(), tmp);
    const AppRun bad = runApp(args + " --device-mass 500 --no-plots --out " + quote(tmp / "bad"));
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("--device-mass: '500' kg per leg is outside 0 to 4 kg"),
              std::string::npos)
        << bad.output;
    const AppRun nan = runApp(args + " --device-mass nan --no-plots --out " + quote(tmp / "bad"));
    EXPECT_EQ(nan.exitCode, 2) << nan.output;
    EXPECT_NE(nan.output.find("--device-mass: 'nan'"), std::string::npos) << nan.output;
    const AppRun zero = runApp(args + " --no-plots --out " + quote(tmp / "zero"));
    const AppRun worn = runApp(args + " --device-mass 0.5 --no-plots --out " + quote(tmp / "worn"));
    ASSERT_EQ(zero.exitCode, 0) << zero.output;
    ASSERT_EQ(worn.exitCode, 0) << worn.output;
    const auto json = [&](const std::string& file) {
        return nlohmann::json::parse(test::readText(tmp / file));
    };
    if (GetParam() == "sweep" || GetParam() == "batch") {
        const std::string dir = GetParam() == "batch" ? "worn/trials/d70" : "worn";
        EXPECT_EQ(json(dir + "/summary.json")["inputs"]["device_mass_kg_per_leg"], 0.5);
        EXPECT_NEAR(readCsv(tmp / dir + "/summary.csv", unknownableSummaryColumns())
                        .column("whole_body_change")
                        .front(),
                    0.08, 1e-12);
    } else if (GetParam() == "design") {
        EXPECT_EQ(json("worn/optimum.json")["inputs"]["device_mass_kg_per_leg"], 0.5);
    } else if (GetParam() == "uncertainty") {
        // the saving is against W_total(0) with the device worn: smaller
        const double saved = json("zero/uncertainty.json")["monte_carlo"]["saving_percent"]["mean"];
        const double less = json("worn/uncertainty.json")["monte_carlo"]["saving_percent"]["mean"];
        EXPECT_LT(less, saved - 1.0);
    } else {
        EXPECT_NE(worn.output.find("a device of 0.5 kg a leg worn"), std::string::npos)
            << worn.output;
        EXPECT_NE(test::readText(tmp / "worn/validation.csv"),
                  test::readText(tmp / "zero/validation.csv"));
    }
}

INSTANTIATE_TEST_SUITE_P(Commands, DeviceMassOnEveryCommand,
                         ::testing::Values("sweep", "batch", "uncertainty", "design", "validate"));

TEST(DeviceMass, ValidateFromStudyNeedsAStatedMass) {
    TempDir tmp("exotendon-device-mass");
    const AppRun run = runApp(
        "validate --experiment collins2015 --device-mass from-study "
        "--no-plots --out " +
        quote(tmp / "out"));
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("--device-mass from-study: no device mass stated"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("collins2015.json"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace exotendon
