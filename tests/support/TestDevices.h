#pragma once
// Hand-made devices for the replay's tests.

#include <cmath>

#include "exotendon/core/ExoAssistance.h"
#include "exotendon/inverse/InverseReplay.h"

namespace exotendon::test {

/// A powered torque that is no linear spring: zero outside [from, to] of the stride (fractions),
/// a half sine peaking at `peak` [N·m] inside, its force m/r on the MTU's line of action and its
/// power −F·V_MTU, engaged where it acts.
inline ExoAssistance halfSineTorque(const InverseReplay& replay, double peak, double from = 0.4,
                                    double to = 0.65) {
    const Stride& stride = replay.stride();
    const std::size_t n = stride.size();
    ExoAssistance exo;
    for (auto* v : {&exo.moment, &exo.force, &exo.power, &exo.engaged}) v->assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double phase = (stride.time[i] - stride.time[0]) / stride.period;
        if (phase < from || phase > to) continue;
        exo.moment[i] = peak * std::sin(M_PI * (phase - from) / (to - from));
        exo.force[i] = exo.moment[i] / replay.momentArm()[i];
        exo.power[i] = -exo.force[i] * replay.mtuVelocity()[i];
        exo.engaged[i] = 1;
    }
    return exo;
}

}  // namespace exotendon::test
