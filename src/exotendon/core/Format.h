#pragma once
/// @file
/// printf-style formatting of one number for messages and reports, e.g.
/// `formatValue("%.3f", 0.1234)` → "0.123". The format must consume exactly one double.

#include <cstdio>
#include <string>

namespace exotendon {

/// `value` formatted by `format` (one double conversion; at most 63 characters).
inline std::string formatValue(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

}  // namespace exotendon
