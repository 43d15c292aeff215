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
    for (KneeCompensation k : {KneeCompensation::None, KneeCompensation::Constant}) {
        const TricepsSummary r =
            summarizeTriceps(t, none, none, netKnee, k, C, 70, MetabolicModel::MinettiAlexander);
        EXPECT_EQ(r.wCompKnee, 0.0) << toString(k);
        EXPECT_EQ(r.wCompKneeConstant, 0.0) << toString(k);
    }
    EXPECT_THROW(summarizeTriceps(t, none, none, netKnee, KneeCompensation::Muscle, C, 70,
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
}

}  // namespace
}  // namespace exotendon
