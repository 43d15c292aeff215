#pragma once
/// @file
/// Numbers and lists of numbers in text, as the options and design maps write them: a whole
/// string as a finite number, a text split at a separator, and a grid `start:step:stop` or
/// `v1,v2,...` (the stiffness grids of §5, the mapped design dimensions of §11). The callers
/// trim and name what they read: every message starts with the option or field they pass.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace exotendon {

/// true if `s` is written in decimal: std::strtod also reads hexadecimal ("0x10" = 16, "0x1p4"),
/// which no option or field of the program means.
bool isDecimalNumber(const std::string& s);

/// The whole of `s` (no surrounding space) as a finite decimal double read by std::strtod, or
/// nothing when `s` is empty, has anything else, is hexadecimal or is out of range.
std::optional<double> finiteNumber(const std::string& s);

/// The parts of `s` between the separators `sep` (n separators give n + 1 parts; empty ones
/// are kept).
std::vector<std::string> splitAt(const std::string& s, char sep);

/// The most values a grid range may give.
inline constexpr std::size_t kMaxGridValues = 100001;

/// How parseValueGrid reads a grid and names it in messages.
struct GridSyntax {
    /// opens every message: the option or field, e.g. "--stiffness" or "--map k"
    std::string label;
    /// what the text should be, after "expected " when a range has not three parts
    std::string expected;
    /// the values in "more than 100001 <noun>", e.g. "stiffnesses"
    std::string noun;
    /// one value from its text (trimming and messages are the caller's); throws InputError
    std::function<double(const std::string&)> number;
    /// if set, called on a range's start and stop (value, text) before it is expanded; may
    /// throw
    std::function<void(double, const std::string&)> checkBound;
};

/// The values of `text`. `start:step:stop` gives start, start + step, ... up to stop
/// (inclusive within 1e-9·step, each rounded to 12 decimals so that 0:0.1:1 gives 0.3), and
/// needs step > 0, stop ≥ start and at most kMaxGridValues values; any other text is a comma
/// list, in the order written. -0 becomes +0. Throws InputError opening with `syntax.label`.
std::vector<double> parseValueGrid(const std::string& text, const GridSyntax& syntax);

}  // namespace exotendon
