#include "exotendon/core/NumberText.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "exotendon/core/Errors.h"

namespace exotendon {

bool isDecimalNumber(const std::string& s) {
    // strtod's only notation besides decimal, inf and nan: hexadecimal, always with an x
    return s.find_first_of("xX") == std::string::npos;
}

std::optional<double> finiteNumber(const std::string& s) {
    if (s.empty() || !isDecimalNumber(s)) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::vector<std::string> splitAt(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i)
        if (i == s.size() || s[i] == sep)
            parts.push_back(s.substr(start, i - start)), start = i + 1;
    return parts;
}

std::vector<double> parseValueGrid(const std::string& text, const GridSyntax& syntax) {
    const std::string& label = syntax.label;
    std::vector<double> values;
    if (text.find(':') != std::string::npos) {
        const std::vector<std::string> p = splitAt(text, ':');
        if (p.size() != 3)
            throw InputError(label + ": '" + text + "': expected " + syntax.expected);
        const double start = syntax.number(p[0]), step = syntax.number(p[1]),
                     stop = syntax.number(p[2]);
        if (!(step > 0)) throw InputError(label + ": the step must be > 0 (got " + p[1] + ")");
        if (syntax.checkBound) {
            syntax.checkBound(start, p[0]);
            syntax.checkBound(stop, p[2]);
        }
        if (stop < start)
            throw InputError(label + ": stop (" + p[2] + ") is below start (" + p[0] + ")");
        const double count = std::floor((stop - start) / step + 1e-9) + 1;
        if (!(count <= static_cast<double>(kMaxGridValues)))
            throw InputError(label + ": more than " + std::to_string(kMaxGridValues) + " " +
                             syntax.noun);
        for (int i = 0; i < static_cast<int>(count); ++i)
            values.push_back(std::round((start + step * i) * 1e12) / 1e12 + 0.0);
    } else {
        for (const std::string& part : splitAt(text, ','))
            values.push_back(syntax.number(part) + 0.0);
    }
    return values;
}

}  // namespace exotendon
