#pragma once
/// @file
/// The exoskeleton spring behind its ratchet clutch as a Simbody force element (§5, §8): a
/// SimTK::Force::Custom along the MTU's line of action (L_EXO = L_MTU, same moment arm r), the
/// MTU's path a MusclePath (model/MusclePath.h: the straight path of model/AnkleModel.h unless
/// another is given; its moment acts on the ankle's pin).
///
/// Discrete state (Simbody discrete variables it allocates in realizeTopology, invalidating
/// Stage::Dynamics): the clutch phase and L_EXO0, plus the bookkeeping of the event rule
/// (core/ClutchEvents.h: stride start, highest angle since the last counted turn). It changes
/// only in this element's event handlers (addEventHandlers()):
///   - a scheduled heel strike at t_0 + k·T (k ≥ 1, periodic strides): applyHeelStrike();
///   - a trigger on the witness θ̇ (required stage Dynamics; rising = plantar→dorsiflexion turn,
///     falling = maximum): applyAngleTurn(), which engages (L_EXO0 = L_MTU now) or releases;
///   - for clutch events placed by ankle angle, a trigger on θ − θ_engage (rising) and on
///     θ − θ_disengage (falling): applyAngleCrossing();
///   - for clutch events placed by stride percentage, a schedule at the rule's times after the
///     last heel strike (calcNextClutchTime): applyClutchTime().
/// Force while engaged: the device's law, F_EXO = F(ρ·(L_MTU − L_EXO0)) (core/ExoDevice.h; the
/// linear spring of §5 is the linear law at ρ = 1), applied as the mobility torque −m_EXO =
/// −ρ·r·F_EXO on the pin (it plantarflexes); its potential energy is the law's energy E(x). Any
/// integrator that honours Simbody's event handlers (a TimeStepper, or CvodeIntegrator through
/// forward/SimbodyForwardModel.h) gets the same clutch.

#include <Simbody.h>

#include <memory>
#include <vector>

#include "exotendon/core/ClutchEvents.h"
#include "exotendon/core/ExoDevice.h"
#include "exotendon/model/AnkleModelSimbody.h"
#include "exotendon/model/MusclePath.h"

namespace exotendon {

class ClutchSpringForce : public SimTK::Force::Custom {
  public:
    /// Any device of §11 (core/ExoDevice.h; the linear spring of §5 is
    /// ExoDevice::linearSpring): a ratchet spring with its law and lever (moment ρ·r·F), an
    /// angle-engaged spring (θ > θ_on, no clutch), or the powered torque τ at the stride
    /// percentage since the last heel strike (rule.strideDuration); applied as the mobility
    /// torque −m_EXO. The clutch state and events are kept for every device (only ratchet springs
    /// act on them); `rule` from makeClutchEventRule().
    ClutchSpringForce(SimTK::GeneralForceSubsystem& forces, const AnkleModelSimbody& model,
                      const ExoDevice& device, const ClutchEventRule& rule);
    /// The same with L_MTU and r from `path` (a unit's of the split triceps, §13.2, which carries
    /// the spring at K_EXO = 0: the exo acts on the lumped unit's line, so only the clutch's
    /// state is kept, as the fast engine keeps it on the unit's path).
    ClutchSpringForce(SimTK::GeneralForceSubsystem& forces, const AnkleModelSimbody& model,
                      std::shared_ptr<const MusclePath> path, const ExoDevice& device,
                      const ClutchEventRule& rule);
    ClutchSpringForce() = default;

    const ExoDevice& getDevice() const;
    const ClutchEventRule& getRule() const;

    ClutchEventState getClutchState(const SimTK::State& state) const;
    void setClutchState(SimTK::State& state, const ClutchEventState& clutch) const;

    /// F_EXO [N] (State realized to Velocity).
    double calcSpringForce(const SimTK::State& state) const;
    /// The spring's potential energy [J] (what Simbody's System::calcEnergy adds up): the law's
    /// springEnergy at the current stretch while engaged (calcExoEnergy), 0 for the powered
    /// profile (State realized to Position).
    double calcPotentialEnergy(const SimTK::State& state) const;
    /// F_EXO, m_EXO, P_EXO = −m_EXO·θ̇ and whether it acts (State realized to Velocity).
    ExoOutput calcExoOutput(const SimTK::State& state) const;

    /// The heel strike at the State's time (realizes Position). Returns the transition.
    ClutchTransition applyHeelStrike(SimTK::State& state) const;
    /// A zero of θ̇ at the State's time, `direction` +1 rising / −1 falling (realizes Position).
    ClutchTransition applyAngleTurn(SimTK::State& state, int direction) const;
    /// A zero of the angle witness of `event` at the State's time (realizes Position).
    ClutchTransition applyAngleCrossing(SimTK::State& state, ClutchEvent event,
                                        int direction) const;
    /// The scheduled clutch event due at the State's time, if any (realizes Position).
    ClutchTransition applyClutchTime(SimTK::State& state) const;
    /// The next scheduled clutch event strictly after t [s] in the State's clutch state.
    double getNextClutchTime(const SimTK::State& state, double t) const;

    /// Adds the θ̇ trigger, the angle triggers and the clutch schedule the rule needs, and, for a
    /// periodic stride starting at t0 [s] with period T [s], the heel-strike schedule t0 + k·T
    /// (k ≥ 1) to `system`, which owns them.
    struct Handlers {
        const SimTK::TriggeredEventHandler* turn;
        const SimTK::ScheduledEventHandler* heelStrike;  ///< null when not periodic
        /// θ − θ_engage, then θ − θ_disengage, for the events placed by angle
        std::vector<const SimTK::TriggeredEventHandler*> angleCrossings;
        const SimTK::ScheduledEventHandler* clutchSchedule;  ///< null without % events
    };
    Handlers addEventHandlers(SimTK::MultibodySystem& system, double t0, double period,
                              bool periodic) const;

  private:
    class Impl;
    const Impl& getImpl() const;
};

}  // namespace exotendon
