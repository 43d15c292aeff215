#include "exotendon/io/FascicleFile.h"

#include <algorithm>

#include "exotendon/core/Errors.h"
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
    if (!normalized && median > 0.3)
        throw ParameterError("", "",
                             "column " + column + ": median " + std::to_string(median) +
                                 " is not a fascicle length in metres (2-10 cm); if the values "
                                 "are L_CE/L_CE0 give {fascicleNormalized}",
                             path);
    if (normalized && median < 0.3)
        throw ParameterError("", "",
                             "column " + column + ": median " + std::to_string(median) +
                                 " is not a normalised fascicle length L_CE/L_CE0 (about 1); if "
                                 "the values are metres leave out {fascicleNormalized}",
                             path);
    return f;
}

}  // namespace exotendon
