// §8 consistency: prescribed kinematics driven by the inverse replay's activation reproduces
// the inverse replay's forces and fascicle lengths (issue 4, first required test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "exotendon/forward/ForwardSimulation.h"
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

struct RoundTrip {
    double maxForceError = 0;      // max |ΔF_MTU| / peak F_MTU, all compared samples
    double maxLengthError = 0;     // max |ΔL_CE| / L_CE0
    double maxForceErrorAway = 0;  // the same outside ±3 samples of the exo-slack instant(s)
    double maxLengthErrorAway = 0;
    std::size_t compared = 0;
    std::size_t infeasible = 0;  // inverse samples with a force deficit
};

// The samples where the engaged exo spring goes slack (F_EXO falls to 0) in the inverse.
std::vector<std::size_t> slackInstants(const StrideSeries& inv) {
    std::vector<std::size_t> out;
    const std::size_t n = inv.size();
    for (std::size_t i = 1; i < n; ++i)
        if (inv.exoForce[i - 1] > 0 && inv.exoForce[i] == 0) out.push_back(i);
    return out;
}

RoundTrip roundTrip(const Stride& stride, double kFrac) {
    const ModelParams params = test::baselineParams();
    const AnkleModel model(params);
    ForwardOptions options;
    options.integrator.relativeTolerance = 1e-7;
    options.integrator.absoluteTolerance = 1e-9;
    ActivationSource source;
    source.kind = ActivationSource::Kind::InverseSameK;
    const ForwardResult r = runForward(model, params, {stride}, {kFrac}, source, options, 0.0);
    const ForwardStrideResult& fs = r.strides.at(0);
    const std::size_t j = kFrac == 0 ? 0 : 1;
    const StrideSeries& fwd = fs.conditions.at(j).run.strides.at(0);
    Geometry g = calcGeometry(model, stride.angle);
    const InverseReplay replay(params.muscle, stride, g.length, g.momentArm, fs.clutch);
    const StrideSeries inv = replay.run(kFrac * params.muscle.tendonStiffness);
    double peak = 0;
    for (double f : inv.mtuForce) peak = std::max(peak, f);
    const std::vector<std::size_t> slack = slackInstants(inv);
    RoundTrip rt;
    for (std::size_t i = 0; i < inv.size(); ++i) {
        if (inv.forceDeficit[i] > 0) ++rt.infeasible;
        if (inv.passiveExcess[i] > 0) continue;  // a deviation of the inverse, not compared
        bool nearSlack = false;
        for (std::size_t s : slack) nearSlack = nearSlack || (i + 3 >= s && i <= s + 3);
        const double ef = std::abs(fwd.mtuForce[i] - inv.mtuForce[i]) / peak;
        const double el = std::abs(fwd.fascicleLength[i] - inv.fascicleLength[i]) /
                          params.muscle.optimalFascicleLength;
        rt.maxForceError = std::max(rt.maxForceError, ef);
        rt.maxLengthError = std::max(rt.maxLengthError, el);
        if (!nearSlack) {
            rt.maxForceErrorAway = std::max(rt.maxForceErrorAway, ef);
            rt.maxLengthErrorAway = std::max(rt.maxLengthErrorAway, el);
        }
        ++rt.compared;
    }
    std::printf(
        "k = %.2f: force error/peak %.2e (away from exo slack %.2e), L_CE error/L_CE0 %.2e "
        "(away %.2e), %zu samples\n",
        kFrac, rt.maxForceError, rt.maxForceErrorAway, rt.maxLengthError, rt.maxLengthErrorAway,
        rt.compared);
    return rt;
}

using test::defaultStride;

Stride subject01Resampled() { return test::subject01RightStride(); }

// K_EXO = 0: force and fascicle length within 1e-3 (of peak force, of L_CE0) everywhere.
void expectNoExoRoundTrip(const Stride& stride) {
    const RoundTrip rt = roundTrip(stride, 0.0);
    EXPECT_EQ(rt.infeasible, 0u);
    EXPECT_GT(rt.compared, 700u);
    EXPECT_LE(rt.maxForceError, 1e-3);
    EXPECT_LE(rt.maxLengthError, 1e-3);
}

// With the clutch: within 1e-3 away from the exo-slack instant (±3 samples), 1e-2 everywhere.
void expectClutchRoundTrip(const Stride& stride, std::initializer_list<double> kFractions) {
    for (double k : kFractions) {
        const RoundTrip rt = roundTrip(stride, k);
        ASSERT_EQ(rt.infeasible, 0u) << "k " << k;
        EXPECT_LE(rt.maxForceErrorAway, 1e-3) << "k " << k;
        EXPECT_LE(rt.maxLengthErrorAway, 1e-3) << "k " << k;
        EXPECT_LE(rt.maxForceError, 1e-2) << "k " << k;
        EXPECT_LE(rt.maxLengthError, 1e-2) << "k " << k;
    }
}

// Tolerances (issue 4): ≤ 1e-3 at K_EXO = 0; with the clutch ≤ 1e-3 away from the exo-slack
// instant and ≤ 1e-2 everywhere. STACK.md measured 2e-4 (K = 0) and 4e-4–6e-4 away / 6.6e-3
// near the slack instant on a prototype: the error is the inverse's difference operator smearing
// the force kink, not the integrator (rtol 1e-7 here).
// Stiffnesses: the inverse must be feasible (no force deficit), or no activation in [0, 1] can
// reproduce its force; on the default stride it is infeasible in push-off from k = 0.3 on (the
// difference operator's smear near the exo-slack instant demands shortening beyond a = 1), so
// the default stride is tested at 0.1 and 0.2 and subject01 at 0.3 and 0.8.
TEST(ForwardRoundTrip, DefaultStrideNoExo) { expectNoExoRoundTrip(defaultStride()); }

TEST(ForwardRoundTrip, DefaultStrideWithClutch) {
    expectClutchRoundTrip(defaultStride(), {0.1, 0.2});
}

TEST(ForwardRoundTrip, Subject01ResampledNoExo) {
    EXOTENDON_REQUIRE_UNLICENSED(test::sharedRaw(test::kSubject01 + "subject01_walk_IK.mot"),
                                 test::sharedRaw(test::kSubject01 + "subject01_walk_ID.sto"));
    expectNoExoRoundTrip(subject01Resampled());
}

TEST(ForwardRoundTrip, Subject01ResampledWithClutch) {
    EXOTENDON_REQUIRE_UNLICENSED(test::sharedRaw(test::kSubject01 + "subject01_walk_IK.mot"),
                                 test::sharedRaw(test::kSubject01 + "subject01_walk_ID.sto"));
    expectClutchRoundTrip(subject01Resampled(), {0.3, 0.8});
}

}  // namespace
}  // namespace exotendon
