// Google Benchmark of stride cutting (issue 18): one pass over the trial, so the time grows
// linearly with its length (Complexity: O(N)), not with length × strides (a 2 M-row trial took
// 12 s when each stride scanned the whole trial).
#include <benchmark/benchmark.h>

#include <cmath>

#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"

namespace {

using namespace exotendon;

/// `rows` samples at 1 kHz, heel strikes every 1.1 s
struct LongTrial {
    Trial trial;
    std::vector<double> heelStrikes;
    explicit LongTrial(std::size_t rows) {
        trial.source = trial.timeFile = "synthetic";
        for (std::size_t i = 0; i < rows; ++i) {
            const double t = 0.001 * static_cast<double>(i);
            trial.time.push_back(t);
            trial.angle.push_back(0.2 * std::sin(2 * M_PI * t / 1.1));
            trial.pfMoment.push_back(80 * std::max(0.0, std::sin(2 * M_PI * t / 1.1)));
        }
        for (double t = 0; t <= trial.time.back(); t += 1.1) heelStrikes.push_back(t);
    }
};

void BM_CutStrides(benchmark::State& state) {
    const LongTrial input(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        Warnings w;
        const std::vector<Stride> strides = cutStrides(input.trial, input.heelStrikes, 0, w);
        benchmark::DoNotOptimize(strides.data());
    }
    state.SetComplexityN(state.range(0));
    state.counters["strides"] = static_cast<double>(input.heelStrikes.size() - 1);
}

}  // namespace

BENCHMARK(BM_CutStrides)->RangeMultiplier(4)->Range(1 << 15, 1 << 21)->Complexity(benchmark::oN);
