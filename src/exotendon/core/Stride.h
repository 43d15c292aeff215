#pragma once
/// @file
/// One stride of walking data, the input of the inverse replay (§1, §6).

#include <cstddef>
#include <string>
#include <vector>

namespace exotendon {

/// One stride, heel strike to heel strike of the same leg (0-100 %). Samples t_0 … t_{N−1}.
/// A periodic stride (one cycle that repeats) has period N·Δt on a uniform grid, or `period` in
/// general, and does not repeat its first sample at the end.
struct Stride {
    std::vector<double> time;      ///< sample times [s], strictly increasing
    std::vector<double> angle;     ///< ankle angle θ [rad], dorsiflexion positive
    std::vector<double> pfMoment;  ///< net ankle moment m_PF [N·m], plantarflexion positive
    bool periodic = false;         ///< true: the samples are one cycle that repeats
    double period = 0;   ///< periodic: cycle duration [s]; else time.back() − time.front()
    int index = 1;       ///< 1-based stride number within its trial
    std::string source;  ///< where it came from (file names, window), for reports

    std::size_t size() const { return time.size(); }
    /// duration of the stride [s] (the period when periodic)
    double duration() const { return period; }
    /// stride phase of sample i [%], 0 at heel strike
    double percent(std::size_t i) const { return 100.0 * (time[i] - time.front()) / period; }
};

}  // namespace exotendon
