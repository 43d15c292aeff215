#include "exotendon/core/ModelParams.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

void checkParameter(const std::string& key, double value, ParameterRule rule,
                    const std::string& file) {
    const std::string got = ", got " + formatNumber(value);
    if (!std::isfinite(value)) throw ModelParameterError(key, "must be finite" + got, file);
    if (rule == ParameterRule::Positive && !(value > 0))
        throw ModelParameterError(key, "must be > 0" + got, file);
    if (rule == ParameterRule::Fraction && !(value > 0 && value < 1))
        throw ModelParameterError(key, "must be a fraction in (0, 1)" + got, file);
    if (rule == ParameterRule::AboveOne && !(value > 1))
        throw ModelParameterError(key, "must be > 1" + got, file);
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
    throw ModelParameterError("muscle.curves.set",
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
