#pragma once
/// @file
/// The Simbody skeleton of the split triceps (§13.2): the ankle model's shank (welded to Ground,
/// the ankle centre at the origin) and foot (a pin at the ankle, θ dorsiflexion positive), and a
/// thigh on a knee pin at the shank's length above the ankle (q = knee flexion θ_K, turning the
/// thigh about +z, model/AnkleModel.h's axis). Stations: the gastrocnemius's origin P and the
/// condyle circle's centre C on the thigh, the calcaneal insertion Q on the foot. The path
/// through them (gastrocnemiusPathThrough of core/Triceps.h) at a posture uses the stations'
/// locations in Ground as Simbody realizes them, so the closed form of gastrocnemiusGeometry()
/// is checked against the multibody system (test TricepsSkeleton.*). The thigh carries no mass:
/// its motion is prescribed (the knee angle of the stride), so only its kinematics enter.

#include <Simbody.h>

#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Triceps.h"

namespace exotendon {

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
