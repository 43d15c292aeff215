#pragma once
/// @file
/// The triceps file (models/triceps_rajagopal2016.json, format `exotendon-triceps-1`): the
/// soleus and the lumped gastrocnemius of §13.2 (core/Triceps.h), every key's unit in its name.
/// Each unit's curves are the lumped unit's (§4); the knee centre lies at the model's shank
/// length above the ankle (§2) and the common insertion is the lumped unit's (§3), so a triceps
/// file is read against the model it joins.
///
/// Validation on load (ParameterError naming the dotted key and the file): missing,
/// unknown or repeated keys, wrong types; forces, lengths, velocities, stiffnesses, the condyle
/// radius > 0; slow-twitch fractions in (0, 1); pennation in [0, π/2) (stated, not modelled:
/// §13.2 ignores it as §2 does); the coordinates of the origin and the condyle circle finite;
/// the soleus's rest length beyond the insertion's distance from the ankle; each unit's fascicle
/// unloaded at the neutral posture in [0.5, 1.5]·L_CE0 (as §2 asks of the lumped unit),
/// reported against its `tendon_slack_length_m`.

#include <string>

#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Triceps.h"

namespace exotendon {

/// the value of the `format` key of a triceps file
inline constexpr const char* kTricepsFormat = "exotendon-triceps-1";

/// The project's triceps file, relative to its resources (io/Resources.h).
inline constexpr const char* kDefaultTricepsFile = "models/triceps_rajagopal2016.json";

/// Parses triceps JSON `text` (named `sourceName` in messages) for the lumped `model`.
TricepsParams parseTricepsJson(const std::string& text, const std::string& sourceName,
                               const ModelParams& model);

/// Whether `key` is a numeric key of a triceps file (dotted, e.g. "soleus.max_isometric_force_N",
/// "gastrocnemius.optimal_fascicle_length_m"; the knee muscles' too).
bool isTricepsKey(const std::string& key);

/// The value of numeric key `key` in `t`, to read or set; ParameterError for a key a triceps
/// file does not have (or a knee muscle's where `t` has none).
double& tricepsNumber(TricepsParams& t, const std::string& key);

/// The checks of a file's values (each key's rule and the relations between them, as on load)
/// asked of `t`, e.g. after tricepsNumber set some; ParameterError naming the key and
/// `sourceName`.
void validateTriceps(const TricepsParams& t, const std::string& sourceName);

/// Reads and validates a triceps file for `model`; InputError if it cannot be read or is not
/// JSON, ParameterError for a bad parameter.
TricepsParams loadTricepsFile(const std::string& path, const ModelParams& model);

}  // namespace exotendon
