#pragma once
/// @file
/// What an integrator needs from a hybrid dynamical system (§8): a continuous state y with
/// dy/dt = f(t, y; discrete state), witness functions g(t, y) whose located zeros are events,
/// scheduled event times, and handlers that may change the discrete state (and y) at an event.
/// CvodeIntegrator integrates any OdeSystem; the fast forward model and the adapter that realizes
/// the Simbody system in every right-hand side are the two implementations.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace exotendon {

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
    /// The handler may change the discrete state and y (size getStateCount()). Returns a text
    /// for the event log per event it acted on (empty: nothing changed).
    virtual std::vector<std::string> handleWitnessEvents(double t, double* y,
                                                         const std::vector<int>& crossing) = 0;
    /// The first scheduled event time strictly after t (infinity if none).
    virtual double getNextScheduledTime(double t) const {
        (void)t;
        return std::numeric_limits<double>::infinity();
    }
    /// Handles the scheduled event at time t (reached exactly); returns log texts.
    virtual std::vector<std::string> handleScheduledEvent(double t, double* y) {
        (void)t, (void)y;
        return {};
    }
};

}  // namespace exotendon
