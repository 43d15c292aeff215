#pragma once
/// @file
/// Uncertainty of the sweet spot (§7) under uncertain model parameters: Monte Carlo draws of
/// the parameters from the distributions of an uncertainty file, each draw a stiffness sweep of
/// the strides, giving the distribution of the sweet spot (% K_SEE and N·m/rad) and of its cost
/// saving; and the first-order and total Sobol' indices of these three outputs to each parameter
/// (Saltelli sampling, Jansen's estimators, bootstrap intervals: batch/Sampling.h).
///
/// The uncertainty file (JSON; every key checked by name):
/// @code
/// {
///   "format": "exotendon-uncertainty-1",
///   "seed": 2016,                       // any whole number 0 … 2^53
///   "draws": 1000,                      // Monte Carlo draws (0 = none)
///   "sobol": {"base_samples": 256,      // N of the Saltelli design (0 = no indices);
///             "bootstrap": 200,         //   N·(d + 2) sweeps
///             "confidence": 0.95},      // optional; these are the defaults but base_samples 0
///   "parameters": {                     // model-file keys (numbers), at least one; with
///                                       //   --triceps split also the triceps file's
///                                       //   (io/TricepsFile.h: "soleus.max_isometric_force_N")
///     "muscle.tendon_stiffness_N_per_m":
///       {"distribution": "lognormal", "median": 390000, "gsd": 1.4, "min": 190000, "max": 800000},
///     "muscle.max_isometric_force_N": {"distribution": "normal", "mean": 6000, "sd": 600,
///                                      "min": 4000, "max": 8000},
///     "muscle.max_shortening_velocity_m_per_s": {"distribution": "uniform", "min": 0.3, "max":
///     0.6}
///   }
/// }
/// @endcode
/// uniform needs min < max; normal mean and sd > 0, lognormal median > 0 and gsd > 1, both with
/// optional min < max (truncation). Both ends of every range must give a valid model (the model
/// file's rules); a draw that breaks a relation between parameters fails the run naming it.
/// Monte Carlo draw k (0-based) takes uniforms 0 … d−1 of the stream seeded with `seed` after
/// k·d earlier ones; the Saltelli design uses the stream seeded with seed + 2 (its bootstrap
/// seed + 3). Parameters not under `muscle.` rebuild the skeleton for every draw (slower).

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "exotendon/batch/Sampling.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/output/RunInputs.h"
#include "exotendon/sweep/Sweep.h"

namespace exotendon {

class AnkleModel;

struct UncertaintySpec {
    std::string source;  ///< the file, for messages
    std::uint64_t seed = 0;
    std::size_t draws = 0;
    std::size_t sobolSamples = 0, bootstrap = 200;
    double confidence = 0.95;
    std::vector<std::pair<std::string, Distribution>> parameters;  ///< in file order
};

/// Parses an uncertainty file's text (InputError naming `source` and the key at fault) and
/// checks its ranges against `base` (ParameterError naming the key).
UncertaintySpec parseUncertaintySpec(const std::string& text, const std::string& source,
                                     const ModelParams& base);
/// reads and parses the file `path`
UncertaintySpec readUncertaintySpec(const std::string& path, const ModelParams& base);
/// The ranges of the triceps file's keys of `spec` (io/TricepsFile.h: soleus.…, gastrocnemius.…,
/// drawn with `--triceps split`) checked against `triceps` as parseUncertaintySpec checks the
/// model's: both ends give a valid triceps (InputError naming the spec file and the key).
void checkTricepsRanges(const UncertaintySpec& spec, const TricepsParams& triceps);

/// The outputs of one sweep.
struct SweetSpotOutput {
    double percentKSee = 0;  ///< refined sweet spot [% K_SEE]
    double nmPerRad = 0;     ///< K_EXO·r̄² there [N·m/rad]
    double saving = 0;       ///< 100·(1 − cost relative to no exo) [%]
    /// where the grid minimum lies: +1 at the grid's largest stiffness (the sweet spot may lie
    /// beyond it: the value is a lower bound), −1 at K_EXO = 0 (no stiffness of the grid helps),
    /// 0 inside the grid (refined by the parabola)
    int gridEdge = 0;
};
/// Names and units of the three outputs, in SweetSpotOutput order.
const std::vector<std::string>& sweetSpotOutputNames();

/// Sweeps of the model with parameters set, on strides whose geometry is prepared once.
class SweetSpotModel {
  public:
    SweetSpotModel(const AnkleModel& model, const ModelParams& base,
                   const std::vector<Stride>& strides, const SweepOptions& options,
                   const std::vector<std::string>& keys);
    /// the sweet spot with `values` (one per key) in place of the base's [their units]
    SweetSpotOutput operator()(const std::vector<double>& values) const;
    /// the model parameters used for `values` (validated; the triceps file's keys left out)
    ModelParams paramsFor(const std::vector<double>& values) const;
    /// with `--triceps split`, both units' parameters used for `values`: the triceps file's
    /// keys (soleus.…, gastrocnemius.…, io/TricepsFile.h) set in options.triceps.params,
    /// validated as the file is
    TricepsParams tricepsFor(const std::vector<double>& values) const;
    /// With `--triceps split` (options.triceps.split): what the drawn `muscle.` keys do there (the
    /// lumped unit's, not the soleus's or gastrocnemius's), one warning; else none. (The keys
    /// the units inherit from the model, `muscle.curves.*`, `geometry.insertion_posterior_m`
    /// and `body.shank_length_m`, are refused by the constructor with a SettingError, and so
    /// are the triceps file's keys without split.)
    Warnings drawNotes() const;

  private:
    const AnkleModel& model_;
    ModelParams base_;
    std::vector<Stride> strides_;
    SweepOptions options_;
    std::vector<std::string> keys_;
    bool muscleOnly_ = true;
    std::vector<StrideGeometry> geometry_;
    Warnings warnings_;
};

/// The largest share of Monte Carlo draws whose sweet spot may sit at the grid's largest
/// stiffness for the statistics of the outputs to stand: beyond it their statistics are marked
/// unreliable (a sweet spot at the edge is a lower bound, so mean, SD and upper quantiles are
/// biased low; the Sobol' indices likewise describe the grid's truncation).
inline constexpr double kMaxUpperEdgeShare = 0.05;

/// How many sweeps found their minimum at either edge of the grid (SweetSpotOutput::gridEdge).
struct GridEdgeCounts {
    std::size_t draws = 0, upper = 0, lower = 0;    ///< Monte Carlo draws: all, at each edge
    std::size_t designSweeps = 0, designUpper = 0;  ///< the Saltelli design's: all, upper edge
    double upperShare() const {
        return draws ? static_cast<double>(upper) / static_cast<double>(draws) : 0.0;
    }
    /// the statistics of the draws stand (upperShare() ≤ kMaxUpperEdgeShare)
    bool reliable() const { return upperShare() <= kMaxUpperEdgeShare; }
};

struct UncertaintyResult {
    std::vector<std::vector<double>> drawValues;  ///< per Monte Carlo draw, per parameter
    std::vector<SweetSpotOutput> draws;           ///< per draw
    std::vector<SobolIndices> sobol;              ///< per output (empty without a design)
    GridEdgeCounts edges;
    Warnings warnings;  ///< the grid-edge warnings (on screen and in uncertainty.json)
};

/// The statistics of one output over the Monte Carlo draws, with the quantile rule of
/// quantileSorted (batch/Population.h: linear interpolation between order statistics), the one
/// rule of the screen, uncertainty.json and the figures' script.
struct OutputStatistics {
    double mean = 0, sd = 0, q2_5 = 0, q25 = 0, median = 0, q75 = 0, q97_5 = 0;
};
/// output `which` (0, 1, 2 in SweetSpotOutput order) of every draw
OutputStatistics describeOutput(const std::vector<SweetSpotOutput>& draws, int which);

/// Runs the Monte Carlo draws and the Saltelli design of `spec` on `jobs` threads; `progress`
/// (may be empty) is called after each sweep with (sweeps done, sweeps in all), from any thread
/// but one call at a time. The result does not depend on `jobs`.
UncertaintyResult runUncertainty(const SweetSpotModel& model, const UncertaintySpec& spec,
                                 std::size_t jobs,
                                 const std::function<void(std::size_t, std::size_t)>& progress);

/// The model inputs of every sweep of the run, in order: the Monte Carlo draws, then the rows
/// of the Saltelli design (SaltelliDesign::rows), each mapped through the distributions.
std::vector<std::vector<double>> uncertaintySweeps(const UncertaintySpec& spec);

/// The outputs of the sweeps `which` (indices into `rows`) on `jobs` threads, in the order of
/// `which`; `progress` as for runUncertainty. Throws NumericalError naming the first failed
/// sweep and its parameter values.
std::vector<SweetSpotOutput> evaluateSweeps(
    const SweetSpotModel& model, const UncertaintySpec& spec,
    const std::vector<std::vector<double>>& rows, const std::vector<std::size_t>& which,
    std::size_t jobs, const std::function<void(std::size_t, std::size_t)>& progress);

/// The result from every sweep's output (`outputs[i]` of `rows[i]`): the draws and the Sobol'
/// indices. runUncertainty = uncertaintySweeps, evaluateSweeps of all, assembleUncertainty.
UncertaintyResult assembleUncertainty(const UncertaintySpec& spec,
                                      const std::vector<std::vector<double>>& rows,
                                      const std::vector<SweetSpotOutput>& outputs);

/// One shard of an uncertainty run (`--shard I/N`: the sweeps i with i mod N = I − 1).
struct UncertaintyShard {
    std::size_t index = 1, count = 1;
    std::size_t totalSweeps = 0;           ///< sweeps of the whole run
    std::string specDigest;                ///< FNV-1a of the uncertainty file's text (hex)
    RunInputs inputs;                      ///< as the whole run records them
    std::vector<std::size_t> sweeps;       ///< 0-based sweep indices of this shard
    std::vector<SweetSpotOutput> outputs;  ///< their outputs
};
/// Writes a shard folder (AtomicDirectory, kind "uncertainty-shard"): shard.json (the shard, the
/// run's inputs, the file digest, the 0-based sweep indices and their three outputs).
Warnings writeUncertaintyShard(const std::string& outDir, const UncertaintyShard& shard);
/// Reads a shard folder; throws InputError if it is none.
UncertaintyShard readUncertaintyShard(const std::string& dir);

/// Writes the folder (AtomicDirectory, kind "uncertainty"): draws.csv (draw, the parameters,
/// the three outputs), sobol.csv (output, parameter, first and total index with their
/// intervals), uncertainty.json (inputs, spec, statistics of each output: mean, SD, 2.5, 25,
/// 50, 75 and 97.5 % quantiles; the indices). Returns the write's warnings.
Warnings writeUncertainty(const std::string& outDir, const UncertaintyResult& result,
                          const UncertaintySpec& spec, const RunInputs& inputs);

}  // namespace exotendon
