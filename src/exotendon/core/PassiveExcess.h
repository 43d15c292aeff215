#pragma once
/// @file
/// The passive branch of the inverse replay and its policy (§6.4 of docs/model.md).
///
/// Where the fascicle length that would carry the demand, L_CE = L_MTU − L_SEE0 − F_demand/K_SEE,
/// stretches the parallel elastic element beyond the demand (F_PE(L_CE) > F_demand), the muscle
/// cannot deliver as little as asked: it is inactive (a = 0) and the unit sits at its passive
/// equilibrium F_SEE(L_MTU − L_CE) = F_PE(L_CE), L_CE > L_CE0 (closed form in
/// core/ContractionDynamics.h, calcPassiveEquilibrium). The unit then carries F_MTU = F_PE, more
/// than the demand; the difference, the *passive excess* F_MTU − F_demand [N] (as a moment
/// r·(F_MTU − F_demand) [N·m]), is a plantarflexing deviation from moment invariance. The same
/// classification applies to a forward simulation's state (passiveExcessForce).

#include "exotendon/core/ModelParams.h"

namespace exotendon {

/// What happens to the passive excess (one option for the inverse replay and the forward
/// simulation alike).
enum class PassiveExcessPolicy {
    Deviate,    ///< reported, not costed (the paper's reading; default)
    Compensate  ///< the dorsiflexors cancel it: it joins m_DF_mtu and so W_comp
};

/// "deviate" or "compensate".
const char* toString(PassiveExcessPolicy policy);

/// The unit's state at one sample of the inverse replay (§6.3–§6.4).
struct UnitState {
    double fascicleLength;  ///< L_CE [m]
    double tendonLength;    ///< L_SEE = L_MTU − L_CE [m]
    double force;           ///< F_MTU = F_SEE [N]
    bool passive;           ///< on the passive branch (a = 0, F_MTU = F_PE > demand)
};

/// The state that carries `demandForce` [N] ≥ 0 at MTU length `mtuLength` [m]:
///   L_SEE = L_SEE0 + F/K_SEE, L_CE = L_MTU − L_SEE, unless F_PE(L_CE) > F; then the passive
///   equilibrium (F_MTU = F_SEE = F_PE(L_CE) > F).
UnitState calcUnitState(const MuscleParams& p, double mtuLength, double demandForce);

/// The passive excess [N] of a state with unit force `force` [N] and parallel elastic force
/// `passiveForce` [N] against the demand `demandForce` [N]: force − demand where
/// passiveForce > demandForce (the passive element alone exceeds the demand), else 0.
double passiveExcessForce(double force, double passiveForce, double demandForce);

}  // namespace exotendon
