#pragma once
/// @file
/// The two ways numbers become text. Every file the program writes uses formatNumber (the
/// shortest text that reads back as exactly the value, so outputs round-trip bit for bit);
/// messages and human summaries use printf-style formatValue, e.g.
/// `formatValue("%.3f", 0.1234)` → "0.123" (the format must consume exactly one double).

#include <array>
#include <charconv>
#include <cstdio>
#include <string>

namespace exotendon {

/// `value` formatted by `format` (one double conversion; at most 63 characters).
inline std::string formatValue(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

/// Shortest text that reads back as exactly `value` (std::to_chars; "nan", "inf" for those —
/// the writers refuse non-finite values before they get here).
inline std::string formatNumber(double value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

}  // namespace exotendon
