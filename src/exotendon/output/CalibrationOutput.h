#pragma once
/// @file
/// The output folder of `exotendon calibrate` (docs/calibration.md), written whole or not at
/// all (io/AtomicDirectory.h):
///   model.json              the fitted model (io/ModelFile.h format; loadable by --model)
///   calibration.json        fitted values with bounds and start, objective terms at start and
///                           end, RMS moment error [N·m] and [% of peak], identifiability,
///                           evaluations, time, options, inputs, warnings
///   activation_pattern.csv  time [s], activation [-] on the first stride's samples (usable as
///                           `exotendon forward --activation`); the nodes as `#` comments
///   fit.csv                 every stride's samples: time [s], stride, stride_percent [%],
///                           measured and model plantarflexion moment [N·m], activation [-],
///                           fascicle length [m], strain L_CE/L_CE0 [-], fascicle velocity
///                           [m/s], and with fascicle data the measured length (or normalised
///                           value) and strain (empty cells where the data do not reach)
/// Figures (figures/moment_fit.*, figures/fascicle_strain.*) are made afterwards by
/// scripts/plot_calibration.py from fit.csv (report/Plot.h's makePlots runs it).

#include <string>
#include <vector>

#include "exotendon/calibrate/Calibration.h"
#include "exotendon/core/Errors.h"
#include "exotendon/output/RunInputs.h"

namespace exotendon {

/// Writes the folder `outDir` (replacing an existing one when complete). Returns warnings that
/// did not stop the commit. Throws ParameterError if the fitted model does not validate,
/// InputError if a file cannot be written.
Warnings writeCalibration(const std::string& outDir, const CalibrationResult& result,
                          const CalibrationOptions& options, const RunInputs& inputs);

/// The text of calibration.json.
std::string calibrationJson(const CalibrationResult& result, const CalibrationOptions& options,
                            const RunInputs& inputs);

/// A few lines for the terminal: fitted values with bounds, errors, identifiability verdicts.
std::string describeCalibration(const CalibrationResult& result);

}  // namespace exotendon
