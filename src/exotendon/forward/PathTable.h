#pragma once
/// @file
/// The MTU path tabulated from the Simbody system once, for the fast forward right-hand side
/// (§3, §8). Realizing Simbody costs 1–9 µs per call against ~80 ns of muscle arithmetic
/// (STACK.md), so the right-hand side does not realize it: L_MTU(θ) and r(θ) are sampled from
/// the Simbody path (calcGeometry: station locations and station Jacobians) on a uniform angle
/// grid and interpolated by not-a-knot cubic splines. With the default 0.25° grid the
/// interpolation error is ~1e-13 m (the path is smooth: L_MTU² = h² + d² + 2hd·sin θ), far below
/// the integrator's tolerances; tests/forward_equivalence_test.cpp integrates the Simbody system
/// itself to show that the two give the same trajectories. The MTU velocity is r(θ)·θ̇ (exact for
/// a one-degree-of-freedom path). Angles [rad], dorsiflexion positive; lengths [m].

#include <vector>

#include "exotendon/core/CubicSpline.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

class AnkleModel;

class PathTable {
  public:
    /// Samples the Simbody path of `model` on [minAngle, maxAngle] [rad] every `step` [rad].
    PathTable(const AnkleModel& model, double minAngle, double maxAngle, double step);
    /// A default range of ±85° every 0.25°.
    explicit PathTable(const AnkleModel& model);

    struct Value {
        double length;     ///< L_MTU [m]
        double momentArm;  ///< r = dL_MTU/dθ [m]
    };
    /// L_MTU and r at θ [rad]; throws NumericalError outside the tabulated range.
    Value calcPath(double angle) const;

    double getMinAngle() const { return minAngle_; }
    double getMaxAngle() const { return maxAngle_; }

  private:
    PathTable(double minAngle, double maxAngle, const std::vector<double>& grid,
              const AnkleModel& model);
    PathTable(double minAngle, double maxAngle, const std::vector<double>& grid, Geometry geometry);
    double minAngle_, maxAngle_;
    CubicSpline length_, momentArm_;
    PiecewiseCubic lengthPolynomial_, momentArmPolynomial_;  // evaluated (core/CubicSpline.h)
};

}  // namespace exotendon
