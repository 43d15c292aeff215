#pragma once
/// @file
/// The gastrocnemius's path under prescribed kinematics (§13.2, §8): the forward model's path
/// when the split triceps is simulated. The ankle's PathTable gives a path of θ alone; the
/// gastrocnemius crosses the knee, so its length L_GAS(θ_A, θ_K) and its moment arms come from
/// core/Triceps.h (gastrocnemiusGeometry, the inverse replay's path, §13.2) at the ankle angle
/// and the knee flexion θ_K(t), a cubic spline through the stride's knee samples on the
/// stride's own knots (periodic when the stride is). The MTU velocity is the path's, exact for
/// a path of two coordinates: V = r_A·θ̇_A − r_K·θ̇_K (r_K = −∂L/∂θ_K). The Simbody engine takes
/// the same knee spline as the thigh's prescribed motion and the path through the skeleton's
/// stations (forward/SimbodyForwardModel.h, model/TricepsSkeleton.h).

#include <vector>

#include "exotendon/core/CubicSpline.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/Triceps.h"
#include "exotendon/forward/PathTable.h"

namespace exotendon {

class UnitPath {
  public:
    /// The path `path` over `stride`'s times with knee flexion `kneeFlexion` [rad], one per
    /// sample; throws SettingError (`kneeAngle`) on another count.
    UnitPath(const GastrocnemiusPath& path, const Stride& stride,
             const std::vector<double>& kneeFlexion);

    struct Value {
        double length;     ///< L_GAS [m]
        double momentArm;  ///< its plantarflexion moment arm r_A [m]
        double velocity;   ///< V_MTU = r_A·θ̇_A − r_K·θ̇_K [m/s], lengthening positive
    };
    /// At the stride's located point `p` (the knee spline shares the stride's knots), ankle angle
    /// θ_A [rad] and its rate θ̇_A [rad/s].
    Value calcPath(const CubicSpline::Point& p, double angle, double angularVelocity) const;

    const CubicSpline& kneeSpline() const { return knee_; }  ///< θ_K(t)
    const GastrocnemiusPath& path() const { return path_; }  ///< the path's parameters

  private:
    GastrocnemiusPath path_;
    CubicSpline knee_;
};

/// A forward unit's path at the stride's located point `p`, ankle angle θ [rad] and rate θ̇
/// [rad/s]: the gastrocnemius's `unit` when given, else the tabulated path `table` of θ alone
/// (V = r·θ̇). Throws NumericalError as PathTable::calcPath.
UnitPath::Value calcUnitPathValue(const PathTable& table, const UnitPath* unit,
                                  const CubicSpline::Point& p, double angle,
                                  double angularVelocity);

}  // namespace exotendon
