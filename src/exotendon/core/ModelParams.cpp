#include "exotendon/core/ModelParams.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

void checkParameter(const std::string& key, double value, ParameterRule rule,
                    const std::string& file) {
    const std::string got = ", got " + formatNumber(value);
    if (!std::isfinite(value)) throw ParameterError(key, "must be finite" + got, file);
    if (rule == ParameterRule::Positive && !(value > 0))
        throw ParameterError(key, "must be > 0" + got, file);
    if (rule == ParameterRule::Fraction && !(value > 0 && value < 1))
        throw ParameterError(key, "must be a fraction in (0, 1)" + got, file);
    if (rule == ParameterRule::AboveOne && !(value > 1))
        throw ParameterError(key, "must be > 1" + got, file);
}

const std::vector<PlausibleRange>& plausibleRanges() {
    // Wide bounds: anthropometric tables give shank 4.3-4.8 % and foot 1.3-1.5 % of body mass
    // (Winter 2009, Table 4.1; de Leva 1996); the plantarflexors' F_max is a few kN (6 kN in
    // M_bio, §2), the dorsiflexors' ≈ 2 kN; Achilles tendon stiffness 190-800 N/mm is reported,
    // a dorsiflexor tendon's ≈ 150 N/mm. Each bound lies a factor of 3-10 beyond those values and
    // well short of the factor of 1000 or 100 a unit slip makes.
    static const std::vector<PlausibleRange> ranges = {
        {"body.mass_kg", kMinBodyMass, kMaxBodyMass, "kg", "a mass in tonnes", "a mass in grams"},
        {"body.height_m", 1.0, 2.5, "m", "a height in another unit", "a height in cm or mm"},
        {"body.shank_length_m", 0.2, 0.7, "m", "a length in another unit", "a length in cm or mm"},
        {"body.shank_mass_fraction", 0.02, 0.1, "", "a fraction of another quantity",
         "a percentage or the mass of another segment"},
        {"body.foot_mass_fraction", 0.005, 0.05, "", "a fraction of another quantity",
         "a percentage or the mass of another segment"},
        {"muscle.max_isometric_force_N", 100, 50e3, "N", "a force in kN", "a force in mN or g"},
        {"muscle.tendon_stiffness_N_per_m", 1e4, 1e7, "N/m", "a stiffness in N/mm or kN/m",
         "a stiffness in another unit"},
        {"dorsiflexor.max_isometric_force_N", 100, 50e3, "N", "a force in kN",
         "a force in mN or g"},
        {"dorsiflexor.tendon_stiffness_N_per_m", 1e4, 1e7, "N/m", "a stiffness in N/mm or kN/m",
         "a stiffness in another unit"},
    };
    return ranges;
}

void checkPlausible(const std::string& key, double value, const std::string& file) {
    for (const PlausibleRange& r : plausibleRanges()) {
        if (key != r.key || (value >= r.min && value <= r.max)) continue;
        const std::string unit = *r.unit ? std::string(" ") + r.unit : std::string();
        throw ParameterError(key,
                             formatNumber(value) + unit + " is outside the plausible range " +
                                 formatNumber(r.min) + " to " + formatNumber(r.max) + unit +
                                 " (is it " + (value < r.min ? r.tooSmall : r.tooLarge) + "?)",
                             file);
    }
}

const std::vector<std::string>& supportedCurveSets() {
    static const std::vector<std::string> sets = {"geyer2010"};
    return sets;
}

void checkCurveSet(const std::string& curveSet, const std::string& file) {
    const std::vector<std::string>& sets = supportedCurveSets();
    if (std::find(sets.begin(), sets.end(), curveSet) != sets.end()) return;
    std::string list;
    for (const std::string& s : sets) list += (list.empty() ? "" : ", ") + s;
    throw ParameterError("muscle.curves.set",
                         "unknown curve set '" + curveSet + "'; supported: " + list, file);
}

namespace {
constexpr ParameterRule Positive = ParameterRule::Positive, Fraction = ParameterRule::Fraction,
                        AboveOne = ParameterRule::AboveOne;
void check(const char* key, double value, ParameterRule rule) { checkParameter(key, value, rule); }
}  // namespace

void validate(const MuscleParams& m) {
    check("muscle.max_isometric_force_N", m.maxIsometricForce, Positive);
    check("muscle.max_shortening_velocity_m_per_s", m.maxShorteningVelocity, Positive);
    check("muscle.optimal_fascicle_length_m", m.optimalFascicleLength, Positive);
    check("muscle.tendon_slack_length_m", m.tendonSlackLength, Positive);
    check("muscle.tendon_stiffness_N_per_m", m.tendonStiffness, Positive);
    check("muscle.curves.force_length_width", m.curves.flWidth, Positive);
    check("muscle.curves.force_length_residual", m.curves.flResidual, Fraction);
    check("muscle.curves.force_velocity_K", m.curves.fvShapeK, Positive);
    check("muscle.curves.force_velocity_eccentric_N", m.curves.fvEccentricN, AboveOne);
    check("muscle.curves.force_velocity_eccentric_slope", m.curves.fvEccentricSlope, Positive);
    checkCurveSet(m.curves.curveSet);
}

}  // namespace exotendon
