// Google Benchmarks of the forward simulation (issue 4: one stride of the default cycle at
// rtol 1e-6 in at most 2 ms prescribed and 5 ms free, on one core). Each iteration simulates one
// stride with CVODE — model, integrator set-up and the 1000 output samples (StrideSeries)
// included; the path table, the inverse replay's activation and the stride's splines
// (StrideSignals) are built once, outside the loop: they do not depend on the stiffness or the
// run, and runForward (over its stiffness grid) and the calibration (over its evaluations) hold
// them so. BM_ForwardPrescribedWithSignals builds the splines in the loop too. Counter
// ms_per_stride = CPU time per stride; the integrator statistics of the last run are reported as
// counters too.
#include <benchmark/benchmark.h>

#include "exotendon/forward/ForwardSimulation.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

namespace {

struct ForwardFixture {
    exotendon::ModelParams params =
        exotendon::loadModelFile(std::string(EXOTENDON_SOURCE_DIR) + "/models/baseline.json");
    exotendon::AnkleModel model{params};
    exotendon::Stride stride;
    exotendon::ClutchTiming clutch;
    std::shared_ptr<const exotendon::PathTable> path;
    std::shared_ptr<const exotendon::StrideSignals> signals;
    exotendon::NeuralSignal neural;
    double fascicle0 = 0;
    ForwardFixture() {
        exotendon::Warnings w;
        stride = exotendon::loadStrideCsv(
            std::string(EXOTENDON_SOURCE_DIR) + "/data/default_stride.csv", true, w);
        const exotendon::ForwardOptions o;
        clutch = exotendon::calcClutchTiming(stride.time, stride.angle, true, stride.period,
                                             o.clutch, "stride 1");
        exotendon::Geometry g = exotendon::calcGeometry(model, stride.angle);
        const exotendon::InverseReplay replay(params.muscle, stride, g.length, g.momentArm, clutch);
        const exotendon::StrideSeries inv = replay.run(0.0);  // baseline activation
        neural = exotendon::NeuralSignal(exotendon::NeuralSignalKind::Activation, stride.time,
                                         inv.activation, true, stride.period);
        fascicle0 = inv.fascicleLength[0];
        path = std::make_shared<const exotendon::PathTable>(model);
        signals = std::make_shared<const exotendon::StrideSignals>(stride);
    }
};

const ForwardFixture& fixture() {
    static const ForwardFixture f;
    return f;
}

void runForwardBench(benchmark::State& state, exotendon::ForwardMode mode,
                     bool signalsInLoop = false) {
    const ForwardFixture& f = fixture();
    exotendon::ForwardOptions options;
    options.mode = mode;
    options.integrator.relativeTolerance = 1e-6;
    const double kExo = 0.4 * f.params.muscle.tendonStiffness;  // the clutch and spring active
    exotendon::IntegratorStats stats;
    for (auto _ : state) {
        const exotendon::ForwardRun run = exotendon::simulateStrides(
            f.params.muscle, f.path, f.stride, f.clutch, f.model.getFootInertiaAboutAnkle(),
            f.neural, kExo, f.fascicle0, 0.0, options, signalsInLoop ? nullptr : f.signals);
        stats = run.stats;
        benchmark::DoNotOptimize(run.strides[0].mtuForce[500]);
    }
    state.counters["ms_per_stride"] = benchmark::Counter(
        1e-3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["steps"] = static_cast<double>(stats.steps);
    state.counters["rhs"] = static_cast<double>(stats.rhsEvaluations);
    state.counters["jacobians"] = static_cast<double>(stats.jacobianEvaluations);
    state.counters["error_test_fails"] = static_cast<double>(stats.errorTestFailures);
}

void BM_ForwardPrescribed(benchmark::State& state) {
    runForwardBench(state, exotendon::ForwardMode::Prescribed);
}
void BM_ForwardFree(benchmark::State& state) {
    runForwardBench(state, exotendon::ForwardMode::Free);
}
void BM_ForwardPrescribedWithSignals(benchmark::State& state) {
    runForwardBench(state, exotendon::ForwardMode::Prescribed, true);
}

}  // namespace

BENCHMARK(BM_ForwardPrescribed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardFree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardPrescribedWithSignals)->Unit(benchmark::kMillisecond);
