// The triceps surae as soleus + gastrocnemius in the inverse replay (§13.2): equal-stress shares
// of the demand, each unit on the §6 kernel, and the split replay of a lumped unit cut in two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/inverse/TricepsReplay.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/Paths.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

constexpr double kDeg = M_PI / 180;

struct SplitSetup {
    ModelParams model = loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
    Stride stride = test::defaultStride();
    std::vector<double> knee =
        readCsv(test::sourceFile("data/default_stride.csv")).column("knee_angle");
    Geometry lumped = calcGeometry(AnkleModel(model), stride.angle);
    ClutchTiming clutch = [this] {
        ClutchOptions o;
        o.prominenceThreshold = 1 * kDeg;
        return calcClutchTiming(stride.time, stride.angle, true, stride.period, o, "stride 1");
    }();
    StrideSeries replayLumped(double fraction) const {
        const InverseReplay r(model.muscle, stride, lumped.length, lumped.momentArm, clutch);
        return r.run(fraction * model.muscle.tendonStiffness);
    }
};

TEST(TricepsReplay, SharesSumToTheDemandAtEqualStressOnEverySample) {
    const SplitSetup s;
    const TricepsParams t = loadTricepsFile(test::sourceFile(kDefaultTricepsFile), s.model);
    const TricepsPaths paths = calcTricepsPaths(s.model, t, s.stride, s.knee);
    for (double fraction : {0.0, 0.6}) {
        const StrideSeries pf = s.replayLumped(fraction);
        const TricepsSeries split = replayTriceps(t, s.stride, pf, paths, s.clutch);
        const double peak = *std::max_element(pf.pfMomentDemand.begin(), pf.pfMomentDemand.end());
        ASSERT_GT(peak, 40);
        for (std::size_t i = 0; i < s.stride.size(); ++i) {
            const double sol = split.soleus.pfMomentDemand[i];
            const double gas = split.gastrocnemius.pfMomentDemand[i];
            ASSERT_NEAR(sol + gas, pf.pfMomentDemand[i], 1e-12 * peak) << i;
            // equal stress: the forces demanded of the two tendons per N of F_max
            const double stressSol = sol / paths.soleus.momentArm[i] / t.soleus.maxIsometricForce;
            const double stressGas =
                gas / paths.gastrocnemius.momentArm[i] / t.gastrocnemius.maxIsometricForce;
            ASSERT_NEAR(stressSol, stressGas, 1e-12) << i;
            // the gastrocnemius's knee moment is its delivered force times r_K
            ASSERT_EQ(split.gastrocnemiusKneeMoment[i],
                      split.gastrocnemius.mtuForce[i] * paths.gastrocnemiusKneeMomentArm[i]);
        }
        // the exo unloads both units: the soleus carries less at 0.6 K_SEE than at 0 (checked
        // below by ∫), and each unit's force is where its own replay put it
        EXPECT_GT(*std::max_element(split.gastrocnemiusKneeMoment.begin(),
                                    split.gastrocnemiusKneeMoment.end()),
                  0.0);
    }
}

TEST(TricepsReplay, TheLumpedUnitCutInTwoGivesTheLumpedTotals) {
    // Two units on the lumped path, with F_max and K_SEE split 0.6/0.4 and every other parameter
    // the lumped unit's: equal stress puts each in the lumped unit's state (L_SEE − L_SEE0 =
    // F/K_SEE is the same), so forces and every metabolic model's W_met add up to the lumped
    // replay's. Tolerance 1e-9 relative (rounding only: the shares are s·F_max,i).
    const SplitSetup s;
    TricepsParams t = loadTricepsFile(test::sourceFile(kDefaultTricepsFile), s.model);
    t.soleus = t.gastrocnemius = s.model.muscle;
    t.soleus.maxIsometricForce *= 0.6, t.soleus.tendonStiffness *= 0.6;
    t.gastrocnemius.maxIsometricForce *= 0.4, t.gastrocnemius.tendonStiffness *= 0.4;
    TricepsPaths paths;
    paths.soleus = paths.gastrocnemius = s.lumped;
    paths.gastrocnemiusKneeMomentArm.assign(s.stride.size(), 0.01);
    for (double fraction : {0.0, 0.4, 0.9}) {
        const StrideSeries pf = s.replayLumped(fraction);
        const TricepsSeries split = replayTriceps(t, s.stride, pf, paths, s.clutch);
        const auto summary = [&](const StrideSeries& series, const MuscleParams& m) {
            return summarizeStride(series, m, 0, 0.04, 0, 70, 0);
        };
        const StrideSummary whole = summary(pf, s.model.muscle);
        const StrideSummary sol = summary(split.soleus, t.soleus);
        const StrideSummary gas = summary(split.gastrocnemius, t.gastrocnemius);
        for (MetabolicModel m : metabolicModels()) {
            const double w = whole.wMetModel[m.index()];
            ASSERT_GT(w, 1) << metabolicModelName(m);
            EXPECT_NEAR(sol.wMetModel[m.index()] + gas.wMetModel[m.index()], w, 1e-9 * w)
                << metabolicModelName(m) << " at " << fraction;
        }
        EXPECT_NEAR(sol.intActivation, whole.intActivation, 1e-9 * whole.intActivation);
        EXPECT_NEAR(gas.intActivation, whole.intActivation, 1e-9 * whole.intActivation);
        EXPECT_NEAR(sol.wPosCe + gas.wPosCe, whole.wPosCe, 1e-9 * whole.wPosCe);
        EXPECT_NEAR(sol.intPfMomentMtu + gas.intPfMomentMtu, whole.intPfMomentMtu,
                    1e-9 * whole.intPfMomentMtu);
        EXPECT_EQ(sol.nPassiveExcess, whole.nPassiveExcess);
        EXPECT_EQ(gas.nInfeasible, whole.nInfeasible);
    }
}

TEST(TricepsReplay, TheRajagopalUnitsOnTheDefaultStride) {
    // Facts of the split model on its stride, as a check that the units are where a reader of
    // docs/model.md §13.2 expects them: the soleus carries the larger share (its F_max·r is
    // larger), the gastrocnemius flexes the knee, the exo lowers both units' metabolic cost.
    const SplitSetup s;
    const TricepsParams t = loadTricepsFile(test::sourceFile(kDefaultTricepsFile), s.model);
    const TricepsPaths paths = calcTricepsPaths(s.model, t, s.stride, s.knee);
    const TricepsSeries none = replayTriceps(t, s.stride, s.replayLumped(0), paths, s.clutch);
    const TricepsSeries half = replayTriceps(t, s.stride, s.replayLumped(0.5), paths, s.clutch);
    const auto wMet = [&](const StrideSeries& series, const MuscleParams& m) {
        return summarizeStride(series, m, 0, 0.04, 0, 70, 0).wMet;
    };
    EXPECT_LT(wMet(half.soleus, t.soleus), wMet(none.soleus, t.soleus));
    EXPECT_LT(wMet(half.gastrocnemius, t.gastrocnemius), wMet(none.gastrocnemius, t.gastrocnemius));
    for (std::size_t i = 0; i < s.stride.size(); ++i) {
        EXPECT_GE(none.soleus.pfMomentDemand[i], none.gastrocnemius.pfMomentDemand[i]) << i;
        EXPECT_GT(paths.gastrocnemiusKneeMomentArm[i], 0) << i;
    }
}

TEST(TricepsReplay, KneeCompensationIsZeroWithoutExoUnderEveryPricing) {
    const SplitSetup s;
    const TricepsParams t = loadTricepsFile(test::sourceFile(kDefaultTricepsFile), s.model);
    const std::vector<double> netKnee =
        readCsv(test::sourceFile("data/default_stride.csv")).column("knee_moment");
    const TricepsPaths paths = calcTricepsPaths(s.model, t, s.stride, s.knee);
    const TricepsSeries none = replayTriceps(t, s.stride, s.replayLumped(0), paths, s.clutch);
    const double C = 0.05;  // J/(N·m·s), any positive value
    for (KneeCompensation k :
         {KneeCompensation::None, KneeCompensation::Constant, KneeCompensation::Muscle}) {
        for (MetabolicModel m : metabolicModels()) {
            const TricepsSummary r = summarizeTriceps(t, none, none, netKnee, k, C, 70, m);
            EXPECT_EQ(r.wCompKnee, 0.0) << toString(k) << " " << metabolicModelName(m);
            EXPECT_EQ(r.wCompKneeConstant, 0.0) << toString(k);
            EXPECT_EQ(r.wCompKneeMuscle, 0.0) << toString(k);
        }
    }
    // `muscle` needs the knee muscles and the knee angle
    TricepsParams noKnee = t;
    noKnee.hasKneeMuscles = false;
    EXPECT_THROW(summarizeTriceps(noKnee, none, none, netKnee, KneeCompensation::Muscle, C, 70,
                                  MetabolicModel::MinettiAlexander),
                 SettingError);
    TricepsSeries noAngle = none;
    noAngle.kneeFlexion.clear();
    EXPECT_THROW(summarizeTriceps(t, noAngle, noAngle, netKnee, KneeCompensation::Muscle, C, 70,
                                  MetabolicModel::MinettiAlexander),
                 SettingError);
    // with the exo: the gastrocnemius flexes the knee less, the price is reported under `none`
    // too but enters only under `constant`, and the units' W_met add up per model
    const TricepsSeries half = replayTriceps(t, s.stride, s.replayLumped(0.5), paths, s.clutch);
    const TricepsSummary off = summarizeTriceps(t, half, none, netKnee, KneeCompensation::None, C,
                                                70, MetabolicModel::Umberger2010);
    const TricepsSummary on = summarizeTriceps(t, half, none, netKnee, KneeCompensation::Constant,
                                               C, 70, MetabolicModel::Umberger2010);
    const TricepsSummary base = summarizeTriceps(t, none, none, netKnee, KneeCompensation::None, C,
                                                 70, MetabolicModel::Umberger2010);
    EXPECT_LT(off.intGastrocnemiusKneeMoment, base.intGastrocnemiusKneeMoment);
    EXPECT_NE(off.wCompKneeConstant, 0.0);
    EXPECT_EQ(off.wCompKnee, 0.0);
    EXPECT_EQ(on.wCompKnee, off.wCompKneeConstant);
    for (MetabolicModel m : metabolicModels())
        EXPECT_EQ(on.wMetModel[m.index()],
                  on.soleus.wMetModel[m.index()] + on.gastrocnemius.wMetModel[m.index()]);
    EXPECT_EQ(on.wMet, on.wMetModel[MetabolicModel::Umberger2010.index()]);
    // `muscle` on the default stride: both knee units replayed (the extensor carries the
    // stride's extension moments), the price is W_met,knee(K) − W_met,knee(0) of the chosen model
    const TricepsSummary muscle = summarizeTriceps(t, half, none, netKnee, KneeCompensation::Muscle,
                                                   C, 70, MetabolicModel::Umberger2010);
    EXPECT_GT(muscle.wMetKneeNoExo, 1.0);
    EXPECT_GT(muscle.kneeExtensor.wMet, 1.0);
    // the flexor (biceps femoris short head, F_max·r ≈ 9 N·m) cannot supply the stride's late-swing
    // flexion moments (up to 31 N·m): infeasible there, as docs/model.md §13.3 says
    EXPECT_GT(muscle.kneeFlexor.nInfeasible, 0);
    EXPECT_NE(muscle.wCompKneeMuscle, 0.0);
    EXPECT_EQ(muscle.wCompKnee, muscle.wCompKneeMuscle);
    EXPECT_EQ(muscle.wCompKneeMuscle,
              muscle.kneeFlexor.wMet + muscle.kneeExtensor.wMet - muscle.wMetKneeNoExo);
    EXPECT_EQ(muscle.wCompKneeConstant, on.wCompKneeConstant);
}

// A hand-made stride for the knee muscles of §13.3: 4 samples over a 1 s periodic cycle, the knee
// held at 0.5 rad (isometric: every velocity 0), both knee units the same round Hill unit
// (F_max 1000 N, V_max 1 m/s, L_CE0 = L_SEE0 = 0.1 m, K_SEE 1e5 N/m, r = 0.02 m) with their paths
// 0.205 m long at that angle. A demand of 10 N·m is F = 500 N, L_SEE = 0.105 m, L_CE = L_CE0:
// f_L = f_V = 1, a = 0.5, P_met = a·F_max·V_max·(0.23 − 0.16) = 35 W (§7), 35 J per stride.
// 5 N·m: F = 250 N, L_CE = 0.1025 m, f_L = exp(ln 0.05·(0.0025/0.056)³) = 0.99973350,
// F_PE = 1000·(0.0025/0.056)² = 1.99298 N, a = (250 − F_PE)/(1000·f_L) = 0.24807313,
// P_met = 17.365119 W. No demand: the fascicle (0.105 m unloaded) is on its passive branch, a = 0.
struct HandKnee {
    TricepsParams triceps = [] {
        TricepsParams t;
        KneeMuscleParams unit;
        unit.muscle = test::baselineParams().muscle;  // the lumped unit's curves (§4)
        unit.muscle.maxIsometricForce = 1000, unit.muscle.maxShorteningVelocity = 1;
        unit.muscle.optimalFascicleLength = 0.1, unit.muscle.tendonSlackLength = 0.1;
        unit.muscle.tendonStiffness = 1e5, unit.momentArm = 0.02;
        t.kneeFlexor = t.kneeExtensor = unit;
        t.kneeFlexor.lengthAtExtension = 0.215;    // 0.215 − 0.02·0.5 = 0.205 m
        t.kneeExtensor.lengthAtExtension = 0.195;  // 0.195 + 0.02·0.5 = 0.205 m
        t.hasKneeMuscles = true;
        return t;
    }();
    /// a triceps replay whose gastrocnemius has knee moment `gastrocnemiusKnee` [N·m]
    TricepsSeries series(double gastrocnemiusKnee) const {
        Stride stride;
        stride.time = {0, 0.25, 0.5, 0.75}, stride.angle.assign(4, 0);
        stride.pfMoment.assign(4, 0), stride.periodic = true, stride.period = 1;
        const MuscleParams& m = triceps.kneeFlexor.muscle;
        TricepsSeries s;
        s.soleus = InverseReplay(m, stride, std::vector<double>(4, 0.2),
                                 std::vector<double>(4, 0.04), ClutchTiming{})
                       .run(0.0);
        s.gastrocnemius = s.soleus;
        s.gastrocnemiusKneeMoment.assign(4, gastrocnemiusKnee);
        s.kneeFlexion.assign(4, 0.5);
        return s;
    }
    TricepsSummary price(double netKnee, double gasNoExo, double gasWithExo) const {
        return summarizeTriceps(triceps, series(gasWithExo), series(gasNoExo),
                                std::vector<double>(4, netKnee), KneeCompensation::Muscle, 0.05, 70,
                                MetabolicModel::MinettiAlexander);
    }
};

TEST(KneeCompensation, MusclePricingHandWorkedOnAFlexingPhase) {
    // m_K = 20 N·m; the gastrocnemius's knee moment falls 15 → 10 N·m with the exo, so the other
    // flexors' demand rises 5 → 10 N·m: W_met,knee 17.365119 → 35 J, W_comp,knee = +17.634881 J.
    const TricepsSummary r = HandKnee().price(20, 15, 10);
    EXPECT_NEAR(r.wMetKneeNoExo, 17.365119, 1e-5);
    EXPECT_NEAR(r.kneeFlexor.wMet, 35.0, 1e-9);
    EXPECT_EQ(r.kneeExtensor.wMet, 0.0);  // no extensor demand: a = 0
    EXPECT_NEAR(r.wCompKnee, 35.0 - 17.365119, 1e-5);
    EXPECT_GT(r.wCompKnee, 0);  // the sign of the decomposition: more flexor demand
    EXPECT_GT(r.wCompKneeConstant, 0);
}

TEST(KneeCompensation, MusclePricingSignFollowsTheDecompositionOnAnExtendingPhase) {
    // m_K = −5 N·m; the gastrocnemius's knee moment falls 5 → 0 N·m with the exo: the extensors
    // work against less flexion, their demand falls 10 → 5 N·m: W_comp,knee = −17.634881 J.
    const TricepsSummary r = HandKnee().price(-5, 5, 0);
    EXPECT_NEAR(r.wMetKneeNoExo, 35.0, 1e-9);
    EXPECT_NEAR(r.kneeExtensor.wMet, 17.365119, 1e-5);
    EXPECT_EQ(r.kneeFlexor.wMet, 0.0);
    EXPECT_NEAR(r.wCompKnee, 17.365119 - 35.0, 1e-5);
    EXPECT_LT(r.wCompKneeConstant, 0);
    // no change of the gastrocnemius: 0, same bits
    EXPECT_EQ(HandKnee().price(-5, 5, 5).wCompKnee, 0.0);
    EXPECT_EQ(HandKnee().price(20, 15, 15).wCompKnee, 0.0);
}

}  // namespace
}  // namespace exotendon
