// Google Benchmarks of the stiffness sweep (issue: at most 100 ns per sample per stiffness on one
// core, geometry included). Counter ns_per_sample = wall time / (samples × stiffnesses).
#include <benchmark/benchmark.h>

#include "exotendon/gait/Strides.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "exotendon/sweep/Sweep.h"

namespace {

using namespace exotendon;

struct Fixture {
    ModelParams params = loadModelFile(std::string(EXOTENDON_SOURCE_DIR) + "/models/baseline.json");
    AnkleModel model{params};
    Stride stride;
    Fixture() {
        Warnings w;
        stride =
            loadStrideCsv(std::string(EXOTENDON_SOURCE_DIR) + "/data/default_stride.csv", true, w);
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

// M_bio as in models/baseline.json, without its dorsiflexor unless `dorsiflexor` (§12: a second
// replay per stiffness where the exo exceeds the demand)
void runSweepBench(benchmark::State& state, bool keepSeries, bool dorsiflexor = false) {
    const Fixture& f0 = fixture();
    struct View {
        ModelParams params;
        const AnkleModel& model;
        const Stride& stride;
    } f{f0.params, f0.model, f0.stride};
    f.params.hasDorsiflexor = dorsiflexor;
    SweepOptions options;
    for (int i = 0; i <= 100; ++i) options.stiffnessFractions.push_back(0.01 * i);
    options.clutch.prominenceThreshold = M_PI / 180;
    options.keepSeries = keepSeries;
    for (auto _ : state) {
        SweepResult r = runSweep(f.model, f.params, {f.stride}, options);
        benchmark::DoNotOptimize(r.sweetSpot.refinedKFraction);
    }
    const double work = static_cast<double>(f.stride.size()) * 101.0;
    state.counters["ns_per_sample"] = benchmark::Counter(
        work * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Sweep(benchmark::State& state) { runSweepBench(state, false); }
void BM_Sweep_KeepSeries(benchmark::State& state) { runSweepBench(state, true); }
void BM_Sweep_Dorsiflexor(benchmark::State& state) { runSweepBench(state, false, true); }

// The summaries-only replay alone (InverseReplay::summarize, the sweep's hot path without the
// per-stride set-up): 101 stiffnesses on the prepared default stride. With `device`, through
// the ExoAssistance entry point (the linear spring's series built once per stiffness outside the
// timed loop, as a design search holds its devices' series).
void runReplayBench(benchmark::State& state, bool device) {
    const Fixture& f = fixture();
    Warnings w;
    ClutchOptions clutch;
    clutch.prominenceThreshold = M_PI / 180;
    const PreparedStride prepared = prepareStride(f.model, f.params.muscle, f.stride, clutch, w);
    std::vector<ExoAssistance> devices;
    for (int i = 0; i <= 100; ++i)
        devices.push_back(
            prepared.replay.linearSpringAssistance(0.01 * i * f.params.muscle.tendonStiffness));
    ReplayScratch scratch;
    for (auto _ : state) {
        double sum = 0;
        for (int i = 0; i <= 100; ++i) {
            const SummaryContext c{0.01 * i, 1.0, f.params.body.mass, 0.0};
            const StrideSummary s =
                device ? prepared.replay.summarize(devices[static_cast<std::size_t>(i)],
                                                   PassiveExcessPolicy::Deviate, c, scratch)
                       : prepared.replay.summarize(0.01 * i * f.params.muscle.tendonStiffness,
                                                   PassiveExcessPolicy::Deviate, c, scratch);
            sum += s.wTotal;
        }
        benchmark::DoNotOptimize(sum);
    }
    state.counters["ns_per_sample"] = benchmark::Counter(
        static_cast<double>(f.stride.size()) * 101.0 * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_ReplaySummary(benchmark::State& state) { runReplayBench(state, false); }
void BM_ReplaySummaryDevice(benchmark::State& state) { runReplayBench(state, true); }

// StrideSummarizer (the sweep's default path: every §12 column, the replay run only where the
// spring acts) at 101 stiffnesses on the prepared default stride, without its set-up; with
// `setUp` the set-up alone (the no-exo replay in full and both baselines), per sample.
void runSummarizerBench(benchmark::State& state, bool setUp) {
    const Fixture& f = fixture();
    Warnings w;
    ClutchOptions clutch;
    clutch.prominenceThreshold = M_PI / 180;
    ModelParams params = f.params;
    params.hasDorsiflexor = false;
    const PreparedStride prepared = prepareStride(f.model, params.muscle, f.stride, clutch, w);
    SummarizerOptions o;
    o.bodyMass = params.body.mass;
    if (setUp) {
        for (auto _ : state)
            benchmark::DoNotOptimize(
                StrideSummarizer(prepared.replay, nullptr, {}, {}, o).noExo().wTotal);
        state.counters["ns_per_sample"] = benchmark::Counter(
            static_cast<double>(f.stride.size()) * 1e-9,
            benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
        return;
    }
    const StrideSummarizer summarizer(prepared.replay, nullptr, {}, {}, o);
    StrideSummarizer::Scratch scratch;
    for (auto _ : state) {
        double sum = 0;
        for (int i = 1; i <= 101; ++i)
            sum += summarizer.summarize(0.01 * i * params.muscle.tendonStiffness, 0.01 * i, scratch)
                       .wTotal;
        benchmark::DoNotOptimize(sum);
    }
    state.counters["ns_per_sample"] = benchmark::Counter(
        static_cast<double>(f.stride.size()) * 101.0 * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_StrideSummarizer(benchmark::State& state) { runSummarizerBench(state, false); }
void BM_StrideSummarizerSetUp(benchmark::State& state) { runSummarizerBench(state, true); }

void BM_Geometry(benchmark::State& state) {
    const Fixture& f = fixture();
    for (auto _ : state) benchmark::DoNotOptimize(calcGeometry(f.model, f.stride.angle).length[0]);
    state.counters["ns_per_sample"] = benchmark::Counter(
        static_cast<double>(f.stride.size()) * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_Sweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sweep_KeepSeries)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sweep_Dorsiflexor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReplaySummary)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReplaySummaryDevice)->Unit(benchmark::kMillisecond);
// Both cores, each thread with its own replay and scratch (a design search's layout): the
// counter is then wall time per (design × sample) over the two threads.
BENCHMARK(BM_ReplaySummaryDevice)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StrideSummarizer)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StrideSummarizerSetUp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Geometry)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
