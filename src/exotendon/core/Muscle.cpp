#include "exotendon/core/Muscle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace exotendon {

namespace {
// ln(flResidual), remembered per thread for the last residual asked for: a model's constant, so
// the logarithm is taken once instead of at every evaluation (the same value bit for bit).
double logResidual(double residual) {
    thread_local double lastResidual = std::numeric_limits<double>::quiet_NaN();
    thread_local double lastLog = std::numeric_limits<double>::quiet_NaN();
    if (!(residual == lastResidual)) {  // NaN never matches: ln(NaN) every time, as before
        lastLog = std::log(residual);
        lastResidual = residual;
    }
    return lastLog;
}
}  // namespace

double activeForceLength(const MuscleParams& p, double fascicleLength) {
    const double x =
        (fascicleLength - p.optimalFascicleLength) / (p.curves.flWidth * p.optimalFascicleLength);
    const double ax = std::abs(x);
    return std::exp(logResidual(p.curves.flResidual) * ax * ax * ax);
}

double forceVelocity(const MuscleParams& p, double v) {
    const double vmax = p.maxShorteningVelocity;
    const double k = p.curves.fvShapeK;
    if (v < 0) return (vmax + v) / (vmax - k * v);  // denominator > vmax > 0
    const double n = p.curves.fvEccentricN;
    return n + (n - 1) * (v - vmax) / (p.curves.fvEccentricSlope * k * v + vmax);
}

double forceVelocityPlateau(const MuscleParams& p) {
    const double n = p.curves.fvEccentricN;
    return n + (n - 1) / (p.curves.fvEccentricSlope * p.curves.fvShapeK);
}

double inverseForceVelocity(const MuscleParams& p, double fv) {
    const double vmax = p.maxShorteningVelocity;
    const double k = p.curves.fvShapeK;
    const double inf = std::numeric_limits<double>::infinity();
    if (fv < 1) {
        const double den = 1 + k * fv;
        return den > 0 ? vmax * (fv - 1) / den : -inf;
    }
    const double n = p.curves.fvEccentricN;
    const double den = (n - 1) + p.curves.fvEccentricSlope * k * (n - fv);
    return den > 0 ? vmax * (fv - 1) / den : inf;
}

double parallelElasticForce(const MuscleParams& p, double fascicleLength) {
    if (fascicleLength <= p.optimalFascicleLength) return 0;
    const double x =
        (fascicleLength - p.optimalFascicleLength) / (p.curves.flWidth * p.optimalFascicleLength);
    return p.maxIsometricForce * x * x;
}

double tendonForce(const MuscleParams& p, double tendonLength) {
    const double stretch = tendonLength - p.tendonSlackLength;
    return stretch > 0 ? p.tendonStiffness * stretch : 0;
}

double tendonLengthAtForce(const MuscleParams& p, double force) {
    return p.tendonSlackLength + force / p.tendonStiffness;
}

double contractileForce(const MuscleParams& p, double activation, double fascicleLength,
                        double fascicleVelocity) {
    return activation * p.maxIsometricForce * activeForceLength(p, fascicleLength) *
               forceVelocity(p, fascicleVelocity) +
           parallelElasticForce(p, fascicleLength);
}

double activeFiberForce(const MuscleParams& p, double activation, double fl, double fv) {
    return activation * p.maxIsometricForce * fl * std::max(fv, 0.0);
}

ActivationSolution solveActivation(const MuscleParams& p, double force, double passiveForce,
                                   double fl, double fv) {
    const double activeDemand = force - passiveForce;
    if (activeDemand <= 0) return {0.0, std::max(-activeDemand, 0.0), 0.0, true};
    const double capacity = p.maxIsometricForce * fl * std::max(fv, 0.0);
    if (activeDemand > capacity) return {1.0, 0.0, activeDemand - capacity, false};
    return {activeDemand / capacity, 0.0, 0.0, true};  // capacity > activeDemand > 0
}

double metabolicRateFactor(double v) {
    if (v >= 0) return 0.23 - 0.16 * std::exp(-8 * v);
    return 0.01 - 0.11 * v + 0.06 * std::exp(23 * v);
}

double metabolicPower(const MuscleParams& p, double activation, double fascicleVelocity) {
    const double vmax = p.maxShorteningVelocity;
    return activation * p.maxIsometricForce * vmax * metabolicRateFactor(-fascicleVelocity / vmax);
}

}  // namespace exotendon
