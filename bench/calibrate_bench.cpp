// Google Benchmark of one calibration (issue 7: one calibration on a 1000-sample stride, aim for
// under 30 s on one core). Each iteration runs calibrate() on the default cycle (1000 samples,
// moment only, M_bio start, default options: 8 nodes, LBFGSB, budget 3000 evaluations, rtol
// 1e-7) including the identifiability analysis. Counters: s_per_calibration (wall time),
// cpu_s_all_threads (CPU time summed over the threads),
// evaluations, identifiability evaluations, final moment RMS error in % of peak.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "exotendon/calibrate/Calibration.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/io/ModelFile.h"

namespace {

void BM_CalibrateDefaultStride(benchmark::State& state) {
    const exotendon::ModelParams params =
        exotendon::loadModelFile(std::string(EXOTENDON_SOURCE_DIR) + "/models/baseline.json");
    exotendon::Warnings w;
    const exotendon::Stride stride = exotendon::loadStrideCsv(
        std::string(EXOTENDON_SOURCE_DIR) + "/data/default_stride.csv", true, w);
    const exotendon::CalibrationOptions options;
    exotendon::CalibrationResult r;
    double seconds = 0, cpu = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        r = exotendon::calibrate(params, {stride}, nullptr, options);
        cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        benchmark::DoNotOptimize(r.terms.objective);
    }
    state.counters["s_per_calibration"] = seconds / static_cast<double>(state.iterations());
    // CPU time of all threads (the gradient's points run concurrently, CalibrationOptions::threads)
    state.counters["cpu_s_all_threads"] = cpu / static_cast<double>(state.iterations());
    state.counters["evaluations"] = static_cast<double>(r.evaluations);
    state.counters["identifiability_evaluations"] =
        static_cast<double>(r.identifiability.evaluations);
    state.counters["moment_rms_pct"] = 100 * r.terms.momentRmsRelative;
    state.counters["samples"] = static_cast<double>(stride.size());
}
BENCHMARK(BM_CalibrateDefaultStride)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
