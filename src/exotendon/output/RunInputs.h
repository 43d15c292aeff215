#pragma once
/// @file
/// The run record: what a run was given (the command line, the model file, the stride sources,
/// the options of the stride preparation and of the command that change its results), written
/// as the `"inputs"` block of every output folder's JSON record (summary.json, optimum.json,
/// calibration.json, uncertainty.json, shard.json) by one writer, runInputsJson.

#include <string>
#include <vector>

namespace exotendon {

/// What a run was given. Each command records the fields it takes (RunKind); the others keep
/// their defaults and are not written.
struct RunInputs {
    std::string description;          ///< e.g. "default stride (data/default_stride.csv)"
    std::vector<std::string> files;   ///< input files read
    std::string modelFile;            ///< model file path (calibrate: the start model)
    std::string command;              ///< the command line
    std::vector<double> heelStrikes;  ///< [s], when cut at heel strikes
    double momentScale = 1;           ///< factor applied to the moments (model mass / subject)
    double speed = 0;                 ///< [m/s], 0 = unknown (written as null)
    double prominenceThreshold = 0;   ///< [rad] (written in degrees)
    std::string engage = "auto", disengage = "auto";  ///< clutch event options
    std::size_t resample = 0;                         ///< 0 = none
    std::string activation;                           ///< forward: where the neural input came from
    std::string fascicleFile, fascicleColumn;         ///< calibrate: measured fascicle lengths
    bool fascicleNormalized = false;                  ///< calibrate: the fascicle column is L/L_OPT
    std::string specFile;                             ///< uncertainty: the uncertainty file
    std::vector<double> kFractions;                   ///< uncertainty: the stiffness grid
    /// uncertainty with `--triceps split` (§13.2): "split", the knee's pricing and the triceps
    /// file read; empty (and not written) with the lumped unit, whose record is unchanged
    std::string triceps, kneeCompensation, tricepsFile;
};

/// The command whose record is written: it picks the keys (each command writes those it takes).
enum class RunKind { Sweep, Design, Forward, Calibrate, Uncertainty };

}  // namespace exotendon
