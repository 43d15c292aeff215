// Checks the program makes before it computes: the output folder, the stage named when memory
// runs out.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "Commands.h"
#include "exotendon/batch/Manifest.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/NumberText.h"
#include "exotendon/core/Text.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/MemoryBudget.h"
#include "exotendon/io/Table.h"
#include "exotendon/sweep/Sweep.h"

namespace exotendon::app {

namespace {
std::string& currentStage() {
    thread_local std::string s = "starting";
    return s;
}
}  // namespace

void setStage(const std::string& stage) { currentStage() = stage; }

const std::string& stage() { return currentStage(); }

std::string canonicalCommand(const Context& context, const std::vector<std::string>& dropped,
                             const std::vector<std::string>& droppedFlags) {
    auto in = [](const std::vector<std::string>& list, const std::string& word) {
        return std::find(list.begin(), list.end(), word) != list.end();
    };
    std::string command = "exotendon";
    for (std::size_t i = 0; i < context.args.size(); ++i) {
        const std::string& a = context.args[i];
        if (in(droppedFlags, a)) continue;
        if (in(dropped, a)) {
            ++i;  // and its value
            continue;
        }
        const std::size_t eq = a.find('=');
        if (eq != std::string::npos && in(dropped, a.substr(0, eq))) continue;
        command += " " + shellWord(a);
    }
    return command;
}

std::string checkOutputFolder(const std::string& out, const std::string& kind,
                              const std::vector<std::string>& inputs) {
    AtomicDirectory::Spec spec;
    spec.kind = kind;
    spec.inputs = inputs;
    const std::string resolved = AtomicDirectory::check(out, spec).string();
    std::string from;
    for (const std::string& f : inputs)
        if (!f.empty()) from += (from.empty() ? " from " : ", ") + f;
    setStage("computing (" + kind + ")" + from);
    return resolved;
}

namespace {
/// "" if `text` is a finite number (stored in `value`), else why not
std::string finiteNumber(const std::string& raw, double& value) {
    const std::string text = trim(raw);
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) return "'" + raw + "' is not a number";
    if (std::isnan(value)) return "'" + raw + "' is not a number (NaN is refused)";
    if (errno == ERANGE && std::abs(value) > 1) return "'" + raw + "' is too large (overflow)";
    if (!std::isfinite(value)) return "'" + raw + "' is infinite; a finite number is needed";
    if (!isDecimalNumber(text))
        return "'" + raw + "' is not a decimal number (hexadecimal is refused)";
    return "";
}
}  // namespace

CLI::Validator positiveNumber() {
    return CLI::Validator(
        [](std::string& text) {
            double v = 0;
            const std::string why = finiteNumber(text, v);
            if (!why.empty()) return why;
            return v > 0 ? std::string() : "'" + text + "' must be > 0";
        },
        "> 0", "POSITIVE");
}

CLI::Validator nonNegativeNumber() {
    return CLI::Validator(
        [](std::string& text) {
            double v = 0;
            const std::string why = finiteNumber(text, v);
            if (!why.empty()) return why;
            return v >= 0 ? std::string() : "'" + text + "' must be >= 0";
        },
        ">= 0", "NONNEGATIVE");
}

CLI::Validator deviceMassValidator() {
    return CLI::Validator(
        [](std::string& text) {
            double v = 0;
            const std::string why = finiteNumber(text, v);
            if (!why.empty()) return why;
            if (v >= 0 && v <= kMaxDeviceMassPerLeg) return std::string();
            return "'" + text + "' kg per leg is outside 0 to " +
                   formatValue("%g", kMaxDeviceMassPerLeg) +
                   " kg (the largest foot load of the added-mass coefficient's source, "
                   "docs/model.md §13.4; a mass in grams is not one in kg)";
        },
        "0 to " + formatValue("%g", kMaxDeviceMassPerLeg), "KG");
}

CLI::Validator relativeTolerance() {
    return CLI::Validator(
        [](std::string& text) {
            double v = 0;
            const std::string why = finiteNumber(text, v);
            if (!why.empty()) return why;
            if (v >= kMinRelativeTolerance && v <= kMaxRelativeTolerance) return std::string();
            return "'" + text + "' is outside " + formatValue("%g", kMinRelativeTolerance) +
                   " to " + formatValue("%g", kMaxRelativeTolerance) +
                   (v > kMaxRelativeTolerance
                        ? " (looser tolerances change the results by more than the round trip's "
                          "1 %: docs/forward.md, Choosing the tolerances; the default is 1e-6)"
                        : " (a relative tolerance near the unit roundoff, 1e-15, cannot be met)");
        },
        "RTOL", "RTOL");
}

CLI::Validator absoluteTolerance() {
    return CLI::Validator(
        [](std::string& text) {
            double v = 0;
            const std::string why = finiteNumber(text, v);
            if (!why.empty()) return why;
            if (v > 0 && v <= kMaxAbsoluteTolerance) return std::string();
            return "'" + text + "' is outside (0, " + formatValue("%g", kMaxAbsoluteTolerance) +
                   "] (the absolute tolerance applies to states of order 1: L_CE/L_CE0, a, "
                   "theta [rad]; looser changes the results by more than the round trip's 1 %: "
                   "docs/forward.md, Choosing the tolerances; the default is 1e-8)";
        },
        "ATOL", "ATOL");
}

CLI::Validator wholeNumber(unsigned long long min, unsigned long long max) {
    const std::string range = std::to_string(min) + " to " + std::to_string(max);
    return CLI::Validator(
        [min, max, range](std::string& raw) {
            const std::string text = trim(raw);
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
                return "'" + raw + "' is not a whole number (" + range + ")";
            errno = 0;
            const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
            if (errno == ERANGE || v < min || v > max) return "'" + raw + "' is outside " + range;
            return std::string();
        },
        range, "WHOLE");
}

std::uint64_t sampleCount(const std::vector<Stride>& strides) {
    std::uint64_t samples = 0;
    for (const Stride& s : strides) samples += s.size();
    return samples;
}

MemoryBudget memoryBudgetOf(const InputOptions& in) {
    return in.maxMemory.empty() ? MemoryBudget()
                                : MemoryBudget::parse(in.maxMemory, "--max-memory");
}

std::size_t seriesPerStiffness(const SweepOptions& options) {
    // sweepTriceps keeps each unit's series (a StrideSeries and the knee's three vectors, within
    // kSeriesVectors) beside the lumped unit's
    return options.triceps.split && options.keepSeries ? 3 : 1;
}

void checkSeriesMemory(const InputOptions& in, const std::vector<Stride>& strides,
                       std::size_t conditions, const std::string& what,
                       std::size_t seriesPerCondition) {
    const MemoryBudget budget = memoryBudgetOf(in);
    const std::uint64_t samples = sampleCount(strides);
    const std::string each =
        seriesPerCondition > 1
            ? ", " + std::to_string(seriesPerCondition) +
                  " series each: the lumped unit's, the soleus's and the gastrocnemius's"
            : "";
    budget.check(MemoryBudget::seriesBytes(samples, conditions * seriesPerCondition),
                 what + " (" + std::to_string(strides.size()) + " stride(s), " +
                     std::to_string(samples) + " samples, " + std::to_string(conditions) +
                     " conditions" + each + ")");
}

}  // namespace exotendon::app
