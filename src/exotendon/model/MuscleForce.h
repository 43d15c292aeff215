#pragma once
/// @file
/// A Hill MTU as a Simbody force element (§4, §8): a SimTK::Force::Custom on a path
/// (model/MusclePath.h) — the lumped plantarflexor's straight path of model/AnkleModel.h, or a
/// unit of the split triceps on its own (§13.2: the soleus's straight path, the gastrocnemius's
/// over the ankle and the knee, model/TricepsSkeleton.h).
///
/// State it allocates (realizeTopology):
///   - continuous Z: z₀ = L_CE/L_CE0 (fascicle length normalised by the optimal length), and,
///     with an excitation input, z₁ = a (activation);
///   - discrete: the contraction branch (core/ContractionDynamics.h), changed only by the
///     branch-switch event handlers this element provides (addEventHandlers()).
/// Force: the tendon force F_SEE(L_MTU − L_CE) pulls along the path (MusclePath::applyTension);
/// on the ankle's pin that is the mobility torque −r·F_SEE (θ is dorsiflexion positive; the MTU
/// plantarflexes). L_MTU, r and V_MTU come from the path at the State (for the straight path
/// Simbody's station kinematics, AnkleModelSimbody::calcPathKinematics).
/// Derivatives (realizeDynamics): dz₀/dt = V_CE/L_CE0 with V_CE from calcContraction() of the
/// core, dz₁/dt = calcActivationRate() of the core — the same functions the fast right-hand side
/// of forward/ForwardModel.h calls.
/// Event triggers (required stage Velocity, so they may use Position-stage quantities): the
/// three contraction witnesses w₀, w₁, w₂ [N], rising and falling; their handler re-selects the
/// branch with selectContractionBranch() (the direction of a crossing is the witness's sign
/// after it).

#include <Simbody.h>

#include <array>
#include <memory>

#include "exotendon/core/ActivationDynamics.h"
#include "exotendon/core/ContractionDynamics.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/model/AnkleModelSimbody.h"
#include "exotendon/model/MusclePath.h"

namespace exotendon {

class MuscleForce : public SimTK::Force::Custom {
  public:
    struct Config {
        MuscleParams muscle{};
        ContractionOptions contraction;
        ActivationTimeConstants activationTimeConstants;
        NeuralSignal neural;  ///< activation (as given) or excitation (through the dynamics)
    };

    /// Adds the element to `forces` (of `model`'s system) on the MTU's straight path of `model`
    /// (AnkleMusclePath). `model` must outlive the system's use.
    MuscleForce(SimTK::GeneralForceSubsystem& forces, const AnkleModelSimbody& model,
                const Config& config);
    /// Adds the element to `forces` (of `system`) on `path`. `system` must outlive its use.
    MuscleForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MultibodySystem& system,
                std::shared_ptr<const MusclePath> path, const Config& config);
    MuscleForce() = default;

    const Config& getConfig() const;

    double getNormalizedFascicleLength(const SimTK::State& state) const;  ///< L_CE/L_CE0
    void setNormalizedFascicleLength(SimTK::State& state, double value) const;
    double getFascicleLength(const SimTK::State& state) const;  ///< L_CE [m]
    /// a [-]: the input at the State's time (activation input) or the state z₁ (excitation)
    double getActivation(const SimTK::State& state) const;
    /// sets z₁ (excitation input only; ignored otherwise)
    void setActivation(SimTK::State& state, double value) const;
    ContractionBranch getBranch(const SimTK::State& state) const;
    void setBranch(SimTK::State& state, ContractionBranch branch) const;

    /// V_CE and the forces (State realized to Velocity).
    ContractionResult calcContraction(const SimTK::State& state) const;
    /// w₀, w₁, w₂ [N] (State realized to Position).
    std::array<double, kContractionWitnessCount> calcWitnesses(const SimTK::State& state) const;
    /// Re-selects the branch after witness crossings (`crossing[k]` +1 rising, −1 falling, 0
    /// none; selectContractionBranch()); returns true if it changed. Realizes Position.
    bool applyWitnessCrossings(SimTK::State& state,
                               const std::array<int, kContractionWitnessCount>& crossing) const;

    /// Adds the three branch-switch triggers to `system` (which owns them); returns them in
    /// witness order (for integrators that evaluate them directly).
    std::array<const SimTK::TriggeredEventHandler*, kContractionWitnessCount> addEventHandlers(
        SimTK::MultibodySystem& system) const;

  private:
    class Impl;  // the Force::Custom::Implementation (a handle has no data members)
    const Impl& getImpl() const;
};

}  // namespace exotendon
