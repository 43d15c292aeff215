#pragma once
/// @file
/// Reading measured fascicle lengths (core/FascicleSeries.h) for a calibration (§9).

#include <string>

#include "exotendon/core/FascicleSeries.h"

namespace exotendon {

/// Reads `column` of a CSV/.sto/.mot file (time in the first column). Throws InputError for a
/// missing column or values ≤ 0, ParameterError (naming `fascicleNormalized`) for values that
/// contradict `normalized` (a median above 0.3 read as metres, or below 0.3 read as L_CE/L_CE0:
/// fascicles are 2–10 cm, normalised ones ≈ 1).
FascicleSeries loadFascicleSeries(const std::string& path, const std::string& column,
                                  bool normalized);

}  // namespace exotendon
