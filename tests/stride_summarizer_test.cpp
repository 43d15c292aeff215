// StrideSummarizer (the §7 summary with every §12 column, the replay run only where a device
// changes it) against the full path it stands for: run() with every series, summarizeStride(),
// the dorsiflexor's replay, the compensation's price and the whole-body estimate
// (StrideSummarizer::summarizeSeries, the sweep's own code). Every field to 1e-12 relative.
#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/TestDevices.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

struct Prepared {
    ModelParams params;
    Stride stride;
    InverseReplay replay;
    Geometry df;
};

Prepared prepare(const ModelParams& params, const Stride& stride) {
    const AnkleModel model(params);
    const Geometry g = calcGeometry(model, stride.angle);
    const ClutchTiming clutch = calcClutchTiming(stride.time, stride.angle, stride.periodic,
                                                 stride.period, ClutchOptions{}, "stride 1");
    return {params, stride, InverseReplay(params.muscle, stride, g.length, g.momentArm, clutch),
            params.hasDorsiflexor ? calcDorsiflexorGeometry(model, stride.angle) : Geometry{}};
}

void expectSame(const StrideSummary& fast, const StrideSummary& full, const std::string& where) {
    for (const SummaryField& member : strideSummaryFields()) {
        const std::string& name = member.name;
        const double a = member(fast), b = member(full);
        EXPECT_LE(std::abs(a - b), 1e-12 * std::max(std::abs(a), std::abs(b)))
            << name << " at " << where << ": fast " << a << ", full " << b;
    }
}

// Every option combination on `p`, the linear spring at `fractions`; returns the rows compared
// where the dorsiflexor's cost moved (compensation), so a test can require them.
int compareOptions(const Prepared& p, const std::vector<double>& fractions) {
    int compensated = 0;
    for (PassiveExcessPolicy policy :
         {PassiveExcessPolicy::Deviate, PassiveExcessPolicy::Compensate})
        for (MetabolicModel model : metabolicModels())
            for (Compensation comp : {Compensation::Constant, Compensation::Muscle}) {
                if (comp == Compensation::Muscle && !p.params.hasDorsiflexor) continue;
                SummarizerOptions o;
                o.policy = policy, o.metabolics = model, o.compensation = comp;
                o.pfShare = 0.3, o.bodyMass = p.params.body.mass, o.speed = 1.25;
                const StrideSummarizer s(p.replay,
                                         p.params.hasDorsiflexor ? &p.params.dorsiflexor : nullptr,
                                         p.df.length, p.df.momentArm, o);
                StrideSummarizer::Scratch scratch;
                StrideSeries series, dfSeries;
                for (double frac : fractions) {
                    const double k = frac * p.params.muscle.tendonStiffness;
                    p.replay.run(k, policy, series);
                    const StrideSummary full = s.summarizeSeries(series, frac, dfSeries);
                    const StrideSummary fast = s.summarize(k, frac, scratch);
                    expectSame(fast, full,
                               "k = " + std::to_string(frac) + ", " + toString(policy) + ", " +
                                   metabolicModelName(model) + ", " + toString(comp));
                    compensated += full.wCompMuscle != 0;
                }
                // the no-exo row is the full path's at K_EXO = 0, and W_comp by the muscle is 0
                // there (§12)
                p.replay.run(0.0, policy, series);
                expectSame(s.noExo(), s.summarizeSeries(series, 0.0, dfSeries), "no exo");
                EXPECT_EQ(s.noExo().wCompMuscle, 0.0);
            }
    return compensated;
}

TEST(StrideSummarizer, DefaultStrideWithDorsiflexorEqualsTheFullPath) {
    const Prepared p = prepare(test::baselineParams(), test::defaultStride());
    ASSERT_TRUE(p.params.hasDorsiflexor);
    const int compensated = compareOptions(p, {0.1, 0.3, 0.5, 0.8, 1.2});
    EXPECT_GT(compensated, 10);
}

TEST(StrideSummarizer, WithoutDorsiflexorAndAHeavierDemand) {
    ModelParams params = test::baselineParams();
    params.hasDorsiflexor = false;
    Stride stride = test::defaultStride();
    for (double& m : stride.pfMoment) m *= 2;
    compareOptions(prepare(params, stride), {0.2, 0.6, 1.0});
}

TEST(StrideSummarizer, PoweredDeviceAndRefusals) {
    const Prepared p = prepare(test::baselineParams(), test::defaultStride());
    const ExoAssistance exo = test::halfSineTorque(p.replay, 90.0);
    SummarizerOptions o;
    o.compensation = Compensation::Muscle;
    o.bodyMass = p.params.body.mass;
    const StrideSummarizer s(p.replay, &p.params.dorsiflexor, p.df.length, p.df.momentArm, o);
    StrideSummarizer::Scratch scratch;
    StrideSeries series, dfSeries;
    p.replay.run(exo, o.policy, series);
    const StrideSummary full = s.summarizeSeries(series, 0.0, dfSeries);
    expectSame(s.summarize(exo, 0.0, scratch), full, "powered");
    EXPECT_GT(full.wCompMuscle, 0.0);  // it exceeds the demand: the dorsiflexors pay
    ExoAssistance shorter = exo;
    shorter.power.pop_back();
    EXPECT_THROW(s.summarize(shorter, 0.0, scratch), InputError);
    EXPECT_THROW(StrideSummarizer(p.replay, nullptr, {}, {}, o), SettingError);
    EXPECT_THROW(
        StrideSummarizer(p.replay, &p.params.dorsiflexor, {0.3}, {0.04}, SummarizerOptions{}),
        InputError);
}

}  // namespace
}  // namespace exotendon
