// Calibration (§9, issue 7): recovery of known parameters from data that the forward
// simulation generated, and the identifiability flag of a set-up that cannot determine K_SEE.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "exotendon/calibrate/Calibration.h"
#include "exotendon/gait/Strides.h"
#include "support/Paths.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

using test::defaultStride;

// The truth: M_bio and the inverse replay's activation at 8 nodes; data = its forward simulation.
struct Synthetic {
    ModelParams truth;
    ActivationPattern pattern;
    Stride stride;  // the default stride's angles with the simulated moment
    FascicleSeries fascicle;
};

const Synthetic& synthetic() {
    static const Synthetic s = [] {
        Synthetic x;
        x.truth = test::baselineParams();
        const Stride base = defaultStride();
        CalibrationOptions o;
        o.maxEvaluations = 1;
        o.analyzeIdentifiability = false;
        // The start pattern calibrate() would build at the truth: the inverse replay's
        // activation sampled at the nodes.
        x.pattern = calibrate(x.truth, {base}, nullptr, o).startPattern;
        const StrideFit fit = simulateCalibrationStride(x.truth, base, x.pattern, o.forward);
        x.stride = base;
        x.stride.pfMoment = fit.modelMoment;
        x.fascicle.time = base.time;
        x.fascicle.value = fit.fascicleLength;
        x.fascicle.source = "synthetic";
        x.fascicle.column = "L_CE";
        return x;
    }();
    return s;
}

void print(const CalibrationResult& r) {
    for (const CalibrationParameter& p : r.parameters)
        std::printf("%-13s start %.6g fitted %.6g\n", p.name.c_str(), p.start, p.value);
    std::printf(
        "moment RMS %.3g %% of peak, fascicle RMS %.3g, J %.3g, %zu evaluations, %.1f s, %s\n",
        100 * r.terms.momentRmsRelative, r.terms.fascicleRms, r.terms.objective, r.evaluations,
        r.seconds, r.status.c_str());
    for (const ParameterIdentifiability& p : r.identifiability.parameters)
        std::printf("  %-13s %.5g +/- %.3g (rel %.3g) R %.4f corr %.3f (%s) %s\n", p.name.c_str(),
                    p.value, p.uncertainty, p.relativeUncertainty, p.multipleCorrelation,
                    p.maxCorrelation, p.mostCorrelatedWith.c_str(), p.note.c_str());
}

TEST(CalibrateRecovery, RecoversTendonStiffnessAndFascicleFraction) {
    const Synthetic& s = synthetic();
    ModelParams start = s.truth;
    const double rho = s.truth.muscle.optimalFascicleLength / s.truth.geometry.mtuRestLength;
    start = applyMorphology(s.truth, 1.25 * s.truth.muscle.tendonStiffness, 0.85 * rho,
                            s.truth.geometry.mtuRestLength, 1.0);
    CalibrationOptions o;
    o.maxEvaluations = 1500;
    // The truth is M_bio, which breaks the baseline conditions on this stride (§9), and the
    // start is off on purpose: the condition penalty and the prior towards the start would pull
    // the fit away from the truth, so this test of the optimiser and the data term turns both
    // off (CalibrateBaseline tests them). L_SEE0 is fitted and must be recovered too.
    o.weights.baseline = 0;
    o.weights.prior = 0;
    std::size_t reports = 0;
    const CalibrationResult r = calibrate(start, {s.stride}, &s.fascicle, o,
                                          [&](const CalibrationProgress&) { ++reports; });
    print(r);
    EXPECT_NEAR(r.fitted.muscle.tendonStiffness / s.truth.muscle.tendonStiffness, 1.0, 0.02);
    EXPECT_NEAR(r.parameters[1].value / rho, 1.0, 0.02);
    ASSERT_EQ(r.parameters[3].name, "(L_MTU0-L_SEE0)/L_CE0");
    EXPECT_NEAR(r.parameters[3].value, 1.0, 0.02);
    EXPECT_EQ(r.fitted.geometry.mtuRestLength, s.truth.geometry.mtuRestLength);
    EXPECT_LT(r.terms.momentRmsRelative, 0.01);
    EXPECT_TRUE(r.identifiability.morphologicalIdentifiable());
    EXPECT_GT(reports, 0u);
    EXPECT_LE(r.evaluations, o.maxEvaluations);
}

// With the moment alone and a pattern more flexible than the truth's (16 nodes against 8), the
// activation compensates K_SEE and L_CE0/L_MTU0: the fit is as good, the parameters are not
// determined, and the report must say so.
TEST(CalibrateIdentifiability, FlagsTendonStiffnessWithMomentAloneAndFlexiblePattern) {
    const Synthetic& s = synthetic();
    const ModelParams start = applyMorphology(s.truth, 1.25 * s.truth.muscle.tendonStiffness, 0.108,
                                              s.truth.geometry.mtuRestLength, 1.0);
    CalibrationOptions o;
    o.maxEvaluations = 1500;
    o.nodeCount = 16;
    o.weights.baseline = 0;  // the data term alone (see the test above)
    o.weights.prior = 0;
    const CalibrationResult r = calibrate(start, {s.stride}, nullptr, o);
    print(r);
    EXPECT_LT(r.terms.momentRmsRelative, 0.01);
    const ParameterIdentifiability& k = r.identifiability.parameters.at(0);
    ASSERT_EQ(k.name, "K_SEE");
    EXPECT_FALSE(k.identifiable);
    EXPECT_GT(k.multipleCorrelation, 0.95);
    EXPECT_FALSE(r.identifiability.morphologicalIdentifiable());
}

// The analysis itself: J = (x·y − 2)², two parameters that enter only as a product, are flagged;
// a well-posed quadratic is not.
TEST(CalibrateIdentifiability, ProductOfTwoParametersIsFlagged) {
    const std::vector<ParameterSpec> specs = {{"x", 0.5, 4.0, true}, {"y", 0.5, 4.0, true}};
    auto phys = [&](const std::vector<double>& z, std::size_t i) {
        return specs[i].lower + z[i] * (specs[i].upper - specs[i].lower);
    };
    const ScaledObjective product = [&](const std::vector<double>& z) {
        const double e = phys(z, 0) * phys(z, 1) - 2.0;
        return e * e;
    };
    const std::vector<double> z = {(1.0 - 0.5) / 3.5, (2.0 - 0.5) / 3.5};  // x = 1, y = 2
    const IdentifiabilityReport bad = analyzeIdentifiability(product, z, 0.0, specs);
    EXPECT_FALSE(bad.parameters[0].identifiable);
    EXPECT_FALSE(bad.parameters[1].identifiable);
    EXPECT_GT(std::abs(bad.parameters[0].maxCorrelation), 0.95);
    EXPECT_EQ(bad.parameters[0].mostCorrelatedWith, "y");
    EXPECT_FALSE(bad.morphologicalIdentifiable());

    const ScaledObjective wellPosed = [&](const std::vector<double>& z) {
        const double a = phys(z, 0) - 1.0, b = phys(z, 1) - 2.0;
        return 1e2 * (a * a + b * b);
    };
    const IdentifiabilityReport good = analyzeIdentifiability(wellPosed, z, 0.0, specs);
    EXPECT_TRUE(good.morphologicalIdentifiable());
    EXPECT_NEAR(good.parameters[0].uncertainty, std::sqrt(1e-6 / 1e2), 1e-7);  // J* + ΔJ
    EXPECT_LT(std::abs(good.parameters[0].maxCorrelation), 1e-6);
    EXPECT_EQ(good.evaluations, 2u * 2u * 2u);  // 2n diagonal + 4·n(n−1)/2 off-diagonal
}

// The pattern: node layout, bounds, and the spline through the nodes.
TEST(CalibrateActivationPattern, NodesAndBounds) {
    const Stride s = defaultStride();
    const ActivationPattern p({0.1, 0.2, 0.6, 0.3, 0.0, 0.0}, true);
    EXPECT_DOUBLE_EQ(p.phase(3), 0.5);
    const std::vector<double> a = p.sample(s);
    ASSERT_EQ(a.size(), s.size());
    EXPECT_NEAR(a[0], 0.1, 1e-12);
    for (double v : a) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
    }
    EXPECT_THROW(ActivationPattern({0.1, 0.2, 1.5, 0.3}, true), InputError);
    EXPECT_THROW(ActivationPattern({0.1, 0.2, 0.3}, true), InputError);
    const ActivationPattern q({0.0, 0.5, 1.0, 0.5}, false);
    EXPECT_DOUBLE_EQ(q.phase(3), 1.0);
}

TEST(CalibrateMorphology, TiedParametersFollowTheFittedOnes) {
    // §2 and §9: L_CE0 = ρ·L_MTU0, L_SEE0 = L_MTU0 − u·L_CE0, and V_max changes with L_CE0 so
    // that V_max/L_CE0 stays that of the start model (8.25 L_CE0/s for M_bio).
    const ModelParams start = test::baselineParams();
    const ModelParams m = applyMorphology(start, 250000.0, 0.15, 0.40, 1.1);
    EXPECT_EQ(m.muscle.tendonStiffness, 250000.0);
    EXPECT_EQ(m.geometry.mtuRestLength, 0.40);
    EXPECT_NEAR(m.muscle.optimalFascicleLength, 0.06, 1e-15);
    EXPECT_NEAR(m.muscle.tendonSlackLength, 0.40 - 1.1 * 0.06, 1e-15);
    EXPECT_NEAR(m.muscle.maxShorteningVelocity, 0.326 / 0.039528 * 0.06, 1e-12);
    EXPECT_EQ(m.muscle.maxIsometricForce, start.muscle.maxIsometricForce);
}

}  // namespace
}  // namespace exotendon
