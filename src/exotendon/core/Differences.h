#pragma once
/// @file
/// The one difference operator of §6.3 and the trapezoid integral of §7.

#include <cstddef>
#include <vector>

namespace exotendon {

/// Time derivative on a (possibly non-uniform) sample grid, second order everywhere: the
/// three-point central formula at interior samples,
///   y'_i ≈ −h₂/(h₁(h₁+h₂))·y_{i−1} + (h₂−h₁)/(h₁h₂)·y_i + h₁/(h₂(h₁+h₂))·y_{i+1},
///   h₁ = t_i − t_{i−1}, h₂ = t_{i+1} − t_i,
/// one-sided three-point formulas at the ends, or a periodic wrap (t_{−1} = t_{N−1} − period,
/// t_N = t_0 + period) for one periodic stride. The weights are computed once per grid; being
/// linear, the operator keeps identities such as V_MTU = V_SEE + V_CE to rounding.
class DifferenceOperator {
  public:
    /// `time` strictly increasing with at least 3 samples; `period` [s] is used only when
    /// periodic (> time.back() − time.front()).
    DifferenceOperator(const std::vector<double>& time, bool periodic, double period);

    /// dy/dt at every sample [unit of y per s].
    std::vector<double> apply(const std::vector<double>& y) const;
    /// Same, into `out` (resized).
    void apply(const std::vector<double>& y, std::vector<double>& out) const;

    /// Same on raw arrays of size() values (`out` must not alias `y`); no allocation.
    void apply(const double* y, double* out) const;
    /// Same at samples lo ≤ i < hi ≤ size() only (the values apply() gives there, bit for bit;
    /// `y` is read at their neighbours too).
    void apply(const double* y, double* out, std::size_t lo, std::size_t hi) const;

    std::size_t size() const { return w0_.size(); }

  private:
    // out_i = w0_i·y[j0_i] + w1_i·y[j1_i] + w2_i·y[j2_i]
    std::vector<double> w0_, w1_, w2_;
    std::vector<std::size_t> j0_, j1_, j2_;
};

/// Trapezoid integral ∫y dt [unit of y · s] over the samples; when periodic the interval from the
/// last sample to t_0 + period is closed with (y_{N−1} + y_0)/2.
double integrateTrapezoid(const std::vector<double>& time, const std::vector<double>& y,
                          bool periodic, double period);

/// Trapezoid integral of max(y, 0) (positive work when y is a power) [unit of y · s].
double integratePositivePart(const std::vector<double>& time, const std::vector<double>& y,
                             bool periodic, double period);

/// Trapezoid integral of min(y, 0) (negative work when y is a power) [unit of y · s].
double integrateNegativePart(const std::vector<double>& time, const std::vector<double>& y,
                             bool periodic, double period);

}  // namespace exotendon
