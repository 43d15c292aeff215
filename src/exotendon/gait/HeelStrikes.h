#pragma once
/// @file
/// Heel strikes from a ground reaction force file (§10): the instants the vertical force
/// rises through a threshold, linearly interpolated between samples.

#include <string>
#include <vector>

namespace exotendon {

struct Table;

struct HeelStrikeOptions {
    double threshold = 20.0;     ///< vertical force threshold [N]
    double minimumStance = 0.2;  ///< contact shorter than this is noise, not a stance [s]
    double minimumSwing = 0.05;  ///< dips below threshold shorter than this do not end a stance [s]
};

/// Heel-strike times [s] in the force series `force` [N] over `time` [s]: upward crossings of
/// the threshold that start a contact of at least minimumStance (dips shorter than minimumSwing
/// merged). A contact already under way at the first sample is not a heel strike; one that the
/// end of the record cuts short counts whatever its duration (its start is a real crossing).
std::vector<double> detectHeelStrikes(const std::vector<double>& time,
                                      const std::vector<double>& force,
                                      const HeelStrikeOptions& options = {});

/// The vertical-force column of `side` ('r'/'l') in a GRF table, as OpenSim example files name
/// it: `ground_force_<side>_vy` if present (Rajagopal-style files); otherwise, for the right side
/// `ground_force_vy` and for the left `1_ground_force_vy` (the subject01/gait10dof18musc
/// convention of its ExternalLoads file). Throws InputError listing the columns when none
/// exists; an explicit column name (--grf-column) bypasses this.
std::string defaultGrfColumn(const Table& grf, char side);

/// Heel strikes read from a GRF file.
struct GrfHeelStrikes {
    std::vector<double> times;  ///< [s]
    std::string column;         ///< the vertical-force column used
    std::vector<std::string> warnings;
};

/// Reads the GRF file `path` (readTable) and detects the heel strikes of `side` in `column`
/// (empty: defaultGrfColumn).
GrfHeelStrikes detectHeelStrikesInFile(const std::string& path, const std::string& column,
                                       char side, const HeelStrikeOptions& options = {});

}  // namespace exotendon
