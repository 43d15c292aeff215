#pragma once
// The subcommands of the exotendon program. Each registers its options on the CLI11 app and a
// function that runs it; main() parses, runs the chosen one and maps exceptions to exit codes.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "exotendon/api/Defaults.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/Units.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/io/MemoryBudget.h"
#include "exotendon/output/SweepOutput.h"
#include "exotendon/report/Plot.h"

namespace exotendon {
struct SweepOptions;
}  // namespace exotendon

namespace exotendon::app {

/// A registered subcommand: its CLI11 node and what runs it (returns the exit code).
struct Command {
    CLI::App* cli;
    std::function<int()> run;
};

/// Everything main() knows that commands may need.
struct Context {
    std::string argv0;              ///< the program's argv[0]
    std::string command;            ///< the whole command line, for reports
    std::vector<std::string> args;  ///< argv[1], argv[2], …
};

/// The command line without the options that do not change results (`dropped`, each with its
/// value, `--opt VALUE` or `--opt=VALUE`; `droppedFlags` without one), words quoted for a POSIX
/// shell where needed: what a run that shards or parallelises records, so that its parts and
/// the whole read alike.
std::string canonicalCommand(const Context& context, const std::vector<std::string>& dropped,
                             const std::vector<std::string>& droppedFlags);

/// Options that choose the model and the strides, shared by the subcommands.
struct InputOptions {
    std::string model;
    std::string stride;
    std::string kinematics, moments, grf, grfColumn, heelStrikes;
    std::string side = std::string(1, kDefaults.side), angleColumn, momentColumn;
    bool periodic = false;
    double grfThreshold = kDefaults.grfThreshold;
    std::size_t resample = 0;
    double scaleToMass = 0;
    std::string maxMemory;  ///< --max-memory; empty = half the physical memory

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
        std::vector<Stride> knees;  ///< each stride's knee (api/Inputs.h LoadedStrides::knees)
        std::string kneeMissing;    ///< why `knees` is empty
        /// files plus `modelPath`: what an output folder may not contain
        std::vector<std::string> inputFiles(const std::string& modelPath) const {
            std::vector<std::string> all = files;
            all.push_back(modelPath);
            return all;
        }
    };
    /// The strides to analyse, resampled and scaled as the options say; the knee columns read
    /// with `kneeFlexionSign` (positive or negative: --knee-flexion-sign, §13.2).
    Loaded loadStrides(const ModelParams& params, const Context& context,
                       const std::string& kneeFlexionSign = "positive") const;
    /// What a run on `loaded` with the model `params` read from `modelPath` was given, for its
    /// summary.json: description, files, heel strikes, model file, command line, moment scale,
    /// resampling (the command adds its own: speed, clutch options, …).
    SweepInputs describeInputs(const Loaded& loaded, const std::string& modelPath,
                               const ModelParams& params, const Context& context) const;
};

/// The sweep's model choices as the command line gives them, defined once for every command
/// that sweeps (sweep, batch, uncertainty, design; validate runs them all, its own options):
/// registered by addSweepModelOptions, copied into the sweep by applySweepModelOptions, written
/// back as options by sweepModelArguments. A new choice is a field here and a line in each.
struct SweepModelChoices {
    std::string metabolics = "minetti-alexander";  ///< --metabolics (§12)
    std::string compensation = "constant";         ///< --compensation (§12)
    double pfShare = kDefaults.pfShare;            ///< --pf-share (§12)
    std::string passiveExcess = "deviate";         ///< --passive-excess (§6.4)
    double deviceMass = 0;                         ///< --device-mass [kg per leg] (§13.4)
    std::string triceps = "lumped";                ///< --triceps lumped|split (§13.2)
    std::string kneeCompensation = "none";         ///< --knee-compensation (§13.3)
    std::string tricepsFile;  ///< --triceps-file; empty: models/triceps_rajagopal2016.json
    std::string kneeFlexionSign = "positive";  ///< --knee-flexion-sign (§13.2, loadStrides)
};

/// The options of `exotendon sweep` (also what `exotendon batch` runs for each trial).
struct SweepCliOptions {
    InputOptions in;
    // the defaults: the façade's too (api/Defaults.h)
    std::string stiffness = kDefaults.stiffnessGrid;
    std::string stiffnessRot;  // N·m/rad grid, replaces --stiffness when given (§12)
    SweepModelChoices model;
    double prominenceDeg = kDefaults.prominenceDeg;
    std::string engage = kDefaults.engage, disengage = kDefaults.disengage;
    double speed = 0;
    std::string out = "results";
    bool noPlots = false;
    bool svg = false;  // --svg: the figures as SVG too
    bool calibrate = false;
};

/// Runs a sweep as `exotendon sweep` does, without the figures: checks `so.out`, (calibrates,)
/// sweeps and writes the folder; `command` is recorded in it; the text summary goes to `log`,
/// warnings to `warn`. Returns the folder written (resolved). Throws as the sweep does. Safe to
/// call from several threads at once (on different output folders).
std::string runSweepJob(const SweepCliOptions& so, const Context& context,
                        const std::string& command, std::ostream& log, std::ostream& warn);

/// Registers `--passive-excess deviate|compensate` (§6.4) on a subcommand, stored in `policy`.
void addPassiveExcessOption(CLI::App& app, std::string& policy);
/// The policy named by the option's value.
PassiveExcessPolicy toPassiveExcessPolicy(const std::string& policy);
/// `--stiffness` (K_EXO as fractions of K_SEE, a grid), stored in `grid`, its default shown.
void addStiffnessOption(CLI::App& app, std::string& grid);
/// `--prominence` (minimum turning-point prominence [deg], >= 0), its default shown.
void addProminenceOption(CLI::App& app, double& prominenceDeg);
/// `--engage` and `--disengage` of the clutch (auto, PCT or ANGLEdeg), their defaults shown.
void addClutchEventOptions(CLI::App& app, std::string& engage, std::string& disengage);
/// `--speed` (walking speed [m/s] > 0, for cost per distance).
void addSpeedOption(CLI::App& app, double& speed);
/// The sweep's model choices (SweepModelChoices), defined once for every command that sweeps
/// (sweep, batch, uncertainty, design): --metabolics, --compensation, --pf-share (§12),
/// --passive-excess (§6.4) and --device-mass (§13.4), stored in `choices`, their defaults shown.
void addSweepModelOptions(CLI::App& app, SweepModelChoices& choices);
/// Sets the sweep's model choices of `options` from `choices` (addSweepModelOptions).
void applySweepModelOptions(const SweepModelChoices& choices, SweepOptions& options);
/// `--triceps`, `--knee-compensation`, `--triceps-file` and `--knee-flexion-sign` (§13.2,
/// §13.3) alone, for a command with model choices of its own (validate); part of
/// addSweepModelOptions.
void addTricepsOptions(CLI::App& app, SweepModelChoices& choices);
/// `--knee-flexion-sign positive|negative` (§13.2: how the input's knee columns are signed;
/// negative for gait2392-derived models), stored in `sign`, its default shown.
void addKneeFlexionSignOption(CLI::App& app, std::string& sign);
/// Sets options.triceps.split and .knee from `choices`; refuses (SettingError) a knee
/// compensation, a triceps file or a knee flexion sign negative without `--triceps split`. Part
/// of applySweepModelOptions.
void applyTricepsOptions(const SweepModelChoices& choices, SweepOptions& options);
/// The triceps file `--triceps split` reads (--triceps-file, else the installed
/// models/triceps_rajagopal2016.json); empty with the lumped unit.
std::string tricepsFilePath(const SweepModelChoices& choices, const Context& context);
/// `--triceps split` (§13.2): the triceps file (--triceps-file, else the installed
/// models/triceps_rajagopal2016.json) read for `params`, and the knee of every stride of
/// `loaded` into options.triceps; refuses (SettingError of `triceps`) strides without a knee,
/// naming the file and the missing column. Nothing with the lumped unit.
void applyTricepsInputs(const SweepModelChoices& choices, const InputOptions::Loaded& loaded,
                        const ModelParams& params, const Context& context, SweepOptions& options);
/// The options that give `choices`, those that differ from the defaults only, each " --opt VALUE"
/// (what a batch records of the sweep its trials run).
std::string sweepModelArguments(const SweepModelChoices& choices);
/// `--device-mass KG` (§13.4) on a subcommand, stored in `mass`: finite, 0 to
/// kMaxDeviceMassPerLeg kg per leg, its default shown.
void addDeviceMassOption(CLI::App& app, double& mass);
/// The check of --device-mass's text (a number of kg, 0 to kMaxDeviceMassPerLeg); validate's
/// `--device-mass from-study|KG` uses it for the number.
CLI::Validator deviceMassValidator();
/// Names what the program is doing, for the out-of-memory message (exit 4). Per thread: each
/// worker of a batch names its own stage.
void setStage(const std::string& stage);
/// the stage this thread last set ("starting" before any)
const std::string& stage();

/// Before computing: checks that `out` may be written (io/AtomicDirectory.h: new, empty or a
/// result of exotendon, and holding none of `inputs`); returns it resolved (absolute, a symlink
/// replaced by its target), the path to write to. Throws InputError.
std::string checkOutputFolder(const std::string& out, const std::string& kind,
                              const std::vector<std::string>& inputs);

/// Checks of numeric options on the raw text, before CLI11 converts it (which lets `nan` through
/// CLI::PositiveNumber and wraps `-1` into a huge unsigned count): each refuses NaN, infinities,
/// overflow and text that is not a number, naming the option (exit 2).
/// a finite number > 0
CLI::Validator positiveNumber();
/// a finite number >= 0
CLI::Validator nonNegativeNumber();
/// a whole number in [min, max], digits only (no sign)
CLI::Validator wholeNumber(unsigned long long min, unsigned long long max);

/// The tolerances the forward round trip tolerates (docs/forward.md "Choosing the tolerances",
/// measured against rtol 1e-10 on the default stride; issue 31): the largest change of a §7
/// summary quantity stays below the summary round trip's 1 % up to rtol 1e-4 prescribed (8.9e-3)
/// and 1e-5 free (5.0e-3), and up to atol 1e-6 either way (1.7e-4 prescribed, 2.2e-3 free; free
/// atol 1e-5 gives 2.0e-2). Looser values changed results silently (prescribed rtol 1e-3: W_total
/// −24 %), so they are refused. Below 1e-14 a relative tolerance near the unit roundoff, about
/// 1e-15, cannot be met.
inline constexpr double kMinRelativeTolerance = 1e-14, kMaxRelativeTolerance = 1e-4;
/// the largest --rtol of the free ankle (ForwardMode::Free)
inline constexpr double kMaxRelativeToleranceFree = 1e-5;
/// the largest --atol (the states L_CE/L_CE0, a, θ [rad], θ̇ [rad/s] are of order 1)
inline constexpr double kMaxAbsoluteTolerance = 1e-6;
/// a finite number > 0 and <= kMaxAbsoluteTolerance (--atol)
CLI::Validator absoluteTolerance();
/// a finite number in [kMinRelativeTolerance, kMaxRelativeTolerance] (--rtol)
CLI::Validator relativeTolerance();

/// The largest --resample accepted (points per stride).
inline constexpr unsigned long long kMaxResample = 1000000;

/// Refuses a run whose time series would not fit the memory budget (--max-memory or half the
/// physical memory): `samples` summed over the strides, at `conditions` stiffnesses × repeats,
/// `seriesPerCondition` series at each (seriesPerStiffness).
void checkSeriesMemory(const InputOptions& in, const std::vector<Stride>& strides,
                       std::size_t conditions, const std::string& what,
                       std::size_t seriesPerCondition = 1);
/// The series a sweep with `options` holds at each stiffness of a stride: 1, or 3 with
/// `--triceps split` and the series kept (the lumped unit's and both units').
std::size_t seriesPerStiffness(const SweepOptions& options);
/// The samples of `strides`, summed (what the memory estimates count).
std::uint64_t sampleCount(const std::vector<Stride>& strides);
/// The budget of `in` (--max-memory, or half the physical memory).
MemoryBudget memoryBudgetOf(const InputOptions& in);

/// This program's option for a library parameter named in a SettingError or a warning
/// (core/Errors.h), e.g. "resample" → "--resample"; an unknown name is returned as it is.
std::string optionName(const std::string& parameter);

/// "warning: …" lines on stderr (or `out`), parameters named by their options.
void printWarnings(const Warnings& warnings);
void printWarnings(const Warnings& warnings, std::ostream& out);

/// Makes the figures of the output folder `outDir` with the script of its kind (plotScriptOf:
/// sweep, forward, design, calibrate, ...); a missing plotting dependency is reported on stderr
/// and is not an error (the numerical outputs stand). Returns true if made. `svg`: SVGs besides
/// the PNGs (--svg).
bool reportPlots(const std::string& outDir, const Context& context, bool svg);

/// The flag --svg of a command that draws figures (the default: PNG only).
void addSvgFlag(CLI::App* cli, bool& svg);

/// A plot outcome's message for this program's user: its parameters as options, a failure
/// prefixed "exotendon plot: " (report/Plot.h).
std::string plotMessage(const PlotOutcome& outcome);

Command addInfoCommand(CLI::App& app, const Context& context);
Command addSweepCommand(CLI::App& app, const Context& context);
Command addForwardCommand(CLI::App& app, const Context& context);
Command addPlotCommand(CLI::App& app, const Context& context);
Command addCalibrateCommand(CLI::App& app, const Context& context);
Command addBatchCommand(CLI::App& app, const Context& context);
Command addMergeCommand(CLI::App& app, const Context& context);
Command addUncertaintyCommand(CLI::App& app, const Context& context);
/// `exotendon merge` of the shard folders of an uncertainty run (`uncertainty --shard`).
int mergeUncertainty(const std::vector<std::string>& dirs, const std::string& out, bool noPlots,
                     bool svg, const Context& context);
Command addDesignCommand(CLI::App& app, const Context& context);
Command addValidateCommand(CLI::App& app, const Context& context);

}  // namespace exotendon::app
