#pragma once
/// @file
/// One stride made ready for any pipeline (sweep, forward, calibration): checked, its clutch
/// timing found on the data (§5), its MTU path taken from the Simbody skeleton (§3) and its
/// inverse replay (§6) set up — everything a stiffness grid shares. The pipelines differ only in
/// what they do at each stiffness.

#include <string>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/inverse/InverseReplay.h"

namespace exotendon {

class AnkleModel;

/// A stride with its clutch timing, geometry and replay.
struct PreparedStride {
    std::string label;     ///< "stride N", for messages
    InverseReplay replay;  ///< holds the stride, the path, the clutch, r̄ and L_EXO0

    const Stride& stride() const { return replay.stride(); }
    const ClutchTiming& clutch() const { return replay.clutch(); }
};

/// Checks `stride` (at least `minSamples` samples, sample times strictly increasing, a positive
/// duration, a period longer than the samples' span when periodic) and throws InputError
/// naming its source and the first fault.
void checkStride(const Stride& stride, std::size_t minSamples);

/// Prepares `stride` with the skeleton of `model` and the muscle of `muscle`: checkStride (at
/// least 4 samples), calcClutchTiming with `clutch` (its warnings appended to `warnings`),
/// calcGeometry, the InverseReplay.
PreparedStride prepareStride(const AnkleModel& model, const MuscleParams& muscle,
                             const Stride& stride, const ClutchOptions& clutch, Warnings& warnings);

}  // namespace exotendon
