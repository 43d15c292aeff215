#pragma once
/// @file
/// The forward model as a Simbody system — the model of record (§8): the ankle model of
/// model/AnkleModelSimbody.h plus
///   - the muscle element (model/MuscleForce.h) with its branch-switch triggers,
///   - the clutch spring element (model/ClutchSpringForce.h) with its θ̇ trigger and heel-strike
///     schedule,
///   - prescribed mode: a Motion::Custom on the pin, θ(t), θ̇(t), θ̈(t) from StrideSignals;
///     free mode: a mobility-torque element applying M_DF + M_ext of forward/StrideSignals.h;
///   - with a unit path (ForwardModelConfig::unitPath, the split triceps's gastrocnemius, §13.2;
///     prescribed mode only): the thigh on its knee pin (model/TricepsSkeleton.h), a
///     Motion::Custom prescribing θ_K(t) from the unit path's knee spline, and both elements on
///     the gastrocnemius's path through the stations (GastrocnemiusMusclePath) in place of the
///     MTU's straight path of model/AnkleModel.h.
/// It is integrated either by Simbody itself (TimeStepper + RungeKuttaMersonIntegrator, which
/// honours the event handlers) or by CvodeIntegrator through SimbodyOdeSystem, which realizes
/// the system in every right-hand side. Both are slow (1–9 µs per realize); they exist to show
/// that the fast ForwardModel integrates the same equations (tests/forward_equivalence_test.cpp).

#include <Simbody.h>

#include <memory>
#include <vector>

#include "exotendon/forward/ForwardModel.h"
#include "exotendon/forward/OdeSystem.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/ClutchSpringForce.h"
#include "exotendon/model/MuscleForce.h"
#include "exotendon/model/MusclePath.h"

namespace exotendon {

class SimbodyForwardModel {
  public:
    /// Builds the system from `params` (its own AnkleModel) and `config` (config.footInertia is
    /// ignored: the foot's inertia is the Simbody body's).
    SimbodyForwardModel(const ModelParams& params, const ForwardModelConfig& config,
                        std::shared_ptr<const StrideSignals> signals);
    SimbodyForwardModel(const SimbodyForwardModel&) = delete;
    SimbodyForwardModel& operator=(const SimbodyForwardModel&) = delete;

    /// The State at t0 [s]: θ, θ̇ from the data (prescribed: by the Motion), L_CE [m], a [-]
    /// (excitation input), clutch armed by the heel strike at t0, the starting branch.
    SimTK::State makeInitialState(double t0, double fascicleLength, double activation) const;
    /// Every quantity at `state` (realizes it to Velocity).
    ForwardSample calcSample(const SimTK::State& state) const;

    /// Integrates with Simbody's RungeKuttaMersonIntegrator (accuracy = its relative error
    /// tolerance) from `initial`, reporting samples at `times` (increasing, times[0] ≥ t0).
    std::vector<ForwardSample> simulateRungeKuttaMerson(const SimTK::State& initial,
                                                        const std::vector<double>& times,
                                                        double accuracy) const;

    const AnkleModel& getModel() const { return model_; }
    const SimTK::MultibodySystem& getSystem() const { return model_.getSimbody().getSystem(); }
    const MuscleForce& getMuscle() const { return muscle_; }
    /// the path both elements pull along (the MTU's straight path, or the unit path's)
    const MusclePath& getPath() const { return *path_; }
    const ClutchSpringForce& getSpring() const { return spring_; }
    const ForwardModelConfig& getConfig() const { return config_; }
    const StrideSignals& getSignals() const { return *signals_; }
    bool isPrescribed() const { return config_.mode == ForwardMode::Prescribed; }
    /// witness handlers in ForwardModel's order: θ̇, w₀, w₁, w₂, then the angle witnesses of
    /// clutch events placed by angle
    const std::vector<const SimTK::TriggeredEventHandler*>& getTriggers() const {
        return triggers_;
    }

  private:
    // the elements' path: the model's straight path, or, with a unit path, the thigh and its
    // motion added to the system and the gastrocnemius's path through the stations
    std::shared_ptr<const MusclePath> addPath();

    ForwardModelConfig config_;
    std::shared_ptr<const StrideSignals> signals_;
    AnkleModel model_;
    std::shared_ptr<const MusclePath> path_;
    MuscleForce muscle_;
    ClutchSpringForce spring_;
    std::vector<const SimTK::TriggeredEventHandler*> triggers_;
};

/// The Simbody system as an OdeSystem: y = Z (prescribed mode) or [q, u, Z] (free mode); every
/// right-hand side sets the State's time and Y, applies the prescribed motion and realizes
/// Stage::Acceleration; witnesses are the Simbody triggers' values; event handling calls the
/// elements' handlers on the State.
class SimbodyOdeSystem : public OdeSystem {
  public:
    SimbodyOdeSystem(const SimbodyForwardModel& model, const SimTK::State& initial);

    std::size_t getStateCount() const override;
    std::size_t getWitnessCount() const override { return model_.getTriggers().size(); }
    void calcDerivative(double t, const double* y, double* ydot) override;
    void calcWitnesses(double t, const double* y, double* g) override;
    std::vector<SystemEvent> handleWitnessEvents(double t, double* y,
                                                 const std::vector<int>& crossing) override;
    double getNextScheduledTime(double t) const override;
    std::vector<SystemEvent> handleScheduledEvent(double t, double* y) override;

    /// the continuous state of `state` in this system's layout
    std::vector<double> getY(const SimTK::State& state) const;
    /// the State at (t, y) in the current discrete state, realized to Velocity
    const SimTK::State& updState(double t, const double* y);

  private:
    void load(double t, const double* y);
    // the record of a clutch transition (`before` sampled before it, `after` the State after)
    SystemEvent clutchEvent(ClutchTransition tr, const ForwardSample& before,
                            const SimTK::State& after) const;
    const SimbodyForwardModel& model_;
    SimTK::State state_;
};

}  // namespace exotendon
