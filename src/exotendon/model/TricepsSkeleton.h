#pragma once
/// @file
/// The Simbody skeleton of the split triceps (§13.2): the ankle model's shank (welded to Ground,
/// the ankle centre at the origin) and foot (a pin at the ankle, θ dorsiflexion positive), and a
/// thigh on a knee pin at the shank's length above the ankle (q = knee flexion θ_K, turning the
/// thigh about +z, model/AnkleModel.h's axis; addThigh). Stations: the gastrocnemius's origin P
/// and the condyle circle's centre C on the thigh, the calcaneal insertion Q on the foot. The
/// path through them (gastrocnemiusPathThrough of core/Triceps.h) at a posture uses the
/// stations' locations in Ground as Simbody realizes them (calcGastrocnemiusAtStations), so the
/// closed form of gastrocnemiusGeometry() is checked against the multibody system (test
/// TricepsSkeleton.*). The thigh carries no mass: its motion is prescribed (the knee angle of the
/// stride), so only its kinematics enter.
///
/// The forward model of the gastrocnemius on the Simbody engine (forward/SimbodyForwardModel.h)
/// adds the thigh to the ankle model's own system and pulls along GastrocnemiusMusclePath: L_GAS
/// and r_A, r_K through the stations, V_GAS = r_A·θ̇_A − r_K·θ̇_K from the two pins' rates (exact
/// for a path of two coordinates), the tension's generalized forces −r_A·F on the ankle's pin and
/// +r_K·F on the knee's (r_K = −∂L/∂θ_K: the tension flexes the knee).

#include <Simbody.h>

#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Triceps.h"
#include "exotendon/model/MusclePath.h"

namespace exotendon {

/// Adds the thigh to `shank`'s tree: a massless body on a pin whose z axis passes through the
/// knee centre, path.kneeHeight up the shank's axis; returns its index (q = θ_K, flexion
/// positive). Its motion must be prescribed (a massless body has no dynamics of its own).
SimTK::MobilizedBodyIndex addThigh(SimTK::MobilizedBody& shank, const GastrocnemiusPath& path);

/// L_GAS, r_A, r_K through the stations of `foot` (Q) and `thigh` (P, C) as `state` (realized to
/// Position) places them.
GastrocnemiusGeometry calcGastrocnemiusAtStations(const SimTK::State& state,
                                                  const SimTK::MobilizedBody& foot,
                                                  const SimTK::MobilizedBody& thigh,
                                                  const GastrocnemiusPath& path);

/// The gastrocnemius's path as a MusclePath of a system whose foot and thigh (addThigh) are the
/// mobilized bodies `foot` and `thigh` of `matter`, which must outlive it.
class GastrocnemiusMusclePath : public MusclePath {
  public:
    GastrocnemiusMusclePath(const SimTK::SimbodyMatterSubsystem& matter,
                            SimTK::MobilizedBodyIndex foot, SimTK::MobilizedBodyIndex thigh,
                            const GastrocnemiusPath& path)
        : matter_(matter), foot_(foot), thigh_(thigh), path_(path) {}
    /// L_GAS and r_A (State realized to Position)
    PathGeometry calcGeometry(const SimTK::State& state) const override;
    /// and V_GAS = r_A·θ̇_A − r_K·θ̇_K (State realized to Velocity)
    PathKinematics calcKinematics(const SimTK::State& state) const override;
    /// −r_A·F on the ankle's pin, +r_K·F on the knee's
    void applyTension(const SimTK::State& state, double tension,
                      SimTK::Vector& mobilityForces) const override;
    /// L_GAS, r_A, r_K (State realized to Position)
    GastrocnemiusGeometry calcGastrocnemiusGeometry(const SimTK::State& state) const;

  private:
    const SimTK::SimbodyMatterSubsystem& matter_;
    SimTK::MobilizedBodyIndex foot_, thigh_;
    GastrocnemiusPath path_;
};

class TricepsSkeleton {
  public:
    /// The skeleton of `triceps` (its gastrocnemius's path; the knee at its knee height).
    explicit TricepsSkeleton(const TricepsParams& triceps);
    TricepsSkeleton(const TricepsSkeleton&) = delete;
    TricepsSkeleton& operator=(const TricepsSkeleton&) = delete;

    /// L_GAS, r_A, r_K at ankle angle θ_A and knee flexion θ_K [rad], from the stations' Ground
    /// locations at that posture. NOT thread-safe (mutates the scratch State).
    GastrocnemiusGeometry calcGastrocnemiusGeometry(double ankleAngle, double kneeFlexion) const;

    const SimTK::MultibodySystem& getSystem() const { return system_; }
    /// the foot's pin (q = θ_A) and the thigh's knee pin (q = θ_K)
    SimTK::MobilizedBodyIndex getFootIndex() const { return footIndex_; }
    SimTK::MobilizedBodyIndex getThighIndex() const { return thighIndex_; }

  private:
    GastrocnemiusPath path_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::MobilizedBodyIndex footIndex_, thighIndex_;
    mutable SimTK::State state_;
};

}  // namespace exotendon
