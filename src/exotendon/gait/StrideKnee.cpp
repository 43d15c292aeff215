#include "exotendon/gait/StrideKnee.h"

#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/Table.h"

namespace exotendon {

KneeFlexionSign parseKneeFlexionSign(const std::string& name) {
    if (name == "positive") return KneeFlexionSign::Positive;
    if (name == "negative") return KneeFlexionSign::Negative;
    throw SettingError("kneeFlexionSign", name, "must be positive or negative");
}

const char* toString(KneeFlexionSign sign) {
    return sign == KneeFlexionSign::Negative ? "negative" : "positive";
}

void applyKneeFlexionSign(KneeFlexionSign sign, std::vector<double>& angle,
                          std::vector<double>& moment) {
    if (sign == KneeFlexionSign::Positive) return;
    for (double& a : angle) a = -a;
    for (double& m : moment) m = -m;
}

std::string kneeSignMismatch(const std::vector<double>& angle, KneeFlexionSign sign) {
    double extreme = 0;
    for (double a : angle)
        if (std::abs(a) > std::abs(extreme)) extreme = a;
    if (!(units::toDegrees(extreme) < -kMinKneeFlexionDeg)) return "";
    const std::string reaches = "the knee angle reaches " +
                                formatValue("%.1f", units::toDegrees(extreme)) +
                                " deg, flexion negative";
    if (sign == KneeFlexionSign::Negative)
        return reaches +
               " after {kneeFlexionSign} negative negated it: the file is flexion "
               "positive already (Rajagopal2016's knee_angle_r); give "
               "{kneeFlexionSign} positive";
    return reaches +
           " (gait2392's convention); the knee is read flexion positive "
           "(Rajagopal2016's knee_angle_r): give {kneeFlexionSign} negative to read "
           "this file's knee angle and moment negated";
}

std::optional<StrideKnee> loadStrideKnee(const std::string& path, const Stride& stride) {
    const Table t = readTable(path);
    const bool rad = t.hasColumn("knee_angle"), deg = t.hasColumn("knee_angle_deg");
    const bool moment = t.hasColumn("knee_moment");
    if (!rad && !deg && !moment) return std::nullopt;
    if (rad && deg)
        throw InputError(path, 0, "knee_angle",
                         "both knee_angle and knee_angle_deg are present; keep one");
    if (!moment)
        throw InputError(path, 0, "knee_moment",
                         "a knee angle column needs knee_moment [N·m] beside it");
    if (!rad && !deg)
        throw InputError(path, 0, "knee_angle",
                         "knee_moment needs knee_angle [rad] or knee_angle_deg [deg] beside it");
    StrideKnee k{t.column(deg ? "knee_angle_deg" : "knee_angle"), t.column("knee_moment")};
    if (deg)
        for (double& a : k.angle) a = units::fromDegrees(a);
    if (k.angle.size() == stride.size() + 1) {  // the repeated last sample the stride dropped
        k.angle.pop_back();
        k.moment.pop_back();
    }
    if (k.angle.size() != stride.size())
        throw InputError(path, 0, "knee_angle",
                         "has " + std::to_string(k.angle.size()) + " rows, the stride " +
                             std::to_string(stride.size()) + " samples");
    return k;
}

}  // namespace exotendon
