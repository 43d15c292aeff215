#include "exotendon/forward/PathTable.h"

#include <cmath>
#include <string>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

namespace {
std::vector<double> angleGrid(double lo, double hi, double step) {
    if (!(hi > lo) || !(step > 0))
        throw SettingError("step", formatNumber(step),
                           "PathTable: the angle grid needs a step > 0 and an upper angle " +
                               formatNumber(hi) + " above the lower " + formatNumber(lo));
    const auto n = static_cast<std::size_t>(std::ceil((hi - lo) / step)) + 1;
    std::vector<double> grid(std::max<std::size_t>(n, 4));
    for (std::size_t i = 0; i < grid.size(); ++i)
        grid[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(grid.size() - 1);
    return grid;
}

}  // namespace

PathTable::PathTable(const AnkleModel& model, double minAngle, double maxAngle, double step)
    : PathTable(minAngle, maxAngle, angleGrid(minAngle, maxAngle, step), model) {}

PathTable::PathTable(double minAngle, double maxAngle, const std::vector<double>& grid,
                     const AnkleModel& model)
    : PathTable(minAngle, maxAngle, grid, calcGeometry(model, grid)) {}

PathTable::PathTable(double minAngle, double maxAngle, const std::vector<double>& grid,
                     Geometry geometry)
    : minAngle_(minAngle),
      maxAngle_(maxAngle),
      length_(grid, std::move(geometry.length)),
      momentArm_(grid, std::move(geometry.momentArm)),
      lengthPolynomial_(length_),
      momentArmPolynomial_(momentArm_) {}

PathTable::PathTable(const AnkleModel& model)
    : PathTable(model, units::fromDegrees(-85), units::fromDegrees(85), units::fromDegrees(0.25)) {}

PathTable::Value PathTable::calcPath(double angle) const {
    if (!(angle >= minAngle_ && angle <= maxAngle_))
        throw NumericalError("ankle angle " + std::to_string(units::toDegrees(angle)) +
                             " deg left the tabulated range of the MTU path [" +
                             std::to_string(units::toDegrees(minAngle_)) + ", " +
                             std::to_string(units::toDegrees(maxAngle_)) + "] deg");
    const CubicSpline::Point p = length_.locatePoint(angle);  // the splines share their knots
    return {lengthPolynomial_.valueAt(p), momentArmPolynomial_.valueAt(p)};
}

}  // namespace exotendon
