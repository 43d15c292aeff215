#include "exotendon/io/OptionParsing.h"

#include <clocale>
#include <cmath>
#include <optional>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/NumberText.h"
#include "exotendon/core/Text.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/Table.h"

namespace exotendon {

namespace {
// A whole (trimmed) string as a finite number, or an InputError naming `option`.
double number(const std::string& raw, const std::string& option, const std::string& expected) {
    const std::string s = trim(raw);
    if (s.empty()) throw InputError(option + ": empty value; expected " + expected);
    if (const std::optional<double> v = finiteNumber(s)) return *v;
    if (!isDecimalNumber(s))
        throw InputError(option + ": '" + s +
                         "' is not a decimal number (hexadecimal is refused); expected " +
                         expected);
    throw InputError(option + ": '" + s + "' is not a finite number; expected " + expected);
}

// A grid `start:step:stop` or a comma list (parseValueGrid). `what` names one value in messages
// ("stiffness fraction"), `unit` follows a bound (" x K_SEE"), `expected` says what was expected.
std::vector<double> parseGrid(const std::string& text, const std::string& option,
                              const std::string& what, const std::string& unit,
                              const std::string& expected, double maxValue) {
    GridSyntax syntax;
    syntax.label = option;
    syntax.expected = expected;
    syntax.noun = "stiffnesses";
    syntax.number = [&](const std::string& s) { return number(s, option, expected); };
    // start and stop before the rounding of the range, which overflows near 1e296
    syntax.checkBound = [&](double v, const std::string& raw) {
        if (std::abs(v) > maxValue)
            throw InputError(option + ": " + trim(raw) + " is above the largest " + what + ", " +
                             formatNumber(maxValue) + unit);
    };
    const std::vector<double> grid = parseValueGrid(text, syntax);
    for (double v : grid) {
        if (v < 0)
            throw InputError(option + ": " + what + (what.back() == 's' ? "es" : "s") +
                             " must be >= 0 (got " + formatNumber(v) + ")");
        if (v > maxValue)
            throw InputError(option + ": " + what + " " + formatNumber(v) +
                             " is above the largest, " + formatNumber(maxValue) + unit);
    }
    return grid;
}
}  // namespace

std::vector<double> parseStiffnessGrid(const std::string& text, const std::string& option) {
    return parseGrid(text, option, "stiffness fraction", " x K_SEE",
                     "start:step:stop or a comma list of fractions of K_SEE >= 0",
                     kMaxStiffnessFraction);
}

std::vector<double> parseRotationalStiffnessGrid(const std::string& text,
                                                 const std::string& option) {
    return parseGrid(text, option, "rotational stiffness", " N m/rad",
                     "start:step:stop or a comma list of rotational stiffnesses >= 0 [N m/rad]",
                     kMaxRotationalStiffness);
}

ClutchEventSpec parseClutchEvent(const std::string& raw, const std::string& option) {
    const std::string expected =
        "a stride percentage (e.g. 10 or 10%), an angle (e.g. -2deg) or auto";
    std::string s = trim(raw);
    if (s == "auto") return {};
    auto endsWith = [&](const std::string& suffix) {
        return s.size() > suffix.size() &&
               s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (endsWith("deg")) {
        const double deg = number(s.substr(0, s.size() - 3), option, expected);
        if (std::abs(deg) > 90) throw InputError(option + ": angle " + s + " is outside +-90 deg");
        return {ClutchEventSpec::Kind::Angle, units::fromDegrees(deg)};
    }
    if (endsWith("%")) s.pop_back();
    const double pct = number(s, option, expected);
    if (pct < 0 || pct >= 100)
        throw InputError(option + ": stride percentage " + s + " is outside [0, 100)");
    return {ClutchEventSpec::Kind::Percent, pct};
}

void parseClutchEvents(const std::string& engage, const std::string& disengage,
                       ClutchOptions& clutch, const std::string& engageOption,
                       const std::string& disengageOption) {
    const ClutchEventSpec on = parseClutchEvent(engage, engageOption);
    const ClutchEventSpec off = parseClutchEvent(disengage, disengageOption);
    using Kind = ClutchEventSpec::Kind;
    if (on.kind == Kind::Percent && off.kind == Kind::Percent && !(off.value > on.value))
        throw InputError(disengageOption + " " + formatValue("%g", off.value) +
                         " % comes at or before " + engageOption + " " +
                         formatValue("%g", on.value) +
                         " %: the clutch would hold for no part of the stride (give a later " +
                         disengageOption + ", or auto)");
    clutch.engage = on;
    clutch.disengage = off;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
    std::vector<double> values;
    for (const std::string& part : splitAt(text, ','))
        values.push_back(number(part, option, "comma-separated numbers"));
    return values;
}

}  // namespace exotendon
