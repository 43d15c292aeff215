#pragma once
/// @file
/// Cubic spline interpolation for resampling strides and putting signals sampled at different
/// rates onto one time base (§6.3: "resample … by cubic interpolation").

#include <vector>

namespace exotendon {

/// Interpolating cubic spline through (x_i, y_i), C² continuous. Non-periodic: "not-a-knot" end
/// conditions (the third derivative is continuous at the second and penultimate knots), which
/// reproduces any cubic exactly; periodic: y, y', y'' continuous across x_0 + period, for data
/// that is one cycle (the first point is not repeated at the end). Outside the knots a
/// non-periodic spline extrapolates its end cubic; a periodic one wraps.
class CubicSpline {
  public:
    /// x strictly increasing, at least 4 points; period > x.back() − x.front() when periodic.
    CubicSpline(std::vector<double> x, std::vector<double> y, bool periodic = false,
                double period = 0);

    /// value at `x`
    double operator()(double x) const;
    /// first derivative at `x`
    double derivative(double x) const;
    /// second derivative at `x`
    double secondDerivative(double x) const;
    /// values at every point of `xs`
    std::vector<double> operator()(const std::vector<double>& xs) const;

  private:
    std::size_t locate(double& x) const;  // wraps x when periodic; returns the interval index
    std::vector<double> x_, y_, m_;       // knots (periodic: with the closing knot), values, y''
    bool periodic_;
    double period_;
    double inverseStep_ = 0;  // (number of intervals)/(x_N − x_0) [1/unit of x]
};

}  // namespace exotendon
