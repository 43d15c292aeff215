#include "exotendon/core/Muscle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exotendon/core/MuscleCurves.inl"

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
    return curves::forceLength(p, logResidual(p.curves.flResidual),
                               p.curves.flWidth * p.optimalFascicleLength, fascicleLength);
}

double forceVelocity(const MuscleParams& p, double v) { return curves::forceVelocity(p, v); }

double forceVelocityPlateau(const MuscleParams& p) {
    const double n = p.curves.fvEccentricN;
    return n + (n - 1) / (p.curves.fvEccentricSlope * p.curves.fvShapeK);
}

double inverseForceVelocity(const MuscleParams& p, double fv) {
    return curves::inverseForceVelocity(p, fv);
}

double parallelElasticForce(const MuscleParams& p, double fascicleLength) {
    return curves::passiveForce(p, p.curves.flWidth * p.optimalFascicleLength, fascicleLength);
}

double tendonForce(const MuscleParams& p, double tendonLength) {
    return curves::tendonForce(p, tendonLength);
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
    return curves::activeFiberForce(p, activation, fl, fv);
}

ActivationSolution solveActivation(const MuscleParams& p, double force, double passiveForce,
                                   double fl, double fv) {
    const double activeDemand = force - passiveForce;
    if (activeDemand <= 0) return {0.0, std::max(-activeDemand, 0.0), 0.0, true};
    const double capacity = p.maxIsometricForce * fl * std::max(fv, 0.0);
    if (activeDemand > capacity) return {1.0, 0.0, activeDemand - capacity, false};
    return {activeDemand / capacity, 0.0, 0.0, true};  // capacity > activeDemand > 0
}

double metabolicRateFactor(double v) { return curves::metabolicRateFactor(v); }

double metabolicPower(const MuscleParams& p, double activation, double fascicleVelocity) {
    return curves::metabolicPower(p, activation, fascicleVelocity);
}

}  // namespace exotendon
