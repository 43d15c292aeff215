#pragma once
/// @file
/// The façade of the exotendon library: one include for a pipeline that loads a model and
/// strides (from files or arrays), sweeps the exo stiffness, simulates one condition forward,
/// maps designs or calibrates, and reads the results in memory. It includes neither Simbody nor
/// a JSON library and compiles as C++17 and C++20; link exotendon::exotendon (not
/// exotendon::simbody), so the host keeps its NDEBUG. SI units; docs/library.md is the guide.
///
/// @code
/// #include <exotendon/api.h>
/// const exotendon::Model model = exotendon::Model::installed("default_stride_calibrated");
/// const exotendon::LoadedStrides in = exotendon::loadStrides(model, {});  // the default stride
/// const exotendon::SweepRun run = exotendon::sweep(model, in.strides);
/// double wTotal = run.at(0.5).statistics->mean.wTotal;  // J, at K_EXO = 0.5 K_SEE
/// @endcode
///
/// Errors: every one is an exotendon::Error (core/Errors.h): InputError (file, line, column, or
/// the array and sample; SettingError, an InputError, for a bad setting, naming it),
/// ParameterError (a model parameter, naming its key), NumericalError (time and state).
/// Thread safety: stated per call (api/Inputs.h, api/Runs.h); every call may run in several
/// threads at once.

#include "exotendon/api/Defaults.h"
#include "exotendon/api/Inputs.h"
#include "exotendon/api/Runs.h"
#include "exotendon/api/Warning.h"
