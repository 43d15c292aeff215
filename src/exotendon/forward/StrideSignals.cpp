#include "exotendon/forward/StrideSignals.h"

#include <algorithm>
#include <stdexcept>

#include "exotendon/core/Errors.h"

namespace exotendon {

namespace {
const Stride& checked(const Stride& s) {
    if (s.size() < 4 || s.angle.size() != s.size() || s.pfMoment.size() != s.size())
        throw InputError(s.source, 0, "",
                         "the forward simulation needs a stride of at least 4 samples (got " +
                             std::to_string(s.size()) + ")");
    if (!(s.period > 0)) throw InputError(s.source, 0, "", "the stride has zero duration");
    return s;
}
}  // namespace

StrideSignals::StrideSignals(const Stride& stride)
    : angle_(checked(stride).time, stride.angle, stride.periodic, stride.period),
      moment_(stride.time, stride.pfMoment, stride.periodic, stride.period),
      start_(stride.time.front()),
      period_(stride.period),
      periodic_(stride.periodic) {
    // an internal invariant: both splines are built on the stride's own times, and evaluate()
    // shares one interval search between them
    if (!angle_.sameKnots(moment_))
        throw std::logic_error("StrideSignals: the splines must share their knots");
}

AnkleMoments calcAnkleMoments(const StrideSignals& signals, double footInertia, double t,
                              double exoMoment, double passiveMoment, PassiveExcessPolicy policy) {
    return calcAnkleMoments(signals.evaluate(t), footInertia, exoMoment, passiveMoment, policy);
}

AnkleMoments calcAnkleMoments(const StrideSignals::Values& signals, double footInertia,
                              double exoMoment, double passiveMoment, PassiveExcessPolicy policy) {
    const double mPf = signals.moment;
    const double demand = std::max(0.0, mPf);
    const double passive = policy == PassiveExcessPolicy::Compensate ? passiveMoment : 0.0;
    return {std::max(0.0, -mPf), std::max(0.0, exoMoment + passive - demand),
            footInertia * signals.angularAcceleration + mPf, demand};
}

}  // namespace exotendon
