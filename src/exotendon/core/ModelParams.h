#pragma once
/// @file
/// Typed parameter structs: everything a model file (models/*.json) holds (§2, §3, §4).
/// All values SI. Defaults are deliberately absent: a model comes from a file (or is filled in by
/// code that says where each number came from); see models/baseline.json for M_bio.

#include <cmath>
#include <string>
#include <vector>

namespace exotendon {

/// Hill-type curve constants of the `geyer2010` set (Geyer & Herr 2010), §4.
struct CurveParams {
    std::string curveSet;     ///< name of the curve set; only "geyer2010" so far
    double flWidth;           ///< w: width of the active force-length curve [1/L_CE0]
    double flResidual;        ///< f_L at L_CE = L_CE0·(1 ± w), i.e. c = ln(flResidual) [-]
    double fvShapeK;          ///< K: curvature of the force-velocity curve [-]
    double fvEccentricN;      ///< N: eccentric force plateau of f_V [-]
    double fvEccentricSlope;  ///< 7.56: eccentric slope factor [-]
};

/// Muscle properties the metabolic models of §12 need (muscle mass m = F_max/σ·ρ·L_CE0 and the
/// fibre-type mix). A model file may omit its `metabolics` block: then the values below apply,
/// OpenSim 4.6's probe defaults (σ = 0.25 MPa, ρ = 1059.7 kg/m³, slow-twitch fraction 0.5).
struct MetabolicParams {
    double specificTension = 0.25e6;  ///< σ [Pa]
    double density = 1059.7;          ///< ρ [kg/m³]
    double slowTwitchFraction = 0.5;  ///< fraction of slow-twitch fibres f_ST ∈ [0, 1] [-]
};

/// A lumped muscle-tendon unit: the plantarflexors (§2) or the dorsiflexors (§12). Pennation:
/// none.
struct MuscleParams {
    double maxIsometricForce;      ///< F_max [N]
    double maxShorteningVelocity;  ///< V_max > 0 [m/s]
    double optimalFascicleLength;  ///< L_CE0 [m]
    double tendonSlackLength;      ///< L_SEE0 [m]
    double tendonStiffness;        ///< K_SEE, linear [N/m]
    CurveParams curves;
    MetabolicParams metabolics;  ///< for the metabolic models of §12
};

/// Checks the muscle parameters (§2, §4) wherever they come from — a model file, a calibration,
/// code: every value finite; F_max, V_max, L_CE0, L_SEE0, K_SEE, w, K and the eccentric slope
/// > 0; the f_L residual in (0, 1); N > 1; the curve set one the project has ("geyer2010").
/// Throws ParameterError naming the model-file key of the first fault (e.g.
/// "muscle.tendon_stiffness_N_per_m"). Called by every constructor that takes them.
void validate(const MuscleParams& muscle);

/// The rule a numeric parameter obeys (besides being finite).
enum class ParameterRule {
    Positive,  ///< > 0
    Fraction,  ///< in (0, 1)
    AboveOne   ///< > 1
};

/// Throws ParameterError naming `key` (and `file` when given) if `value` is not finite or
/// breaks `rule`; the one numeric check of validate() and of the model-file reader.
void checkParameter(const std::string& key, double value, ParameterRule rule,
                    const std::string& file = "");

/// The plausible body masses [kg] of a model file's `body.mass_kg`, `--scale-to-mass` and a batch
/// manifest's `mass`: wide, to catch unit slips (grams, a mass of 0.07 t) rather than to judge
/// anyone (a child of 6 weighs ≈ 20 kg).
inline constexpr double kMinBodyMass = 20, kMaxBodyMass = 300;

/// A plausible range of a model-file number: wide, meant to catch a unit slip (kN for N, N/mm
/// for N/m, cm for m), not to judge a subject or a muscle.
struct PlausibleRange {
    const char* key;       ///< dotted model-file key, e.g. "body.mass_kg"
    double min, max;       ///< bounds, inclusive, in the key's unit
    const char* unit;      ///< the key's unit, e.g. "kg"
    const char* tooSmall;  ///< the likely slip of a value below min, e.g. "a force in kN"
    const char* tooLarge;  ///< the likely slip of a value above max, e.g. "a mass in grams"
};

/// The plausible ranges of the model file's numbers that have one (body mass and height, shank
/// length, segment mass fractions, F_max and K_SEE of both muscles); see ModelParams.cpp for the
/// sources of the bounds.
const std::vector<PlausibleRange>& plausibleRanges();

/// Throws ParameterError naming `key`, the value, the range and the likely unit slip if
/// `key` has a plausible range (plausibleRanges()) and `value` lies outside it.
void checkPlausible(const std::string& key, double value, const std::string& file = "");

/// The Hill curve sets the project has (§4): {"geyer2010"}.
const std::vector<std::string>& supportedCurveSets();

/// Throws ParameterError for "muscle.curves.set" if `curveSet` is not supported.
void checkCurveSet(const std::string& curveSet, const std::string& file = "");

/// Skeleton and MTU path (§3). The origin height follows from the rest length:
/// h = sqrt(L_MTU0² − d²), so that L_MTU(θ = 0) = L_MTU0.
struct GeometryParams {
    double mtuRestLength;       ///< L_MTU0 = path length at θ = 0 [m]
    double insertionPosterior;  ///< d: insertion posterior of the ankle centre, foot frame [m]

    /// origin height h above the ankle centre on the shank axis [m]
    double originHeight() const {
        return std::sqrt(mtuRestLength * mtuRestLength - insertionPosterior * insertionPosterior);
    }
};

/// Body size and the anthropometric table used for segment inertias (§3). Segment mass is a
/// fraction of body mass; length a fraction of height (or given); the centre of mass and the
/// radius of gyration about it are fractions of segment length (Winter 2009, Table 4.1).
struct BodyParams {
    double mass;                      ///< body mass [kg]
    double height;                    ///< body height [m]
    double shankLength;               ///< L_SHANK [m]
    double shankMassFraction;         ///< shank mass / body mass [-]
    double shankComFraction;          ///< shank COM from the knee / shank length [-]
    double shankGyrationFraction;     ///< shank radius of gyration about its COM / length [-]
    double footMassFraction;          ///< foot mass / body mass [-]
    double footLengthFraction;        ///< foot length / body height [-]
    double footComFraction;           ///< foot COM anterior of the ankle / foot length [-]
    double footGyrationFraction;      ///< foot radius of gyration about its COM / foot length [-]
    std::string anthropometrySource;  ///< where the fractions come from (free text; may be empty)
};

/// The lumped dorsiflexor unit of §12 (tibialis anterior with the toe extensors): its muscle
/// (same curve set as the plantarflexors) and a straight path from the shank axis to a station
/// d_DF anterior of the ankle centre at the joint's height on the foot. Dorsiflexion shortens it:
///   L_DF(θ)² = h² + d² − 2·h·d·sin θ,  r_DF = −dL_DF/dθ = h·d·cos θ/L_DF > 0,
/// h = sqrt(L_DF0² − d²).
struct DorsiflexorParams {
    MuscleParams muscle;       ///< F_max, V_max, L_CE0, L_SEE0, K_SEE; curves = the PF's
    double mtuRestLength;      ///< L_DF0 = path length at θ = 0 [m]
    double insertionAnterior;  ///< d_DF: insertion anterior of the ankle centre, foot frame [m]
    std::string source;        ///< where the values come from (free text; may be empty)

    /// origin height h above the ankle centre on the shank axis [m]
    double originHeight() const {
        return std::sqrt(mtuRestLength * mtuRestLength - insertionAnterior * insertionAnterior);
    }
};

/// Everything a model file holds.
struct ModelParams {
    std::string name;  ///< e.g. "M_bio"
    BodyParams body;
    MuscleParams muscle;
    GeometryParams geometry;
    bool hasDorsiflexor = false;    ///< the file has a `dorsiflexor` block
    DorsiflexorParams dorsiflexor;  ///< valid only if hasDorsiflexor
    std::string description;        ///< free text (may be empty)
};

}  // namespace exotendon
