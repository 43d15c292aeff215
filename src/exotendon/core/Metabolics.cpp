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

double minettiAlexanderPower(const MuscleParams& muscle, const MetabolicSample& x) {
    return metabolicPower(muscle, x.activation, x.fascicleVelocity);
}

namespace {
// The row functions of the two OpenSim models, with their default options.
double umberger2010Default(const MuscleParams& muscle, const MetabolicSample& x) {
    return umberger2010Power(muscle, x);
}
double bhargava2004Default(const MuscleParams& muscle, const MetabolicSample& x) {
    return bhargava2004Power(muscle, x);
}

std::vector<MetabolicModelRow>& table() {
    static std::vector<MetabolicModelRow> rows = {
        {"minetti-alexander", "minetti_alexander", &minettiAlexanderPower, "docs/model.md §7"},
        {"umberger2010", "umberger2010", &umberger2010Default, "docs/model.md §12"},
        {"bhargava2004", "bhargava2004", &bhargava2004Default, "docs/model.md §12"},
    };
    return rows;
}
}  // namespace

const std::vector<MetabolicModelRow>& metabolicModelTable() { return table(); }

MetabolicModel registerMetabolicModel(MetabolicModelRow row) {
    std::vector<MetabolicModelRow>& rows = table();
    const auto fail = [&](const std::string& why) {
        throw SettingError("metabolics", row.name, why);
    };
    if (row.name.empty() || row.columnStem.empty()) fail("a model needs a name and a column stem");
    if (!row.power) fail("a model needs a power function");
    for (const MetabolicModelRow& r : rows)
        if (r.name == row.name || r.columnStem == row.columnStem)
            fail("a metabolic model of this name or column stem exists");
    if (rows.size() >= kMaxMetabolicModels)
        fail("the table of metabolic models is full (" + std::to_string(kMaxMetabolicModels) +
             " models)");
    rows.push_back(std::move(row));
    return MetabolicModel(rows.size() - 1);
}

std::vector<MetabolicModel> metabolicModels() {
    std::vector<MetabolicModel> all;
    for (std::size_t i = 0; i < table().size(); ++i) all.emplace_back(i);
    return all;
}

const std::string& metabolicModelName(MetabolicModel model) {
    return table().at(model.index()).name;
}

const std::string& metabolicModelColumn(MetabolicModel model) {
    return table().at(model.index()).columnStem;
}

std::string metabolicModelNames() {
    std::string names;
    for (const MetabolicModelRow& r : table()) names += (names.empty() ? "" : ", ") + r.name;
    return names;
}

MetabolicModel parseMetabolicModel(const std::string& name) {
    for (MetabolicModel m : metabolicModels())
        if (name == metabolicModelName(m)) return m;
    throw SettingError("metabolics", name,
                       "unknown metabolic model; known: " + metabolicModelNames());
}

double metabolicPowerOf(MetabolicModel model, const MuscleParams& muscle,
                        const MetabolicSample& x) {
    return table().at(model.index()).power(muscle, x);
}

}  // namespace exotendon
