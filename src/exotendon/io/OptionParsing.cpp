#include "exotendon/io/OptionParsing.h"

#include <cerrno>
#include <clocale>
#include <cmath>
#include <cstdlib>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/Table.h"

namespace exotendon {

namespace {
// A whole (trimmed) string as a finite number, or an InputError naming `option`.
double number(const std::string& raw, const std::string& option, const std::string& expected) {
    const std::string s = detail::trim(raw);
    if (s.empty()) throw InputError(option + ": empty value; expected " + expected);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
        throw InputError(option + ": '" + s + "' is not a finite number; expected " + expected);
    return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i)
        if (i == s.size() || s[i] == sep)
            parts.push_back(s.substr(start, i - start)), start = i + 1;
    return parts;
}
}  // namespace

std::vector<double> parseStiffnessGrid(const std::string& text, const std::string& option) {
    const std::string expected = "start:step:stop or a comma list of fractions of K_SEE >= 0";
    std::vector<double> grid;
    if (text.find(':') != std::string::npos) {
        const std::vector<std::string> p = split(text, ':');
        if (p.size() != 3) throw InputError(option + ": '" + text + "': expected " + expected);
        const double start = number(p[0], option, expected), step = number(p[1], option, expected),
                     stop = number(p[2], option, expected);
        if (!(step > 0)) throw InputError(option + ": the step must be > 0 (got " + p[1] + ")");
        for (double v : {start, stop})  // before the rounding below, which overflows near 1e296
            if (std::abs(v) > kMaxStiffnessFraction)
                throw InputError(option + ": " + detail::trim(v == start ? p[0] : p[2]) +
                                 " is above the largest stiffness fraction, " +
                                 formatNumber(kMaxStiffnessFraction) + " x K_SEE");
        if (stop < start)
            throw InputError(option + ": stop (" + p[2] + ") is below start (" + p[0] + ")");
        const double count = std::floor((stop - start) / step + 1e-9) + 1;
        if (count > 100001) throw InputError(option + ": more than 100001 stiffnesses");
        // Rounded to 12 decimals so that 0:0.1:1 gives 0.3, not 0.30000000000000004.
        for (int i = 0; i < static_cast<int>(count); ++i)
            grid.push_back(std::round((start + step * i) * 1e12) / 1e12);
    } else {
        for (const std::string& part : split(text, ','))
            grid.push_back(number(part, option, expected));
    }
    for (double& v : grid) {
        if (v < 0)
            throw InputError(option + ": stiffness fractions must be >= 0 (got " + formatNumber(v) +
                             ")");
        if (v > kMaxStiffnessFraction)
            throw InputError(option + ": stiffness fraction " + formatNumber(v) +
                             " is above the largest, " + formatNumber(kMaxStiffnessFraction) +
                             " x K_SEE");
        v += 0.0;  // -0 -> +0
    }
    return grid;
}

ClutchEventSpec parseClutchEvent(const std::string& raw, const std::string& option) {
    const std::string expected =
        "a stride percentage (e.g. 10 or 10%), an angle (e.g. -2deg) or auto";
    std::string s = detail::trim(raw);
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

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
    std::vector<double> values;
    for (const std::string& part : split(text, ','))
        values.push_back(number(part, option, "comma-separated numbers"));
    return values;
}

}  // namespace exotendon
