#pragma once
/// @file
/// The skeleton and the plantarflexor path (§3): a Simbody system with a shank fixed to
/// ground and a foot on a pin joint at the ankle, and the straight MTU path between an origin
/// station on the shank and an insertion station on the calcaneus.
///
/// This header does not include Simbody (it is cheap to include). Code that needs the Simbody
/// objects themselves (force elements, integrators) includes model/AnkleModelSimbody.h.
///
/// Frames (all right-handed, SI units):
///  - Ground: x anterior, y up, z lateral (to the right); the ankle joint centre is the origin.
///  - Shank: welded to ground with the identity transform, so its frame coincides with Ground;
///    its long axis is +y, from the ankle centre (y = 0) up to the knee (y = L_SHANK).
///  - Foot: origin at the ankle centre, on a pin about z; at θ = 0 its frame coincides with
///    Ground. Its long axis is +x (the toes are anterior).
///
/// Coordinate θ [rad]: the pin's single q. θ > 0 is dorsiflexion: the foot turns counter-clockwise
/// about +z as seen from +z (toes up, heel down), which lengthens the MTU path. The generalized
/// speed u = dθ/dt [rad/s] (a pin has q̇ = u).
///
/// Path (§3): origin O on the shank axis at height h = sqrt(L_MTU0² − d²) above the ankle
/// centre, O = (0, h, 0) in the shank frame; insertion I at d = 0.041 m posterior of the ankle
/// centre at the joint's height, I = (−d, 0, 0) in the foot frame. L_MTU = |I − O| in Ground;
/// the plantarflexion moment arm is r = dL_MTU/dθ (> 0: the MTU's tension plantarflexes), and the
/// MTU's lengthening velocity is dL_MTU/dt = r·θ̇. All three come from Simbody's station
/// kinematics; model/Geometry.h documents the closed form used only to test them.
///
/// Segments (docs/anthropometry.md; Winter 2009, Table 4.1): mass = fraction × body mass; COM at
/// a fraction of segment length (shank: measured down from the knee; foot: anterior of the ankle
/// along +x at the ankle's height); central moment of inertia m·(ρ·length)² with ρ the radius of
/// gyration fraction. The table gives one (sagittal) radius of gyration, and only the moment about
/// the pin's z axis enters this one-degree-of-freedom model; the central inertia is therefore set
/// isotropic (m·(ρ·length)² about every axis), a valid inertia whose out-of-plane moments play no
/// role. Foot length = footLengthFraction × body height.
///
/// Gravity: none. The system has no gravity force: the foot's weight and the ground reaction enter
/// the free-ankle simulation lumped in M_ext = I_foot·θ̈_data − M_net,data (§8), so gravity in
/// Simbody would count the foot's weight twice.

#include <memory>

#include "exotendon/core/ModelParams.h"

namespace exotendon {

class AnkleModelSimbody;  // the Simbody objects; defined in model/AnkleModelSimbody.h

/// Kinematics of the MTU path at one instant.
struct PathKinematics {
    double length;               ///< L_MTU [m]
    double momentArm;            ///< r = dL_MTU/dθ [m]; > 0 = plantarflexion moment arm
    double lengtheningVelocity;  ///< dL_MTU/dt [m/s]; lengthening positive
};

/// The ankle skeleton and MTU path as a Simbody system (§3). Movable, not copyable; a
/// moved-from AnkleModel may only be destroyed or assigned to.
///
/// Example:
/// @code
/// const AnkleModel model(loadModelFile("models/baseline.json"));
/// const PathKinematics k = model.calcPathKinematics(10 * M_PI / 180, 0.5);  // θ, θ̇ [rad, rad/s]
/// // k.length [m], k.momentArm [m], k.lengtheningVelocity = k.momentArm·0.5 [m/s]
/// const Geometry g = calcGeometry(model, stride.angle);  // L_MTU and r at every sample
/// @endcode
class AnkleModel {
  public:
    /// Builds and topology-realizes the Simbody system. Validates the body and geometry
    /// parameters it uses; throws ParameterError naming the model-file key (e.g.
    /// "geometry.insertion_posterior_m") if one is non-finite or non-physical.
    explicit AnkleModel(const ModelParams& params);
    ~AnkleModel();
    AnkleModel(AnkleModel&&) noexcept;
    AnkleModel& operator=(AnkleModel&&) noexcept;
    AnkleModel(const AnkleModel&) = delete;
    AnkleModel& operator=(const AnkleModel&) = delete;

    /// Path kinematics at ankle angle θ [rad] and angular velocity θ̇ [rad/s]: sets q and u in a
    /// scratch State, realizes Velocity, and takes L_MTU from the station locations, dL_MTU/dt
    /// from the station velocities (unit vector · relative velocity) and r from Simbody's station
    /// Jacobians times a unit pin speed (dL_MTU/dt is linear in u, so r = dL_MTU/dt at u = 1),
    /// so dL_MTU/dt = r·θ̇ is a check, not an identity. Uses a scratch State owned by the
    /// model: NOT thread-safe (use one AnkleModel per thread, or calcGeometry()).
    PathKinematics calcPathKinematics(double angle, double angularVelocity) const;

    const ModelParams& getParams() const;

    double getShankLength() const;  ///< L_SHANK [m]
    double getShankMass() const;    ///< [kg]
    /// shank COM above the ankle centre, on the shank axis [m]
    double getShankComHeight() const;
    /// shank moment of inertia about its COM (any axis; see the file comment) [kg·m²]
    double getShankInertiaAboutCom() const;

    double getFootLength() const;  ///< [m]
    double getFootMass() const;    ///< [kg]
    /// foot COM anterior of the ankle centre along the foot's +x [m]
    double getFootComAnterior() const;
    /// foot moment of inertia about its COM (any axis) [kg·m²]
    double getFootInertiaAboutCom() const;
    /// foot moment of inertia about the ankle's pin axis (z) [kg·m²], read back from the Simbody
    /// body (central inertia + parallel-axis term); the 1×1 mass matrix of the system
    double getFootInertiaAboutAnkle() const;

    double getOriginHeight() const;        ///< h: origin above the ankle centre [m]
    double getInsertionPosterior() const;  ///< d: insertion posterior of the ankle centre [m]

    /// The Simbody objects (system, subsystems, bodies, stations, states). Include
    /// model/AnkleModelSimbody.h to use them.
    const AnkleModelSimbody& getSimbody() const;
    AnkleModelSimbody& updSimbody();

  private:
    std::unique_ptr<AnkleModelSimbody> simbody_;
};

}  // namespace exotendon
