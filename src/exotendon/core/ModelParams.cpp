#include "exotendon/core/ModelParams.h"

#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

namespace {
enum class Rule { Positive, Fraction, AboveOne };

void check(const char* key, double value, Rule rule) {
    const std::string got = ", got " + formatValue("%.6g", value);
    if (!std::isfinite(value)) throw ModelParameterError(key, "must be finite" + got);
    if (rule == Rule::Positive && !(value > 0)) throw ModelParameterError(key, "must be > 0" + got);
    if (rule == Rule::Fraction && !(value > 0 && value < 1))
        throw ModelParameterError(key, "must be a fraction in (0, 1)" + got);
    if (rule == Rule::AboveOne && !(value > 1)) throw ModelParameterError(key, "must be > 1" + got);
}
}  // namespace

void validate(const MuscleParams& m) {
    check("muscle.max_isometric_force_N", m.maxIsometricForce, Rule::Positive);
    check("muscle.max_shortening_velocity_m_per_s", m.maxShorteningVelocity, Rule::Positive);
    check("muscle.optimal_fascicle_length_m", m.optimalFascicleLength, Rule::Positive);
    check("muscle.tendon_slack_length_m", m.tendonSlackLength, Rule::Positive);
    check("muscle.tendon_stiffness_N_per_m", m.tendonStiffness, Rule::Positive);
    check("muscle.curves.force_length_width", m.curves.flWidth, Rule::Positive);
    check("muscle.curves.force_length_residual", m.curves.flResidual, Rule::Fraction);
    check("muscle.curves.force_velocity_K", m.curves.fvShapeK, Rule::Positive);
    check("muscle.curves.force_velocity_eccentric_N", m.curves.fvEccentricN, Rule::AboveOne);
    check("muscle.curves.force_velocity_eccentric_slope", m.curves.fvEccentricSlope,
          Rule::Positive);
    if (m.curves.curveSet != "geyer2010")
        throw ModelParameterError("muscle.curves.set", "unknown curve set '" + m.curves.curveSet +
                                                           "'; supported: geyer2010");
}

}  // namespace exotendon
