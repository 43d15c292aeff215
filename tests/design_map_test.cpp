// Design maps and the optimiser (design/DesignMap.h): parallel and serial maps agree bit for bit,
// the optimiser's result is no worse than the best grid design and meets every constraint, and
// the best linear spring is the sweep's grid minimum under the constraints.
#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/design/DesignMap.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/sweep/Sweep.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

using P = DesignParam;

DesignSpec bilinearSpec() {
    DesignSpec spec;
    spec.family = DeviceFamily::ratchet(SpringLaw::Kind::Bilinear);
    spec.base = defaultDesign();
    spec.prominenceThreshold = M_PI / 180;
    spec.dimensions = {parseMapDimension("k=0:0.1:1", "test"),
                       parseMapDimension("knee=2:4:14", "test")};
    return spec;
}

TEST(DesignMap, ParallelAndSerialMapsAreIdentical) {
    const ModelParams params = test::baselineParams();
    const AnkleModel model(params);
    DesignSpec spec = bilinearSpec();
    spec.dimensions.push_back(parseMapDimension("engage=4:4:16%", "test"));
    spec.constraints.maxExoTorque = 50;
    Warnings w;
    const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
    const std::vector<Design> designs = mapDesigns(spec);
    ASSERT_EQ(designs.size(), 11u * 4u * 4u);
    std::size_t calls = 0;
    DesignMapOptions serial{1, [&](std::size_t, std::size_t) { ++calls; }};
    const std::vector<DesignRow> a = evaluateDesigns(evaluator, designs, serial);
    const std::vector<DesignRow> b = evaluateDesigns(evaluator, designs, DesignMapOptions{3, {}});
    EXPECT_GT(calls, 0u);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].design.values, b[i].design.values) << i;
        EXPECT_EQ(a[i].design.values, designs[i].values) << i;
        for (const SummaryField& member : strideSummaryFields()) {
            const std::string& name = member.name;
            ASSERT_EQ(member(a[i].evaluation.statistics.mean),
                      member(b[i].evaluation.statistics.mean))
                << name << " of design " << i;
        }
        EXPECT_EQ(a[i].evaluation.margins, b[i].evaluation.margins) << i;
        EXPECT_EQ(a[i].evaluation.feasible, b[i].evaluation.feasible) << i;
    }
    // the torque limit binds somewhere and not everywhere
    const auto feasible =
        std::count_if(a.begin(), a.end(), [](const DesignRow& r) { return r.evaluation.feasible; });
    EXPECT_GT(feasible, 0);
    EXPECT_LT(feasible, static_cast<long>(a.size()));
}

TEST(DesignMap, OptimiserIsNoWorseThanTheGridAndMeetsEveryConstraint) {
    const ModelParams params = test::baselineParams();
    const AnkleModel model(params);
    DesignSpec spec = bilinearSpec();
    spec.constraints.maxExoTorque = 45;
    spec.constraints.maxFascicleStrain = 1.3;
    spec.constraints.noForceDeficit = true;
    spec.optimise = true;
    spec.maxEvaluations = 80;
    const DesignResult r = runDesign(model, params, {test::defaultStride()}, spec, {2, {}});
    ASSERT_LT(r.best, r.rows.size());
    ASSERT_TRUE(r.optimiser.ran) << r.optimiser.status;
    EXPECT_GT(r.optimiser.evaluations, 0);
    EXPECT_LE(r.optimiser.evaluations, spec.maxEvaluations + 1);
    const DesignRow& grid = r.rows[r.best];
    EXPECT_LE(r.optimum.evaluation.statistics.mean.wTotal, grid.evaluation.statistics.mean.wTotal);
    // Re-evaluated from its parameters alone, the optimum is what was reported, and feasible.
    Warnings w;
    const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
    const DesignEvaluation again = evaluator.evaluate(r.optimum.design);
    EXPECT_EQ(again.statistics.mean.wTotal, r.optimum.evaluation.statistics.mean.wTotal);
    ASSERT_EQ(again.margins.size(), 3u);
    EXPECT_LE(again.peakExoMoment, 45.0);
    EXPECT_LE(again.statistics.mean.maxFascicleStrain, 1.3);
    EXPECT_EQ(again.statistics.mean.maxForceDeficit, 0.0);
    for (double m : again.margins) EXPECT_GE(m, 0.0);
    EXPECT_TRUE(again.feasible);
    // within the map's bounds
    EXPECT_GE(r.optimum.design[P::K], 0.0);
    EXPECT_LE(r.optimum.design[P::K], 1.0);
    EXPECT_GE(r.optimum.design[P::Knee], 2.0);
    EXPECT_LE(r.optimum.design[P::Knee], 14.0);
    // Every feasible grid design costs at least the grid best.
    for (const DesignRow& row : r.rows) {
        if (!row.evaluation.feasible) continue;
        EXPECT_GE(row.evaluation.statistics.mean.wTotal, grid.evaluation.statistics.mean.wTotal);
    }
}

TEST(DesignMap, BestLinearSpringIsTheSweepMinimumUnderTheConstraints) {
    const ModelParams params = test::baselineParams();
    const AnkleModel model(params);
    DesignSpec spec = bilinearSpec();
    spec.constraints.maxExoTorque = 40;
    const DesignResult r = runDesign(model, params, {test::defaultStride()}, spec, {2, {}});
    // The same search by hand on the sweep: the cheapest k of 0:0.01:1 whose peak m_EXO ≤ 40 N·m.
    SweepOptions options;
    for (int i = 0; i <= 100; ++i) options.stiffnessFractions.push_back(0.01 * i);
    options.clutch.prominenceThreshold = M_PI / 180;
    const SweepResult sweep = runSweep(model, params, {test::defaultStride()}, options);
    options.keepSeries = false;  // the summaries-only path the design map takes
    options.section12 = false;   // (without the §12 columns)
    const SweepResult fast = runSweep(model, params, {test::defaultStride()}, options);
    double bestCost = INFINITY, bestK = -1;
    for (std::size_t j = 1; j < sweep.kFractions.size(); ++j) {
        const StrideSeries& s = sweep.strides[0].series[j];
        double peak = 0;
        for (double m : s.exoMoment) peak = std::max(peak, m);
        const double cost = fast.strides[0].summaries[j].wTotal;
        if (peak <= 40 && cost < bestCost) bestCost = cost, bestK = sweep.kFractions[j];
    }
    ASSERT_GT(bestK, 0.0);  // (K_EXO = 0 costs more than the best spring)
    ASSERT_TRUE(r.bestLinearFeasible);
    EXPECT_EQ(r.bestLinear.design[P::K], bestK);
    EXPECT_EQ(r.bestLinear.evaluation.statistics.mean.wTotal, bestCost);
}

TEST(DesignMap, Section12ChoicesPriceTheMapAndTheComparisonAlike) {
    // --metabolics umberger2010 --compensation muscle: every row is the sweep's row with the same
    // choices (bit for bit), its W_total the chosen model's W_met plus the dorsiflexor's extra
    // cost, and the best linear spring is sought with the same prices, so that over a grid that
    // contains the map's it is no dearer than the map's best (it was priced by the defaults
    // before, which made the comparison meaningless).
    const ModelParams params = test::baselineParams();
    const AnkleModel model(params);
    const Stride stride = test::defaultStride();
    DesignSpec spec;
    spec.family = DeviceFamily::ratchet(SpringLaw::Kind::Linear);
    spec.base = defaultDesign();
    spec.prominenceThreshold = M_PI / 180;
    spec.dimensions = {parseMapDimension("k=0:0.1:1", "test")};
    spec.metabolics = MetabolicModel::Umberger2010;
    spec.compensation = Compensation::Muscle;
    spec.pfShare = 0.4;
    const DesignResult r = runDesign(model, params, {stride}, spec, DesignMapOptions{1, {}});
    ASSERT_EQ(r.rows.size(), 11u);
    SweepOptions options;
    options.stiffnessFractions.clear();
    for (const DesignRow& row : r.rows) options.stiffnessFractions.push_back(row.design[P::K]);
    options.clutch.prominenceThreshold = M_PI / 180;
    options.keepSeries = false;
    options.metabolics = MetabolicModel::Umberger2010;
    options.compensation = Compensation::Muscle;
    options.pfShare = 0.4;
    const SweepResult sweep = runSweep(model, params, {stride}, options);
    int compensated = 0;
    for (std::size_t j = 0; j < r.rows.size(); ++j) {
        const StrideSummary& d = r.rows[j].evaluation.statistics.mean;
        for (const SummaryField& member : strideSummaryFields()) {
            const std::string& name = member.name;
            EXPECT_EQ(member(sweep.strides[0].summaries[j]), member(d)) << name << " row " << j;
        }
        EXPECT_DOUBLE_EQ(d.wTotal,
                         d.wMetModel[MetabolicModel::Umberger2010.index()] + d.wCompMuscle);
        EXPECT_NEAR(d.wholeBodyChange,
                    0.4 * (d.wTotal / r.rows[0].evaluation.statistics.mean.wTotal - 1), 1e-12);
        compensated += d.wCompMuscle > 0;
    }
    EXPECT_GT(compensated, 3);
    ASSERT_LT(r.best, r.rows.size());
    EXPECT_LE(r.bestLinear.evaluation.statistics.mean.wTotal,
              r.rows[r.best].evaluation.statistics.mean.wTotal);
    // a dorsiflexor is needed to price by the muscle
    ModelParams noDorsiflexor = params;
    noDorsiflexor.hasDorsiflexor = false;
    Warnings w;
    EXPECT_THROW(DesignEvaluator(model, noDorsiflexor, {stride}, spec, w), SettingError);
}

}  // namespace
}  // namespace exotendon
