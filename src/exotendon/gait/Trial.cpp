#include "exotendon/gait/Trial.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>

#include "exotendon/core/CubicSpline.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Text.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/Table.h"

namespace exotendon {

std::vector<double> angleInRadians(const Table& table, const std::string& name) {
    const std::size_t j = table.columnIndex(name);
    std::vector<double> angle = table.columns[j];
    const std::string& label = table.labels[j];
    const bool degrees = table.inDegrees.has_value() ? *table.inDegrees : endsWith(label, "_deg");
    if (degrees) {
        // The mirror of the check below: an ankle in walking moves through about 20-30 deg over
        // a stride (Winter 2009: about 30 deg; even slow or impaired gait keeps well above
        // 10 deg), while radians read as degrees span a few tenths of a "degree" (a 0.5 rad
        // swing shows as 0.5 deg). A whole file spanning less than kMinAnkleRangeDeg = 2 deg
        // lies a factor of 4 above such a mislabelled swing and 10 below walking's.
        const auto [lo, hi] = std::minmax_element(angle.begin(), angle.end());
        if (*hi - *lo < kMinAnkleRangeDeg) {
            const std::string claim = table.inDegrees.has_value() ? "the header says inDegrees=yes"
                                                                  : "the column name ends in _deg";
            throw InputError(table.source, 0, label,
                             "the ankle angle spans only " + formatValue("%.3g", *hi - *lo) +
                                 " deg over the whole file (" + formatValue("%.4g", *lo) + " to " +
                                 formatValue("%.4g", *hi) + " deg); " + claim +
                                 ", but a walking ankle moves through 20-30 deg: the values look "
                                 "like radians labelled as degrees. " +
                                 (table.inDegrees.has_value() ? "Fix the header (inDegrees=no)"
                                                              : "Drop the _deg suffix") +
                                 " (at least " + formatValue("%g", kMinAnkleRangeDeg) +
                                 " deg of range is needed)");
        }
        for (double& a : angle) a = units::fromDegrees(a);
        return angle;
    }
    const auto extreme = std::max_element(
        angle.begin(), angle.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    if (std::abs(*extreme) > M_PI / 2) {
        const std::string ext = lowerCase(std::filesystem::path(table.source).extension().string());
        const bool storage = ext == ".sto" || ext == ".mot" || !table.header.empty();
        const std::string claim =
            table.inDegrees.has_value() ? "the header says inDegrees=no"
            : storage ? "the Storage header has no inDegrees line, so the angle column (without a "
                        "_deg suffix) is taken as radians"
                      : "a CSV angle column without the _deg suffix is in radians";
        const std::size_t row = static_cast<std::size_t>(extreme - angle.begin());
        throw InputError(table.source, row < table.rowLines.size() ? table.rowLines[row] : 0, label,
                         "data row " + std::to_string(row + 1) + ": ankle angle of " +
                             std::to_string(*extreme) + " rad (" +
                             std::to_string(units::toDegrees(*extreme)) +
                             " deg) is not anatomical; " + claim +
                             ", but the values look like degrees. Fix the header "
                             "(inDegrees=yes) or name the column with a _deg suffix");
    }
    return angle;
}

void checkPlantarflexionSign(const std::vector<double>& time, const std::vector<double>& pfMoment,
                             const std::string& file, const std::string& column, bool openSimSign) {
    if (pfMoment.empty()) return;
    const auto extreme = std::max_element(pfMoment.begin(), pfMoment.end(), [](double a, double b) {
        return std::abs(a) < std::abs(b);
    });
    if (!(*extreme < 0)) return;
    const std::size_t i = static_cast<std::size_t>(extreme - pfMoment.begin());
    const double fileValue = openSimSign ? -*extreme : *extreme;
    const std::string at = " at t = " + formatValue("%.6g", time.at(i)) + " s";
    throw InputError(
        file, 0, column,
        (openSimSign ? "the moment is largest at " + formatValue("%+.4g", fileValue) + " N m" + at +
                           ", which in OpenSim's sign (positive in dorsiflexion, m_PF = -value) "
                           "is a dorsiflexion moment"
                     : "the plantarflexion moment is largest at " +
                           formatValue("%+.4g", fileValue) + " N m" + at +
                           ", a dorsiflexion moment (pf_moment is positive in plantarflexion)") +
            ", while walking's ankle moment peaks in plantarflexion at push-off: the sign looks "
            "flipped (docs/model.md §1; signs are never guessed). Negate the column");
}

void checkMomentPerBodyMass(const std::vector<double>& time, const std::vector<double>& pfMoment,
                            double bodyMass, const std::string& massSource, const std::string& file,
                            const std::string& column) {
    if (pfMoment.empty() || !(bodyMass > 0)) return;
    const auto peak = std::max_element(pfMoment.begin(), pfMoment.end());
    // a stride without plantarflexion moment is a result of its own (the sweep says so)
    if (!(*peak > 0)) return;
    const double perKg = *peak / bodyMass;
    if (perKg >= kMinPeakMomentPerKg && perKg <= kMaxPeakMomentPerKg) return;
    const std::size_t i = static_cast<std::size_t>(peak - pfMoment.begin());
    const std::string slip =
        perKg < kMinPeakMomentPerKg
            ? "the values look like a moment normalised to body mass (N m/kg): multiply them by "
              "the body mass (" +
                  formatValue("%g", bodyMass) + " kg gives a peak of " +
                  formatValue("%.4g", *peak * bodyMass) + " N m)"
            : "the values look " + formatValue("%.2g", perKg / kTypicalPeakMomentPerKg) +
                  " times too large (a unit slip such as N cm or N mm, a scale factor, or the "
                  "moment of a heavier subject: {scaleToMass})";
    throw SettingError("", "",
                       "the plantarflexion moment peaks at " + formatValue("%.4g", *peak) +
                           " N m at t = " + formatValue("%.6g", time.at(i)) + " s, " +
                           formatValue("%.3g", perKg) + " N m/kg for " + massSource + " of " +
                           formatValue("%g", bodyMass) + " kg, while walking's peaks near " +
                           formatValue("%g", kTypicalPeakMomentPerKg) + " N m/kg (expected " +
                           formatValue("%g", kMinPeakMomentPerKg) + " to " +
                           formatValue("%g", kMaxPeakMomentPerKg) + " N m/kg): " + slip,
                       file, 0, column);
}

namespace {
// The knee's series of `trial` (its samples: the kinematics rows `use`), or why not;
// `sameBase`: the moment file's samples are the kinematics' (else interpolated, cubic).
void loadTrialKnee(const Table& kin, const Table& id, const std::string& side, KneeFlexionSign sign,
                   const std::vector<bool>& use, bool sameBase, Trial& trial) {
    const std::string angleName = "knee_angle_" + side, momentName = angleName + "_moment";
    if (!kin.hasColumn(angleName) || !id.hasColumn(momentName)) {
        const bool angle = kin.hasColumn(angleName);
        trial.kneeMissing =
            (angle ? id.source : kin.source) + " has no column " + (angle ? momentName : angleName);
        return;
    }
    const std::vector<double> angle = angleInRadians(kin, angleName);
    const std::vector<double>& moment = id.column(momentName);
    std::optional<CubicSpline> spline;
    if (!sameBase) spline.emplace(id.time(), moment);
    for (std::size_t i = 0; i < use.size(); ++i) {
        if (!use[i]) continue;
        trial.kneeAngle.push_back(angle[i]);
        trial.kneeMoment.push_back(sameBase ? moment[i] : (*spline)(kin.time()[i]));
    }
    applyKneeFlexionSign(sign, trial.kneeAngle, trial.kneeMoment);
    const std::string mismatch = kneeSignMismatch(trial.kneeAngle, sign);
    if (!mismatch.empty()) {  // refused by --triceps split only
        trial.kneeMissing =
            kin.source + ", column " + kin.labels[kin.columnIndex(angleName)] + ": " + mismatch;
        trial.kneeAngle.clear();
        trial.kneeMoment.clear();
    }
}
}  // namespace

Trial loadTrial(const std::string& kinematicsPath, const std::string& momentsPath,
                const TrialColumns& columns) {
    if (columns.side != 'r' && columns.side != 'l')
        throw InputError(std::string("side must be r or l (got '") + columns.side + "')");
    const std::string side(1, columns.side);
    const std::string angleName =
        columns.angleColumn.empty() ? "ankle_angle_" + side : columns.angleColumn;
    const std::string momentName =
        columns.momentColumn.empty() ? "ankle_angle_" + side + "_moment" : columns.momentColumn;

    const Table kin = readTable(kinematicsPath);
    const Table id = readTable(momentsPath);
    checkTimeSteps(kin);
    checkTimeSteps(id);
    Trial trial;
    for (const Table* t : {&kin, &id})
        trial.warnings.insert(trial.warnings.end(), t->warnings.begin(), t->warnings.end());
    const std::vector<double> angle = angleInRadians(kin, angleName);
    const std::vector<double>& moment = id.column(momentName);  // inDegrees never applies
    if (id.inDegrees.value_or(false))
        trial.warnings.push_back(momentsPath +
                                 ": the header says inDegrees=yes, which concerns coordinates "
                                 "(angles) only; the moments are used as written, in N·m (§1)");
    const std::vector<double>& tk = kin.time();
    const std::vector<double>& tm = id.time();

    // Files written by one pipeline share a time base up to rounding (subject01's ID times are
    // offset by 5e-7 s from its IK times): equal within 0.1 % of the smallest step counts as one.
    double minStep = tk[1] - tk[0];
    for (std::size_t i = 1; i < tk.size(); ++i) minStep = std::min(minStep, tk[i] - tk[i - 1]);
    const double tolerance = 1e-3 * minStep;
    const double start = std::max(tk.front(), tm.front()) - tolerance;
    const double end = std::min(tk.back(), tm.back()) + tolerance;
    if (!(end > start + 2 * tolerance))
        throw InputError(momentsPath, 0, "time",
                         "the moment file's time range does not overlap the kinematics file's");
    const bool sameBase = tk.size() == tm.size() &&
                          std::equal(tk.begin(), tk.end(), tm.begin(), [&](double a, double b) {
                              return std::abs(a - b) <= tolerance;
                          });
    std::optional<CubicSpline> momentSpline;
    if (!sameBase) {
        momentSpline.emplace(tm, moment);
        trial.warnings.push_back("the moments (" + momentsPath +
                                 ") are sampled differently from the kinematics; interpolated "
                                 "(cubic) onto the kinematics time base");
    }
    std::vector<bool> used(tk.size(), false);
    for (std::size_t i = 0; i < tk.size(); ++i) {
        if (tk[i] < start || tk[i] > end) continue;
        used[i] = true;
        trial.time.push_back(tk[i]);
        if (i < kin.rowLines.size()) trial.lines.push_back(kin.rowLines[i]);
        trial.angle.push_back(angle[i]);
        trial.pfMoment.push_back(-(sameBase ? moment[i] : (*momentSpline)(tk[i])));
    }
    if (trial.time.size() < 4)
        throw InputError(kinematicsPath, 0, "time",
                         "fewer than 4 samples where kinematics and moments overlap");
    checkPlantarflexionSign(trial.time, trial.pfMoment, momentsPath,
                            id.labels[id.columnIndex(momentName)], true);
    loadTrialKnee(kin, id, side, columns.kneeSign, used, sameBase, trial);
    trial.timeFile = kinematicsPath;
    trial.source = kinematicsPath + " [" + kin.labels[kin.columnIndex(angleName)] + "], " +
                   momentsPath + " [" + id.labels[id.columnIndex(momentName)] + "]";
    return trial;
}

}  // namespace exotendon
