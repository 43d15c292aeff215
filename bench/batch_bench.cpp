// Google Benchmarks of the batch layer (issue 16):
//   BM_BatchSweep/<jobs>   the real program's `exotendon batch` on 50 trials (the default stride
//                          and the Apache-2.0 trial, perturbed in mass and resampling; an 11-level
//                          sweep each, every output file written), --jobs 1 and 2; counter
//                          trials_per_second (wall time). Target: jobs 2 ≥ 1.8 × jobs 1.
//   BM_MonteCarlo          10,000 parameter draws (K_SEE, F_max, V_max) × an 11-level sweep of
//                          the default stride, summaries only, on 2 threads; counter
//                          draws_per_second (wall time). Target ≥ 2000.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "exotendon/batch/Uncertainty.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"

namespace {

namespace fs = std::filesystem;
using namespace exotendon;

/// a scratch folder of this process (removed at the end of each benchmark)
fs::path scratch() {
    const fs::path d =
        fs::temp_directory_path() / ("exotendon-bench-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

/// 50 trials: 25 of the default stride (mass 60 … 84 kg, every other one resampled to 800
/// points), 25 of the Apache-2.0 trial's recorded right stride (the same masses).
std::string manifest50() {
    const fs::path path = scratch() / "manifest50.csv";
    const std::string raj = std::string(EXOTENDON_SOURCE_DIR) + "/tests/data/rajagopal2016/";
    std::ofstream out(path);
    out << "id,kinematics,moments,heel_strikes,resample,mass,speed\n";
    for (int i = 0; i < 25; ++i)
        out << "default-" << i << ",,,," << (i % 2 ? "800" : "") << "," << 60 + i << ",1.25\n";
    for (int i = 0; i < 25; ++i)
        out << "rajagopal-" << i << "," << raj << "coordinates.sto," << raj
            << "id_walk.sto,0.45;1.4112," << (i % 2 ? "800" : "") << "," << 60 + i << ",1.25\n";
    return path.string();
}

void BM_BatchSweep(benchmark::State& state) {
    const std::string manifest = manifest50();
    const fs::path out = scratch() / "batch";
    const std::string command = std::string(EXOTENDON_APP) + " batch " + manifest +
                                " --no-plots --jobs " + std::to_string(state.range(0)) + " --out " +
                                out.string() + " > /dev/null 2>&1";
    for (auto _ : state) {
        state.PauseTiming();
        fs::remove_all(out);
        state.ResumeTiming();
        if (std::system(command.c_str()) != 0) state.SkipWithError("exotendon batch failed");
    }
    state.counters["trials_per_second"] =
        benchmark::Counter(50, benchmark::Counter::kIsIterationInvariantRate);
    fs::remove_all(scratch());
}

void BM_MonteCarlo(benchmark::State& state) {
    const ModelParams params =
        loadModelFile(std::string(EXOTENDON_SOURCE_DIR) + "/models/default_stride_calibrated.json");
    const AnkleModel model(params);
    Warnings w;
    const Stride stride =
        loadStrideCsv(std::string(EXOTENDON_SOURCE_DIR) + "/data/default_stride.csv", true, w);
    const UncertaintySpec spec = parseUncertaintySpec(
        R"({"format": "exotendon-uncertainty-1", "seed": 2016, "draws": 10000, "parameters": {
          "muscle.tendon_stiffness_N_per_m": {"distribution": "lognormal", "median": 270000,
                                              "gsd": 1.3, "min": 190000, "max": 800000},
          "muscle.max_isometric_force_N": {"distribution": "normal", "mean": 6000, "sd": 600,
                                           "min": 4500, "max": 7500},
          "muscle.max_shortening_velocity_m_per_s": {"distribution": "uniform", "min": 0.4,
                                                     "max": 0.6}}})",
        "bench", params);
    SweepOptions options;
    for (int i = 0; i <= 10; ++i) options.stiffnessFractions.push_back(0.1 * i);
    options.keepSeries = false;
    const SweetSpotModel sweeps(model, params, {stride}, options,
                                {"muscle.tendon_stiffness_N_per_m", "muscle.max_isometric_force_N",
                                 "muscle.max_shortening_velocity_m_per_s"});
    for (auto _ : state) {
        const UncertaintyResult r = runUncertainty(sweeps, spec, 2, {});
        benchmark::DoNotOptimize(r.draws.back().percentKSee);
    }
    state.counters["draws_per_second"] =
        benchmark::Counter(10000, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_BatchSweep)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_MonteCarlo)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
