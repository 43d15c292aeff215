#include "exotendon/report/Plot.h"

#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/Resources.h"

extern char** environ;

namespace exotendon {

std::string missingMatplotlibMessage(const std::string& python) {
    return "matplotlib is not available for " + python + " (install python3-matplotlib)";
}

std::string plotPython(const std::string& python) {
    const char* env = std::getenv("EXOTENDON_PYTHON");
    if (env != nullptr && *env != '\0') return env;
    return python.empty() ? kDefaultPython : python;
}

namespace {

/// The names the plot scripts write that `outDir`'s manifest lists as added later.
std::vector<std::string> plotNames(const AtomicDirectory::Recorded& recorded) {
    std::vector<std::string> names;
    for (const std::string& n : recorded.addedLater)
        if (n == "figures" || n == "report.html") names.push_back(n);
    return names;
}

/// "" if the plot script may replace the figures of `outDir`, else why not (exit code 2).
std::string refusal(const std::string& outDir, const AtomicDirectory::Recorded& recorded) {
    std::error_code ec;
    if (recorded.kind == "batch" &&
        !std::filesystem::is_regular_file(std::filesystem::path(outDir) / "population.csv", ec))
        return "" + outDir +
               ": the batch in this folder has not finished (it has no population.csv: a run was "
               "interrupted, or one is still going); run the same exotendon batch command with "
               "{out} " +
               outDir + " again to finish it, then plot";
    std::string foreign;
    try {
        foreign = AtomicDirectory::firstUnrecordedAddition(outDir, plotNames(recorded));
    } catch (const std::exception& e) {
        return std::string("") + e.what();
    }
    if (foreign.empty()) return "";
    return "" + outDir + ": refusing to replace the figures: '" + foreign +
           "' is not one of the files exotendon wrote there (" + AtomicDirectory::kAdditions +
           " does not list it). Nothing was changed; move it out of " + outDir +
           " (or delete it) and run again." +
           AtomicDirectory::unrecordedAdditionsNote(outDir, foreign);
}

}  // namespace

PlotOutcome makePlots(const std::string& outDir, const std::string& scriptPath,
                      const std::string& python, bool svg) {
    const std::string interpreter = plotPython(python);
    PlotOutcome outcome;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(scriptPath, ec)) {
        outcome.message = "plot script not found: " + scriptPath;
        return outcome;
    }
    const AtomicDirectory::Recorded recorded = AtomicDirectory::recorded(outDir);
    outcome.message = refusal(outDir, recorded);
    if (!outcome.message.empty()) {
        outcome.exitCode = 2;
        return outcome;
    }

    std::vector<std::string> args = {interpreter, scriptPath, "--quiet-missing-deps"};
    if (svg) args.push_back("--svg");
    args.insert(args.end(), {"--", outDir});
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);

    pid_t pid = 0;
    const int spawnError =
        ::posix_spawnp(&pid, interpreter.c_str(), nullptr, nullptr, argv.data(), environ);
    if (spawnError != 0) {
        outcome.message = missingMatplotlibMessage(interpreter) + ": cannot run " + interpreter +
                          ": " + std::strerror(spawnError);
        return outcome;
    }

    int status = 0;
    pid_t waited = 0;
    do {
        waited = ::waitpid(pid, &status, 0);
    } while (waited == -1 && errno == EINTR);
    if (waited == -1) {
        outcome.message = std::string("cannot wait for the plot script: ") + std::strerror(errno);
        return outcome;
    }

    if (WIFEXITED(status)) {
        outcome.exitCode = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        outcome.exitCode = 128 + WTERMSIG(status);
    }
    // posix_spawnp of glibc reports a failed exec as an error above; other C libraries let the
    // child exit with 127 instead.
    if (outcome.exitCode == 127) {
        outcome.message = missingMatplotlibMessage(interpreter) + ": cannot run " + interpreter;
        return outcome;
    }
    if (outcome.exitCode == 0) {
        outcome.ok = true;
        const std::filesystem::path dir(outDir);
        outcome.message = "figures: " + (dir / "figures").string();
        std::error_code ec;  // every script writes a report (scripts/report_page.py)
        if (std::filesystem::is_regular_file(dir / "report.html", ec))
            outcome.message += ", report: " + (dir / "report.html").string();
        try {  // the figures are the program's: a later run may replace them
            AtomicDirectory::recordAdditions(dir, plotNames(recorded));
        } catch (const std::exception& e) {  // InputError, or a folder that cannot be listed
            outcome.message += std::string(" (warning: ") + e.what() +
                               "; a later run will refuse to replace these figures)";
        }
    } else if (outcome.exitCode == kPlotMissingDependencyExit) {
        outcome.message = missingMatplotlibMessage(interpreter);
    } else if (WIFSIGNALED(status)) {
        outcome.message = "the plot script was killed by signal " +
                          std::to_string(WTERMSIG(status)) + "; figures not made";
    } else {
        outcome.message = "figures not made (" + scriptPath + " exited with code " +
                          std::to_string(outcome.exitCode) + ")";
    }
    return outcome;
}

int plotExitCode(const PlotOutcome& outcome) {
    if (outcome.ok) return 0;
    if (outcome.exitCode == 2) return 2;
    if (outcome.exitCode == -1 || outcome.exitCode == 127 ||
        outcome.exitCode == kPlotMissingDependencyExit)
        return 5;
    if (outcome.exitCode > 128) return outcome.exitCode;
    return 1;
}

std::string plotScriptOf(const std::string& outDir) {
    namespace fs = std::filesystem;
    auto has = [&](const char* name) {
        std::error_code ec;
        return fs::is_regular_file(fs::path(outDir) / name, ec);
    };
    if (has("optimum.json")) return "scripts/plot_design.py";
    if (has("validation.json")) return "scripts/plot_validation.py";
    if (has("uncertainty.json")) return "scripts/plot_uncertainty.py";
    if (has("population.csv")) return "scripts/plot_population.py";
    if (has("calibration.json") && !has("summary.csv")) return "scripts/plot_calibration.py";
    return "scripts/plot_sweep.py";
}

std::string defaultPlotScript(const std::string& argv0) {
    return findResource("scripts/plot_sweep.py", argv0);
}

}  // namespace exotendon
