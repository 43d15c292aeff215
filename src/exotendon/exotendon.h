#pragma once
/// @file
/// The whole public API of exotendon in one include: `#include <exotendon/exotendon.h>`.
///
/// Data flows one way, one folder (layer) per step, each depending only on the ones above it:
/// files (io/) → stride (gait/, core/Stride.h) → model (model/) → inverse replay over a
/// stiffness sweep (inverse/, sweep/) or forward simulation (forward/) → per-stride energetics
/// (energetics/) → output folder (output/SweepOutput.h) and figures (report/). The overview page
/// of the API reference (docs/overview.md) describes the layers.
///
/// Everything is in namespace exotendon; SI units throughout (angles in rad, moments in N·m,
/// plantarflexion moment positive, dorsiflexion angle positive). Bad input throws the types of
/// core/Errors.h: InputError (file, line, column), ParameterError (model-file key),
/// SettingError (a library parameter, named as in the code), NumericalError. There is no global
/// state (beyond the program's signal-cleanup registry, which is guarded by a mutex).
///
/// This header includes model/AnkleModelSimbody.h (and others) and therefore Simbody.h (about
/// 3.5 s of compile time); include the individual headers to avoid that. Targets that include it
/// must be compiled as C++17 without NDEBUG: linking the CMake target exotendon::exotendon arranges
/// both.
///
/// Every installed header under src/exotendon/ must be listed here, and none of the internal
/// ones (a `/// @internal` line: the program's own, or needing nlohmann/json; not installed);
/// tests/headers_test.cpp checks both. A pipeline that needs neither Simbody nor the layers
/// should include the façade <exotendon/api.h> instead (docs/library.md).
///
/// Example: a stiffness sweep on the default stride, printing the sweet spot.
/// @code
/// #include <exotendon/exotendon.h>
/// #include <iostream>
///
/// int main() {
///     using namespace exotendon;
///     const std::string share = "/usr/local/share/exotendon";  // CMake: ${exotendon_DATA_DIR}
///     const ModelParams params = loadModelFile(share + "/models/baseline.json");
///     const AnkleModel model(params);
///     Warnings warnings;
///     const Stride stride = loadStrideCsv(share + "/data/default_stride.csv", true, warnings);
///     SweepOptions options;
///     for (int i = 0; i <= 10; ++i) options.stiffnessFractions.push_back(0.1 * i);
///     const SweepResult result = runSweep(model, params, {stride}, options);
///     std::cout << describeSweep(result, params);  // clutch times, "sweet spot: k = ..."
/// }
/// @endcode

// api/: the façade (<exotendon/api.h> includes these and nothing with Simbody)
#include "exotendon/api.h"
#include "exotendon/api/Defaults.h"
#include "exotendon/api/Inputs.h"
#include "exotendon/api/Runs.h"
#include "exotendon/api/Warning.h"

// core/: pure physics on parameter structs, no Simbody, no I/O
#include "exotendon/core/ActivationDynamics.h"
#include "exotendon/core/Clutch.h"
#include "exotendon/core/ClutchEvents.h"
#include "exotendon/core/Compensation.h"
#include "exotendon/core/ContractionDynamics.h"
#include "exotendon/core/CubicSpline.h"
#include "exotendon/core/DesignSpace.h"
#include "exotendon/core/Differences.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/ExoAssistance.h"
#include "exotendon/core/ExoDevice.h"
#include "exotendon/core/FascicleSeries.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Muscle.h"
#include "exotendon/core/NumberText.h"
#include "exotendon/core/Parallel.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/StrideSeries.h"
#include "exotendon/core/Text.h"
#include "exotendon/core/Triceps.h"
#include "exotendon/core/Units.h"

// io/: Storage and CSV files, model files, installed resources
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/DesignFile.h"
#include "exotendon/io/FascicleFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/NeuralSignalFile.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/StorageFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"

// gait/: trials, heel strikes, strides
#include "exotendon/gait/HeelStrikes.h"
#include "exotendon/gait/StrideKnee.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"

// model/: the Simbody shank-foot system, the MTU path, the muscle and clutch-spring elements
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/AnkleModelSimbody.h"
#include "exotendon/model/ClutchSpringForce.h"
#include "exotendon/model/Geometry.h"
#include "exotendon/model/MuscleForce.h"
#include "exotendon/model/MusclePath.h"
#include "exotendon/model/TricepsSkeleton.h"

// inverse/: the inverse replay of one stride
#include "exotendon/inverse/DorsiflexorDemand.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/inverse/TricepsReplay.h"
#include "exotendon/inverse/TricepsSplit.h"

// forward/: the CVODE integrator and the forward simulation of a stride
#include "exotendon/forward/CvodeIntegrator.h"
#include "exotendon/forward/ForwardModel.h"
#include "exotendon/forward/ForwardSimulation.h"
#include "exotendon/forward/OdeSystem.h"
#include "exotendon/forward/PathTable.h"
#include "exotendon/forward/ShortVectorOps.h"
#include "exotendon/forward/SimbodyForwardModel.h"
#include "exotendon/forward/StrideSignals.h"
#include "exotendon/forward/TricepsForwardModel.h"
#include "exotendon/forward/UnitPath.h"

// design/: the design map of §11, its optimiser and the optimum's forward check
#include "exotendon/design/DesignEvaluator.h"
#include "exotendon/design/DesignForward.h"
#include "exotendon/design/DesignMap.h"

// energetics/: per-stride work and metabolic cost, statistics, sweet spot
#include "exotendon/energetics/BaselineConditions.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/energetics/SweepStatistics.h"

// sweep/: the stiffness sweep over strides
#include "exotendon/sweep/Sweep.h"
#include "exotendon/sweep/TricepsSweep.h"

// validate/: the published stiffness studies as data and their comparison with the model (§13)
#include "exotendon/validate/Evidence.h"
#include "exotendon/validate/Experiment.h"
#include "exotendon/validate/Validation.h"

// calibrate/: fitting the morphological parameters and an activation pattern to walking data
#include "exotendon/calibrate/ActivationPattern.h"
#include "exotendon/calibrate/Calibration.h"
#include "exotendon/calibrate/CalibrationProblem.h"
#include "exotendon/calibrate/Identifiability.h"

// output/: the output folders of sweep, forward, calibrate and design, their run record and the
// writers they share
#include "exotendon/output/CalibrationOutput.h"
#include "exotendon/output/DesignOutput.h"
#include "exotendon/output/ForwardOutput.h"
#include "exotendon/output/RunInputs.h"
#include "exotendon/output/SummaryTables.h"
#include "exotendon/output/SweepOutput.h"
#include "exotendon/output/ValidationOutput.h"

// batch/: many trials (manifest, population summary, resumable shard folders, merging) and
// the uncertainty of the sweet spot (distributions, Monte Carlo, Sobol' indices)
#include "exotendon/batch/Manifest.h"
#include "exotendon/batch/Population.h"
#include "exotendon/batch/Sampling.h"
#include "exotendon/batch/Uncertainty.h"

// report/: figures from written outputs
#include "exotendon/report/Plot.h"
