#pragma once
/// @file
/// The manifest of a batch run: a CSV file, one row per trial, naming the trial (`id`) and its
/// inputs with the meaning of the sweep's input options:
///
/// | column | meaning |
/// |---|---|
/// | `id` (required) | the trial's name: its folder `trials/<id>/`; letters, digits, `.`, `_`, `-`,
/// at most 64 characters, not starting with `.` nor ending in `.done.json`, unique when case is
/// ignored | | `stride` | one stride as CSV
/// (`--stride`); empty with no `kinematics`: the embedded default stride | | `kinematics`,
/// `moments` | inverse kinematics and dynamics files (`--kinematics`, `--moments`) | | `grf`,
/// `heel_strikes`, `periodic` | exactly one with `kinematics` (`--grf`, `--heel-strikes` as
/// `T1;T2;…`, `--periodic` as yes/no) | | `side`, `angle_column`, `moment_column`, `grf_column`,
/// `grf_threshold` | as the options of those names [N for the threshold] | | `resample` | points
/// per stride (0 = none) | | `mass` | subject mass [kg] (`--scale-to-mass`) | | `speed` | walking
/// speed [m/s] (`--speed`) | | `model` | model file, or `calibrate` (fit M_bio to the trial first,
/// as `sweep --calibrate`) |
///
/// Only `id` is required; every other column may be absent or empty (the sweep's default).
/// Paths are relative to the manifest's folder. Lines starting with `#` and blank lines are
/// skipped; cells may be quoted ("a,b" with "" for a quote). An unknown or duplicate column
/// fails the whole manifest; a bad cell fails its row only (ManifestRow::error), naming the
/// manifest, the line and the column.

#include <cstddef>
#include <string>
#include <vector>

namespace exotendon {

/// One trial's inputs, as its manifest row gives them (paths resolved against the manifest's
/// folder, absolute).
struct TrialSpec {
    std::string id;
    std::string stride;
    std::string kinematics, moments, grf, grfColumn;
    std::vector<double> heelStrikes;  ///< [s]
    bool periodic = false;
    std::string side = "r", angleColumn, momentColumn;
    double grfThreshold = 20;  ///< [N]
    std::size_t resample = 0;  ///< points per stride; 0 = the samples
    double mass = 0;           ///< subject mass [kg]; 0 = not scaled
    double speed = 0;          ///< walking speed [m/s]; 0 = unknown
    std::string model;         ///< model file; "" = the default rule
    bool calibrate = false;    ///< the model column says `calibrate`
    /// the files this trial reads (stride, kinematics, moments, grf, model), in that order
    std::vector<std::string> files() const;
};

/// A row of the manifest: its trial, or why it cannot run.
struct ManifestRow {
    std::size_t line = 0;   ///< 1-based line in the manifest
    std::size_t index = 0;  ///< 0-based position among the trial rows
    std::string id;         ///< as given (may be empty or invalid when error is set)
    TrialSpec spec;         ///< valid when error is empty
    std::string error;      ///< "<manifest>:<line>, column <name>: <what is wrong>", or ""
};

struct Manifest {
    std::string source;                ///< the manifest's path as given
    std::vector<std::string> columns;  ///< header, in file order
    std::vector<ManifestRow> rows;     ///< trial rows in file order
};

/// The columns a manifest may have, in documentation order.
const std::vector<std::string>& manifestColumns();

/// Parses manifest text; `source` names it in messages, `baseDir` resolves relative paths.
/// Throws InputError for a fault of the whole file (empty, no `id` column, unknown or duplicate
/// column, a quote left open); row faults are recorded in the row. Whether files exist is checked
/// here (a row naming a missing file fails with the column).
Manifest parseManifestText(const std::string& text, const std::string& source,
                           const std::string& baseDir);

/// Reads and parses the manifest file `path` (relative paths against its folder).
Manifest readManifest(const std::string& path);

/// The command line of `exotendon sweep` that runs this trial as the batch does (its inputs, then
/// `options`: the batch's sweep options, e.g. "--stiffness 0:0.1:1"); paths quoted for a POSIX
/// shell where needed. It names the trial in its summary.json and its batch record.
std::string trialCommand(const TrialSpec& spec, const std::string& options);

/// `word` quoted for a POSIX shell ('…') unless it is made of safe characters only.
std::string shellWord(const std::string& word);

/// Splits one CSV line into cells: commas separate, a cell in double quotes may hold commas and
/// doubled quotes. Throws InputError(source, line, "", …) for an unclosed quote.
std::vector<std::string> splitCsvLine(const std::string& line, const std::string& source,
                                      std::size_t lineNumber);

/// `cell` quoted for a CSV file when it holds a comma, quote or line break.
std::string csvCell(const std::string& cell);

}  // namespace exotendon
