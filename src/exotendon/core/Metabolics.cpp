#include "exotendon/core/Metabolics.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Muscle.h"

namespace exotendon {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxSlowShorteningRate = 100;  // Umberger's cap on the slow-twitch term [W/kg]
constexpr double kMinimumHeatRate = 1;          // Umberger 2003, p. 104 [W/kg]
}  // namespace

const char* metabolicModelName(MetabolicModel model) {
    switch (model) {
        case MetabolicModel::Umberger2010:
            return "umberger2010";
        case MetabolicModel::Bhargava2004:
            return "bhargava2004";
        case MetabolicModel::MinettiAlexander:
            break;
    }
    return "minetti-alexander";
}

std::string metabolicModelColumn(MetabolicModel model) {
    std::string name = metabolicModelName(model);
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

MetabolicModel parseMetabolicModel(const std::string& name) {
    std::string known;
    for (MetabolicModel m : kMetabolicModels) {
        if (name == metabolicModelName(m)) return m;
        known += std::string(known.empty() ? "" : ", ") + metabolicModelName(m);
    }
    throw ParameterError("metabolics", name, "unknown metabolic model; known: " + known);
}

double muscleMass(const MuscleParams& p) {
    const MetabolicParams& m = p.metabolics;
    return m.specificTension > 0
               ? p.maxIsometricForce / m.specificTension * m.density * p.optimalFascicleLength
               : 0.0;
}

namespace {
// sin(πu/2) and cos(πu/2), shared by both models' recruitment
struct Recruitment {
    double sine, cosine;
};
// (u = 0, the common case of a stride, exactly: sin 0 = 0, cos 0 = 1)
Recruitment recruitment(double u) {
    return u == 0 ? Recruitment{0.0, 1.0}
                  : Recruitment{std::sin(0.5 * kPi * u), std::cos(0.5 * kPi * u)};
}

double umberger(const MuscleParams& p, const MetabolicSample& x, const UmbergerOptions& o,
                const Recruitment& r) {
    const double mass = muscleMass(p);
    if (!(mass > 0) || !(p.optimalFascicleLength > 0)) return 0.0;
    const double u = x.excitation, a = x.activation;
    const double A = u > a ? u : 0.5 * (u + a);
    double f = p.metabolics.slowTwitchFraction;
    if (o.recruitmentModel) {
        const double uSlow = f * r.sine;
        const double uFast = (1 - f) * (1 - r.cosine);
        f = uSlow + uFast > 0 ? uSlow / (uSlow + uFast) : 1.0;  // u = 0: f = 1
    }
    const double lengthRatio = x.fascicleLength / p.optimalFascicleLength;
    const double hAm = 128 * (1 - f) + 25;
    const double am = o.aerobicFactor * (A == 0 ? 0.0 : std::pow(A, 0.6)) *  // 0^0.6 = 0
                      (lengthRatio <= 1 ? hAm : (0.4 + 0.6 * x.forceLength) * hAm);

    const double vNorm = x.fascicleVelocity / p.optimalFascicleLength;  // [L_CE0/s]
    const double vFast = p.maxShorteningVelocity / p.optimalFascicleLength;
    const double vSlow = vFast / 2.5;
    const double alphaFast = 153 / vFast, alphaSlow = 100 / vSlow;  // vFast > 0 (validated)
    double sh = 0;
    if (vNorm <= 0) {
        const double slow = std::min(-alphaSlow * vNorm, kMaxSlowShorteningRate);
        sh = o.aerobicFactor * A * A * (slow * f - alphaFast * vNorm * (1 - f));
    } else {
        sh = o.aerobicFactor * A * (o.includeNegativeWork ? 4.0 : 0.3) * alphaSlow * vNorm;
    }
    if (lengthRatio > 1) sh *= x.forceLength;

    const double active = std::max(x.activeForce, 0.0);
    const double work = (o.includeNegativeWork || x.fascicleVelocity <= 0)
                            ? -active * x.fascicleVelocity / mass
                            : 0.0;
    if (o.forbidNegativeTotalPower && am + sh + work < 0) sh -= am + sh + work;
    const double heat = o.minimumHeatRate ? std::max(am + sh, kMinimumHeatRate) : am + sh;
    return mass * (heat + work);
}
}  // namespace

double umberger2010Power(const MuscleParams& p, const MetabolicSample& x,
                         const UmbergerOptions& o) {
    return umberger(p, x, o, recruitment(x.excitation));
}

double bhargavaLengthDependence(double l) {
    if (l <= 0.5) return 0.5;
    if (l <= 1.0) return 0.5 + (l - 0.5);        // 0.5 → 1 over [0.5, 1]
    if (l <= 1.5) return 1.0 - 2.0 * (l - 1.0);  // 1 → 0 over [1, 1.5]
    return 0.0;
}

namespace {
double bhargava(const MuscleParams& p, const MetabolicSample& x, const BhargavaOptions& o,
                const Recruitment& r) {
    const double mass = muscleMass(p);
    if (!(mass > 0) || !(p.optimalFascicleLength > 0)) return 0.0;
    const double f = p.metabolics.slowTwitchFraction;
    const double uSlow = f * r.sine;
    const double uFast = (1 - f) * (1 - r.cosine);
    const double activationHeat = mass * (o.activationSlow * uSlow + o.activationFast * uFast);
    const double maintenanceHeat =
        mass * bhargavaLengthDependence(x.fascicleLength / p.optimalFascicleLength) *
        (o.maintenanceSlow * uSlow + o.maintenanceFast * uFast);
    const double active = std::max(x.activeForce, 0.0);
    const double v = x.fascicleVelocity;
    double sh = v <= 0 ? -0.25 * (active + x.passiveForce) * v : 0.0;
    const double work = (o.includeNegativeWork || v <= 0) ? -active * v : 0.0;
    const double total = activationHeat + maintenanceHeat + sh + work;
    if (o.forbidNegativeTotalPower && total < 0) sh -= total;
    const double heat = activationHeat + maintenanceHeat + sh;
    return (o.minimumHeatRate ? std::max(heat, kMinimumHeatRate * mass) : heat) + work;
}
}  // namespace

double bhargava2004Power(const MuscleParams& p, const MetabolicSample& x,
                         const BhargavaOptions& o) {
    return bhargava(p, x, o, recruitment(x.excitation));
}

std::array<double, 2> calcOpenSimModelPowers(const MuscleParams& muscle, const MetabolicSample& x) {
    const Recruitment r = recruitment(x.excitation);
    return {umberger(muscle, x, UmbergerOptions{}, r), bhargava(muscle, x, BhargavaOptions{}, r)};
}

MetabolicPowers metabolicPowers(const MuscleParams& muscle, const MetabolicSample& x) {
    const std::array<double, 2> p = calcOpenSimModelPowers(muscle, x);
    return {metabolicPower(muscle, x.activation, x.fascicleVelocity), p[0], p[1]};
}

double metabolicPowerOf(MetabolicModel model, const MuscleParams& muscle,
                        const MetabolicSample& x) {
    switch (model) {
        case MetabolicModel::Umberger2010:
            return umberger2010Power(muscle, x);
        case MetabolicModel::Bhargava2004:
            return bhargava2004Power(muscle, x);
        case MetabolicModel::MinettiAlexander:
            break;
    }
    return metabolicPower(muscle, x.activation, x.fascicleVelocity);
}

}  // namespace exotendon
