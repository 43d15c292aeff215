#pragma once
/// @file
/// Metabolic power of one lumped muscle (§7, §12): three models as small pure functions of one
/// sample's muscle state. Velocities lengthening-positive, V = 0 counts as shortening, powers
/// [W] positive when the muscle spends energy. Basal rate: off (it belongs to the whole body).
///
/// - `minetti-alexander` (§7, the default; Sawicki & Khan eqs. 8-10): metabolicPower() of
///   core/Muscle.h, P = a·F_max·V_max·f_met(−V_CE/V_max).
/// - `umberger2010` (Umberger et al. 2003, J Biomech 36:1755, with the changes of Umberger 2010,
///   J R Soc Interface 7:1329), as OpenSim 4.6's Umberger2010MuscleMetabolicsProbe computes it
///   with its default settings (UmbergerOptions).
/// - `bhargava2004` (Bhargava, Pandy & Anderson 2004, J Biomech 37:81), as OpenSim 4.6's
///   Bhargava2004MuscleMetabolicsProbe computes it with its default settings (BhargavaOptions).
///
/// Muscle mass (both OpenSim models): m = F_max/σ·ρ·L_CE0 [kg].

#include <array>
#include <string>

#include "exotendon/core/ModelParams.h"

namespace exotendon {

/// The metabolic models of §12.
enum class MetabolicModel { MinettiAlexander, Umberger2010, Bhargava2004 };

/// Every model, in output order.
inline constexpr std::array<MetabolicModel, 3> kMetabolicModels = {
    MetabolicModel::MinettiAlexander, MetabolicModel::Umberger2010, MetabolicModel::Bhargava2004};

/// "minetti-alexander", "umberger2010", "bhargava2004"
const char* metabolicModelName(MetabolicModel model);
/// The name as it appears in column names: "minetti_alexander", "umberger2010", "bhargava2004".
std::string metabolicModelColumn(MetabolicModel model);
/// The model called `name` (as metabolicModelName gives it); otherwise a ParameterError of the
/// parameter `metabolics` listing the names known.
MetabolicModel parseMetabolicModel(const std::string& name);

/// Muscle mass [kg]: m = F_max/σ·ρ·L_CE0 (0 if σ ≤ 0).
double muscleMass(const MuscleParams& muscle);

/// One sample of a muscle's state, as the energetics see it.
struct MetabolicSample {
    double excitation;        ///< u ∈ [0, 1] [-] (the inverse replay: u = a)
    double activation;        ///< a ∈ [0, 1] [-]
    double fascicleLength;    ///< L_CE [m]
    double fascicleVelocity;  ///< V_CE [m/s], lengthening positive
    double activeForce;       ///< active fibre force a·F_max·f_L·max(f_V, 0) [N]
    double passiveForce;      ///< F_PE [N]
    double forceLength;       ///< f_L(L_CE) [-]
};

/// Settings of the Umberger model; the defaults are OpenSim 4.6's probe defaults. All three
/// flags false is "Umberger 2010 as published" (there is no single "Uchida" switch).
struct UmbergerOptions {
    double aerobicFactor = 1.5;            ///< S: 1.5 for aerobic activity [-]
    bool recruitmentModel = true;          ///< Bhargava's slow-twitch recruitment (Uchida 2016)
    bool includeNegativeWork = true;       ///< W includes lengthening work; α_L = 4·α_S,ST
    bool forbidNegativeTotalPower = true;  ///< raise the shortening heat so that E ≥ 0
    bool minimumHeatRate = true;           ///< total heat ≥ 1 W/kg (Umberger 2003, p. 104)
};

/// Umberger 2010 metabolic power [W], per unit mass in W/kg then × m:
///   A = u if u > a, else (u + a)/2;
///   f = f_ST, or with the recruitment model u_ST = f_ST·sin(πu/2), u_FT = (1 − f_ST)(1 −
///       cos(πu/2)), f = u_ST/(u_ST + u_FT) (f = 1 at u = 0);
///   h_AM = 128·(1 − f) + 25;  AM = S·A^0.6·h_AM for L̃ ≤ 1, S·A^0.6·(0.4 + 0.6·f_L)·h_AM for
///       L̃ > 1  (L̃ = L_CE/L_CE0);
///   ṽ = V_CE/L_CE0 [L_CE0/s]; V_FT = V_max/L_CE0, V_ST = V_FT/2.5; α_FT = 153/V_FT,
///       α_ST = 100/V_ST;
///   ṽ ≤ 0: SH = S·A²·(min(−α_ST·ṽ, 100)·f − α_FT·ṽ·(1 − f));
///   ṽ > 0: SH = S·A·c_L·α_ST·ṽ, c_L = 4 with negative work, else 0.3;  SH ×= f_L if L̃ > 1;
///   W = −F_act·V_CE/m (F_act clamped ≥ 0; 0 when lengthening without negative work);
///   forbid negative: if AM + SH + W < 0, SH −= AM + SH + W;
///   then the floor: AM + SH ≥ 1 W/kg;   P = m·(AM + SH + W).
double umberger2010Power(const MuscleParams& muscle, const MetabolicSample& x,
                         const UmbergerOptions& options = {});

/// Settings of the Bhargava model; the defaults are OpenSim 4.6's probe defaults.
struct BhargavaOptions {
    double activationSlow = 40;    ///< activation heat constant, slow twitch [W/kg]
    double activationFast = 133;   ///< activation heat constant, fast twitch [W/kg]
    double maintenanceSlow = 74;   ///< maintenance heat constant, slow twitch [W/kg]
    double maintenanceFast = 111;  ///< maintenance heat constant, fast twitch [W/kg]
    bool includeNegativeWork = true;
    bool forbidNegativeTotalPower = true;
    bool minimumHeatRate = true;  ///< total heat ≥ 1 W/kg·m
};

/// The fibre-length dependence g(L̃) of Bhargava's maintenance heat [-]: piecewise linear
/// through (0, 0.5), (0.5, 0.5), (1, 1), (1.5, 0), (2, 0), constant beyond.
double bhargavaLengthDependence(double normalizedLength);

/// Bhargava 2004 metabolic power [W] (excitation u only in the activation and maintenance heats):
///   u_ST = f_ST·sin(πu/2), u_FT = (1 − f_ST)(1 − cos(πu/2));
///   A = m·(40·u_ST + 133·u_FT);  M = m·g(L̃)·(74·u_ST + 111·u_FT);
///   SH = −0.25·(F_act + F_PE)·V_CE for V_CE ≤ 0, 0 for V_CE > 0;
///   W = −F_act·V_CE (0 when lengthening without negative work);
///   forbid negative: if A + M + SH + W < 0, SH −= A + M + SH + W;
///   then the floor: A + M + SH ≥ 1 W/kg·m;   P = A + M + SH + W.
double bhargava2004Power(const MuscleParams& muscle, const MetabolicSample& x,
                         const BhargavaOptions& options = {});

/// The power [W] of every model at one sample, in the order of kMetabolicModels.
struct MetabolicPowers {
    double minettiAlexander, umberger2010, bhargava2004;
};
/// All three at once (the recruitment's sine and cosine computed once), each with its default
/// options; equal to metabolicPowerOf for each model.
MetabolicPowers metabolicPowers(const MuscleParams& muscle, const MetabolicSample& x);

/// umberger2010 and bhargava2004 [W] at once (the recruitment's sine and cosine computed once),
/// each with its default options: {umberger2010Power, bhargava2004Power}.
std::array<double, 2> calcOpenSimModelPowers(const MuscleParams& muscle, const MetabolicSample& x);

/// Metabolic power [W] of `model` at sample `x` (minetti-alexander uses a and V_CE only).
double metabolicPowerOf(MetabolicModel model, const MuscleParams& muscle, const MetabolicSample& x);

}  // namespace exotendon
