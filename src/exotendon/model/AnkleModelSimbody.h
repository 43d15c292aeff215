#pragma once
/// @file
/// The Simbody side of AnkleModel (its private implementation, published for the layers that
/// add Simbody force elements or integrate the system, §8). Includes Simbody.h: include it
/// only from sources that need Simbody. Frames, signs, stations and segment properties are
/// documented in model/AnkleModel.h.
///
/// Adding force elements: add them to updForces() (e.g. a SimTK::Force::Custom using getFoot(),
/// getShank(), getOriginInShank(), getInsertionInFoot()), then call realizeTopology(). The model
/// also notices a stale topology by itself (System topology version vs. its states') and
/// re-realizes it before its next computation, so its own path computations keep working.

#include <Simbody.h>

#include "exotendon/core/ModelParams.h"
#include "exotendon/model/AnkleModel.h"

namespace exotendon {

/// Mass properties of the two segments, derived from BodyParams (SI).
struct SegmentProperties {
    double shankLength;           ///< [m]
    double shankMass;             ///< [kg]
    double shankComHeight;        ///< COM above the ankle centre [m]
    double shankInertiaAboutCom;  ///< central moment, isotropic [kg·m²]
    double footLength;            ///< [m]
    double footMass;              ///< [kg]
    double footComAnterior;       ///< COM anterior of the ankle centre (foot +x) [m]
    double footInertiaAboutCom;   ///< central moment, isotropic [kg·m²]
};

/// Length and moment arm of the MTU path (what a Position-stage State determines).
struct PathGeometry {
    double length;     ///< L_MTU [m]
    double momentArm;  ///< r = dL_MTU/dθ [m]; > 0 = plantarflexion moment arm
};

class AnkleModelSimbody {
  public:
    /// Validates the parameters (ParameterError naming the key) and builds the system.
    explicit AnkleModelSimbody(const ModelParams& params);
    AnkleModelSimbody(const AnkleModelSimbody&) = delete;
    AnkleModelSimbody& operator=(const AnkleModelSimbody&) = delete;

    const ModelParams& getParams() const { return params_; }
    const SegmentProperties& getSegments() const { return segments_; }

    const SimTK::MultibodySystem& getSystem() const { return system_; }
    SimTK::MultibodySystem& updSystem() { return system_; }
    const SimTK::SimbodyMatterSubsystem& getMatter() const { return matter_; }
    SimTK::SimbodyMatterSubsystem& updMatter() { return matter_; }
    const SimTK::GeneralForceSubsystem& getForces() const { return forces_; }
    SimTK::GeneralForceSubsystem& updForces() { return forces_; }

    SimTK::MobilizedBodyIndex getShankIndex() const { return shankIndex_; }
    SimTK::MobilizedBodyIndex getFootIndex() const { return footIndex_; }
    /// the shank, a MobilizedBody::Weld to Ground
    const SimTK::MobilizedBody& getShank() const;
    /// the foot's pin; q = θ [rad], u = θ̇ [rad/s], dorsiflexion positive
    const SimTK::MobilizedBody::Pin& getFoot() const;

    /// MTU origin O = (0, h, 0) in the shank frame [m]
    const SimTK::Vec3& getOriginInShank() const { return originInShank_; }
    /// MTU insertion I = (−d, 0, 0) in the foot frame [m]
    const SimTK::Vec3& getInsertionInFoot() const { return insertionInFoot_; }

    /// Realizes the system's topology (again) and refreshes the model's default and scratch
    /// States; call it after adding force elements. Invalidates States made before.
    void realizeTopology() const;
    /// The default State (θ = 0, θ̇ = 0), topology-realized; refreshed first if stale.
    const SimTK::State& getDefaultState() const;

    /// From a State whose position kinematics are realized (Stage::Position, or
    /// SimbodyMatterSubsystem::realizePositionKinematics): L_MTU = |p_I − p_O| from Simbody's
    /// station locations in Ground, and r = ê·(J_I − J_O)·e_u, ê = (p_I − p_O)/L_MTU, the
    /// lengthening velocity at θ̇ = 1 (the State's own u is not used): the origin is on the shank,
    /// so J_O·e_u = 0, and J_I·e_u = v + ω × (p_I − p_B) with (ω, v) the pin's hinge column
    /// (Simbody's getHCol) and p_B the foot's origin.
    PathGeometry calcPathGeometry(const SimTK::State& state) const;
    /// The dorsiflexor's path (§12), as calcPathGeometry() for its stations: L_DF and
    /// r_DF = −dL_DF/dθ (> 0: its tension dorsiflexes). Throws ParameterError
    /// ("dorsiflexor") if the model has none.
    PathGeometry calcDorsiflexorPathGeometry(const SimTK::State& state) const;
    /// dorsiflexor origin on the shank axis, (0, h_DF, 0) [m] (zero without a dorsiflexor)
    const SimTK::Vec3& getDorsiflexorOriginInShank() const { return dfOriginInShank_; }
    /// dorsiflexor insertion, (d_DF, 0, 0) in the foot frame [m] (zero without a dorsiflexor)
    const SimTK::Vec3& getDorsiflexorInsertionInFoot() const { return dfInsertionInFoot_; }
    /// As calcPathGeometry(), plus dL_MTU/dt = ê·(v_I − v_O) from Simbody's station velocities;
    /// the State must be realized to at least Stage::Velocity.
    PathKinematics calcPathKinematics(const SimTK::State& state) const;
    /// Sets q = θ [rad], u = θ̇ [rad/s] in the scratch State, realizes Velocity and returns
    /// calcPathKinematics() of it. NOT thread-safe (mutates the scratch State).
    PathKinematics calcPathKinematics(double angle, double angularVelocity) const;

  private:
    void refreshIfStale() const;
    SimTK::Vec3 calcPathVector(const SimTK::State& state) const;  ///< p_I − p_O in Ground [m]
    // L and dL/dθ of the straight path between `origin` (shank) and `insertion` (foot)
    PathGeometry calcStraightPath(const SimTK::State& state, const SimTK::Vec3& origin,
                                  const SimTK::Vec3& insertion) const;

    ModelParams params_;
    SegmentProperties segments_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    SimTK::MobilizedBodyIndex shankIndex_;
    SimTK::MobilizedBodyIndex footIndex_;
    SimTK::Vec3 originInShank_;
    SimTK::Vec3 insertionInFoot_;
    SimTK::Vec3 dfOriginInShank_{0, 0, 0};
    SimTK::Vec3 dfInsertionInFoot_{0, 0, 0};
    mutable SimTK::State defaultState_;
    mutable SimTK::State scratchState_;
};

}  // namespace exotendon
