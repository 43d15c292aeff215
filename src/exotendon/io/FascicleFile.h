#pragma once
/// @file
/// Reading measured fascicle lengths (core/FascicleSeries.h) for a calibration (§9).

#include <string>

#include "exotendon/core/FascicleSeries.h"

namespace exotendon {

/// The median a column of normalised fascicle lengths L_CE/L_CE0 [-] must have: a fascicle works
/// at 0.5–1.5 L_CE0 (§4); metres (0.02–0.1) fall below, millimetres far above.
inline constexpr double kMinNormalizedFascicle = 0.3, kMaxNormalizedFascicle = 2.0;

/// Reads `column` of a CSV/.sto/.mot file (time in the first column). Throws InputError for a
/// missing column or values ≤ 0, SettingError (naming `fascicleNormalized`) for values that
/// contradict `normalized` (a median above 0.3 read as metres, or outside
/// [kMinNormalizedFascicle, kMaxNormalizedFascicle] read as L_CE/L_CE0: fascicles are 2–10 cm,
/// normalised ones ≈ 1), naming the file, the column, the median and the range of the values.
FascicleSeries loadFascicleSeries(const std::string& path, const std::string& column,
                                  bool normalized);

}  // namespace exotendon
