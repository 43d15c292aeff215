// §13.2 and §8 consistency for the split triceps: prescribed kinematics, each unit (soleus,
// gastrocnemius) driven by its own activation from the split inverse replay, reproduces every §7
// summary quantity of that unit's inverse replay within 1 % at every stiffness of 0:0.2:1, on the
// default stride (the model calibrated on it) with its knee angles. "Within 1 %" as
// tests/forward_summary_roundtrip_test.cpp judges it: against the quantity's own scale, the
// larger of its value at K_EXO and at K_EXO = 0, deviations (deficit, excess, their counts and
// durations) against what they deviate from.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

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

/// The units' inverse summaries at every stiffness of grid(), as runForward's split drives them
struct InverseUnits {
    std::vector<StrideSummary> soleus, gastrocnemius;
};
InverseUnits inverseUnits(const SplitForward& s, const ClutchTiming& clutch) {
    Warnings w;
    const PreparedStride prepared = prepareStride(s.model, s.params.muscle, s.stride, {}, w);
    const TricepsPaths paths = calcTricepsPaths(s.params, s.triceps, s.stride, s.knee);
    InverseUnits u;
    for (double k : grid()) {
        const StrideSeries pf = prepared.replay.run(k * s.params.muscle.tendonStiffness);
        const TricepsSeries t = replayTriceps(s.triceps, s.stride, pf, paths, clutch);
        u.soleus.push_back(
            summarizeStride(t.soleus, s.triceps.soleus, k, 0, 0, s.params.body.mass, 0));
        u.gastrocnemius.push_back(summarizeStride(t.gastrocnemius, s.triceps.gastrocnemius, k, 0, 0,
                                                  s.params.body.mass, 0));
    }
    return u;
}

void expectUnitAgrees(const std::vector<StrideSummary>& inverse,
                      const std::vector<StrideSummary>& forward, double period, std::size_t n,
                      const std::string& unit) {
    ASSERT_EQ(inverse.size(), forward.size());
    const StrideSummary& zero = inverse[0];
    const std::map<std::string, double> deviationScale = {
        {"max_force_deficit_N", zero.peakTotalForce},
        {"max_passive_excess_N", zero.peakTotalForce},
        {"int_passive_excess_moment_Nms", zero.intPfMomentMtu},
        {"n_infeasible", static_cast<double>(n)},
        {"n_passive_excess", static_cast<double>(n)},
        {"infeasible_duration_s", period},
        {"passive_excess_duration_s", period}};
    std::size_t compared = 0;
    for (std::size_t j = 0; j < inverse.size(); ++j) {
        const StrideSummary& a = inverse[j];
        const StrideSummary& b = forward[j];
        ASSERT_GT(a.wMet, 1) << unit;
        for (const SummaryField& member : strideSummaryFields()) {
            double scale = std::max(std::abs(member(a)), std::abs(member(zero)));
            const auto it = deviationScale.find(member.name);
            if (it != deviationScale.end()) scale = std::max(scale, it->second);
            if (member.name == "max_passive_excess_moment_Nm")
                scale = std::max(scale, zero.peakTotalForce * 0.05);  // r ≈ 0.04–0.05 m
            EXPECT_LE(std::abs(member(b) - member(a)), 0.01 * scale)
                << unit << ", k = " << grid()[j] << ": " << member.name << " forward " << member(b)
                << " inverse " << member(a);
            ++compared;
        }
    }
    EXPECT_GT(compared, 100u);
}

TEST(ForwardTriceps, EachUnitReproducesItsSplitInverseReplayWithinOnePercent) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    const ForwardResult fwd =
        runForward(s.model, s.params, {s.stride}, grid(), source, s.options(), 0.0);
    const ForwardStrideResult& fs = fwd.strides.at(0);
    const InverseUnits inv = inverseUnits(s, fs.clutch);
    std::vector<StrideSummary> soleus, gastrocnemius;
    for (const ForwardCondition& c : fs.conditions) {
        soleus.push_back(c.soleusSummaries.at(0));
        gastrocnemius.push_back(c.gastrocnemiusSummaries.at(0));
    }
    expectUnitAgrees(inv.soleus, soleus, s.stride.period, s.stride.size(), "soleus");
    expectUnitAgrees(inv.gastrocnemius, gastrocnemius, s.stride.period, s.stride.size(),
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

TEST(ForwardTriceps, TheLumpedRunIsTheSameWithTheSplitBesideIt) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    const std::vector<double> k = {0.0, 0.5};
    const ForwardResult lumped = runForward(s.model, s.params, {s.stride}, k, source, {}, 0.0);
    const ForwardResult split =
        runForward(s.model, s.params, {s.stride}, k, source, s.options(), 0.0);
    for (std::size_t j = 0; j < k.size(); ++j) {
        const ForwardCondition& a = lumped.strides[0].conditions[j];
        const ForwardCondition& b = split.strides[0].conditions[j];
        EXPECT_TRUE(a.soleusSummaries.empty());
        for (const SummaryField& member : strideSummaryFields())
            EXPECT_EQ(member(a.summaries[0]), member(b.summaries[0])) << member.name;
    }
}

TEST(ForwardTriceps, RefusesWhatItCannotSimulate) {
    const SplitForward s;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    ForwardOptions free = s.options();
    free.mode = ForwardMode::Free;
    EXPECT_THROW(runForward(s.model, s.params, {s.stride}, {0.0}, source, free, 0.0), SettingError);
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
