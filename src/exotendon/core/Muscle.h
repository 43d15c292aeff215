#pragma once
/// @file
/// Hill-type muscle-tendon curves, curve set `geyer2010` (Geyer & Herr 2010), §4. Pure
/// functions on MuscleParams; every division is guarded. Signs: fascicle velocity V_CE is
/// lengthening-positive, V_max > 0.

#include "exotendon/core/ModelParams.h"

namespace exotendon {

/// Active force-length factor [-]:
///   f_L(L_CE) = exp(c·|(L_CE − L_CE0)/(w·L_CE0)|³),  c = ln(flResidual) (= ln 0.05).
/// f_L(L_CE0) = 1 and f_L(L_CE0·(1 ± w)) = flResidual.
double activeForceLength(const MuscleParams& p, double fascicleLength);

/// Force-velocity factor [-], V_CE [m/s] lengthening-positive:
///   shortening (V_CE < 0):  f_V = (V_max + V_CE)/(V_max − K·V_CE)  (negative beyond −V_max:
///                            not clamped, so callers see infeasible demands);
///   lengthening (V_CE ≥ 0): f_V = N + (N − 1)(V_CE − V_max)/(s·K·V_CE + V_max),  s = 7.56.
/// f_V(0) = 1, f_V(−V_max) = 0, f_V → N + (N − 1)/(s·K) (≈ 1.513) as V_CE → ∞.
double forceVelocity(const MuscleParams& p, double fascicleVelocity);

/// Inverse of forceVelocity on its monotonic range: the V_CE [m/s] at which f_V = fv.
///   fv < 1: V_CE = V_max (fv − 1)/(1 + K·fv);   fv ≥ 1: V_CE = V_max (fv − 1)/((N − 1) + s·K(N −
///   fv)).
/// Requires −1/K < fv < forceVelocityPlateau(p); outside it the result is ±infinity.
double inverseForceVelocity(const MuscleParams& p, double fv);

/// The eccentric plateau of f_V [-]: N + (N − 1)/(s·K).
double forceVelocityPlateau(const MuscleParams& p);

/// Parallel elastic force [N]: F_PE = F_max·((L_CE − L_CE0)/(w·L_CE0))² for L_CE > L_CE0, else 0.
double parallelElasticForce(const MuscleParams& p, double fascicleLength);

/// Series elastic (tendon) force [N], linear: F_SEE = K_SEE·(L_SEE − L_SEE0) for L_SEE > L_SEE0,
/// else 0.
double tendonForce(const MuscleParams& p, double tendonLength);

/// Tendon length [m] that carries a force F ≥ 0 [N]: L_SEE = L_SEE0 + F/K_SEE.
double tendonLengthAtForce(const MuscleParams& p, double force);

/// Contractile element force [N]: F_CE = a·F_max·f_L·f_V + F_PE, activation a ∈ [0, 1].
double contractileForce(const MuscleParams& p, double activation, double fascicleLength,
                        double fascicleVelocity);

/// CE active force produced [N]: a·F_max·f_L·max(f_V, 0) (§6.4: never negative; beyond
/// −V_max the muscle produces nothing rather than a pull in the wrong direction).
double activeFiberForce(const MuscleParams& p, double activation, double fl, double fv);

/// Outcome of inverting F_MTU = a·F_max·f_L·f_V + F_PE for the activation (§6.4).
struct ActivationSolution {
    double activation;  ///< a ∈ [0, 1] [-]
    double
        passiveExcess;  ///< F_PE − F_MTU where the muscle is passively over-stretched, else 0 [N]
    double forceDeficit;  ///< F_MTU − F_PE − F_max·f_L·max(f_V, 0) where a = 1 is not enough [N]
    bool feasible;        ///< false where forceDeficit > 0
};

/// Activation that makes the CE carry `force` [N] at the given length [m] and velocity [m/s]:
///   a = (F_MTU − F_PE)/(F_max·f_L·f_V).
/// F_PE > F_MTU → a = 0 and passiveExcess = F_PE − F_MTU. Demand above a = 1
/// (F_MTU − F_PE > F_max·f_L·max(f_V, 0)) → a = 1, infeasible, forceDeficit = the unmet force.
/// The factors f_L and f_V are passed in so callers that already have them do not recompute.
ActivationSolution solveActivation(const MuscleParams& p, double force, double passiveForce,
                                   double fl, double fv);

/// Metabolic rate factor f_met(ṽ) [-] of Sawicki & Khan eqs. 8-10 (exponential fit, after
/// Alexander 1997 / Minetti & Alexander 1997), ṽ = shortening velocity / V_max = −V_CE/V_max:
///   ṽ ≥ 0: f_met = 0.23 − 0.16·e^(−8ṽ);   ṽ < 0: f_met = 0.01 − 0.11·ṽ + 0.06·e^(23ṽ).
double metabolicRateFactor(double normalizedShorteningVelocity);

/// Metabolic power of the CE [W]: P_met = a·F_max·V_max·f_met(−V_CE/V_max).
double metabolicPower(const MuscleParams& p, double activation, double fascicleVelocity);

}  // namespace exotendon
