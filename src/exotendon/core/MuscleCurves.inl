// The Hill curves of core/Muscle.h (§4, §7), each written once: the functions of core/Muscle.cpp
// and the inverse replay's sample loops (inverse/InverseReplay.cpp) both call these, the replay
// with its model's constants computed once. Private to those two sources (not a public header):
// inlined into the replay's loops, and a change here rebuilds only them. The formulas and their
// ranges are documented in core/Muscle.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "exotendon/core/ModelParams.h"

namespace exotendon::curves {

/// f_L at `lce` [m]; `logResidual` = ln(flResidual), `width` = w·L_CE0 [m].
inline double forceLength(const MuscleParams& p, double logResidual, double width, double lce) {
    const double ax = std::abs((lce - p.optimalFascicleLength) / width);
    return std::exp(logResidual * ax * ax * ax);
}

/// f_V at `v` [m/s].
inline double forceVelocity(const MuscleParams& p, double v) {
    const double vmax = p.maxShorteningVelocity, k = p.curves.fvShapeK;
    if (v < 0) return (vmax + v) / (vmax - k * v);  // denominator > vmax > 0
    const double n = p.curves.fvEccentricN;
    return n + (n - 1) * (v - vmax) / (p.curves.fvEccentricSlope * k * v + vmax);
}

/// The V_CE [m/s] at which f_V = fv (±infinity outside the curve's range).
inline double inverseForceVelocity(const MuscleParams& p, double fv) {
    const double vmax = p.maxShorteningVelocity, k = p.curves.fvShapeK;
    const double inf = std::numeric_limits<double>::infinity();
    if (fv < 1) {
        const double den = 1 + k * fv;
        return den > 0 ? vmax * (fv - 1) / den : -inf;
    }
    const double n = p.curves.fvEccentricN;
    const double den = (n - 1) + p.curves.fvEccentricSlope * k * (n - fv);
    return den > 0 ? vmax * (fv - 1) / den : inf;
}

/// F_PE [N] at `lce` [m]; `width` = w·L_CE0 [m].
inline double passiveForce(const MuscleParams& p, double width, double lce) {
    if (lce <= p.optimalFascicleLength) return 0;
    const double x = (lce - p.optimalFascicleLength) / width;
    return p.maxIsometricForce * x * x;
}

/// F_SEE [N] at the tendon length [m].
inline double tendonForce(const MuscleParams& p, double tendonLength) {
    const double stretch = tendonLength - p.tendonSlackLength;
    return stretch > 0 ? p.tendonStiffness * stretch : 0;
}

/// a·F_max·f_L·max(f_V, 0) [N].
inline double activeFiberForce(const MuscleParams& p, double activation, double fl, double fv) {
    return activation * p.maxIsometricForce * fl * std::max(fv, 0.0);
}

/// f_met(ṽ) [-], ṽ = −V_CE/V_max.
inline double metabolicRateFactor(double v) {
    if (v >= 0) return 0.23 - 0.16 * std::exp(-8 * v);
    return 0.01 - 0.11 * v + 0.06 * std::exp(23 * v);
}

/// P_met [W] at activation a and V_CE [m/s].
inline double metabolicPower(const MuscleParams& p, double activation, double fascicleVelocity) {
    const double vmax = p.maxShorteningVelocity;
    return activation * p.maxIsometricForce * vmax * metabolicRateFactor(-fascicleVelocity / vmax);
}

}  // namespace exotendon::curves
