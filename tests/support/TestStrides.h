#pragma once
// The strides many tests run on: the embedded default stride (periodic, project data) and
// subject01's right stride 0.6182–1.8522 s resampled to 1000 points (unlicensed data: guard with
// EXOTENDON_REQUIRE_UNLICENSED, tests/support/Paths.h).
#include "Paths.h"
#include "exotendon/core/Stride.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"

namespace exotendon::test {

inline Stride defaultStride() {
    Warnings w;
    return loadStrideCsv(sourceFile("data/default_stride.csv"), true, w);
}

/// Four samples 10 ms apart, θ = 0, m_PF = 1 N·m, non-periodic (period 0.03 s): the smallest
/// stride the replay accepts, for tests of its checks.
/// The default cycle cut open (not periodic: one-sided differences, open integrals) with a demand
/// so high at the first 40 and the last 30 samples that it starts and ends infeasible.
inline Stride openStrideWithInfeasibleEnds() {
    Stride stride = defaultStride();
    stride.periodic = false;
    stride.period = stride.time.back() - stride.time.front();
    const std::size_t n = stride.size();
    for (std::size_t i = 0; i < 40; ++i) stride.pfMoment[i] = 150.0 * (1.0 + 0.02 * i);
    for (std::size_t i = n - 30; i < n; ++i) stride.pfMoment[i] = 140.0;
    return stride;
}

inline Stride flatFourSampleStride() {
    Stride stride;
    stride.time = {0.0, 0.01, 0.02, 0.03};
    stride.angle = {0, 0, 0, 0};
    stride.pfMoment = {1, 1, 1, 1};
    stride.period = 0.03;
    return stride;
}

inline std::string subject01File(const std::string& name) { return sharedRaw(kSubject01 + name); }

inline Stride subject01RightStride() {
    const Trial trial = loadTrial(subject01File("subject01_walk_IK.mot"),
                                  subject01File("subject01_walk_ID.sto"), {});
    Warnings w;
    return cutStrides(trial, {0.6182, 1.8522}, 1000, w).at(0);
}

}  // namespace exotendon::test
