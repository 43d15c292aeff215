#include "exotendon/core/ClutchEvents.h"

#include <algorithm>

#include "exotendon/core/Errors.h"

namespace exotendon {

ClutchEventRule makeClutchEventRule(const ClutchTiming& timing, const std::vector<double>& time,
                                    double period, const ClutchOptions& options,
                                    ClutchGuard guard) {
    if (options.engage.kind != ClutchEventSpec::Kind::Automatic ||
        options.disengage.kind != ClutchEventSpec::Kind::Automatic)
        throw ParameterError("", "",
                             "the forward simulation places clutch events at the ankle's turning "
                             "points only ({engage} and {disengage} automatic)");
    ClutchEventRule rule;
    rule.guard = guard;
    rule.strideDuration = period;
    rule.engageWindowFraction = options.engageWindowFraction;
    rule.prominenceThreshold = options.prominenceThreshold;
    rule.engageAtHeelStrike = timing.engagedAtHeelStrike;
    const std::size_t n = time.size();
    if (n == 0) return rule;
    if (!timing.engagedAtHeelStrike && timing.engageIndex < n)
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
