#pragma once
/// @file
/// Measured fascicle lengths of a trial (ultrasound), the optional data of a calibration (§9);
/// io/FascicleFile.h reads them.

#include <string>
#include <vector>

namespace exotendon {

/// Measured fascicle lengths: L_CE [m] or L_CE/L_CE0 [-], on the trial's time base [s].
struct FascicleSeries {
    std::vector<double> time, value;
    bool normalized = false;
    std::string source, column;
};

}  // namespace exotendon
