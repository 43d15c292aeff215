#pragma once
/// @file
/// Contraction dynamics of the Hill-type MTU (§4, §8): the fascicle velocity that keeps
/// the contractile element (CE) and the tendon (SEE) in force equilibrium, with a documented
/// passive rule where that equilibrium has no usable solution, and the witness functions that
/// locate the switches between the two. Pure functions; the Simbody muscle element
/// (model/MuscleForce.h) and the fast forward right-hand side (forward/ForwardModel.h) both call
/// them, so the arithmetic exists once.
///
/// **Active branch.** With L_SEE = L_MTU − L_CE, the series equilibrium
///     F_SEE(L_SEE) = a·F_max·f_L(L_CE)·f_V(V_CE) + F_PE(L_CE)
/// gives the demanded force-velocity factor f_V = D/C with the *active demand*
/// D = F_SEE − F_PE [N] and the *active capacity* C = a·F_max·f_L [N]; both f_V branches invert in
/// closed form (inverseForceVelocity), so V_CE = f_V⁻¹(D/C). The inverse is used only where it
/// is well conditioned:
///   - C ≥ C_off = capacityOff·F_max (a → 0 or f_L → 0 make D/C meaningless);
///   - D ≥ fvLow·C, fvLow = −0.05 (slightly below f_V = 0, the shortening limit V_CE = −V_max,
///     on Geyer's curve continued: V_CE(fvLow) ≈ −1.4·V_max). A slack tendon with F_PE = 0 has
///     D = 0 and the genuine solution V_CE = −V_max (the fascicle takes up the slack at maximum
///     speed); a slack or weak tendon against a stretched PE (F_SEE < F_PE) falls below;
///   - D ≤ fvHigh·C, fvHigh = f_V(2·V_max) ≈ 1.5065, just under the eccentric plateau ≈ 1.513 where
///     f_V⁻¹ → ∞ (lengthening faster than twice V_max is not a usable solution).
///
/// **Passive branch** (the documented rule, §8). The tendon relaxes to the state the inverse
/// replay assumes when the muscle is inactive: F_SEE = F_PE, i.e. the fascicle length L*(L_MTU)
/// that solves L_MTU − L* = L_SEE0 + F_PE(L*)/K_SEE (closed form below), approached with a fast
/// first-order time constant τ_p while following the MTU:
///     V_CE = (dL*/dL_MTU)·V_MTU + (L* − L_CE)/τ_p,   τ_p = 2 ms.
/// So the error e = L_CE − L* obeys ė = −e/τ_p exactly. L*: if L_MTU − L_SEE0 ≤ L_CE0 the PE is
/// slack and L* = L_MTU − L_SEE0; else with y = L* − L_CE0, s = w·L_CE0, c = F_max/(K_SEE·s²)
/// and Δ = L_MTU − L_SEE0 − L_CE0 > 0:  c·y² + y − Δ = 0,  y = 2Δ/(1 + √(1 + 4cΔ)),
/// dL*/dL_MTU = 1/√(1 + 4cΔ). An activation floor is *not* used (§8: it leaves a residual
/// force ≈ 1.35·a_min·F_max and makes the system stiff enough for stale-Jacobian Newton steps to
/// be accepted wrongly).
///
/// **Switching.** Three witness functions, continuous in the state, in newtons:
///     w₀ = C − C_thr,  w₁ = D − fvLow·C̄,  w₂ = fvHigh·C̄ − D,   C̄ = max(C, C_thr),
/// with C_thr = C_off in the active branch and C_on = capacityOn·F_max (> C_off, hysteresis) in
/// the passive one. (C̄ = C wherever the active branch holds; the floor keeps w₁, w₂ away from
/// zero while a passive muscle with C → 0 sits at D = 0.) The active branch is left when any
/// witness falls through zero; the passive branch is left when all three are positive. Switches
/// happen only at located roots of these functions (CVODE root finding, or Simbody event triggers),
/// never inside a step.
///
/// Units: lengths [m], velocities [m/s] lengthening-positive, forces [N], activation [-].

#include <array>

#include "exotendon/core/ModelParams.h"

namespace exotendon {

/// Which contraction law is in force.
enum class ContractionBranch : int {
    Active = 0,  ///< series equilibrium solved for V_CE
    Passive = 1  ///< tendon relaxes to F_SEE = F_PE (see the file comment)
};

/// Thresholds and the passive time constant of the contraction dynamics (defaults documented in
/// the file comment).
struct ContractionOptions {
    double capacityOff = 1e-4;           ///< C_off / F_max: leave the active branch below [-]
    double capacityOn = 1.5e-4;          ///< C_on / F_max: may enter the active branch above [-]
    double fvLow = -0.05;                ///< lowest usable demanded f_V [-]
    double maxLengtheningFactor = 2.0;   ///< fvHigh = f_V(factor·V_max) [-]
    double passiveTimeConstant = 0.002;  ///< τ_p [s]
};

/// Number of witness functions of the contraction dynamics.
inline constexpr int kContractionWitnessCount = 3;

/// The muscle at one instant.
struct ContractionResult {
    double tendonForce;       ///< F_SEE = F_MTU [N]
    double passiveForce;      ///< F_PE [N]
    double forceLength;       ///< f_L [-]
    double fascicleVelocity;  ///< V_CE = dL_CE/dt [m/s]
    double forceVelocity;     ///< f_V(V_CE) [-]
    double activeForce;  ///< a·F_max·f_L·max(f_V, 0) [N] (= D in the active branch, D ≥ 0)
};

/// Passive equilibrium fascicle length L*(L_MTU) [m] and its derivative dL*/dL_MTU [-].
struct PassiveEquilibrium {
    double fascicleLength;
    double slope;
};
PassiveEquilibrium calcPassiveEquilibrium(const MuscleParams& p, double mtuLength);

/// The demanded upper force-velocity factor fvHigh = f_V(maxLengtheningFactor·V_max) [-].
double calcForceVelocityHigh(const MuscleParams& p, const ContractionOptions& o);

/// V_CE and the forces at activation a [-], fascicle length L_CE [m], MTU length L_MTU [m] and
/// MTU lengthening velocity V_MTU [m/s], in `branch`.
ContractionResult calcContraction(const MuscleParams& p, const ContractionOptions& o,
                                  ContractionBranch branch, double activation,
                                  double fascicleLength, double mtuLength, double mtuVelocity);

/// The witnesses w₀, w₁, w₂ [N] of the current `branch` (see the file comment).
std::array<double, kContractionWitnessCount> calcContractionWitnesses(
    const MuscleParams& p, const ContractionOptions& o, ContractionBranch branch, double activation,
    double fascicleLength, double mtuLength);

/// The branch after a located root. `crossing[k]` is +1 (w_k rose through 0), −1 (fell) or 0 (no
/// root of w_k): a witness that crossed counts with the sign of its crossing, whatever rounding
/// left in its value; the others count with the sign of their value.
ContractionBranch selectContractionBranch(
    const MuscleParams& p, const ContractionOptions& o, ContractionBranch current,
    double activation, double fascicleLength, double mtuLength,
    const std::array<int, kContractionWitnessCount>& crossing);

/// The branch to start in: active if all witnesses of the passive branch (strict thresholds)
/// are positive, else passive.
ContractionBranch initialContractionBranch(const MuscleParams& p, const ContractionOptions& o,
                                           double activation, double fascicleLength,
                                           double mtuLength);

}  // namespace exotendon
