#include "exotendon/forward/UnitPath.h"

#include <string>

#include "exotendon/core/Errors.h"

namespace exotendon {

namespace {
const std::vector<double>& checkedKnee(const Stride& stride, const std::vector<double>& knee) {
    if (knee.size() != stride.size())
        throw SettingError("kneeAngle", "",
                           "needs one knee angle per sample of the stride (" +
                               std::to_string(stride.size()) + "), got " +
                               std::to_string(knee.size()));
    return knee;
}
}  // namespace

UnitPath::UnitPath(const GastrocnemiusPath& path, const Stride& stride,
                   const std::vector<double>& kneeFlexion)
    : path_(path),
      knee_(stride.time, checkedKnee(stride, kneeFlexion), stride.periodic, stride.period) {}

UnitPath::Value UnitPath::calcPath(const CubicSpline::Point& p, double angle,
                                   double angularVelocity) const {
    const GastrocnemiusGeometry g = gastrocnemiusGeometry(path_, angle, knee_.valueAt(p));
    return {g.length, g.ankleMomentArm,
            g.ankleMomentArm * angularVelocity - g.kneeMomentArm * knee_.derivativeAt(p)};
}

UnitPath::Value calcUnitPathValue(const PathTable& table, const UnitPath* unit,
                                  const CubicSpline::Point& p, double angle,
                                  double angularVelocity) {
    if (unit) return unit->calcPath(p, angle, angularVelocity);
    const PathTable::Value path = table.calcPath(angle);
    return {path.length, path.momentArm, path.momentArm * angularVelocity};
}

}  // namespace exotendon
