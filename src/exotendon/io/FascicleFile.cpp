#include "exotendon/io/FascicleFile.h"

#include <algorithm>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/io/Table.h"

namespace exotendon {

FascicleSeries loadFascicleSeries(const std::string& path, const std::string& column,
                                  bool normalized) {
    const Table t = readTable(path);
    FascicleSeries f;
    f.source = path;
    f.column = column;
    f.normalized = normalized;
    f.time = t.time();
    f.value = t.column(column);
    for (std::size_t i = 0; i < f.value.size(); ++i)
        if (!(f.value[i] > 0))
            throw InputError(path, 0, column,
                             "fascicle lengths must be > 0 (row " + std::to_string(i + 1) + ")");
    std::vector<double> sorted = f.value;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    // what values of another unit look like (issue 31: millimetres were told to give
    // {fascicleNormalized}, which then refused them, and percentages were called millimetres)
    const std::string largeValues =
        "the values look like millimetres (fascicles are 20-100 mm: divide by 1000) or a percent "
        "of L_CE0 (50-150 %: divide by 100 and give {fascicleNormalized})";
    if (!normalized && median > 0.3)
        throw SettingError("", "",
                           "column " + column + ": median " + formatValue("%.4g", median) +
                               " is not a fascicle length in metres (2-10 cm); " +
                               (median <= kMaxNormalizedFascicle
                                    ? "if the values are L_CE/L_CE0 give {fascicleNormalized}"
                                    : largeValues),
                           path);
    // A normalised fascicle works between about 0.5 and 1.5 L_CE0 (the active force-length
    // curve's width, §4); kMinNormalizedFascicle to kMaxNormalizedFascicle leaves room on both
    // sides, while metres (0.02-0.1) fall below and millimetres (20-100) far above it.
    if (normalized && !(median >= kMinNormalizedFascicle && median <= kMaxNormalizedFascicle)) {
        const auto [lo, hi] = std::minmax_element(f.value.begin(), f.value.end());
        throw SettingError(
            "", "",
            "column " + column + ": median " + formatValue("%.4g", median) + " (values " +
                formatValue("%.4g", *lo) + " to " + formatValue("%.4g", *hi) +
                ") is not a normalised fascicle length L_CE/L_CE0, which lies within " +
                formatValue("%g", kMinNormalizedFascicle) + " to " +
                formatValue("%g", kMaxNormalizedFascicle) +
                (median < kMinNormalizedFascicle
                     ? "; if the values are metres leave out {fascicleNormalized}"
                     : "; " + largeValues + " (millimetres: then leave out {fascicleNormalized})"),
            path);
    }
    return f;
}

}  // namespace exotendon
