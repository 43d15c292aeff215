// §13.2–§13.3 in the sweep and the program (issue 29 items 1, 2, 4): --triceps split and
// --knee-compensation parsed, refused where they cannot work, the units' W_met and the knee's
// compensation in W_total, the units' columns equal to hand sums of their series, the default
// run unchanged, and the knee of an OpenSim trial.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exotendon/api/Inputs.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/Units.h"
#include "exotendon/gait/StrideKnee.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/MemoryBudget.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"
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

nlohmann::json readJson(const std::string& path) {
    return nlohmann::json::parse(test::readText(path));
}

ModelParams calibratedModel() {
    return loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
}

/// The split sweep of the default stride (its knee columns) with knee pricing `knee`.
SweepResult splitSweep(KneeCompensation knee, const std::vector<double>& grid = {0, 0.3, 0.6}) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    const Stride stride = test::defaultStride();
    const StrideKnee k = *loadStrideKnee(test::sourceFile("data/default_stride.csv"), stride);
    SweepOptions o;
    o.stiffnessFractions = grid;
    o.triceps.split = true;
    o.triceps.knee = knee;
    o.triceps.params = loadTricepsFile(test::sourceFile("models/triceps_rajagopal2016.json"), p);
    o.triceps.kneeAngle = {k.angle};
    o.triceps.kneeMoment = {k.moment};
    return runSweep(model, p, {stride}, o);
}

TEST(TricepsSweep, TheUnitsWMetAndTheKneeEnterTheTotal) {
    const SweepResult r = splitSweep(KneeCompensation::Constant);
    ASSERT_TRUE(r.tricepsSplit);
    for (const StrideSummary& s : r.strides[0].summaries) {
        EXPECT_GT(s.solWMet, 0.0);
        EXPECT_GT(s.gasWMet, 0.0);
        EXPECT_EQ(s.wMet, s.solWMet + s.gasWMet);  // the chosen model's split W_met
        EXPECT_NE(s.wMet, s.lumpedWMet);
        EXPECT_EQ(s.wCompKnee, s.wCompKneeConstant);
        // by hand from the summary's fields (no device worn: W_dev 0)
        EXPECT_DOUBLE_EQ(s.wTotal, s.solWMet + s.gasWMet + s.wComp + s.wCompKnee);
        EXPECT_GT(s.solPeakForce, s.gasPeakForce);  // the soleus is the larger unit
    }
    const std::vector<StrideSummary>& s = r.strides[0].summaries;
    EXPECT_NE(s[2].wCompKnee, 0.0);  // the exo changes the gastrocnemius's knee moment
    EXPECT_DOUBLE_EQ(s[2].wholeBodyChange, kDefaultPfShare * (s[2].wTotal / s[0].wTotal - 1));
}

TEST(TricepsSweep, KneeCompensationIsZeroWithoutExoUnderEveryPricing) {
    for (KneeCompensation k :
         {KneeCompensation::None, KneeCompensation::Constant, KneeCompensation::Muscle}) {
        const SweepResult r = splitSweep(k);
        EXPECT_EQ(r.strides[0].summaries[0].wCompKnee, 0.0) << toString(k);
        EXPECT_EQ(r.strides[0].summaries[0].wCompKneeConstant, 0.0) << toString(k);
        if (k == KneeCompensation::None) {
            for (const StrideSummary& s : r.strides[0].summaries) EXPECT_EQ(s.wCompKnee, 0.0);
        } else {  // the exo changes the knee muscles' demands, so their price
            EXPECT_NE(r.strides[0].summaries[2].wCompKnee, 0.0) << toString(k);
        }
    }
}

TEST(TricepsSweep, TheKneesConstantPriceMovesTheSweetSpot) {
    std::vector<double> grid;
    for (int i = 0; i <= 20; ++i) grid.push_back(0.05 * i);
    const SweepResult none = splitSweep(KneeCompensation::None, grid);
    const SweepResult constant = splitSweep(KneeCompensation::Constant, grid);
    EXPECT_NE(none.sweetSpot.refinedKFraction, constant.sweetSpot.refinedKFraction);
}

TEST(TricepsSweep, RefusedWithoutAKneeOrWithTheLumpedUnit) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    SweepOptions o;
    o.stiffnessFractions = {0, 0.5};
    o.triceps.knee = KneeCompensation::Constant;  // lumped
    try {
        runSweep(model, p, {test::defaultStride()}, o);
        ADD_FAILURE() << "knee compensation with the lumped unit accepted";
    } catch (const SettingError& e) {
        EXPECT_EQ(e.parameter(), "kneeCompensation");
    }
    o.triceps.knee = KneeCompensation::None;
    o.triceps.split = true;  // no knee series
    try {
        runSweep(model, p, {test::defaultStride()}, o);
        ADD_FAILURE() << "split without a knee accepted";
    } catch (const SettingError& e) {
        EXPECT_EQ(e.parameter(), "triceps");
    }
}

TEST(TricepsSweep, TheDefaultRunIsUnchangedAndHasNoUnitColumns) {
    TempDir tmp("exotendon-triceps");
    const std::string grid = " --no-plots --stiffness 0:0.25:1 --out ";
    const AppRun plain = runApp("sweep" + grid + quote(tmp / "plain"));
    const AppRun lumped =
        runApp("sweep --triceps lumped --knee-compensation none" + grid + quote(tmp / "lumped"));
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    ASSERT_EQ(lumped.exitCode, 0) << lumped.output;
    std::vector<std::string> files = {"/summary.csv", "/strides.csv"};
    for (const auto& e : std::filesystem::directory_iterator(tmp / "plain/series"))
        files.push_back("/series/" + e.path().filename().string());
    ASSERT_EQ(files.size(), 2 + 2 * 5u);  // a .sto and a .csv a stiffness, no unit's series
    for (const std::string& file : files)
        EXPECT_EQ(test::readText(tmp / "plain" + file), test::readText(tmp / "lumped" + file))
            << file;
    const std::string header = test::readText(tmp / "plain/summary.csv");
    EXPECT_EQ(header.find("sol_w_met_J"), std::string::npos);
    EXPECT_EQ(header.find("w_comp_knee_J"), std::string::npos);
    EXPECT_EQ(test::readText(tmp / "plain/summary.json").find("\"triceps\""), std::string::npos);
}

TEST(TricepsSweep, TheProgramWritesTheUnitsColumnsAndSeries) {
    TempDir tmp("exotendon-triceps");
    const AppRun run = runApp(
        "sweep --triceps split --knee-compensation constant --no-plots --stiffness 0:0.5:1 --out " +
        quote(tmp / "split"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Table t = readCsv(tmp / "split/summary.csv", unknownableSummaryColumns());
    for (const char* c : {"sol_w_met_J", "gas_w_met_J", "w_comp_knee_J", "int_gas_knee_moment_Nms",
                          "sol_peak_force_N", "gas_w_met_umberger2010_J"})
        EXPECT_TRUE(t.hasColumn(c)) << c;
    const std::vector<double>& total = t.column("w_total_J");
    for (std::size_t j = 0; j < total.size(); ++j)
        EXPECT_NEAR(total[j],
                    t.column("sol_w_met_J")[j] + t.column("gas_w_met_J")[j] +
                        t.column("w_comp_J")[j] + t.column("w_comp_knee_J")[j],
                    1e-9 * total[j]);
    EXPECT_NE(test::readText(tmp / "split/summary.json").find("\"knee_compensation\""),
              std::string::npos);
    std::size_t units = 0;  // a soleus's and a gastrocnemius's .sto and .csv a stiffness
    for (const auto& e : std::filesystem::directory_iterator(tmp / "split/series")) {
        const std::string name = e.path().filename().string();
        units += name.find("_soleus.") != std::string::npos ||
                 name.find("_gastrocnemius.") != std::string::npos;
    }
    EXPECT_EQ(units, 4 * 3u);
}

/// ∫f(y) dt by the trapezoid rule, closed around the cycle of duration `period` (§7), by hand
double handTrapezoid(const std::vector<double>& t, const std::vector<double>& y, double period,
                     double (*f)(double)) {
    double sum = 0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
        sum += 0.5 * (f(y[i]) + f(y[i + 1])) * (t[i + 1] - t[i]);
    return sum + 0.5 * (f(y.back()) + f(y.front())) * (t.front() + period - t.back());
}
double itself(double v) { return v; }
double positivePart(double v) { return std::max(v, 0.0); }
double negativePart(double v) { return std::min(v, 0.0); }

// Issue 29 item 1: every per-unit quantity in the outputs. The split run's columns of each unit
// (mean activation, fascicle range, MTU work) and the gastrocnemius's knee columns equal sums
// done by hand on the unit's written series; the lumped run has none of them.
TEST(TricepsSweep, TheUnitsColumnsEqualHandSumsOfTheirSeries) {
    TempDir tmp("exotendon-triceps");
    const std::string grid = " --no-plots --stiffness 0:0.5:1 --out ";
    const AppRun run =
        runApp("sweep --triceps split --knee-compensation constant" + grid + quote(tmp / "split"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const AppRun lumped = runApp("sweep" + grid + quote(tmp / "lumped"));
    ASSERT_EQ(lumped.exitCode, 0) << lumped.output;
    const TricepsParams units =
        loadTricepsFile(test::sourceFile("models/triceps_rajagopal2016.json"), calibratedModel());
    // summary.csv: the means over the one stride, its values
    const Table strides = readCsv(tmp / "split/summary.csv", unknownableSummaryColumns());
    const Table plain = readCsv(tmp / "lumped/summary.csv", unknownableSummaryColumns());
    const std::size_t row = 1;  // 0.5 K_SEE
    const double period = strides.column("stride_duration_s")[row];
    const auto cell = [&](const std::string& c) { return strides.column(c)[row]; };
    const std::pair<const char*, double> unitsL0[] = {
        {"sol", units.soleus.optimalFascicleLength},
        {"gas", units.gastrocnemius.optimalFascicleLength}};
    for (const auto& [unit, l0] : unitsL0) {
        const std::string prefix = std::string(unit) + "_";
        const Table s =
            readCsv(tmp / ("split/series/stride1_k01_0.500_" +
                           std::string(unit[0] == 's' ? "soleus" : "gastrocnemius") + ".csv"));
        const std::vector<double>& t = s.column("time");
        const std::vector<double>& power = s.column("mtu_power_W");
        const std::vector<double>& l = s.column("fascicle_length_m");
        EXPECT_NEAR(cell(prefix + "w_pos_mtu_J"), handTrapezoid(t, power, period, positivePart),
                    1e-9);
        EXPECT_NEAR(cell(prefix + "w_neg_mtu_J"), handTrapezoid(t, power, period, negativePart),
                    1e-9);
        EXPECT_LT(cell(prefix + "w_neg_mtu_J"), 0.0);
        EXPECT_NEAR(cell(prefix + "mean_activation"),
                    handTrapezoid(t, s.column("activation"), period, itself) / period, 1e-12);
        EXPECT_DOUBLE_EQ(cell(prefix + "min_ce_strain"),
                         *std::min_element(l.begin(), l.end()) / l0);
        EXPECT_DOUBLE_EQ(cell(prefix + "max_ce_strain"),
                         *std::max_element(l.begin(), l.end()) / l0);
        EXPECT_LT(cell(prefix + "min_ce_strain"), cell(prefix + "max_ce_strain"));
        for (const char* c : {"w_pos_mtu_J", "w_neg_mtu_J", "mean_activation", "min_ce_strain"})
            EXPECT_FALSE(plain.hasColumn(prefix + c)) << c;
    }
    // the gastrocnemius's knee: m_K,GAS integrates to the column, the demands decompose m_K
    const Table g = readCsv(tmp / "split/series/stride1_k01_0.500_gastrocnemius.csv");
    const std::vector<double>& mK = g.column("knee_moment_Nm");
    const std::vector<double>& mGas = g.column("gas_knee_moment_Nm");
    EXPECT_NEAR(cell("int_gas_knee_moment_Nms"),
                handTrapezoid(g.column("time"), mGas, period, itself), 1e-9);
    double flexing = 0;
    for (std::size_t i = 0; i < mK.size(); ++i) {
        EXPECT_EQ(g.column("knee_flexor_demand_Nm")[i], std::max(0.0, mK[i] - mGas[i])) << i;
        EXPECT_EQ(g.column("knee_extensor_demand_Nm")[i], std::max(0.0, mGas[i] - mK[i])) << i;
        flexing = std::max(flexing, g.column("knee_flexion_rad")[i]);
    }
    EXPECT_GT(flexing, 0.5);  // swing flexion, in radians
    EXPECT_FALSE(
        readCsv(tmp / "split/series/stride1_k01_0.500_soleus.csv").hasColumn("gas_knee_moment_Nm"));
}

TEST(TricepsSweep, TheOpenSimTrialsKneeInRadiansFlexionPositive) {
    // the Apache-2.0 Rajagopal2016 trial in the repository: coordinates.sto in radians
    // (inDegrees=no), id_walk.sto's knee_angle_r_moment the generalized force along the
    // flexion-positive knee_angle_r
    TrialColumns c;
    const Trial trial =
        loadTrial(test::rajagopal("coordinates.sto"), test::rajagopal("id_walk.sto"), c);
    ASSERT_TRUE(trial.kneeMissing.empty()) << trial.kneeMissing;
    ASSERT_EQ(trial.kneeAngle.size(), trial.time.size());
    const Table kin = readTable(test::rajagopal("coordinates.sto"));
    const Table id = readTable(test::rajagopal("id_walk.sto"));
    const std::size_t i = 600;  // a sample by hand: the files' own values, same time base
    ASSERT_NEAR(trial.time[i], kin.time()[i], 1e-12);
    EXPECT_EQ(trial.kneeAngle[i], kin.column("knee_angle_r")[i]);
    EXPECT_EQ(trial.kneeMoment[i], id.column("knee_angle_r_moment")[i]);
    double peak = 0;
    for (double a : trial.kneeAngle) peak = std::max(peak, a);
    EXPECT_GT(units::toDegrees(peak), 50.0);  // swing flexion, positive
}

TEST(TricepsSweep, TheKneeIsResampledAndScaledAsTheStride) {
    const ModelParams p = calibratedModel();
    StrideFiles files;  // the default stride, resampled to 500 points, scaled from 80 kg
    files.stride = test::sourceFile("data/default_stride.csv");
    files.cutting.periodic = true;
    const LoadedStrides plain = loadStrides(p, files);
    files.cutting.resample = 500;
    files.cutting.scaleToMass = 80;
    const LoadedStrides scaled = loadStrides(p, files);
    ASSERT_EQ(plain.knees.size(), 1u);
    ASSERT_EQ(scaled.knees.size(), 1u);
    ASSERT_EQ(scaled.knees[0].size(), 500u);
    EXPECT_EQ(scaled.knees[0].time, scaled.strides[0].time);
    // sample 0 of a periodic grid is the file's first sample: the angle as read, the moment
    // scaled by model mass / subject mass as the ankle's
    EXPECT_NEAR(scaled.knees[0].angle[0], plain.knees[0].angle[0], 1e-12);
    EXPECT_NEAR(scaled.knees[0].pfMoment[0], plain.knees[0].pfMoment[0] * p.body.mass / 80, 1e-9);
    EXPECT_NEAR(scaled.strides[0].pfMoment[0], plain.strides[0].pfMoment[0] * p.body.mass / 80,
                1e-9);
}

TEST(TricepsSweep, EveryCommandThatSweepsTakesTheOptions) {
    TempDir tmp("exotendon-triceps");
    std::ofstream(tmp / "m.csv") << "id,kinematics,moments,heel_strikes,resample,mass,speed\n"
                                    "d70,,,,200,,1.25\n";
    std::ofstream(tmp / "u.json") << R"({"format": "exotendon-uncertainty-1", "seed": 7,
        "draws": 2, "parameters": {"muscle.tendon_stiffness_N_per_m": {"distribution":
        "lognormal", "median": 270000, "gsd": 1.3, "min": 190000, "max": 800000}}})";
    const std::string split = " --triceps split --knee-compensation constant --no-plots --out ";
    const AppRun batch = runApp("batch " + quote(tmp / "m.csv") + " --stiffness 0:0.5:1" + split +
                                quote(tmp / "batch"));
    ASSERT_EQ(batch.exitCode, 0) << batch.output;
    const Table trial = readCsv(tmp / "batch/trials/d70/summary.csv", unknownableSummaryColumns());
    EXPECT_TRUE(trial.hasColumn("w_comp_knee_J"));
    const AppRun validate =
        runApp("validate --experiment collins2015" + split + quote(tmp / "validate"));
    EXPECT_EQ(validate.exitCode, 0) << validate.output;
    const AppRun uncertainty = runApp("uncertainty " + quote(tmp / "u.json") +
                                      " --stiffness 0:0.5:1" + split + quote(tmp / "uncertainty"));
    EXPECT_EQ(uncertainty.exitCode, 0) << uncertainty.output;
    // design takes split too (tests/design_triceps_test.cpp checks what it computes)
    const AppRun design = runApp("design --map k=0:0.5:1" + split + quote(tmp / "design"));
    EXPECT_EQ(design.exitCode, 0) << design.output;
    EXPECT_NE(test::readText(tmp / "design/designs.csv").find(",w_comp_knee_J,"),
              std::string::npos);
}

// The memory estimate counts both units' series beside the lumped unit's at every stiffness
// (sweep, and so batch's trials; validate); the lumped estimate is the one it always was.
TEST(TricepsSweep, TheMemoryEstimateCountsBothUnitsSeries) {
    TempDir tmp("exotendon-triceps");
    const auto estimate = [&](const std::string& command) {  // the refusal's "about X"
        const AppRun run =
            runApp(command + " --max-memory 1M --no-plots --out " + quote(tmp / "refused"));
        EXPECT_EQ(run.exitCode, 2) << run.output;
        const std::size_t at = run.output.find("would need about ");
        EXPECT_NE(at, std::string::npos) << run.output;
        if (at == std::string::npos) return std::string();
        return run.output.substr(at + 17, run.output.find(" of memory", at) - at - 17);
    };
    const std::string sweep = "sweep --stiffness 0:0.01:1";
    const std::string lumped = estimate(sweep);
    EXPECT_EQ(lumped,
              MemoryBudget::format(MemoryBudget::seriesBytes(test::defaultStride().size(), 101)));
    EXPECT_GT(std::stod(estimate(sweep + " --triceps split")), std::stod(lumped));
    const std::string validate = "validate --compensation constant --metabolics minetti-alexander";
    EXPECT_GT(std::stod(estimate(validate + " --triceps split")), std::stod(estimate(validate)));
    EXPECT_FALSE(std::filesystem::exists(tmp / "refused"));
}

// validate.json and summary.json record the split, its knee pricing and the triceps file read
// (as the command line gives it); the lumped record keeps exactly its old keys.
TEST(TricepsSweep, ValidateAndSweepRecordTheTricepsChoiceAndFile) {
    TempDir tmp("exotendon-triceps");
    const std::string file = tmp / "t.json";
    std::filesystem::copy_file(test::sourceFile("models/triceps_rajagopal2016.json"), file);
    const std::string validate =
        "validate --experiment collins2015 --compensation constant --metabolics "
        "minetti-alexander --no-plots --out ";
    const AppRun lumped = runApp(validate + quote(tmp / "lumped"));
    ASSERT_EQ(lumped.exitCode, 0) << lumped.output;
    const nlohmann::json record = readJson(tmp / "lumped/validation.json");
    std::vector<std::string> keys;
    for (const auto& item : record["inputs"].items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"command", "default_stride", "description", "files",
                                              "model_file", "model_name"}));
    const std::string split =
        " --triceps split --knee-compensation constant --triceps-file " + quote(file);
    const AppRun run = runApp(validate + quote(tmp / "split") + split);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json in = readJson(tmp / "split/validation.json")["inputs"];
    EXPECT_EQ(in["triceps"], "split");
    EXPECT_EQ(in["knee_compensation"], "constant");
    EXPECT_EQ(in["triceps_file"], file);
    const AppRun sweep =
        runApp("sweep --stiffness 0,0.5 --no-plots --out " + quote(tmp / "sweep") + split);
    ASSERT_EQ(sweep.exitCode, 0) << sweep.output;
    EXPECT_EQ(readJson(tmp / "sweep/summary.json")["inputs"]["triceps_file"], file);
    const AppRun plain = runApp("sweep --stiffness 0,0.5 --no-plots --out " + quote(tmp / "plain"));
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    EXPECT_FALSE(readJson(tmp / "plain/summary.json")["inputs"].contains("triceps_file"));
}

}  // namespace
}  // namespace exotendon
