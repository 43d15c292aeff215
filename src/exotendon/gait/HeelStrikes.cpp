#include "exotendon/gait/HeelStrikes.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "exotendon/core/Errors.h"
#include "exotendon/io/Table.h"

namespace exotendon {

std::vector<double> detectHeelStrikes(const std::vector<double>& t, const std::vector<double>& f,
                                      const HeelStrikeOptions& o) {
    if (t.size() != f.size())
        throw SettingError("f", std::to_string(f.size()) + " samples",
                           "detectHeelStrikes: expected one force per time of {t} (" +
                               std::to_string(t.size()) + ")");
    auto crossing = [&](std::size_t i) {  // threshold between samples i−1 and i
        return t[i - 1] + (o.threshold - f[i - 1]) / (f[i] - f[i - 1]) * (t[i] - t[i - 1]);
    };
    // Contacts [on, off]; on is NaN for a contact already under way at the first sample.
    std::vector<std::pair<double, double>> contacts;
    bool inContact = !f.empty() && f[0] >= o.threshold;
    double on = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (!inContact && f[i - 1] < o.threshold && f[i] >= o.threshold) {
            inContact = true;
            on = crossing(i);
        } else if (inContact && f[i - 1] >= o.threshold && f[i] < o.threshold) {
            inContact = false;
            contacts.emplace_back(on, crossing(i));
        }
    }
    const bool truncated = inContact;  // the record ends during a contact
    if (inContact) contacts.emplace_back(on, t.back());
    // Merge contacts separated by dips shorter than minimumSwing.
    std::vector<std::pair<double, double>> merged;
    for (const auto& c : contacts) {
        if (!merged.empty() && c.first - merged.back().second < o.minimumSwing)
            merged.back().second = c.second;
        else
            merged.push_back(c);
    }
    std::vector<double> strikes;
    for (std::size_t k = 0; k < merged.size(); ++k) {
        const auto [start, stop] = merged[k];
        const bool cutShort = truncated && k + 1 == merged.size();
        if (!std::isnan(start) && (stop - start >= o.minimumStance || cutShort))
            strikes.push_back(start);
    }
    return strikes;
}

std::string defaultGrfColumn(const Table& grf, char side) {
    const std::string s(1, side);
    for (const std::string& name :
         {"ground_force_" + s + "_vy",
          std::string(side == 'r' ? "ground_force_vy" : "1_ground_force_vy")})
        if (grf.hasColumn(name)) return name;
    // Let columnIndex produce the error that lists the columns that exist.
    grf.columnIndex("ground_force_" + s + "_vy");
    throw InputError(grf.source, 0, "", "no vertical ground force column");  // not reached
}

GrfHeelStrikes detectHeelStrikesInFile(const std::string& path, const std::string& column,
                                       char side, const HeelStrikeOptions& options) {
    const Table grf = readTable(path);
    GrfHeelStrikes out;
    out.warnings = grf.warnings;
    out.column = column.empty() ? defaultGrfColumn(grf, side) : column;
    out.times = detectHeelStrikes(grf.time(), grf.column(out.column), options);
    return out;
}

}  // namespace exotendon
