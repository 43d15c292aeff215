// §13.2 and §8 consistency for the split triceps: prescribed kinematics, each unit (soleus,
// gastrocnemius) driven by its own activation from the split inverse replay, reproduces every §7
// summary quantity of that unit's inverse replay within 1 % at every stiffness of 0:0.2:1, on the
// default stride (the model calibrated on it) with its knee angles. "Within 1 %" as
// tests/forward_summary_roundtrip_test.cpp judges it: against the quantity's own scale, the
// larger of its value at K_EXO and at K_EXO = 0, deviations (deficit, excess, their counts and
// durations) against what they deviate from. The Simbody engine (each unit its own Simbody
// system: the gastrocnemius on its thigh's knee pin, the knee prescribed by a Motion) integrates
// the same equations as the fast one, unit by unit, and reproduces the inverse as it does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

#include "exotendon/core/Units.h"
#include "exotendon/forward/ForwardSimulation.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/inverse/TricepsReplay.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/model/AnkleModel.h"
#include "support/Paths.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

constexpr double kDeg = units::kRadiansPerDegree;

std::vector<double> grid() { return {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}; }

struct SplitForward {
    ModelParams params = loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
    AnkleModel model{params};
    Stride stride = test::defaultStride();
    std::vector<double> knee =
        readCsv(test::sourceFile("data/default_stride.csv")).column("knee_angle");
    TricepsParams triceps = loadTricepsFile(test::sourceFile(kDefaultTricepsFile), params);
    ForwardOptions options() const {
        ForwardOptions o;
        o.triceps.split = true;
        o.triceps.params = triceps;
        o.triceps.kneeAngle = {knee};
        return o;
    }
};

/// The units' inverse summaries at every stiffness of `ks`, as runForward's split drives them
struct InverseUnits {
    std::vector<StrideSummary> soleus, gastrocnemius;
};
InverseUnits inverseUnits(const SplitForward& s, const ClutchTiming& clutch,
                          const std::vector<double>& ks) {
    Warnings w;
    const PreparedStride prepared = prepareStride(s.model, s.params.muscle, s.stride, {}, w);
    const TricepsPaths paths = calcTricepsPaths(s.params, s.triceps, s.stride, s.knee);
    InverseUnits u;
    for (double k : ks) {
        const StrideSeries pf = prepared.replay.run(k * s.params.muscle.tendonStiffness);
        const TricepsSeries t = replayTriceps(s.triceps, s.stride, pf, paths, clutch);
        u.soleus.push_back(
            summarizeStride(t.soleus, s.triceps.soleus, k, 0, 0, s.params.body.mass, 0));
        u.gastrocnemius.push_back(summarizeStride(t.gastrocnemius, s.triceps.gastrocnemius, k, 0, 0,
                                                  s.params.body.mass, 0));
    }
    return u;
}

/// The scale a §7 quantity `member` of a unit is judged against: the larger of its value `a` and
/// its value at K_EXO = 0 `zero`, deviations (deficit, excess, their counts and durations) against
/// what they deviate from (`n` samples of a stride of `period` [s])
double scaleOf(const SummaryField& member, const StrideSummary& a, const StrideSummary& zero,
               double period, std::size_t n) {
    const std::map<std::string, double> deviationScale = {
        {"max_force_deficit_N", zero.peakTotalForce},
        {"max_passive_excess_N", zero.peakTotalForce},
        {"max_passive_excess_moment_Nm", zero.peakTotalForce * 0.05},  // r ≈ 0.04–0.05 m
        {"int_passive_excess_moment_Nms", zero.intPfMomentMtu},
        // the dorsiflexors' moment: under `compensate` at K_EXO = 0, the passive excess's
        {"int_df_moment_mtu_Nms", zero.intPfMomentMtu},
        {"n_infeasible", static_cast<double>(n)},
        {"n_passive_excess", static_cast<double>(n)},
        {"infeasible_duration_s", period},
        {"passive_excess_duration_s", period}};
    double scale = std::max(std::abs(member(a)), std::abs(member(zero)));
    const auto it = deviationScale.find(member.name);
    return it != deviationScale.end() ? std::max(scale, it->second) : scale;
}

void expectUnitAgrees(const std::vector<StrideSummary>& inverse,
                      const std::vector<StrideSummary>& forward, double period, std::size_t n,
                      const std::string& unit, const std::vector<double>& ks = grid()) {
    ASSERT_EQ(inverse.size(), forward.size());
    std::size_t compared = 0;
    for (std::size_t j = 0; j < inverse.size(); ++j) {
        const StrideSummary& a = inverse[j];
        const StrideSummary& b = forward[j];
        ASSERT_GT(a.wMet, 1) << unit;
        for (const SummaryField& member : strideSummaryFields()) {
            EXPECT_LE(std::abs(member(b) - member(a)),
                      0.01 * scaleOf(member, a, inverse[0], period, n))
                << unit << ", k = " << ks[j] << ": " << member.name << " forward " << member(b)
                << " inverse " << member(a);
            ++compared;
        }
    }
    EXPECT_GT(compared, 30 * inverse.size());
}

/// Each unit's forward summaries over the conditions of `r`'s one stride
InverseUnits forwardUnits(const ForwardResult& r) {
    InverseUnits u;
    for (const ForwardCondition& c : r.strides.at(0).conditions) {
        u.soleus.push_back(c.soleusSummaries.at(0));
        u.gastrocnemius.push_back(c.gastrocnemiusSummaries.at(0));
    }
    return u;
}

TEST(ForwardTriceps, EachUnitReproducesItsSplitInverseReplayWithinOnePercent) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    const ForwardResult fwd =
        runForward(s.model, s.params, {s.stride}, grid(), source, s.options(), 0.0);
    const ForwardStrideResult& fs = fwd.strides.at(0);
    const InverseUnits inv = inverseUnits(s, fs.clutch, grid());
    const InverseUnits units = forwardUnits(fwd);
    expectUnitAgrees(inv.soleus, units.soleus, s.stride.period, s.stride.size(), "soleus");
    expectUnitAgrees(inv.gastrocnemius, units.gastrocnemius, s.stride.period, s.stride.size(),
                     "gastrocnemius");
    // pointwise: each unit's force and fascicle length follow its inverse replay
    const TricepsPaths paths = calcTricepsPaths(s.params, s.triceps, s.stride, s.knee);
    Warnings w;
    const PreparedStride prepared = prepareStride(s.model, s.params.muscle, s.stride, {}, w);
    const TricepsSeries half =
        replayTriceps(s.triceps, s.stride,
                      prepared.replay.run(0.6 * s.params.muscle.tendonStiffness), paths, fs.clutch);
    const ForwardCondition& c = fs.conditions.at(3);  // k = 0.6
    ASSERT_NEAR(c.kFraction, 0.6, 1e-12);
    const StrideSeries& gas = c.triceps.gastrocnemius.strides.at(0);
    double maxForce = 0, maxForceError = 0, maxFascicleError = 0;
    for (std::size_t i = 0; i < s.stride.size(); ++i) {
        maxForce = std::max(maxForce, half.gastrocnemius.mtuForce[i]);
        maxForceError =
            std::max(maxForceError, std::abs(gas.mtuForce[i] - half.gastrocnemius.mtuForce[i]));
        maxFascicleError =
            std::max(maxFascicleError,
                     std::abs(gas.fascicleLength[i] - half.gastrocnemius.fascicleLength[i]));
        ASSERT_NEAR(gas.mtuLength[i], paths.gastrocnemius.length[i], 1e-9) << i;
    }
    EXPECT_LT(maxForceError, 0.02 * maxForce);
    EXPECT_LT(maxFascicleError, 0.01 * s.triceps.gastrocnemius.optimalFascicleLength);
}

// The Simbody engine's split: each unit's summaries equal the fast engine's on every §7 quantity
// to 1e-5 of the quantity's scale (scaleOf) at rtol 1e-9. At rtol 1e-7, the tolerance of the
// lumped engines' comparison (ForwardEngines.FastAndSimbodyAgree), the two BDF runs' integration
// errors, whose realisation depends on the last bits of the right-hand sides, reach 4e-4 of the
// soleus's positive tendon work; at 1e-9 they stay below 1e-6 of every scale (measured), so the
// bound compares the equations with a margin of ten for that rounding. Pointwise the
// gastrocnemius's path through the Simbody stations (the knee prescribed by a Motion) is the
// fast engine's closed form to 1e-12 m, and each unit's L_CE agrees to 1e-6 of its L_CE0.
TEST(ForwardTriceps, TheSimbodyEngineEqualsTheFastEngineUnitByUnit) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    ForwardOptions o = s.options();
    o.integrator.relativeTolerance = 1e-9;
    o.integrator.absoluteTolerance = 1e-11;
    const std::vector<double> ks = {0.0, 0.5};
    const ForwardResult fast = runForward(s.model, s.params, {s.stride}, ks, source, o, 0.0);
    o.engine = ForwardEngine::Simbody;
    const ForwardResult sb = runForward(s.model, s.params, {s.stride}, ks, source, o, 0.0);
    const InverseUnits a = forwardUnits(fast), b = forwardUnits(sb);
    const double T = s.stride.period;
    const std::size_t n = s.stride.size();
    for (const auto& [unit, fa, fb] :
         {std::tuple{"soleus", &a.soleus, &b.soleus},
          std::tuple{"gastrocnemius", &a.gastrocnemius, &b.gastrocnemius}})
        for (std::size_t j = 0; j < ks.size(); ++j)
            for (const SummaryField& member : strideSummaryFields()) {
                const double x = member((*fa)[j]), y = member((*fb)[j]);
                EXPECT_LE(std::abs(x - y), 1e-5 * scaleOf(member, (*fa)[j], (*fa)[0], T, n))
                    << unit << ", k " << ks[j] << ": " << member.name << " fast " << x
                    << " simbody " << y;
            }
    for (std::size_t j = 0; j < ks.size(); ++j) {
        const TricepsForwardRun& f = fast.strides[0].conditions[j].triceps;
        const TricepsForwardRun& g = sb.strides[0].conditions[j].triceps;
        const StrideSeries &fg = f.gastrocnemius.strides.at(0), &gg = g.gastrocnemius.strides.at(0);
        const StrideSeries &fs = f.soleus.strides.at(0), &gs = g.soleus.strides.at(0);
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_NEAR(gg.mtuLength[i], fg.mtuLength[i], 1e-12) << i;
            ASSERT_NEAR(gg.momentArm[i], fg.momentArm[i], 1e-12) << i;
            ASSERT_NEAR(gg.mtuVelocity[i], fg.mtuVelocity[i], 1e-9) << i;
            EXPECT_NEAR(gg.fascicleLength[i], fg.fascicleLength[i],
                        1e-6 * s.triceps.gastrocnemius.optimalFascicleLength)
                << i;
            EXPECT_NEAR(gs.fascicleLength[i], fs.fascicleLength[i],
                        1e-6 * s.triceps.soleus.optimalFascicleLength)
                << i;
        }
    }
}

// Each unit of the Simbody engine's split reproduces its split inverse replay within 1 % on every
// §7 quantity (as EachUnitReproducesItsSplitInverseReplayWithinOnePercent on the fast engine), at
// the forward command's default tolerances, at K_EXO = 0, 0.4 and 1 K_SEE.
TEST(ForwardTriceps, OnTheSimbodyEngineEachUnitReproducesItsSplitInverseReplayWithinOnePercent) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    ForwardOptions o = s.options();
    o.engine = ForwardEngine::Simbody;
    const std::vector<double> ks = {0.0, 0.4, 1.0};
    const ForwardResult fwd = runForward(s.model, s.params, {s.stride}, ks, source, o, 0.0);
    const InverseUnits inv = inverseUnits(s, fwd.strides.at(0).clutch, ks);
    const InverseUnits units = forwardUnits(fwd);
    expectUnitAgrees(inv.soleus, units.soleus, s.stride.period, s.stride.size(), "soleus", ks);
    expectUnitAgrees(inv.gastrocnemius, units.gastrocnemius, s.stride.period, s.stride.size(),
                     "gastrocnemius", ks);
}

/// The lumped run under `lumpedOptions` equals, bit for bit, the lumped run of `splitOptions`
/// (the same with the split simulated beside it) at K_EXO = 0 and 0.5 K_SEE
void expectLumpedRunUnchanged(const SplitForward& s, const ActivationSource& source,
                              const ForwardOptions& lumpedOptions,
                              const ForwardOptions& splitOptions, const std::string& label) {
    const std::vector<double> k = {0.0, 0.5};
    const ForwardResult lumped =
        runForward(s.model, s.params, {s.stride}, k, source, lumpedOptions, 0.0);
    const ForwardResult split =
        runForward(s.model, s.params, {s.stride}, k, source, splitOptions, 0.0);
    for (std::size_t j = 0; j < k.size(); ++j) {
        const ForwardCondition& a = lumped.strides[0].conditions[j];
        const ForwardCondition& b = split.strides[0].conditions[j];
        EXPECT_TRUE(a.soleusSummaries.empty()) << label;
        EXPECT_FALSE(b.soleusSummaries.empty()) << label;
        for (const SummaryField& member : strideSummaryFields())
            EXPECT_EQ(member(a.summaries[0]), member(b.summaries[0])) << member.name << label;
        EXPECT_EQ(a.run.strides[0].angle, b.run.strides[0].angle) << label;
        EXPECT_EQ(a.run.maxAngleDeviation, b.run.maxAngleDeviation) << label;
    }
}

// The lumped run of either engine is the same, bit for bit, with the split simulated beside it.
TEST(ForwardTriceps, TheLumpedRunIsTheSameWithTheSplitBesideIt) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    for (ForwardEngine engine : {ForwardEngine::Fast, ForwardEngine::Simbody}) {
        ForwardOptions lumpedOptions, splitOptions = s.options();
        lumpedOptions.engine = splitOptions.engine = engine;
        expectLumpedRunUnchanged(s, source, lumpedOptions, splitOptions,
                                 engine == ForwardEngine::Simbody ? " (Simbody)" : " (fast)");
    }
}

// Free mode (§8 b): the foot free under both units, the knee prescribed. At K_EXO = 0, driven by
// the split inverse replay's activations, the units' moments sum to the demand (equal stress) and
// M_ext is the lumped free mode's. With Rajagopal's soleus passively over-stretched in late stance
// (its inverse's passive branch, §6.4), under `compensate` (the dorsiflexors hold each unit's
// passive excess over its share) the foot follows the data within the lumped free mode's 0.5°
// (ForwardFreeMode, ForwardEvents tests) and each unit reproduces its split inverse replay within
// 1 % on every §7 quantity, as under prescribed kinematics; under `deviate` the foot answers to the
// excess and departs, as the lumped M_bio's does.
TEST(ForwardTriceps, FreeFootFollowsTheDataAtNoExoAndEachUnitItsInverse) {
    const SplitForward s;
    ForwardOptions o = s.options();
    o.mode = ForwardMode::Free;
    o.passiveExcess = PassiveExcessPolicy::Compensate;
    ActivationSource source;  // the inverse replay at K_EXO = 0
    const ForwardResult fwd = runForward(s.model, s.params, {s.stride}, {0.0}, source, o, 0.0);
    const ForwardCondition& c = fwd.strides.at(0).conditions.at(0);
    const ForwardRun& sol = c.triceps.soleus;
    std::printf("split free, K = 0: max |dtheta| %.4f deg (lumped free %.4f deg), %ld steps\n",
                sol.maxAngleDeviation.at(0) / kDeg, c.run.maxAngleDeviation.at(0) / kDeg,
                sol.stats.steps);
    EXPECT_LE(sol.maxAngleDeviation.at(0), 0.5 * kDeg);
    EXPECT_EQ(sol.maxAngleDeviation, c.triceps.gastrocnemius.maxAngleDeviation);  // one foot
    Warnings w;
    const PreparedStride prepared = prepareStride(s.model, s.params.muscle, s.stride, {}, w);
    const TricepsPaths paths = calcTricepsPaths(s.params, s.triceps, s.stride, s.knee);
    const TricepsSeries inv =
        replayTriceps(s.triceps, s.stride, prepared.replay.run(0.0, o.passiveExcess), paths,
                      fwd.strides[0].clutch, o.passiveExcess);
    const auto summary = [&](const StrideSeries& x, const MuscleParams& m) {
        return summarizeStride(x, m, 0.0, 0, 0, s.params.body.mass, 0);
    };
    ASSERT_GT(*std::max_element(inv.soleus.passiveExcess.begin(), inv.soleus.passiveExcess.end()),
              1.0);  // the soleus's passive branch is exercised [N]
    expectUnitAgrees({summary(inv.soleus, s.triceps.soleus)}, c.soleusSummaries, s.stride.period,
                     s.stride.size(), "soleus", {0.0});
    expectUnitAgrees({summary(inv.gastrocnemius, s.triceps.gastrocnemius)},
                     c.gastrocnemiusSummaries, s.stride.period, s.stride.size(), "gastrocnemius",
                     {0.0});
    // pointwise: each unit's force, fascicle length and activation follow its inverse replay, and
    // the foot's angle is the simulated one in both units' series
    const StrideSeries* fwdUnits[] = {&sol.strides.at(0), &c.triceps.gastrocnemius.strides.at(0)};
    const StrideSeries* invUnits[] = {&inv.soleus, &inv.gastrocnemius};
    const MuscleParams* muscles[] = {&s.triceps.soleus, &s.triceps.gastrocnemius};
    for (int u = 0; u < 2; ++u) {
        const StrideSeries &f = *fwdUnits[u], &i = *invUnits[u];
        const double maxForce = *std::max_element(i.mtuForce.begin(), i.mtuForce.end());
        for (std::size_t k = 0; k < s.stride.size(); ++k) {
            EXPECT_NEAR(f.mtuForce[k], i.mtuForce[k], 0.02 * maxForce) << u << " " << k;
            EXPECT_NEAR(f.fascicleLength[k], i.fascicleLength[k],
                        0.01 * muscles[u]->optimalFascicleLength)
                << u << " " << k;
            EXPECT_NEAR(f.activation[k], i.activation[k], 1e-9) << u << " " << k;
            EXPECT_EQ(f.angle[k], fwdUnits[0]->angle[k]);
        }
    }
    // under deviate nothing holds the soleus's excess: the foot departs (reported)
    o.passiveExcess = PassiveExcessPolicy::Deviate;
    const ForwardResult dev = runForward(s.model, s.params, {s.stride}, {0.0}, source, o, 0.0);
    EXPECT_GT(dev.strides[0].conditions[0].triceps.soleus.maxAngleDeviation.at(0), 2.0 * kDeg);
}

// Free mode with the exo (§5, §8 b): the clutch engages, and the foot answers to the exo's moment
// on the lumped unit's line — driven by the no-exo activation the exo plantarflexes the foot off
// the data; driven by the activation at the simulated stiffness (the exo's moment taken off the
// units' shares) it stays far closer to the data.
TEST(ForwardTriceps, FreeFootAnswersToTheExo) {
    const SplitForward s;
    ForwardOptions o = s.options();
    o.mode = ForwardMode::Free;
    o.passiveExcess = PassiveExcessPolicy::Compensate;  // the soleus's excess held (see above)
    ActivationSource noExo;                             // the inverse replay at K_EXO = 0
    ActivationSource same;
    same.kind = ActivationSource::Kind::InverseSameK;
    const ForwardResult a = runForward(s.model, s.params, {s.stride}, {0.5}, noExo, o, 0.0);
    const ForwardResult b = runForward(s.model, s.params, {s.stride}, {0.5}, same, o, 0.0);
    const ForwardRun& zero = a.strides[0].conditions.at(0).triceps.soleus;
    const ForwardRun& pushed = a.strides[0].conditions.at(1).triceps.soleus;
    const ForwardRun& matched = b.strides[0].conditions.at(1).triceps.soleus;
    std::size_t engaged = 0;
    for (const IntegratorEvent& e : pushed.events)
        engaged += e.event.kind == SystemEventKind::ClutchEngaged;
    EXPECT_GE(engaged, 1u);
    std::printf(
        "split free, K = 0.5 K_SEE: max |dtheta| %.3f deg (no-exo activation), %.3f deg "
        "(activation at K), %.3f deg at K = 0\n",
        pushed.maxAngleDeviation[0] / kDeg, matched.maxAngleDeviation[0] / kDeg,
        zero.maxAngleDeviation[0] / kDeg);
    EXPECT_GT(pushed.maxAngleDeviation[0], 2.0 * kDeg);
    EXPECT_GT(pushed.maxAngleDeviation[0], 4.0 * matched.maxAngleDeviation[0]);
    // plantarflexed off the data: the exo adds to the units' moment
    const StrideSeries& x = pushed.strides.at(0);
    double lowest = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        lowest = std::min(lowest, x.angle[i] - s.stride.angle[i]);
    EXPECT_LT(lowest, -2.0 * kDeg);
}

// The lumped free run beside the split is the lumped free run alone, bit for bit.
TEST(ForwardTriceps, TheLumpedFreeRunIsTheSameWithTheSplitBesideIt) {
    const SplitForward s;
    ForwardOptions lumpedOptions;
    lumpedOptions.mode = ForwardMode::Free;
    ForwardOptions splitOptions = s.options();
    splitOptions.mode = ForwardMode::Free;
    expectLumpedRunUnchanged(s, ActivationSource(), lumpedOptions, splitOptions, " (free)");
}

TEST(ForwardTriceps, RefusesWhatItCannotSimulate) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    ForwardOptions simbodyFree = s.options();
    simbodyFree.mode = ForwardMode::Free;
    simbodyFree.engine = ForwardEngine::Simbody;
    EXPECT_THROW(runForward(s.model, s.params, {s.stride}, {0.0}, source, simbodyFree, 0.0),
                 SettingError);
    ForwardOptions noKnee = s.options();
    noKnee.triceps.kneeAngle.clear();
    EXPECT_THROW(runForward(s.model, s.params, {s.stride}, {0.0}, source, noKnee, 0.0),
                 SettingError);
    ForwardOptions shortKnee = s.options();
    shortKnee.triceps.kneeAngle[0].pop_back();
    EXPECT_THROW(runForward(s.model, s.params, {s.stride}, {0.0}, source, shortKnee, 0.0),
                 SettingError);
}

}  // namespace
}  // namespace exotendon
