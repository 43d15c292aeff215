// `design --triceps split` (issue 29 item 4, docs/model.md §13.2–§13.3): each design's summary is
// the split's, priced by the sweep's own code (inverse/TricepsSplit.h), so the linear spring of
// the design is `sweep --triceps split` bit for bit; the knee compensation is 0 at the no-exo
// design under every pricing; the constraints on the muscle hold for each unit; the lumped
// design's outputs are the lumped sweep's; the program runs on the default stride and on the
// OpenSim trial with split.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "exotendon/design/DesignEvaluator.h"
#include "exotendon/gait/StrideKnee.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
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

ModelParams calibratedModel() {
    return loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
}

/// The split choice of the default stride (its knee columns) with knee pricing `knee`.
TricepsChoice splitChoice(const ModelParams& p, const Stride& stride, KneeCompensation knee) {
    const StrideKnee k = *loadStrideKnee(test::sourceFile("data/default_stride.csv"), stride);
    TricepsChoice t;
    t.split = true;
    t.knee = knee;
    t.params = loadTricepsFile(test::sourceFile("models/triceps_rajagopal2016.json"), p);
    t.kneeAngle = {k.angle};
    t.kneeMoment = {k.moment};
    return t;
}

DesignSpec linearSpec(const TricepsChoice& triceps, double deviceMass) {
    DesignSpec spec;
    spec.family = DeviceFamily::ratchet(SpringLaw::Kind::Linear);
    spec.base = defaultDesign();
    spec.triceps = triceps;
    spec.deviceMass = deviceMass;
    return spec;
}

Design linearAt(double k) {
    Design d = defaultDesign();
    d[DesignParam::K] = k;
    return d;
}

TEST(DesignTriceps, TheLinearSpringIsTheSplitSweepBitForBit) {
    // Every column of the split's field table (W_total, each unit's W_met, W_comp,knee, W_dev,
    // the whole-body estimate, …) of the design's linear auto-clutch spring at a stiffness is
    // the split sweep's at that stiffness, under each knee pricing, with a device worn.
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    const Stride stride = test::defaultStride();
    for (KneeCompensation knee : {KneeCompensation::Constant, KneeCompensation::Muscle}) {
        SweepOptions o;
        o.stiffnessFractions = {0, 0.3, 0.6};
        o.triceps = splitChoice(p, stride, knee);
        o.deviceMass = 0.5;
        o.keepSeries = false;  // the sweep's summaries-only path, which the design takes
        const SweepResult sweep = runSweep(model, p, {stride}, o);
        Warnings w;
        const DesignEvaluator evaluator(model, p, {stride}, linearSpec(o.triceps, 0.5), w);
        for (std::size_t j = 0; j < o.stiffnessFractions.size(); ++j) {
            const DesignEvaluation e = evaluator.evaluate(linearAt(o.stiffnessFractions[j]));
            ASSERT_TRUE(e.valid);
            const StrideSummary& want = sweep.strides[0].summaries[j];
            for (const SummaryField& f : strideSummaryFields(true))
                EXPECT_EQ(f(e.statistics.mean), f(want)) << f.name << " at " << j;
            EXPECT_NE(want.wMet, want.lumpedWMet);  // the split's W_met, not the lumped one's
        }
        EXPECT_NE(sweep.strides[0].summaries[2].wCompKnee, 0.0) << toString(knee);
        for (const SummaryField& f : strideSummaryFields(true))
            EXPECT_EQ(f(evaluator.noExo().at(0)), f(sweep.strides[0].summaries[0])) << f.name;
    }
}

TEST(DesignTriceps, KneeCompensationIsZeroAtTheNoExoDesignUnderEveryPricing) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    const Stride stride = test::defaultStride();
    for (KneeCompensation knee :
         {KneeCompensation::None, KneeCompensation::Constant, KneeCompensation::Muscle}) {
        Warnings w;
        const DesignEvaluator evaluator(model, p, {stride},
                                        linearSpec(splitChoice(p, stride, knee), 0), w);
        const StrideSummary noExo = evaluator.evaluate(linearAt(0)).statistics.mean;
        EXPECT_EQ(noExo.wCompKnee, 0.0) << toString(knee);
        EXPECT_EQ(noExo.wCompKneeConstant, 0.0) << toString(knee);
        EXPECT_EQ(evaluator.noExo().at(0).wCompKnee, 0.0) << toString(knee);
        EXPECT_EQ(noExo.wTotal, noExo.solWMet + noExo.gasWMet + noExo.wComp) << toString(knee);
        // with the exo the knee is priced (none: never)
        const StrideSummary assisted = evaluator.evaluate(linearAt(0.6)).statistics.mean;
        EXPECT_EQ(assisted.wCompKnee == 0.0, knee == KneeCompensation::None) << toString(knee);
    }
}

TEST(DesignTriceps, TheFascicleAndDeficitConstraintsHoldForEachUnit) {
    // The strain margin is the limit minus the larger of the soleus's and the gastrocnemius's
    // max L_CE/L_CE0 (not the lumped unit's); the passive-excess margin stays the lumped replay's.
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    const Stride stride = test::defaultStride();
    DesignSpec spec = linearSpec(splitChoice(p, stride, KneeCompensation::None), 0);
    spec.constraints.maxFascicleStrain = 1.2;
    spec.constraints.maxPassiveExcessMoment = 50;
    spec.constraints.noForceDeficit = true;
    Warnings w;
    const DesignEvaluator evaluator(model, p, {stride}, spec, w);
    DesignSpec lumpedSpec = spec;
    lumpedSpec.triceps = TricepsChoice{};
    const DesignEvaluator lumped(model, p, {stride}, lumpedSpec, w);
    for (double k : {0.0, 0.4, 0.9}) {
        const DesignEvaluation e = evaluator.evaluate(linearAt(k));
        const StrideSummary& s = e.statistics.mean;
        ASSERT_EQ(e.margins.size(), 3u);
        EXPECT_EQ(e.margins[0], 1.2 - std::max(s.solMaxStrain, s.gasMaxStrain)) << k;
        EXPECT_NE(std::max(s.solMaxStrain, s.gasMaxStrain), s.maxFascicleStrain) << k;
        EXPECT_EQ(e.margins[1], 50 - s.maxPassiveExcessMoment) << k;
        EXPECT_EQ(e.margins[1], lumped.evaluate(linearAt(k)).margins[1]) << k;
        EXPECT_LE(e.margins[2], 0.0);
    }
    const DesignEvaluation& noExo = evaluator.noExoEvaluation();
    const StrideSummary& s0 = evaluator.noExo().at(0);
    EXPECT_EQ(noExo.margins[0], 1.2 - std::max(s0.solMaxStrain, s0.gasMaxStrain));
}

/// The rows of a CSV file as text cells, by column name.
struct CsvText {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    const std::string& at(std::size_t row, const std::string& column) const {
        const auto it = std::find(header.begin(), header.end(), column);
        if (it == header.end()) throw std::runtime_error("no column " + column);
        return rows.at(row).at(static_cast<std::size_t>(it - header.begin()));
    }
};
CsvText readCsvText(const std::filesystem::path& path) {
    std::stringstream text(test::readText(path));
    CsvText t;
    std::string line;
    while (std::getline(text, line)) {
        std::vector<std::string> cells;
        std::stringstream l(line);
        std::string cell;
        while (std::getline(l, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.emplace_back();
        if (t.header.empty())
            t.header = std::move(cells);
        else
            t.rows.push_back(std::move(cells));
    }
    return t;
}

TEST(DesignTriceps, TheLumpedDesignsComparisonIsTheLumpedSweepsSummaryToTheDigit) {
    // comparison.csv's no-exo row is the lumped sweep's K_EXO = 0 row of strides.csv cell for
    // cell as written, its best-linear row the sweep's row at that stiffness (the sweep's full
    // replay, 1e-12 relative: tests/stride_summarizer_test.cpp), with none of the split's columns.
    TempDir tmp("exotendon-design-triceps");
    const AppRun design =
        runApp("design --map k=0:0.1:1 --no-plots --out " + quote(tmp / "design"));
    ASSERT_EQ(design.exitCode, 0) << design.output;
    const CsvText c = readCsvText(tmp / "design/comparison.csv");
    ASSERT_EQ(c.rows.size(), 3u);
    EXPECT_EQ(std::find(c.header.begin(), c.header.end(), "sol_w_met_J"), c.header.end());
    const std::string kBest = c.at(1, "k_frac");
    const AppRun sweep =
        runApp("sweep --stiffness 0," + kBest + " --no-plots --out " + quote(tmp / "sweep"));
    ASSERT_EQ(sweep.exitCode, 0) << sweep.output;
    const CsvText s = readCsvText(tmp / "sweep/strides.csv");
    ASSERT_EQ(s.rows.size(), 2u);
    for (const std::string& name : strideSummaryLabels(false)) {
        EXPECT_EQ(c.at(0, name), s.at(0, name)) << name;
        if (s.at(1, name).empty()) {  // the cost per distance without a speed
            EXPECT_EQ(c.at(1, name), "") << name;
            continue;
        }
        const double want = std::stod(s.at(1, name));
        EXPECT_NEAR(std::stod(c.at(1, name)), want, 1e-12 * std::max(1.0, std::abs(want))) << name;
    }
}

TEST(DesignTriceps, TheProgramDesignsWithTheSplitOnTheDefaultStrideAndTheOpenSimTrial) {
    TempDir tmp("exotendon-design-triceps");
    const AppRun run = runApp(
        "design --triceps split --knee-compensation constant --map k=0:0.2:1 "
        "--max-strain 1.3 --heatmap gas_max_ce_strain --forward --no-plots --out " +
        quote(tmp / "default"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const CsvText d = readCsvText(tmp / "default/designs.csv");
    ASSERT_EQ(d.rows.size(), 6u);
    for (std::size_t row = 0; row < d.rows.size(); ++row) {
        const double total = std::stod(d.at(row, "w_total_J"));
        EXPECT_NEAR(total,
                    std::stod(d.at(row, "sol_w_met_J")) + std::stod(d.at(row, "gas_w_met_J")) +
                        std::stod(d.at(row, "w_comp_J")) + std::stod(d.at(row, "w_comp_knee_J")),
                    1e-9 * total);
    }
    EXPECT_EQ(d.at(0, "w_comp_knee_J"), "0");
    const nlohmann::json j = nlohmann::json::parse(test::readText(tmp / "default/optimum.json"));
    EXPECT_EQ(j["inputs"]["triceps"], "split");
    EXPECT_EQ(j["inputs"]["knee_compensation"], "constant");
    EXPECT_TRUE(j["optimum"]["summary_mean"].contains("gas_w_met_J"));
    EXPECT_EQ(j["heatmaps"], nlohmann::json::array({"gas_max_ce_strain"}));  // a unit's column
    // the forward check simulates both units too, each within §8's 1 % of its inverse replay
    const nlohmann::json& check = j["forward_check"]["strides"].at(0);
    EXPECT_LE(check["max_relative_deviation"].get<double>(), 0.01);
    for (const char* unit : {"soleus", "gastrocnemius"}) {
        ASSERT_TRUE(check.contains(unit)) << unit;
        EXPECT_LE(check[unit]["max_relative_deviation"].get<double>(), 0.01) << unit;
        EXPECT_GT(check[unit]["w_met_J_forward"].get<double>(), 0.0) << unit;
    }
    EXPECT_TRUE(std::filesystem::exists(tmp / "default/series/optimum_stride1_gastrocnemius.sto"));
    EXPECT_TRUE(std::filesystem::exists(tmp / "default/series/best_linear_stride1_soleus.csv"));

    const std::string ik = test::rajagopal("coordinates.sto"), id = test::rajagopal("id_walk.sto");
    const AppRun trial = runApp("design --kinematics " + quote(ik) + " --moments " + quote(id) +
                                " --heel-strikes 0.46,1.1,1.75 --resample 300 --triceps split "
                                "--knee-compensation muscle --map k=0:0.5:1 --forward "
                                "--no-plots --out " +
                                quote(tmp / "trial"));
    ASSERT_EQ(trial.exitCode, 0) << trial.output;
    const CsvText t = readCsvText(tmp / "trial/comparison.csv");
    EXPECT_EQ(t.at(0, "n_strides"), "2");
    EXPECT_GT(std::stod(t.at(0, "gas_w_met_J")), 0.0);
    const nlohmann::json t2 = nlohmann::json::parse(test::readText(tmp / "trial/optimum.json"));
    EXPECT_TRUE(t2["forward_check"]["strides"].at(1).contains("gastrocnemius"));
}

}  // namespace
}  // namespace exotendon
