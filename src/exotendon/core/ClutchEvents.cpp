#include "exotendon/core/ClutchEvents.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "exotendon/core/Errors.h"

namespace exotendon {

ClutchEventRule makeClutchEventRule(const ClutchTiming& timing, const std::vector<double>& time,
                                    const std::vector<double>& angle, double period,
                                    const ClutchOptions& options, ClutchGuard guard) {
    using Kind = ClutchEventSpec::Kind;
    ClutchEventRule rule;
    rule.guard = guard;
    rule.strideDuration = period;
    rule.engageWindowFraction = options.engageWindowFraction;
    rule.prominenceThreshold = options.prominenceThreshold;
    rule.engageKind = options.engage.kind;
    rule.disengageKind = options.disengage.kind;
    if (rule.engageKind == Kind::Angle) rule.engageAngle = options.engage.value;
    if (rule.disengageKind == Kind::Angle) rule.disengageAngle = options.disengage.value;
    const std::size_t n = time.size();
    // a percentage at the stride's first sample engages at heel strike
    rule.engageAtHeelStrike = rule.engageKind == Kind::Automatic ? timing.engagedAtHeelStrike
                              : rule.engageKind == Kind::Percent ? n > 0 && timing.engageIndex == 0
                                                                 : false;
    if (n == 0) return rule;
    if (angle.size() != n)
        throw InputError("clutch events: the stride has " + std::to_string(n) + " times and " +
                         std::to_string(angle.size()) + " angles");
    if (guard == ClutchGuard::DataTurningPoints) {  // the data's angle at the event's sample
        if (rule.engageKind == Kind::Angle && timing.engageIndex < n)
            rule.engageAngle = angle[timing.engageIndex];
        if (rule.disengageKind == Kind::Angle && timing.disengageIndex < n)
            rule.disengageAngle = angle[timing.disengageIndex];
    }
    if (!rule.engageAtHeelStrike && timing.engageIndex < n)
        rule.engageOffset = time[timing.engageIndex] - time.front();
    if (timing.disengageIndex < n)
        rule.disengageOffset = time[timing.disengageIndex] - time.front();
    rule.timeTolerance = 1.5 * period / static_cast<double>(n);
    return rule;
}

ClutchTransition applyHeelStrike(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                 double angle, double mtuLength) {
    const bool wasEngaged = state.isEngaged();
    state.strideStart = t;
    state.peakAngle = angle;
    if (rule.engageAtHeelStrike) {
        state.phase = ClutchPhase::Engaged;
        state.slackLength = mtuLength;
        return ClutchTransition::Engaged;
    }
    state.phase = ClutchPhase::Armed;
    return wasEngaged ? ClutchTransition::Released : ClutchTransition::None;
}

ClutchTransition applyAngleTurn(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                int direction, double angle, double mtuLength) {
    if (direction < 0) {  // a maximum: only the drop guard's reference changes
        state.peakAngle = std::max(state.peakAngle, angle);
        return ClutchTransition::None;
    }
    state.peakAngle = std::max(state.peakAngle, angle);
    const double sinceHeelStrike = t - state.strideStart;
    // only events placed automatically act on turning points
    const bool automatic = state.phase == ClutchPhase::Armed
                               ? rule.engageKind == ClutchEventSpec::Kind::Automatic
                           : state.phase == ClutchPhase::Engaged
                               ? rule.disengageKind == ClutchEventSpec::Kind::Automatic
                               : false;
    if (!automatic) return ClutchTransition::None;
    bool counted = false;
    if (rule.guard == ClutchGuard::AngleDrop) {
        counted = state.peakAngle - angle >= rule.prominenceThreshold;
    } else {
        const double target = state.phase == ClutchPhase::Armed     ? rule.engageOffset
                              : state.phase == ClutchPhase::Engaged ? rule.disengageOffset
                                                                    : std::nan("");
        counted = std::abs(sinceHeelStrike - target) <= rule.timeTolerance;  // false for NaN
    }
    if (!counted) return ClutchTransition::None;
    state.peakAngle = angle;
    if (state.phase == ClutchPhase::Armed &&
        sinceHeelStrike <= rule.engageWindowFraction * rule.strideDuration + rule.timeTolerance) {
        state.phase = ClutchPhase::Engaged;
        state.slackLength = mtuLength;
        return ClutchTransition::Engaged;
    }
    if (state.phase == ClutchPhase::Engaged) {
        state.phase = ClutchPhase::Released;
        return ClutchTransition::Released;
    }
    return ClutchTransition::None;
}

double calcClutchAngleWitness(const ClutchEventRule& rule, ClutchEvent event, double angle) {
    const double target = event == ClutchEvent::Engage ? rule.engageAngle : rule.disengageAngle;
    return std::isnan(target) ? 0.0 : angle - target;
}

ClutchTransition applyAngleCrossing(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                    ClutchEvent event, int direction, double mtuLength) {
    using Kind = ClutchEventSpec::Kind;
    const bool engage = event == ClutchEvent::Engage;
    // engage: an armed clutch, θ rising through θ_engage; disengage: an engaged one, falling
    if (engage ? !(rule.engageKind == Kind::Angle && state.phase == ClutchPhase::Armed &&
                   direction > 0)
               : !(rule.disengageKind == Kind::Angle && state.phase == ClutchPhase::Engaged &&
                   direction < 0))
        return ClutchTransition::None;
    if (rule.guard == ClutchGuard::DataTurningPoints) {
        const double target = engage ? rule.engageOffset : rule.disengageOffset;
        if (!(std::abs(t - state.strideStart - target) <= rule.timeTolerance))  // false for NaN
            return ClutchTransition::None;
    }
    if (engage) {
        state.phase = ClutchPhase::Engaged;
        state.slackLength = mtuLength;
        return ClutchTransition::Engaged;
    }
    state.phase = ClutchPhase::Released;
    return ClutchTransition::Released;
}

namespace {
// The scheduled engage and disengage times of the current stride [s] (NaN: none in this phase).
std::pair<double, double> scheduledClutchTimes(const ClutchEventRule& rule,
                                               const ClutchEventState& state) {
    using Kind = ClutchEventSpec::Kind;
    const double none = std::nan("");
    const bool armed = state.phase == ClutchPhase::Armed;
    const double engage = rule.engageKind == Kind::Percent && armed && !rule.engageAtHeelStrike
                              ? state.strideStart + rule.engageOffset
                              : none;
    const double disengage =
        rule.disengageKind == Kind::Percent && (armed || state.phase == ClutchPhase::Engaged)
            ? state.strideStart + rule.disengageOffset
            : none;
    return {engage, disengage};
}
}  // namespace

double calcNextClutchTime(const ClutchEventRule& rule, const ClutchEventState& state, double t) {
    const double tol = 1e-9 * rule.strideDuration;
    const auto [engage, disengage] = scheduledClutchTimes(rule, state);
    double next = std::numeric_limits<double>::infinity();
    for (double x : {engage, disengage})
        if (x > t + tol) next = std::min(next, x);  // false for NaN
    return next;
}

ClutchTransition applyClutchTime(const ClutchEventRule& rule, ClutchEventState& state, double t,
                                 double mtuLength) {
    const double tol = 1e-9 * rule.strideDuration;
    const auto [engage, disengage] = scheduledClutchTimes(rule, state);
    if (std::abs(t - engage) <= tol) {  // false for NaN
        state.phase = ClutchPhase::Engaged;
        state.slackLength = mtuLength;
        return ClutchTransition::Engaged;
    }
    if (std::abs(t - disengage) <= tol) {
        const bool wasEngaged = state.isEngaged();
        state.phase = ClutchPhase::Released;
        return wasEngaged ? ClutchTransition::Released : ClutchTransition::None;
    }
    return ClutchTransition::None;
}

double calcNextHeelStrike(double t0, double period, double t, bool includeCurrent) {
    const double tol = 1e-9 * period;
    double k = std::max(1.0, std::floor((t - t0) / period));
    while (true) {
        const double hs = t0 + k * period;
        if (includeCurrent ? hs >= t - tol : hs > t + tol) return hs;
        k += 1;
    }
}

}  // namespace exotendon
