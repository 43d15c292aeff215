#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Muscle.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/Paths.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

constexpr double kDeg = M_PI / 180;

ClutchOptions defaultClutch() {
    ClutchOptions o;
    o.prominenceThreshold = 1 * kDeg;
    return o;
}

struct RealStride {
    Stride stride;
    ClutchTiming clutch;
    Geometry geometry;
};

RealStride defaultStride() {
    static const AnkleModel model(test::baselineParams());
    Warnings w;
    RealStride r;
    r.stride = loadStrideCsv(test::sourceFile("data/default_stride.csv"), true, w);
    r.clutch = calcClutchTiming(r.stride.time, r.stride.angle, true, r.stride.period,
                                defaultClutch(), "stride 1");
    r.geometry = calcGeometry(model, r.stride.angle);
    return r;
}

TEST(InverseReplay, PerSampleIdentitiesOnRealData) {
    const MuscleParams p = test::baselineParams().muscle;
    const RealStride r = defaultStride();
    const InverseReplay replay(p, r.stride, r.geometry.length, r.geometry.momentArm, r.clutch);
    for (double kFrac : {0.0, 0.3, 0.7, 1.0}) {
        const StrideSeries s = replay.run(kFrac * p.tendonStiffness);
        double vScale = 0;
        for (double v : s.mtuVelocity) vScale = std::max(vScale, std::abs(v));
        std::size_t activeFeasible = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            // Net moment conserved up to the reported deviations (§6.4):
            // m_PF_mtu + m_EXO − m_DF_mtu = m_PF_total + r·(passive excess) − r·(force deficit).
            EXPECT_NEAR(
                s.pfMomentMtu[i] + s.exoMoment[i] - s.dfMomentMtu[i],
                s.pfMomentTotal[i] + s.passiveExcessMoment[i] - s.momentArm[i] * s.forceDeficit[i],
                1e-12 * (1 + s.pfMomentTotal[i]));
            // V_MTU = V_CE + V_SEE to rounding.
            EXPECT_NEAR(s.mtuVelocity[i], s.fascicleVelocity[i] + s.tendonVelocity[i],
                        1e-12 * vScale);
            EXPECT_NEAR(s.mtuForce[i], tendonForce(p, s.tendonLength[i]),
                        1e-9 * (1 + s.mtuForce[i]));
            if (s.activation[i] > 0 && s.forceDeficit[i] == 0) {
                ++activeFeasible;
                // F_CE = F_SEE where the muscle is active and the demand feasible.
                EXPECT_NEAR(contractileForce(p, s.activation[i], s.fascicleLength[i],
                                             s.fascicleVelocity[i]),
                            s.mtuForce[i], 1e-9 * s.mtuForce[i]);
            }
            EXPECT_GE(s.activation[i], 0.0);
            EXPECT_LE(s.activation[i], 1.0);
            if (kFrac == 0.0) {
                EXPECT_EQ(s.exoForce[i], 0.0);
                EXPECT_EQ(s.dfMomentMtu[i], 0.0);
            }
        }
        EXPECT_GT(activeFeasible, s.size() / 10);  // the F_CE check ran on real samples
    }
}

TEST(InverseReplay, ExoSpringIsConservativeOverAStride) {
    const MuscleParams p = test::baselineParams().muscle;
    const RealStride r = defaultStride();
    // Engages at the early-stance minimum and disengages at the push-off minimum, where the path
    // is shorter than the slack length: the spring is slack at both ends.
    ASSERT_LT(r.clutch.disengageIndex, r.stride.size());
    ASSERT_LT(r.geometry.length[r.clutch.disengageIndex], r.geometry.length[r.clutch.engageIndex]);
    const InverseReplay replay(p, r.stride, r.geometry.length, r.geometry.momentArm, r.clutch);
    const StrideSeries s = replay.run(0.5 * p.tendonStiffness);
    const double wPos = integratePositivePart(s.time, s.exoPower, true, s.period);
    const double wNet = integrateTrapezoid(s.time, s.exoPower, true, s.period);
    EXPECT_GT(wPos, 1.0);  // it does store and return energy (J)
    EXPECT_LE(std::abs(wNet), 1e-3 * wPos);
}

TEST(InverseReplay, HandComputedSample) {
    // Five samples, dt = 10 ms, non-periodic; moment arm 0.04 m; clutch engaged at samples 1-3,
    // so L_EXO0 = L_MTU[1] = 0.367 m; K_EXO = 0.5·K_SEE = 157 700 N/m. Sample 2:
    //   F_EXO = 157700·(0.368 − 0.367) = 157.7 N;  m_EXO = 157.7·0.04 = 6.308 N·m
    //   m_PF_mtu = 80 − 6.308 = 73.692 N·m;  F_MTU = 73.692/0.04 = 1842.3 N
    //   L_SEE = 0.326472 + 1842.3/315400 = 0.332313154…;  L_CE = 0.368 − L_SEE = 0.035686846 m
    //   sample 1: F_MTU = 60/0.04 = 1500 N → L_CE = 0.367 − 0.326472 − 1500/315400 = 0.0357721344
    //   sample 3: F_EXO = 315.4 N, F_MTU = (70 − 12.616)/0.04 = 1434.6 N → L_CE = 0.0379794902
    //   V_CE = (0.0379794902 − 0.0357721344)/0.02 = 0.11036779 m/s (lengthening)
    //   f_L = exp(ln 0.05·|(0.035686846 − 0.039528)/(0.56·0.039528)|³) = 0.98446845
    //   f_V = 1.5 + 0.5·(0.11036779 − 0.326)/(37.8·0.11036779 + 0.326) = 1.47602969
    //   a = 1842.3/(6000·0.98446845·1.47602969) = 0.21130618
    //   P_met = a·6000·0.326·(0.01 − 0.11·ṽ + 0.06·e^(23ṽ)), ṽ = −0.11036779/0.326 → 19.5355674 W
    const MuscleParams p = test::baselineParams().muscle;
    Stride stride;
    stride.time = {0.0, 0.01, 0.02, 0.03, 0.04};
    stride.angle = {0, 0, 0, 0, 0};  // not used with given geometry
    stride.pfMoment = {50, 60, 80, 70, 40};
    stride.period = 0.04;
    ClutchTiming clutch;
    clutch.engageIndex = 1;
    clutch.disengageIndex = 4;
    const InverseReplay replay(p, stride, {0.366, 0.367, 0.368, 0.369, 0.370},
                               {0.04, 0.04, 0.04, 0.04, 0.04}, clutch);
    const StrideSeries s = replay.run(0.5 * p.tendonStiffness);
    EXPECT_NEAR(s.exoForce[2], 157.7, 1e-9);
    EXPECT_NEAR(s.exoMoment[2], 6.308, 1e-11);
    EXPECT_NEAR(s.mtuForce[2], 1842.3, 1e-9);
    EXPECT_NEAR(s.fascicleLength[2], 0.035686846, 1e-9);
    EXPECT_NEAR(s.fascicleVelocity[2], 0.11036779, 1e-8);
    EXPECT_NEAR(s.forceLength[2], 0.98446845, 1e-8);
    EXPECT_NEAR(s.forceVelocity[2], 1.47602969, 1e-8);
    EXPECT_NEAR(s.activation[2], 0.21130618, 1e-8);
    EXPECT_NEAR(s.metabolicPower[2], 19.5355674, 1e-6);
    EXPECT_EQ(s.exoForce[4], 0.0);  // disengaged
    EXPECT_EQ(s.exoForce[1], 0.0);  // at slack length
}

TEST(InverseReplay, ExoAboveDemandIsCompensatedByDorsiflexors) {
    const MuscleParams p = test::baselineParams().muscle;
    Stride stride;
    stride.time = {0.0, 0.01, 0.02, 0.03, 0.04};
    stride.angle = {0, 0, 0, 0, 0};
    stride.pfMoment = {10, 5, -3, 5, 10};
    stride.period = 0.04;
    ClutchTiming clutch;
    clutch.engageIndex = 0;
    clutch.disengageIndex = 5;
    // MTU lengths short enough that the unloaded fascicle stays below L_CE0 (no passive branch).
    const InverseReplay replay(p, stride, {0.362, 0.363, 0.364, 0.365, 0.366},
                               {0.04, 0.04, 0.04, 0.04, 0.04}, clutch);
    const StrideSeries s = replay.run(p.tendonStiffness);
    // Sample 2: F_EXO = 315400·0.002 = 630.8 N, m_EXO = 25.232 N·m > demand max(0, −3) = 0.
    EXPECT_EQ(s.pfMomentMtu[2], 0.0);
    EXPECT_NEAR(s.dfMomentMtu[2], 25.232, 1e-9);
    EXPECT_NEAR(s.dfMomentData[2], 3.0, 1e-12);
    EXPECT_EQ(s.mtuForce[2], 0.0);
}

TEST(InverseReplay, Subject01ClutchTimesMatchTheData) {
    EXOTENDON_REQUIRE_UNLICENSED(test::sharedRaw(test::kSubject01 + "subject01_walk_IK.mot"),
                                 test::sharedRaw(test::kSubject01 + "subject01_walk_ID.sto"));
    const Trial trial = loadTrial(test::sharedRaw(test::kSubject01 + "subject01_walk_IK.mot"),
                                  test::sharedRaw(test::kSubject01 + "subject01_walk_ID.sto"), {});
    const double sample = 1.0 / 60;
    for (std::size_t resample : {0u, 1000u}) {
        Warnings w;
        const Stride s = cutStrides(trial, {0.6182, 1.8522}, resample, w).at(0);
        const ClutchTiming t =
            calcClutchTiming(s.time, s.angle, false, s.period, defaultClutch(), "stride 1");
        ASSERT_FALSE(t.engagedAtHeelStrike);
        ASSERT_LT(t.disengageIndex, s.size());
        EXPECT_NEAR(s.time[t.engageIndex], 0.685, sample) << "resample " << resample;
        EXPECT_NEAR(s.angle[t.engageIndex] / kDeg, -2.9, 0.15);
        EXPECT_NEAR(s.time[t.disengageIndex], 1.443, sample);
        EXPECT_GE(s.angle[t.disengageIndex] / kDeg, -8.45);
        EXPECT_LE(s.angle[t.disengageIndex] / kDeg, -8.15);
    }
}

TEST(InverseReplay, MeanMomentArmOfAPeriodicStrideClosesTheCycle) {
    // §5: K_EXO·r̄², r̄ the moment arm averaged over the stride's time; §7: integrals by the
    // trapezoid, closed around the cycle when periodic. Samples at 0, 0.1, 0.3, 0.6 s of a
    // 1 s cycle, r = 40, 50, 30, 60 mm:
    //   ∫r dt = 0.1·0.045 + 0.2·0.040 + 0.3·0.045 + 0.4·(0.060 + 0.040)/2 = 0.046 m·s
    //   r̄ = 0.046 m (open trapezoid: 0.026 m·s, over the sampled 0.6 s 0.04333 m).
    const MuscleParams p = test::baselineParams().muscle;
    Stride stride;
    stride.time = {0.0, 0.1, 0.3, 0.6};
    stride.angle = {0, 0, 0, 0};
    stride.pfMoment = {10, 20, 30, 5};
    stride.periodic = true;
    stride.period = 1.0;
    const InverseReplay replay(p, stride, {0.366, 0.367, 0.368, 0.367},
                               {0.040, 0.050, 0.030, 0.060}, ClutchTiming{});
    EXPECT_NEAR(replay.meanMomentArm(), 0.046, 1e-15);
    // The same samples as an open stride are averaged over their own span.
    stride.periodic = false;
    stride.period = 0.6;
    const InverseReplay open(p, stride, {0.366, 0.367, 0.368, 0.367}, {0.040, 0.050, 0.030, 0.060},
                             ClutchTiming{});
    EXPECT_NEAR(open.meanMomentArm(), 0.026 / 0.6, 1e-15);
}

TEST(InverseReplay, RejectsNonPositiveMomentArm) {
    const MuscleParams p = test::baselineParams().muscle;
    const Stride stride = test::flatFourSampleStride();
    EXPECT_THROW(InverseReplay(p, stride, {0.366, 0.366, 0.366, 0.366}, {0.04, 0.0, 0.04, 0.04},
                               ClutchTiming{}),
                 InputError);
}

}  // namespace
}  // namespace exotendon
