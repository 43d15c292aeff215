#include "exotendon/io/MemoryBudget.h"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Text.h"
#include "exotendon/io/Table.h"

namespace exotendon {

MemoryBudget::MemoryBudget() {
    const std::uint64_t physical = physicalMemory();
    if (physical == 0) {
        bytes_ = 4ULL << 30;
        origin_ = "the default 4 GiB (physical memory unknown)";
    } else {
        bytes_ = physical / 2;
        origin_ = "half of the " + format(physical) + " of physical memory";
    }
}

MemoryBudget::MemoryBudget(std::uint64_t bytes, std::string origin)
    : bytes_(bytes), origin_(std::move(origin)) {}

std::uint64_t MemoryBudget::physicalMemory() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
    if (pages <= 0 || size <= 0) return 0;
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size);
}

std::uint64_t MemoryBudget::seriesBytes(std::uint64_t samples, std::uint64_t conditions) {
    const double bytes = static_cast<double>(samples) * static_cast<double>(conditions) *
                             static_cast<double>(kSeriesVectors * sizeof(double)) +
                         static_cast<double>(kBaseBytes);
    if (bytes >= 1.8e19) return std::numeric_limits<std::uint64_t>::max();
    return static_cast<std::uint64_t>(bytes);
}

std::string MemoryBudget::format(std::uint64_t bytes) {
    const double b = static_cast<double>(bytes);
    if (b >= 1e18) return formatValue("%.3g", b) + " bytes";
    if (b >= 1e9) return formatValue("%.1f", b / 1e9) + " GB";
    if (b >= 1e6) return formatValue("%.1f", b / 1e6) + " MB";
    return formatValue("%.0f", b) + " bytes";
}

MemoryBudget MemoryBudget::parse(const std::string& raw, const std::string& option) {
    const std::string text = trim(raw);
    const std::string expected = "a size such as 8G, 512M or 2000000000 (bytes)";
    if (text.empty()) throw InputError(option + ": empty value; expected " + expected);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    std::string unit(end);
    for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (end == text.c_str() || errno == ERANGE || !std::isfinite(value))
        throw InputError(option + ": '" + text + "' is not a size; expected " + expected);
    if (unit == "B" || unit == "IB") unit.clear();
    if (unit.size() >= 2 && unit.back() == 'B') unit.pop_back();  // GB, GIB
    if (unit.size() == 2 && unit.back() == 'I') unit.pop_back();  // GI
    double factor = 1;
    if (unit == "K")
        factor = 1024.0;
    else if (unit == "M")
        factor = 1024.0 * 1024;
    else if (unit == "G")
        factor = 1024.0 * 1024 * 1024;
    else if (unit == "T")
        factor = 1024.0 * 1024 * 1024 * 1024;
    else if (!unit.empty())
        throw InputError(option + ": unknown unit '" + std::string(end) + "' in '" + text +
                         "'; expected " + expected);
    const double bytes = value * factor;
    if (!(bytes > 0))
        throw InputError(option + ": '" + text + "' must be a positive size; expected " + expected);
    if (bytes >= 1.8e19) throw InputError(option + ": '" + text + "' is too large");
    return MemoryBudget(static_cast<std::uint64_t>(bytes), option + " " + text);
}

void MemoryBudget::check(std::uint64_t estimate, const std::string& what, const std::string& held,
                         const std::string& advice) const {
    if (estimate <= bytes_) return;
    throw SettingError("", "",
                       what + " would need about " + format(estimate) +
                           " of memory (estimated before starting: " + held +
                           "), above the budget of " + format(bytes_) + " (" + origin_ + "). " +
                           advice + ", or set {memoryBudget}");
}

}  // namespace exotendon
