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
///   - **placed events** (§5's clutch-timing studies, ClutchOptions engage/disengage, the rules
///     of calcClutchTiming): a *stride percentage* is a scheduled time after the last heel
///     strike, t_HS + (t_i − t_0) with i the sample calcClutchTiming places it at on the data
///     (the first sample at or after the percentage; a disengage at least one sample after the
///     engage sample); an *ankle angle* is a zero of the witness θ − θ_event [rad]: engage where
///     θ rises through θ_engage (the first such crossing after heel strike), disengage where it
///     falls through θ_disengage (the first after engagement). At an engagement L_EXO0 = L_MTU
///     now, as at a turning point. A stride percentage of 0 engages at heel strike. A scheduled
///     disengagement that comes while the clutch is still armed (free ankle only: it engages
///     later than the data) releases it for the rest of the stride.
/// Which minima and crossings count (the prominence rule of §5 needs the whole signal, which only
/// a prescribed angle has):
///   - ClutchGuard::DataTurningPoints (prescribed kinematics): the minima that calcClutchTiming()
///     accepts on the data's samples; a root of θ̇ counts if it lies within `timeTolerance`
///     (1.5 sample intervals) of that sample's time. The clutch then does what the inverse replay
///     does, at the exact turning point of the interpolated angle instead of the nearest sample.
///     For an event placed by angle the witness's angle is the data's angle at the sample where
///     calcClutchTiming places the event (the first sample at or beyond θ_event in the event's
///     direction): the interpolated angle passes through it at that sample's time, so the clutch
///     acts there with L_EXO0 = L_MTU of that sample, as the inverse replay does (with θ_event
///     itself, L_EXO0 would differ by up to one sample's stretch, ≈ 2 % of the force on the
///     default stride). Such a crossing counts likewise only within `timeTolerance` of that
///     sample's time, so wiggles of the spline between other samples do not move the clutch.
///   - ClutchGuard::AngleDrop (free ankle, θ emerges): a minimum counts if θ dropped to it by at
///     least the prominence threshold from the highest θ since heel strike or the last counted
///     minimum (the left half of the prominence, the part known when the minimum happens); an
///     event placed by angle is the crossing of θ_event itself, and every crossing in its
///     direction counts.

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
    /// how each event is placed: the automatic turning point, a stride percentage, an angle
    ClutchEventSpec::Kind engageKind = ClutchEventSpec::Kind::Automatic;
    ClutchEventSpec::Kind disengageKind = ClutchEventSpec::Kind::Automatic;
    /// the angles of the witnesses of angle-placed events [rad] (NaN otherwise): θ_engage,
    /// θ_disengage (AngleDrop), the data's angle at the event's sample (DataTurningPoints)
    double engageAngle = std::numeric_limits<double>::quiet_NaN();
    double disengageAngle = std::numeric_limits<double>::quiet_NaN();
    /// time after heel strike of the data's sample where calcClutchTiming places the engage /
    /// disengage event [s] (NaN: none): the target of DataTurningPoints for turning points and
    /// angle crossings, the scheduled time of percentage-placed events under either guard
    double engageOffset = std::numeric_limits<double>::quiet_NaN();
    double disengageOffset = std::numeric_limits<double>::quiet_NaN();
    double timeTolerance = 0;  ///< DataTurningPoints: allowed |t − t_target| [s]

    /// number of angle witnesses θ − θ_event the rule needs (0, 1 or 2: engage first)
    int angleWitnessCount() const {
        return (engageKind == ClutchEventSpec::Kind::Angle ? 1 : 0) +
               (disengageKind == ClutchEventSpec::Kind::Angle ? 1 : 0);
    }
    /// whether it has percentage-placed (scheduled) events
    bool hasScheduledEvents() const {
        return engageKind == ClutchEventSpec::Kind::Percent ||
               disengageKind == ClutchEventSpec::Kind::Percent;
    }
};

/// The rule for a stride whose samples `time` [s] and `angle` [rad] gave `timing`
/// (calcClutchTiming with `options`, whose engage/disengage placements it takes).
ClutchEventRule makeClutchEventRule(const ClutchTiming& timing, const std::vector<double>& time,
                                    const std::vector<double>& angle, double period,
                                    const ClutchOptions& options, ClutchGuard guard);

enum class ClutchTransition { None, Engaged, Released };

/// Heel strike at time t [s] with ankle angle θ [rad] and MTU length L_MTU [m].
ClutchTransition applyHeelStrike(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                 double angle, double mtuLength);

/// A located zero of θ̇ at time t: `direction` +1 rising (minimum of θ), −1 falling (maximum).
/// Acts only on events placed automatically.
ClutchTransition applyAngleTurn(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                int direction, double angle, double mtuLength);

/// Which event an angle witness places.
enum class ClutchEvent { Engage, Disengage };

/// The angle witness of `event`, θ − θ_event [rad] (`angle` θ [rad]); 0 for an event not placed
/// by angle.
double calcClutchAngleWitness(const ClutchEventRule& rule, ClutchEvent event, double angle);

/// A located zero of the angle witness of `event` at time t, `direction` +1 rising / −1 falling:
/// an armed clutch engages on a rising engage crossing (L_EXO0 = `mtuLength` [m]), an engaged one
/// releases on a falling disengage crossing, when the guard counts it (see the file comment).
ClutchTransition applyAngleCrossing(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                    ClutchEvent event, int direction, double mtuLength);

/// The clutch's next scheduled (percentage-placed) event strictly after t [s], given its state:
/// the engage time strideStart + engageOffset while armed, the disengage time strideStart +
/// disengageOffset while armed or engaged; infinity if none. Times within 1e-9·T count as equal.
double calcNextClutchTime(const ClutchEventRule& rule, const ClutchEventState& state, double t);

/// The scheduled clutch event due at time t [s] (reached exactly, within 1e-9·T): engages
/// (L_EXO0 = `mtuLength` [m]) or releases; None if nothing is due at t.
ClutchTransition applyClutchTime(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                 double mtuLength);

/// The first heel strike t0 + k·T (k ≥ 1) strictly after t [s] (≥ t when includeCurrent); times
/// within 1e-9·T count as equal.
double calcNextHeelStrike(double t0, double period, double t, bool includeCurrent);

/// The clutch's witness function: θ̇ [rad/s].
inline double calcClutchWitness(double angularVelocity) { return angularVelocity; }

}  // namespace exotendon
