// Outputs interpolated inside CVODE's steps (CvodeOutputMode::OneStep, the default) against the
// former one CV_NORMAL call per output time (CvodeOutputMode::Normal), docs/performance.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "exotendon/forward/ForwardSimulation.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

struct Setup {
    ModelParams params = test::baselineParams();
    AnkleModel model{params};
    Stride stride = test::defaultStride();
    ClutchTiming clutch;
    NeuralSignal neural;
    std::shared_ptr<const PathTable> path;
    double fascicle0 = 0;
    Setup() {
        clutch = calcClutchTiming(stride.time, stride.angle, true, stride.period, ClutchOptions{},
                                  "stride 1");
        const Geometry g = calcGeometry(model, stride.angle);
        const InverseReplay replay(params.muscle, stride, g.length, g.momentArm, clutch);
        const StrideSeries inv = replay.run(0.0);
        neural = NeuralSignal(NeuralSignalKind::Activation, stride.time, inv.activation, true,
                              stride.period);
        fascicle0 = inv.fascicleLength[0];
        path = std::make_shared<const PathTable>(model);
    }
    ForwardRun run(ForwardMode mode, double kFrac, CvodeOutputMode output, double rtol,
                   double atol) const {
        ForwardOptions options;
        options.mode = mode;
        options.strideCount = 2;  // a heel strike (stop time) inside the run
        options.integrator.relativeTolerance = rtol;
        options.integrator.absoluteTolerance = atol;
        options.integrator.outputMode = output;
        return simulateStrides(params.muscle, path, stride, clutch,
                               model.getFootInertiaAboutAnkle(), neural,
                               kFrac * params.muscle.tendonStiffness, fascicle0, 0.0, options);
    }
};

const Setup& setup() {
    static const Setup s;
    return s;
}

struct Error {
    double force = 0;      // max |ΔF_SEE| / peak F_SEE
    double length = 0;     // max |ΔL_CE| / L_CE0
    double angle = 0;      // max |Δθ| [rad]
    double eventTime = 0;  // max |Δt| of the events [s]
};

// The largest differences of `run` from `reference` (the same events, in the same order).
Error errorOf(const ForwardRun& run, const ForwardRun& reference) {
    Error d;
    const double l0 = setup().params.muscle.optimalFascicleLength;
    EXPECT_EQ(run.strides.size(), reference.strides.size());
    for (std::size_t s = 0; s < std::min(run.strides.size(), reference.strides.size()); ++s) {
        const StrideSeries& a = run.strides[s];
        const StrideSeries& b = reference.strides[s];
        EXPECT_EQ(a.size(), b.size());
        double peak = 0;
        for (double f : b.mtuForce) peak = std::max(peak, f);
        for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
            EXPECT_EQ(a.time[i], b.time[i]);
            d.force = std::max(d.force, std::abs(a.mtuForce[i] - b.mtuForce[i]) / peak);
            d.length = std::max(d.length, std::abs(a.fascicleLength[i] - b.fascicleLength[i]) / l0);
            d.angle = std::max(d.angle, std::abs(a.angle[i] - b.angle[i]));
        }
    }
    EXPECT_EQ(run.events.size(), reference.events.size());
    for (std::size_t e = 0; e < std::min(run.events.size(), reference.events.size()); ++e) {
        EXPECT_EQ(run.events[e].event.kind, reference.events[e].event.kind) << e;
        d.eventTime =
            std::max(d.eventTime, std::abs(run.events[e].time - reference.events[e].time));
    }
    return d;
}

struct Bounds {
    double force, length, angle, eventTime;
};

void expectWithin(const Error& e, const Bounds& b) {
    EXPECT_LE(e.force, b.force);
    EXPECT_LE(e.length, b.length);
    EXPECT_LE(e.angle, b.angle);
    EXPECT_LE(e.eventTime, b.eventTime);
}

// The one-step outputs (interpolated inside CVODE's steps; no restart at the clutch events of
// prescribed kinematics) against the CV_NORMAL outputs (one CVode call per output, the former
// integrator). They do not agree bit for bit: the root finder's brackets differ (step end
// against output time), the located times differ by ~1e-14 s, and the step-size control then
// takes other steps, so each run carries its own integration error of the size its tolerance
// allows. Hence: (1) at rtol 1e-10 the two agree within `tight` (the interpolation and the event
// handling are right to the integration accuracy); (2) at the benchmark's rtol 1e-6 both lie
// within `loose` of the rtol-1e-10 reference (the one-step run is as accurate as the former).
// The free ankle's events are turning points of θ̇, located to Δθ̇/θ̈ with θ̈ small there: at
// rtol 1e-6 either loop places them up to ≈ 3e-4 s from the reference (docs/performance.md).
void checkAccuracy(ForwardMode mode, double kFrac, const Bounds& tight, const Bounds& loose) {
    const Setup& s = setup();
    const ForwardRun reference = s.run(mode, kFrac, CvodeOutputMode::Normal, 1e-10, 1e-12);
    const ForwardRun oneStepTight = s.run(mode, kFrac, CvodeOutputMode::OneStep, 1e-10, 1e-12);
    const ForwardRun oneStep = s.run(mode, kFrac, CvodeOutputMode::OneStep, 1e-6, 1e-8);
    const ForwardRun normal = s.run(mode, kFrac, CvodeOutputMode::Normal, 1e-6, 1e-8);
    const Error t = errorOf(oneStepTight, reference);
    const Error a = errorOf(oneStep, reference), b = errorOf(normal, reference);
    std::printf(
        "%s k = %.1f, rtol 1e-10: one step vs normal: F_SEE %.2e, L_CE %.2e, θ %.2e rad, events "
        "%.2e s\n  rtol 1e-6, vs the reference, one step / normal: F_SEE %.2e / %.2e, L_CE "
        "%.2e / %.2e, θ %.2e / %.2e rad, events %.2e / %.2e s; steps %ld / %ld\n",
        mode == ForwardMode::Free ? "free" : "prescribed", kFrac, t.force, t.length, t.angle,
        t.eventTime, a.force, b.force, a.length, b.length, a.angle, b.angle, a.eventTime,
        b.eventTime, oneStep.stats.steps, normal.stats.steps);
    expectWithin(t, tight);
    expectWithin(a, loose);
    expectWithin(b, loose);
}

TEST(ForwardOneStep, PrescribedAgreesWithNormalOutputs) {
    checkAccuracy(ForwardMode::Prescribed, 0.4, {1e-7, 1e-7, 0, 1e-9}, {2e-4, 5e-5, 0, 1e-8});
}

TEST(ForwardOneStep, FreeAgreesWithNormalOutputs) {
    for (double k : {0.0, 0.4})
        checkAccuracy(ForwardMode::Free, k, {1e-7, 1e-7, 1e-7, 1e-8}, {2e-3, 5e-4, 5e-4, 3e-4});
}

}  // namespace
}  // namespace exotendon
