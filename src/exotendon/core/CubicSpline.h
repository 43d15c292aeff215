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

    /// `x` located among the knots: its interval and x itself (wrapped into the cycle when
    /// periodic). Splines on the same knots (sameKnots) share one located point, so a caller that
    /// needs several splines or derivatives at one x searches once; the values are those of
    /// operator(), derivative() and secondDerivative(), bit for bit.
    struct Point {
        std::size_t interval;
        double x;
    };
    Point locatePoint(double x) const;
    double valueAt(const Point& p) const;
    double derivativeAt(const Point& p) const;
    double secondDerivativeAt(const Point& p) const;
    /// the same knots, periodicity and period as `other`
    bool sameKnots(const CubicSpline& other) const {
        return periodic_ == other.periodic_ && period_ == other.period_ && x_ == other.x_;
    }

    /// the knots (periodic: with the closing knot x_0 + T), values and second derivatives there
    const std::vector<double>& knots() const { return x_; }
    const std::vector<double>& values() const { return y_; }
    const std::vector<double>& secondDerivatives() const { return m_; }

    /// fmod(fmod(d, T) + T, T) [unit of x], the periodic wrap of an offset d from the first knot
    /// into [0, T) for T > 0, bit for bit (for |d| ≤ T without fmod's divisions).
    static double wrap(double d, double period);

  private:
    std::size_t locate(double& x) const;  // wraps x when periodic; returns the interval index
    std::vector<double> x_, y_, m_;       // knots (periodic: with the closing knot), values, y''
    bool periodic_;
    double period_;
    double inverseStep_ = 0;  // (number of intervals)/(x_N − x_0) [1/unit of x]
};

/// The polynomial form of a CubicSpline, for evaluations in a hot loop (the forward model's
/// right-hand side: the MTU path of forward/PathTable.h). On interval i, with
/// s = x − x_i, h_i = x_{i+1} − x_i and m the second derivatives at the knots,
///     y(s)  = y_i + s·(b_i + s·(c_i + s·d_i)),
///     b_i = (y_{i+1} − y_i)/h_i − h_i·(2·m_i + m_{i+1})/6,  c_i = m_i/2,  d_i = (m_{i+1} −
///     m_i)/(6·h_i), y'(s) = b_i + s·(2·c_i + 3·d_i·s),  y''(s) = 2·c_i + 6·d_i·s,
/// evaluated by Horner's rule without a division. The same cubic as CubicSpline's valueAt,
/// derivativeAt and secondDerivativeAt to rounding (a few units in the last place of the
/// largest term), not bit for bit. Points come from the spline's own locatePoint.
class PiecewiseCubic {
  public:
    explicit PiecewiseCubic(const CubicSpline& spline);
    double valueAt(const CubicSpline::Point& p) const {
        const Coefficients& k = c_[p.interval];
        const double s = p.x - k.x;
        return k.y + s * (k.b + s * (k.c + s * k.d));
    }
    double derivativeAt(const CubicSpline::Point& p) const {
        const Coefficients& k = c_[p.interval];
        const double s = p.x - k.x;
        return k.b + s * (2 * k.c + 3 * k.d * s);
    }
    double secondDerivativeAt(const CubicSpline::Point& p) const {
        const Coefficients& k = c_[p.interval];
        return 2 * k.c + 6 * k.d * (p.x - k.x);
    }

  private:
    struct Coefficients {
        double x, y, b, c, d;  // interval start x_i, y_i and the coefficients above
    };
    std::vector<Coefficients> c_;
};

}  // namespace exotendon
