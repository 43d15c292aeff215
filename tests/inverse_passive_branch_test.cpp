// §6.4: the passive branch of the inverse replay (the unit's passive equilibrium where the
// parallel elastic force exceeds the demand), its policy, and the CE active force that is never
// negative.
#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Muscle.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/Paths.h"
#include "support/TestParams.h"

namespace exotendon {
namespace {

// M_bio on the default stride has passive excess at K_EXO = 0 (it breaks the baseline
// conditions there, §9): the samples to test the branch on.
StrideSeries replayDefaultStride(double kFrac, PassiveExcessPolicy policy) {
    const ModelParams params = test::baselineParams();
    const AnkleModel model(params);
    Warnings w;
    const Stride stride = loadStrideCsv(test::sourceFile("data/default_stride.csv"), true, w);
    Geometry g = calcGeometry(model, stride.angle);
    const ClutchTiming clutch = calcClutchTiming(stride.time, stride.angle, stride.periodic,
                                                 stride.period, ClutchOptions{}, "stride 1");
    const InverseReplay replay(params.muscle, stride, g.length, g.momentArm, clutch);
    return replay.run(kFrac * params.muscle.tendonStiffness, policy);
}

TEST(InversePassiveBranch, HandComputedSample) {
    // L_MTU 4 mm above L_SEE0 + L_CE0 with no demand: the tendon takes F = K_SEE·(L_MTU − L_CE −
    // L_SEE0) = F_PE(L_CE) = F_max·((L_CE − L_CE0)/(w·L_CE0))². With x = L_CE − L_CE0,
    // Δ = 0.004 m, A = F_max/(w·L_CE0)²: A·x² + K_SEE·x − K_SEE·Δ = 0, x by the quadratic
    // formula (written here independently of the library's form).
    const MuscleParams p = test::baselineParams().muscle;
    const double delta = 0.004;
    const double mtu = p.tendonSlackLength + p.optimalFascicleLength + delta;
    const double a = 6000.0 / std::pow(0.56 * 0.039528, 2), b = 315400.0, c = -315400.0 * delta;
    const double x = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
    const double expectedForce = a * x * x;
    const UnitState s = calcUnitState(p, mtu, 0.0);
    EXPECT_TRUE(s.passive);
    EXPECT_NEAR(s.fascicleLength, 0.039528 + x, 1e-12);
    EXPECT_NEAR(s.force, expectedForce, 1e-9 * expectedForce);
    EXPECT_NEAR(s.force, 315400.0 * (mtu - s.fascicleLength - 0.326472), 1e-9 * expectedForce);
    EXPECT_GT(expectedForce, 100.0);  // a real force: the numbers above are not degenerate
    // A demand above that force leaves the branch: the demand state carries it exactly.
    const UnitState active = calcUnitState(p, mtu, 2 * expectedForce);
    EXPECT_FALSE(active.passive);
    EXPECT_DOUBLE_EQ(active.force, 2 * expectedForce);
    EXPECT_NEAR(active.tendonLength, 0.326472 + 2 * expectedForce / 315400.0, 1e-15);
}

TEST(InversePassiveBranch, DemandJustBelowTheEquilibriumForceIsPassive) {
    // §6.4: the branch is taken wherever F_PE(L_CE) of the demand state exceeds the demand, by
    // however little. At L_MTU 4 mm above L_SEE0 + L_CE0 the passive equilibrium carries
    // F* ≈ 151.65 N; a demand of 0.9·F* leaves a demand state with F_PE ≈ 155.8 N > 0.9·F*
    // (only 1.14 times the demand): the unit sits at the equilibrium, F* with an excess 0.1·F*.
    const MuscleParams p = test::baselineParams().muscle;
    const double mtu = p.tendonSlackLength + p.optimalFascicleLength + 0.004;
    const UnitState unloaded = calcUnitState(p, mtu, 0.0);
    ASSERT_TRUE(unloaded.passive);
    const double equilibrium = unloaded.force;
    EXPECT_NEAR(equilibrium, 151.652, 1e-3);
    const double demand = 0.9 * equilibrium;
    const double demandFascicle = mtu - tendonLengthAtForce(p, demand);
    EXPECT_GT(parallelElasticForce(p, demandFascicle), demand);
    EXPECT_LT(parallelElasticForce(p, demandFascicle), 1.2 * demand);
    const UnitState s = calcUnitState(p, mtu, demand);
    EXPECT_TRUE(s.passive);
    EXPECT_NEAR(s.force, equilibrium, 1e-9 * equilibrium);
    EXPECT_NEAR(s.fascicleLength, unloaded.fascicleLength, 1e-15);
    EXPECT_NEAR(passiveExcessForce(s.force, parallelElasticForce(p, s.fascicleLength), demand),
                0.1 * equilibrium, 1e-9 * equilibrium);
    // At the equilibrium force itself the demand state is the equilibrium: either branch gives
    // the same state.
    const UnitState at = calcUnitState(p, mtu, equilibrium);
    EXPECT_NEAR(at.fascicleLength, unloaded.fascicleLength, 1e-12);
    EXPECT_NEAR(at.force, equilibrium, 1e-9 * equilibrium);
}

TEST(InversePassiveBranch, EquilibriumZeroActivationAndTheMomentIdentity) {
    const MuscleParams p = test::baselineParams().muscle;
    for (double kFrac : {0.0, 0.5}) {
        const StrideSeries dev = replayDefaultStride(kFrac, PassiveExcessPolicy::Deviate);
        const StrideSeries comp = replayDefaultStride(kFrac, PassiveExcessPolicy::Compensate);
        std::size_t passive = 0;
        for (std::size_t i = 0; i < dev.size(); ++i) {
            // The net moment: what the data ask is delivered, up to the reported deviations
            // (the passive excess, and the force deficit where infeasible).
            const double deficitMoment = dev.momentArm[i] * dev.forceDeficit[i];
            EXPECT_NEAR(dev.pfMomentMtu[i] + dev.exoMoment[i] - dev.dfMomentMtu[i],
                        dev.pfMomentTotal[i] + dev.passiveExcessMoment[i] - deficitMoment, 1e-9)
                << "k " << kFrac << " i " << i;
            // Under compensate the dorsiflexors cancel the excess.
            EXPECT_NEAR(comp.pfMomentMtu[i] + comp.exoMoment[i] - comp.dfMomentMtu[i],
                        comp.pfMomentTotal[i] - comp.momentArm[i] * comp.forceDeficit[i], 1e-9);
            EXPECT_GE(dev.activeForce[i], 0.0);
            if (!(dev.passiveExcess[i] > 0)) continue;
            ++passive;
            const double see = tendonForce(p, dev.tendonLength[i]);
            const double pe = parallelElasticForce(p, dev.fascicleLength[i]);
            EXPECT_NEAR(see, pe, 1e-9 * pe) << "F_SEE = F_PE on the passive branch, i " << i;
            EXPECT_DOUBLE_EQ(dev.mtuForce[i], see);
            EXPECT_EQ(dev.activation[i], 0.0);
            EXPECT_EQ(dev.metabolicPower[i], 0.0);
            EXPECT_GT(dev.fascicleLength[i], p.optimalFascicleLength);
            EXPECT_NEAR(dev.mtuForce[i] * dev.momentArm[i],
                        dev.pfMomentDemand[i] + dev.passiveExcessMoment[i], 1e-9);
            EXPECT_NEAR(dev.fascicleLength[i] + dev.tendonLength[i], dev.mtuLength[i], 1e-15);
        }
        EXPECT_GT(passive, 100u) << "M_bio on the default stride has passive excess, k " << kFrac;
    }
}

TEST(InversePassiveBranch, ActiveForceIsNeverNegativeAndDeficitIsPhysical) {
    // M_bio on the default stride is infeasible in push-off at high stiffness: there the muscle
    // does its most (a = 1) and the unit carries less than the demand.
    const MuscleParams p = test::baselineParams().muscle;
    const StrideSeries s = replayDefaultStride(1.0, PassiveExcessPolicy::Deviate);
    std::size_t infeasible = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_GE(s.activeForce[i], 0.0) << i;
        EXPECT_GE(s.activation[i], 0.0);
        EXPECT_LE(s.activation[i], 1.0);
        if (!(s.forceDeficit[i] > 0)) continue;
        ++infeasible;
        EXPECT_EQ(s.activation[i], 1.0);
        EXPECT_NEAR(s.forceDeficit[i], s.pfMomentDemand[i] / s.momentArm[i] - s.mtuForce[i], 1e-9);
        EXPECT_NEAR(s.mtuForce[i], tendonForce(p, s.tendonLength[i]), 1e-9);
    }
    EXPECT_GT(infeasible, 0u);
}

}  // namespace
}  // namespace exotendon
