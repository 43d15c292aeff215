#pragma once
/// @file
/// Figures and report of a sweep output folder (§10): runs scripts/plot_sweep.py with a
/// Python interpreter that has matplotlib. The script writes `<outDir>/figures/*.png` (and *.svg
/// when asked for; all or none) and `<outDir>/report.html`; the numerical outputs are never
/// touched, so a missing interpreter or matplotlib is reported (ok = false) and is not an error of
/// the sweep.

#include <string>

namespace exotendon {

/// Interpreter used when neither the caller nor $EXOTENDON_PYTHON names another: Debian's,
/// which has python3-matplotlib.
inline const std::string kDefaultPython = "/usr/bin/python3";

/// Exit code of plot_sweep.py when matplotlib (or numpy) cannot be imported.
inline constexpr int kPlotMissingDependencyExit = 3;

/// What became of one plotting run.
struct PlotOutcome {
    bool ok = false;    ///< figures and report written
    int exitCode = -1;  ///< the script's exit code; -1 if it was not started; 128 + signal
    /// one line for the user: what was written, or what went wrong (without a program's name;
    /// parameters as `{name}` placeholders: core/Errors.h renderParameterNames)
    std::string message;
};

/// The program's exit code for a failed `outcome` (docs/robustness.md, *Exit codes*): 2 a folder
/// the script cannot or may not plot (refused before it ran, or its own exit code 2), 5 no plotting
/// dependency (the interpreter or the script could not be run, or matplotlib is missing),
/// 128 + N the script was killed by signal N, 1 the script failed otherwise (a full disk, a bug).
int plotExitCode(const PlotOutcome& outcome);

/// "matplotlib is not available for <python> (install python3-matplotlib)"
std::string missingMatplotlibMessage(const std::string& python);

/// The interpreter actually used: $EXOTENDON_PYTHON when set and not empty, else `python`.
std::string plotPython(const std::string& python = kDefaultPython);

/// Runs `<interpreter> <scriptPath> --quiet-missing-deps [--svg] -- <outDir>` (posix_spawnp, no
/// shell: any characters in the paths are fine; a name without '/' is looked up in PATH), waits
/// for it and lets its stdout/stderr through. The interpreter is plotPython(python); `svg` adds
/// --svg (each figure as SVG too; without it PNG only).
///   ok = true                  exit code 0;
///   missing interpreter        ok = false, exitCode -1, message = missingMatplotlibMessage(...)
///                              followed by why it could not be started;
///   matplotlib missing         ok = false, exitCode 3, message = missingMatplotlibMessage(...);
///   missing script             ok = false, exitCode -1, message names the path;
///   any other failure          ok = false, the script's exit code (2: not a sweep folder; its
///                              own message is already on stderr), message says figures were
///                              not made.
/// Before the script runs, the folder is checked (exitCode 2, the script not started, nothing
/// changed, message naming the folder and what to do): `figures/` (and `report.html`, where the
/// folder's manifest lists it as added later) may hold only files the program recorded in
/// `.exotendon-additions.json` (a file of the user's there is refused, as a foreign file at the
/// top of a result folder is), and a batch folder must have its population.csv (an interrupted
/// or running batch has none). After a successful run the files written are recorded
/// (AtomicDirectory::recordAdditions).
/// Never throws for these conditions (std::bad_alloc aside).
PlotOutcome makePlots(const std::string& outDir, const std::string& scriptPath,
                      const std::string& python = kDefaultPython, bool svg = false);

/// The plotting script of an output folder of the program, chosen by what the folder holds
/// (relative to the installation, for findResource):
///   optimum.json                          exotendon design       scripts/plot_design.py
///   validation.json                       exotendon validate     scripts/plot_validation.py
///   uncertainty.json                      exotendon uncertainty  scripts/plot_uncertainty.py
///   population.csv                        exotendon batch/merge  scripts/plot_population.py
///   calibration.json, no summary.csv      exotendon calibrate    scripts/plot_calibration.py
///   anything else (sweep, forward)                               scripts/plot_sweep.py
/// (a sweep with --calibrate also holds calibration.json, beside its summary.csv). The script
/// itself checks the folder and refuses one that is not of its kind (exit code 2).
std::string plotScriptOf(const std::string& outDir);

/// Path of scripts/plot_sweep.py found by findResource (throws InputError listing the places
/// searched when none has it). `argv0` is the program's argv[0] (may be empty).
std::string defaultPlotScript(const std::string& argv0);

}  // namespace exotendon
