#pragma once
/// @file
/// A low-dimensional activation pattern over one stride for the calibration (§9).
///
/// Theory. The pattern is N node values a_k ∈ [0, 1] at equally spaced stride phases
/// φ_k (fractions of the stride, 0 = heel strike):
///   periodic stride:     φ_k = k/N,        k = 0 … N−1 (the node at φ = 1 is node 0);
///   non-periodic stride: φ_k = k/(N−1),    k = 0 … N−1 (both heel strikes carry a node).
/// Between nodes it is a cubic spline (periodic, or not-a-knot at the ends: core/CubicSpline.h)
/// through the nodes, clamped to [0, 1] because a spline may overshoot between nodes. The node
/// values are bounded in [0, 1] by the optimiser (hard bounds, not a smooth map), so any pattern
/// the calibration produces is a feasible activation. Node phases are stride fractions, so one
/// pattern applies to strides of different durations (node k of a stride of duration T at
/// t_0 + φ_k·T). The pattern is an *activation* input of the forward simulation (no
/// activation dynamics, §8).

#include <cstddef>
#include <vector>

#include "exotendon/core/ActivationDynamics.h"
#include "exotendon/core/Stride.h"

namespace exotendon {

class ActivationPattern {
  public:
    /// The fewest and most nodes accepted (a cubic spline needs 4 points).
    static constexpr std::size_t kMinNodes = 4;
    static constexpr std::size_t kMaxNodes = 40;

    ActivationPattern() = default;
    /// `values` [-] at the node phases; `periodic` chooses the node layout above. Throws
    /// InputError unless kMinNodes ≤ N ≤ kMaxNodes and every value is finite in [0, 1].
    ActivationPattern(std::vector<double> values, bool periodic);

    /// The pattern whose nodes sample `activation` (one value per sample of `stride`, e.g. the
    /// inverse replay's activation) at the node phases, linearly interpolated between samples and
    /// clamped to [0, 1]; the usual start of a calibration.
    static ActivationPattern fromSamples(const Stride& stride,
                                         const std::vector<double>& activation,
                                         std::size_t nodeCount);

    std::size_t size() const { return values_.size(); }
    bool periodic() const { return periodic_; }
    const std::vector<double>& values() const { return values_; }
    /// node phase φ_k [fraction of the stride]
    double phase(std::size_t k) const;

    /// The activation signal on `stride`'s time base (nodes at t_0 + φ_k·T, periodic with the
    /// stride when the pattern is periodic) for simulateStrides().
    NeuralSignal toSignal(const Stride& stride) const;
    /// The clamped activation at every sample of `stride` [-].
    std::vector<double> sample(const Stride& stride) const;

  private:
    std::vector<double> values_;
    bool periodic_ = true;
};

}  // namespace exotendon
