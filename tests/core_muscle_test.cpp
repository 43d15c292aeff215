#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Muscle.h"
#include "support/TestParams.h"

namespace exotendon {
namespace {

class CoreMuscle : public ::testing::Test {
  protected:
    MuscleParams p = test::baselineParams().muscle;
};

TEST_F(CoreMuscle, ForceLengthIsOneAtOptimumAndResidualAtWidth) {
    EXPECT_DOUBLE_EQ(activeForceLength(p, p.optimalFascicleLength), 1.0);
    const double l0 = p.optimalFascicleLength, w = p.curves.flWidth;
    EXPECT_NEAR(activeForceLength(p, l0 * (1 + w)), 0.05, 1e-14);
    EXPECT_NEAR(activeForceLength(p, l0 * (1 - w)), 0.05, 1e-14);
    EXPECT_LT(activeForceLength(p, 1.1 * l0), 1.0);
}

TEST_F(CoreMuscle, ForceVelocityAnchorsAndContinuity) {
    const double vmax = p.maxShorteningVelocity;
    EXPECT_DOUBLE_EQ(forceVelocity(p, 0.0), 1.0);
    EXPECT_NEAR(forceVelocity(p, -vmax), 0.0, 1e-15);
    const double eps = 1e-9;
    EXPECT_NEAR(forceVelocity(p, -eps), forceVelocity(p, eps), 1e-7);
    // slopes agree at 0? Not required; monotonic increase is.
    double previous = forceVelocity(p, -vmax);
    for (double v = -vmax; v <= 3 * vmax; v += vmax / 50) {
        const double f = forceVelocity(p, v);
        EXPECT_GE(f, previous - 1e-15);
        previous = f;
    }
    EXPECT_LT(forceVelocity(p, 1e6), forceVelocityPlateau(p));
    EXPECT_NEAR(forceVelocityPlateau(p), 1.5 + 0.5 / (7.56 * 5), 1e-15);
}

TEST_F(CoreMuscle, InverseForceVelocityRoundTrips) {
    const double vmax = p.maxShorteningVelocity;
    for (double v = -0.99 * vmax; v < 5 * vmax; v += vmax / 37) {
        EXPECT_NEAR(inverseForceVelocity(p, forceVelocity(p, v)), v, 1e-12 * (1 + std::abs(v)))
            << "v = " << v;
    }
    EXPECT_TRUE(std::isinf(inverseForceVelocity(p, forceVelocityPlateau(p))));
}

TEST_F(CoreMuscle, ParallelElasticIsZeroBelowOptimum) {
    EXPECT_EQ(parallelElasticForce(p, 0.9 * p.optimalFascicleLength), 0.0);
    EXPECT_EQ(parallelElasticForce(p, p.optimalFascicleLength), 0.0);
    // At L_CE0·(1 + w) the passive force equals F_max.
    EXPECT_NEAR(parallelElasticForce(p, p.optimalFascicleLength * (1 + p.curves.flWidth)),
                p.maxIsometricForce, 1e-9);
}

TEST_F(CoreMuscle, ParallelElasticStartsExactlyAtTheOptimum) {
    // §4: F_PE = 0 for every L_CE ≤ L_CE0 (not only well below it), and it grows from there.
    const double l0 = p.optimalFascicleLength;
    for (double f : {0.5, 0.95, 0.999}) EXPECT_EQ(parallelElasticForce(p, f * l0), 0.0) << f;
    EXPECT_EQ(parallelElasticForce(p, std::nextafter(l0, 0.0)), 0.0);
    const double x = 0.001 / p.curves.flWidth;  // L_CE = 1.001·L_CE0
    EXPECT_NEAR(parallelElasticForce(p, 1.001 * l0), p.maxIsometricForce * x * x,
                1e-9 * p.maxIsometricForce * x * x);
}

TEST_F(CoreMuscle, ActiveFiberForceIsNeverNegative) {
    // §6.4: the CE's active force a·F_max·f_L·max(f_V, 0): shortening faster than V_max
    // (f_V < 0) produces nothing, not a push.
    EXPECT_EQ(activeFiberForce(p, 1.0, 0.9, -0.2), 0.0);
    EXPECT_EQ(activeFiberForce(p, 0.4, 1.0, forceVelocity(p, -1.5 * p.maxShorteningVelocity)), 0.0);
    EXPECT_DOUBLE_EQ(activeFiberForce(p, 0.5, 0.9, 1.2), 0.5 * 6000 * 0.9 * 1.2);
}

TEST_F(CoreMuscle, TendonIsLinearAndSlack) {
    EXPECT_EQ(tendonForce(p, p.tendonSlackLength - 1e-3), 0.0);
    EXPECT_NEAR(tendonForce(p, p.tendonSlackLength + 1e-3), 315.4, 1e-9);
    EXPECT_NEAR(tendonForce(p, tendonLengthAtForce(p, 2500.0)), 2500.0, 1e-9);
}

TEST_F(CoreMuscle, ActivationInverseRecoversForwardEvaluation) {
    for (double a : {0.05, 0.3, 0.77, 1.0}) {
        for (double l : {0.8, 0.95, 1.0, 1.1}) {
            for (double v : {-0.5, -0.1, 0.0, 0.2, 1.5}) {
                const double length = l * p.optimalFascicleLength;
                const double velocity = v * p.maxShorteningVelocity;
                const double force = contractileForce(p, a, length, velocity);
                const ActivationSolution s =
                    solveActivation(p, force, parallelElasticForce(p, length),
                                    activeForceLength(p, length), forceVelocity(p, velocity));
                EXPECT_TRUE(s.feasible);
                EXPECT_NEAR(s.activation, a, 1e-12);
                EXPECT_EQ(s.forceDeficit, 0.0);
            }
        }
    }
}

TEST_F(CoreMuscle, ActivationReportsPassiveExcessAndDeficit) {
    const ActivationSolution passive = solveActivation(p, 100.0, 150.0, 1.0, 1.0);
    EXPECT_EQ(passive.activation, 0.0);
    EXPECT_DOUBLE_EQ(passive.passiveExcess, 50.0);
    const ActivationSolution over = solveActivation(p, 7000.0, 0.0, 0.9, 1.0);
    EXPECT_EQ(over.activation, 1.0);
    EXPECT_FALSE(over.feasible);
    EXPECT_NEAR(over.forceDeficit, 7000.0 - 5400.0, 1e-9);
    // Shortening faster than V_max: f_V < 0, nothing can be produced.
    const ActivationSolution fast = solveActivation(p, 100.0, 0.0, 1.0, -0.2);
    EXPECT_FALSE(fast.feasible);
    EXPECT_DOUBLE_EQ(fast.forceDeficit, 100.0);
}

TEST_F(CoreMuscle, MetabolicFactorIsContinuousAtZero) {
    EXPECT_NEAR(metabolicRateFactor(0.0), 0.07, 1e-15);
    EXPECT_NEAR(metabolicRateFactor(-1e-10), metabolicRateFactor(1e-10), 1e-9);
    // Hand values: shortening at V_max/4: 0.23 − 0.16·e^(−2); lengthening at V_max/4:
    // 0.01 + 0.0275 + 0.06·e^(−5.75).
    EXPECT_NEAR(metabolicRateFactor(0.25), 0.23 - 0.16 * std::exp(-2.0), 1e-15);
    EXPECT_NEAR(metabolicRateFactor(-0.25), 0.01 + 0.0275 + 0.06 * std::exp(-5.75), 1e-15);
    // P_met = a·F_max·V_max·f_met(−V_CE/V_max)
    EXPECT_NEAR(metabolicPower(p, 0.5, -0.25 * p.maxShorteningVelocity),
                0.5 * 6000 * 0.326 * (0.23 - 0.16 * std::exp(-2.0)), 1e-12);
}

}  // namespace
}  // namespace exotendon
