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
            d.length =
                std::max(d.length, std::abs(a.fascicleLength[i] - b.fascicleLength[i]) / l0);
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

// At the benchmark's rtol 1e-6 the one-step outputs are as accurate as the CV_NORMAL ones: both
// measured against a CV_NORMAL run at rtol 1e-10, the one-step error is at most twice the
// normal one (plus 1e-9, the reference's own error), in F_SEE, L_CE, θ and the event times. The
// two do not agree bit for bit: the root finder brackets differ (step end against output time),
// the located times differ by ~1e-14 s and the step-size control then takes other steps, so
// each carries its own integration error of the size the tolerance allows.
void checkAccuracy(ForwardMode mode, double kFrac) {
    const Setup& s = setup();
    const ForwardRun reference = s.run(mode, kFrac, CvodeOutputMode::Normal, 1e-10, 1e-12);
    const ForwardRun oneStep = s.run(mode, kFrac, CvodeOutputMode::OneStep, 1e-6, 1e-8);
    const ForwardRun normal = s.run(mode, kFrac, CvodeOutputMode::Normal, 1e-6, 1e-8);
    const Error a = errorOf(oneStep, reference), b = errorOf(normal, reference);
    std::printf(
        "k = %.1f: one step / normal: F_SEE %.2e / %.2e, L_CE %.2e / %.2e, θ %.2e / %.2e rad, "
        "events %.2e / %.2e s; steps %ld / %ld\n",
        kFrac, a.force, b.force, a.length, b.length, a.angle, b.angle, a.eventTime, b.eventTime,
        oneStep.stats.steps, normal.stats.steps);
    EXPECT_LE(a.force, 2 * b.force + 1e-9);
    EXPECT_LE(a.length, 2 * b.length + 1e-9);
    EXPECT_LE(a.angle, 2 * b.angle + 1e-9);
    EXPECT_LE(a.eventTime, 2 * b.eventTime + 1e-9);
    // the same steps give the same values: outputs at the step ends are CVODE's own
    EXPECT_GT(oneStep.stats.steps, 0.8 * normal.stats.steps);
    EXPECT_LT(oneStep.stats.steps, 1.2 * normal.stats.steps);
}

TEST(ForwardOneStep, PrescribedAsAccurateAsNormalOutputs) { checkAccuracy(ForwardMode::Prescribed, 0.4); }

TEST(ForwardOneStep, FreeAsAccurateAsNormalOutputs) {
    checkAccuracy(ForwardMode::Free, 0.0);
    checkAccuracy(ForwardMode::Free, 0.4);
}

}  // namespace
}  // namespace exotendon
