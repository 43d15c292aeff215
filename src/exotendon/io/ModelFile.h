#pragma once
/// @file
/// Model files (models/*.json, format `exotendon-model-1`): every parameter of ModelParams
/// under a fixed key whose name carries its unit (SI), e.g. `muscle.tendon_stiffness_N_per_m`.
/// See models/baseline.json for the layout and §2 for the baseline values.
///
/// Validation on load (each failure a ParameterError naming the dotted key and the file):
/// missing or unknown keys, keys given twice, wrong JSON types, non-finite numbers; lengths,
/// masses, forces, velocities, stiffnesses, `force_length_width`, `force_velocity_K` and
/// `force_velocity_eccentric_slope` > 0; mass, length, centre-of-mass and gyration fractions
/// and `force_length_residual` in (0, 1); `force_velocity_eccentric_N` > 1; `curves.set` one
/// of the supported sets (geyer2010); `body.shank_length_m` < `body.height_m`;
/// `insertion_posterior_m`, `optimal_fascicle_length_m` and `tendon_slack_length_m` each
/// < `mtu_rest_length_m`; and L_CE0 + L_SEE0 = L_MTU0 within 1e-6 m (reported against
/// `muscle.tendon_slack_length_m`, with the expected value). A JSON syntax error is an
/// InputError with the line and column.

#include <string>

#include "exotendon/core/Errors.h"
#include "exotendon/core/ModelParams.h"

namespace exotendon {

/// the value of the `format` key this code reads and writes
inline constexpr const char* kModelFormat = "exotendon-model-1";

/// Reads and validates a model file. Throws InputError if it cannot be read or is not JSON,
/// ParameterError for an invalid parameter.
///
/// Example:
/// @code
/// ModelParams params = loadModelFile("models/baseline.json");  // M_bio of §2
/// params.muscle.tendonStiffness *= 1.5;                        // K_SEE [N/m]
/// saveModelFile("stiff_tendon.json", params);                  // validates, then writes
/// @endcode
ModelParams loadModelFile(const std::string& path);

/// Parses and validates model JSON text; `sourceName` (a file name) is used in messages.
ModelParams parseModelJson(const std::string& text, const std::string& sourceName);

/// The model as pretty JSON (2-space indent, keys in the order of models/baseline.json,
/// numbers that read back bitwise). `description` and `anthropometry_source` are written only
/// when non-empty. No validation.
std::string modelToJson(const ModelParams& params);

/// Checks `params` as parseModelJson does — every number by its key's rule, the relations
/// between them — without JSON (for many models, e.g. Monte Carlo draws); throws
/// ParameterError naming the key and `source`.
void validateModel(const ModelParams& params, const std::string& source);

/// The number of `params` at the model file's dotted key (e.g.
/// "muscle.tendon_stiffness_N_per_m" [N/m]), to read or set; throws ParameterError if the
/// key is not a numeric parameter (the message lists them).
double& modelNumber(ModelParams& params, const std::string& key);

/// Validates `params` as loadModelFile would (ParameterError naming the key; nothing is
/// written then) and writes modelToJson(params) to `path` (InputError if it cannot be
/// written). loadModelFile(path) then returns the same values, field by field.
void saveModelFile(const std::string& path, const ModelParams& params);

}  // namespace exotendon
