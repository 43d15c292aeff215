#pragma once
/// @file
/// Writes a SweepResult to an output folder (§10):
///   summary.csv   one row per stiffness: mean over strides of every StrideSummary field (the
///                 required columns first), then n_strides, then `<field>_sd` and `<field>_rel`
///                 (mean normalised to K_EXO = 0) for the main quantities;
///   strides.csv   the same fields per stride (column `stride` first);
///   summary.json  inputs, model parameters, clutch times per stride, C, warnings, infeasible
///                 and passive-excess flags, the sweet spot;
///   `series/stride<S>_k<I>_<K>.sto|.csv`   every time series of StrideSeries per stride and
///                 stiffness (I the grid index, K the value: stiffnessLabels).
/// The folder is written through an AtomicDirectory: complete, or not at all.

#include <string>
#include <utility>
#include <vector>

#include "exotendon/core/ModelParams.h"
#include "exotendon/output/RunInputs.h"
#include "exotendon/sweep/Sweep.h"
#include "exotendon/validate/Evidence.h"

namespace exotendon {

class AtomicDirectory;

/// What the sweep was given (the run record, RunInputs.h), and the model fitted first.
struct SweepInputs : RunInputs {
    /// the model was fitted to these strides first (sweep --calibrate): written as model.json
    /// and calibration.json (the given JSON texts) beside the results
    std::string fittedModelJson, calibrationJson;
    /// the prediction beside the studies of data/experiments (summary.json "evidence", when
    /// available)
    EvidenceComparison evidence;
    /// `--triceps split`: the triceps file read (§13.2; recorded with the split only)
    std::string tricepsFile;
};

/// The sweep written to `outDir` (replacing an existing folder whole). Returns the warnings of
/// the write itself.
///
/// Example:
/// @code
/// SweepInputs inputs;
/// inputs.description = "default stride";
/// inputs.modelFile = "models/baseline.json";
/// const Warnings written = writeSweep("results-default", result, params, inputs);
/// std::cout << describeSweep(result, params);  // clutch times, sweet spot, deviations
/// @endcode
Warnings writeSweep(const std::string& outDir, const SweepResult& result, const ModelParams& params,
                    const SweepInputs& inputs);

/// The stiffness part of the series file names of a grid, one per grid point: `k<I>_<value>`,
/// I the grid index zero-padded to the grid's width (at least 2 digits), the value with as many
/// decimals (at least 3) as the grid needs for no two to read alike, e.g. "k03_0.5004". The index
/// alone makes them unique; throws std::logic_error if two coincide anyway.
std::vector<std::string> stiffnessLabels(const std::vector<double>& kFractions);

/// File name stem of the series of stride `strideIndex` at the grid point labelled
/// `stiffnessLabel` (stiffnessLabels), e.g. "stride1_k03_0.5004".
/// `--triceps split`: the soleus's and the gastrocnemius's series of `units` beside a lumped
/// series `series/<stem>` (series/<stem>_soleus, series/<stem>_gastrocnemius, .sto and .csv),
/// each with `header` and its `unit`; the gastrocnemius's adds the knee (§13.3): θ_K, m_K,
/// m_K,GAS and the knee muscles' demands.
void writeTricepsSeriesFiles(AtomicDirectory& dir, const std::string& stem,
                             const TricepsSeries& units,
                             std::vector<std::pair<std::string, std::string>> header);

std::string seriesStem(int strideIndex, const std::string& stiffnessLabel);

/// The human summary printed on stdout: clutch times, sweet spot, infeasible or passive-excess
/// conditions.
std::string describeSweep(const SweepResult& result, const ModelParams& params);

}  // namespace exotendon
