#pragma once
/// @file
/// MTU path length and moment arm over a series of ankle angles (§3, §6.1), computed from
/// the Simbody system of an AnkleModel, plus the closed form of the same geometry.
///
/// Closed form (law of cosines). With the origin O = (0, h, 0) and the insertion at rest
/// (−d, 0, 0) turned by θ about z, I(θ) = (−d·cos θ, −d·sin θ, 0), so
///     L_MTU(θ)² = h² + d² + 2·h·d·sin θ,        r(θ) = dL_MTU/dθ = h·d·cos θ / L_MTU(θ),
/// with h = sqrt(L_MTU0² − d²) (so L_MTU(0) = L_MTU0 and r(0) = h·d/L_MTU0 ≈ 0.0407 m for M_bio).
/// closedFormLength() and closedFormMomentArm() exist ONLY to test the Simbody path and to
/// document it; the project's path (calcGeometry(), AnkleModel::calcPathKinematics()) comes
/// from Simbody.

#include <vector>

#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Triceps.h"

namespace exotendon {

class AnkleModel;

/// Path geometry per sample.
struct Geometry {
    std::vector<double> length;     ///< L_MTU [m]
    std::vector<double> momentArm;  ///< r = dL_MTU/dθ [m]; > 0 = plantarflexion moment arm
};

/// L_MTU and r at every angle θ [rad] (dorsiflexion positive). Per sample: sets q = θ in a State
/// of its own, realizes the matter subsystem's position kinematics (the bodies' poses and the
/// pin's hinge matrix: what Stage::Position computes for the path, with the same values), and
/// takes L_MTU from Simbody's station locations and r from the pin's hinge column
/// (AnkleModelSimbody::calcPathGeometry()). Works on a copy of the default State, not on the
/// model's scratch State. Throws InputError for a non-finite angle (naming the 0-based sample).
Geometry calcGeometry(const AnkleModel& model, const std::vector<double>& angle);

/// The dorsiflexor's path (§12) at every angle θ [rad], as calcGeometry(): `length` L_DF [m],
/// `momentArm` r_DF = −dL_DF/dθ [m] (> 0: its tension dorsiflexes). Throws ParameterError
/// if the model has no dorsiflexor.
Geometry calcDorsiflexorGeometry(const AnkleModel& model, const std::vector<double>& angle);

/// The soleus's path (§13.2) at every angle θ [rad]: the lumped unit's path (§3) with the soleus's
/// rest length, from the Simbody system of `model` with its geometry and muscle replaced by the
/// soleus's (`length` L_SOL [m], `momentArm` r_SOL = dL_SOL/dθ [m]); as calcGeometry().
Geometry calcSoleusGeometry(const ModelParams& model, const TricepsParams& triceps,
                            const std::vector<double>& angle);

/// Closed form of the dorsiflexor's path (for tests and documentation only): the insertion
/// (d, 0, 0) turned by θ is (d·cos θ, d·sin θ, 0), so L_DF(θ)² = h² + d² − 2·h·d·sin θ [m] and
/// r_DF(θ) = −dL_DF/dθ = h·d·cos θ/L_DF(θ) [m], h = sqrt(L_DF0² − d²); r_DF(0) = h·d/L_DF0.
double closedFormDorsiflexorLength(const DorsiflexorParams& df, double angle);
/// r_DF(θ) = h·d·cos θ / L_DF(θ) [m]. For tests and documentation only.
double closedFormDorsiflexorMomentArm(const DorsiflexorParams& df, double angle);

/// L_MTU(θ) = sqrt(h² + d² + 2·h·d·sin θ) [m]. For tests and documentation only (see above).
double closedFormLength(const GeometryParams& geometry, double angle);

/// r(θ) = h·d·cos θ / L_MTU(θ) [m]. For tests and documentation only (see above).
double closedFormMomentArm(const GeometryParams& geometry, double angle);

}  // namespace exotendon
