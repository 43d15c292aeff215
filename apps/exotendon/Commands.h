#pragma once
// The subcommands of the exotendon program. Each registers its options on the CLI11 app and a
// function that runs it; main() parses, runs the chosen one and maps exceptions to exit codes.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Stride.h"

namespace exotendon::app {

/// A registered subcommand: its CLI11 node and what runs it (returns the exit code).
struct Command {
    CLI::App* cli;
    std::function<int()> run;
};

/// Everything main() knows that commands may need.
struct Context {
    std::string argv0;    ///< the program's argv[0]
    std::string command;  ///< the whole command line, for reports
};

/// Options that choose the model and the strides, shared by the subcommands.
struct InputOptions {
    std::string model;
    std::string stride;
    std::string kinematics, moments, grf, grfColumn, heelStrikes;
    std::string side = "r", angleColumn, momentColumn;
    bool periodic = false;
    double grfThreshold = 20.0;
    std::size_t resample = 0;
    double scaleToMass = 0;

    /// Adds the options to a subcommand.
    void addTo(CLI::App& app);
    /// The model file: --model; else, on the embedded default stride, the model calibrated on it
    /// (models/default_stride_calibrated.json), and on the user's own data M_bio
    /// (models/baseline.json). `calibrationStart`: the model a calibration starts from (M_bio
    /// unless --model).
    std::string modelPath(const Context& context, bool calibrationStart = false) const;
    /// true when no stride input is given (the embedded default stride)
    bool usesDefaultStride() const {
        return stride.empty() && kinematics.empty() && moments.empty();
    }

    /// What loadStrides() found besides the strides.
    struct Loaded {
        std::vector<Stride> strides;
        std::vector<double> heelStrikes;  ///< [s], when cut at heel strikes
        std::string description;          ///< what the input was
        std::vector<std::string> files;   ///< input files read
        Warnings warnings;
    };
    /// The strides to analyse, resampled and scaled as the options say.
    Loaded loadStrides(const ModelParams& params, const Context& context) const;
};

/// Registers `--passive-excess deviate|compensate` (§6.4) on a subcommand, stored in `policy`.
void addPassiveExcessOption(CLI::App& app, std::string& policy);
/// The policy named by the option's value.
PassiveExcessPolicy toPassiveExcessPolicy(const std::string& policy);

/// "warning: …" lines on stderr.
void printWarnings(const Warnings& warnings);

/// Makes the figures and report.html of the sweep folder `outDir`; a missing plotting dependency
/// is reported on stderr and is not an error (the numerical outputs stand). Returns true if made.
bool reportPlots(const std::string& outDir, const Context& context);

Command addInfoCommand(CLI::App& app, const Context& context);
Command addSweepCommand(CLI::App& app, const Context& context);
Command addForwardCommand(CLI::App& app, const Context& context);
Command addPlotCommand(CLI::App& app, const Context& context);
Command addCalibrateCommand(CLI::App& app, const Context& context);

}  // namespace exotendon::app
