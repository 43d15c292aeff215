#pragma once
/// @file
/// The line a force element of the ankle pulls along (§3, §8, §13.2): what MuscleForce and
/// ClutchSpringForce read of their path at a State, and how a tension along it loads the
/// system's pins. AnkleMusclePath is the MTU's straight path of model/AnkleModelSimbody.h (the
/// lumped unit's, the soleus's with its own rest length): the elements built on an
/// AnkleModelSimbody alone take it, value for value as they computed it before there was a
/// choice. The gastrocnemius's path over the ankle and the knee is GastrocnemiusMusclePath of
/// model/TricepsSkeleton.h.
///
/// Lengths [m], moment arms [m] (> 0: the tension plantarflexes), velocities [m/s], lengthening
/// positive; a tension F [N] ≥ 0 pulls the path's ends together.

#include <Simbody.h>

#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/AnkleModelSimbody.h"

namespace exotendon {

class MusclePath {
  public:
    virtual ~MusclePath() = default;
    /// L and the plantarflexion moment arm r_A = ∂L/∂θ_A (State realized to Position).
    virtual PathGeometry calcGeometry(const SimTK::State& state) const = 0;
    /// The same and dL/dt (State realized to Velocity).
    virtual PathKinematics calcKinematics(const SimTK::State& state) const = 0;
    /// Adds the generalized forces of the tension `tension` [N] along the path to
    /// `mobilityForces` (State realized to Position): −(∂L/∂q)·F on every coordinate q it spans.
    virtual void applyTension(const SimTK::State& state, double tension,
                              SimTK::Vector& mobilityForces) const = 0;
};

/// The MTU's straight path of `model` (calcPathGeometry, calcPathKinematics; the tension's
/// moment −r·F on the foot's pin). `model` must outlive the path.
class AnkleMusclePath : public MusclePath {
  public:
    explicit AnkleMusclePath(const AnkleModelSimbody& model) : model_(model) {}
    PathGeometry calcGeometry(const SimTK::State& state) const override {
        return model_.calcPathGeometry(state);
    }
    PathKinematics calcKinematics(const SimTK::State& state) const override {
        return model_.calcPathKinematics(state);
    }
    void applyTension(const SimTK::State& state, double tension,
                      SimTK::Vector& mobilityForces) const override {
        model_.getFoot().applyOneMobilityForce(
            state, 0, -model_.calcPathGeometry(state).momentArm * tension, mobilityForces);
    }

  private:
    const AnkleModelSimbody& model_;
};

}  // namespace exotendon
