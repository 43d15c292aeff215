#pragma once
/// @file
/// The ratchet clutch of §5 as events in continuous time (§8): what the clutch's
/// discrete state is, and how heel strikes and turning points of the ankle change it. Pure
/// functions; the Simbody clutch-spring element (model/ClutchSpringForce.h) and the fast forward
/// model (forward/ForwardModel.h) both call them, so the rule exists once.
///
/// Discrete state: the phase (armed / engaged / released) and the spring's slack length L_EXO0.
/// Events:
///   - **heel strike** (a scheduled time, t_HS = t_0 + k·T): the clutch re-arms. A clutch still
///     engaged (no disengaging turn in the stride, §5) releases first. If the data's stride
///     has no engaging turn in its first 30 % (ClutchTiming::engagedAtHeelStrike), it engages at
///     once with L_EXO0 = L_MTU(t_HS).
///   - **turning point of the ankle**: a zero of the witness θ̇ [rad/s]. Rising through zero
///     (θ̈ > 0) is a plantar→dorsiflexion turn, a local minimum of θ; falling is a maximum.
///     An armed clutch engages at a *counted* minimum in the first 30 % of the stride
///     (L_EXO0 = L_MTU there); an engaged one releases at the next counted minimum.
/// Which minima count (the prominence rule of §5 needs the whole signal, which only a
/// prescribed angle has):
///   - ClutchGuard::DataTurningPoints (prescribed kinematics): the minima that calcClutchTiming()
///     accepts on the data's samples; a root of θ̇ counts if it lies within `timeTolerance`
///     (1.5 sample intervals) of that sample's time. The clutch then does what the inverse replay
///     does, at the exact turning point of the interpolated angle instead of the nearest sample.
///   - ClutchGuard::AngleDrop (free ankle, θ emerges): a minimum counts if θ dropped to it by at
///     least the prominence threshold from the highest θ since heel strike or the last counted
///     minimum (the left half of the prominence, the part known when the minimum happens).

#include <cmath>
#include <limits>
#include <vector>

#include "exotendon/core/Clutch.h"

namespace exotendon {

enum class ClutchPhase : int {
    Armed = 0,    ///< waiting for the engaging turn
    Engaged = 1,  ///< spring in the load path
    Released = 2  ///< disengaged until the next heel strike
};

/// The clutch's discrete state.
struct ClutchEventState {
    ClutchPhase phase = ClutchPhase::Released;
    double slackLength = std::numeric_limits<double>::quiet_NaN();  ///< L_EXO0 [m]
    double strideStart = 0;  ///< time of the last heel strike [s]
    double peakAngle = 0;    ///< highest θ since heel strike or the last counted minimum [rad]
    bool isEngaged() const { return phase == ClutchPhase::Engaged; }
};

enum class ClutchGuard { DataTurningPoints, AngleDrop };

/// The parameters of the event rule for one stride pattern.
struct ClutchEventRule {
    ClutchGuard guard = ClutchGuard::DataTurningPoints;
    double strideDuration = 0;          ///< T [s]
    double engageWindowFraction = 0.3;  ///< engaging minimum within this fraction of T [-]
    double prominenceThreshold = 0;     ///< AngleDrop: minimum drop [rad]
    bool engageAtHeelStrike = false;    ///< the data has no early-stance turn
    /// DataTurningPoints: time after heel strike of the accepted engaging / disengaging minimum
    /// [s] (NaN: none)
    double engageOffset = std::numeric_limits<double>::quiet_NaN();
    double disengageOffset = std::numeric_limits<double>::quiet_NaN();
    double timeTolerance = 0;  ///< DataTurningPoints: allowed |t − t_target| [s]
};

/// The rule for a stride whose samples `time` [s] gave `timing` (calcClutchTiming). Throws
/// InputError if the clutch events were placed by percentage or angle (the forward simulation
/// implements the automatic rule only).
ClutchEventRule makeClutchEventRule(const ClutchTiming& timing, const std::vector<double>& time,
                                    double period, const ClutchOptions& options, ClutchGuard guard);

enum class ClutchTransition { None, Engaged, Released };

/// Heel strike at time t [s] with ankle angle θ [rad] and MTU length L_MTU [m].
ClutchTransition applyHeelStrike(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                 double angle, double mtuLength);

/// A located zero of θ̇ at time t: `direction` +1 rising (minimum of θ), −1 falling (maximum).
ClutchTransition applyAngleTurn(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                int direction, double angle, double mtuLength);

/// The first heel strike t0 + k·T (k ≥ 1) strictly after t [s] (≥ t when includeCurrent); times
/// within 1e-9·T count as equal.
double calcNextHeelStrike(double t0, double period, double t, bool includeCurrent);

/// The clutch's witness function: θ̇ [rad/s].
inline double calcClutchWitness(double angularVelocity) { return angularVelocity; }

}  // namespace exotendon
