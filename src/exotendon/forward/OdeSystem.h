#pragma once
/// @file
/// What an integrator needs from a hybrid dynamical system (§8): a continuous state y with
/// dy/dt = f(t, y; discrete state), witness functions g(t, y) whose located zeros are events,
/// scheduled event times, and handlers that may change the discrete state (and y) at an event.
/// CvodeIntegrator integrates any OdeSystem; the fast forward model and the adapter that realizes
/// the Simbody system in every right-hand side are the two implementations.

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "exotendon/core/ClutchEvents.h"

namespace exotendon {

/// What a hybrid system did at an event (§8).
enum class SystemEventKind {
    ClutchEngaged,   ///< the ankle turned to dorsiflexion: the spring engaged (L_EXO0 set)
    ClutchReleased,  ///< the turn after push-off: the spring released
    HeelStrike,      ///< a new stride: the clutch re-armed (`clutch` says what else it did)
    ActiveBranch,    ///< the muscle took the active branch of the contraction dynamics
    PassiveBranch,   ///< the muscle took the passive branch
    Other            ///< any other system's event (e.g. a test system's witness)
};

/// One event a system acted on: a typed record, formatted only when written
/// (forward/ForwardModel.h describeEvent, output/ForwardOutput.h).
struct SystemEvent {
    SystemEventKind kind = SystemEventKind::Other;
    /// HeelStrike: what it did to the clutch (None: re-armed; Released: released an engaged
    /// clutch and re-armed; Engaged: engaged it, no early-stance turn)
    ClutchTransition clutch = ClutchTransition::None;
    double angle = std::numeric_limits<double>::quiet_NaN();           ///< θ at the event [rad]
    double exoSlackLength = std::numeric_limits<double>::quiet_NaN();  ///< L_EXO0 set [m]
    double exoForce = std::numeric_limits<double>::quiet_NaN();  ///< F_EXO before a release [N]
    /// branch switches: the contraction witnesses that crossed (+1 rising, −1 falling, 0 not):
    /// activation capacity a·f_L, demand above f_V's lower range, demand below the plateau
    std::array<int, 3> crossing{};
};

class OdeSystem {
  public:
    virtual ~OdeSystem() = default;

    /// number of continuous states (fixed)
    virtual std::size_t getStateCount() const = 0;
    /// number of witness functions (fixed)
    virtual std::size_t getWitnessCount() const = 0;
    /// Names of the states, for error messages.
    virtual std::string getStateName(std::size_t i) const { return "y[" + std::to_string(i) + "]"; }

    /// dy/dt at (t, y) in the current discrete state. May throw (the integrator reports it).
    virtual void calcDerivative(double t, const double* y, double* ydot) = 0;
    /// g(t, y), getWitnessCount() values.
    virtual void calcWitnesses(double t, const double* y, double* g) = 0;
    /// Located zeros of witnesses at time t: `crossing[k]` = +1 (rising), −1 (falling), 0 (none).
    /// The handler may change the discrete state and y (size getStateCount()). Returns the
    /// events it acted on (empty: nothing changed, the integrator goes on without a restart).
    virtual std::vector<SystemEvent> handleWitnessEvents(double t, double* y,
                                                         const std::vector<int>& crossing) = 0;
    /// The first scheduled event time strictly after t (infinity if none).
    virtual double getNextScheduledTime(double t) const {
        (void)t;
        return std::numeric_limits<double>::infinity();
    }
    /// Handles the scheduled event at time t (reached exactly); returns the events acted on.
    virtual std::vector<SystemEvent> handleScheduledEvent(double t, double* y) {
        (void)t, (void)y;
        return {};
    }
    /// Whether an event the handler acted on changed the right-hand side (or y), so that the
    /// integrator must restart there. An event that changes only what the outputs report (the
    /// clutch under prescribed kinematics, which the muscle does not feel) needs no restart: the
    /// integration goes on through it with its order and step size.
    virtual bool changesDynamics(const SystemEvent& event) const {
        (void)event;
        return true;
    }
};

}  // namespace exotendon
