#include "exotendon/core/CubicSpline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

namespace {
// Thomas algorithm for lo_i x_{i−1} + di_i x_i + up_i x_{i+1} = rhs_i (diagonally dominant).
std::vector<double> solveTridiagonal(const std::vector<double>& lo, std::vector<double> di,
                                     const std::vector<double>& up, std::vector<double> rhs) {
    const std::size_t n = di.size();
    for (std::size_t i = 1; i < n; ++i) {
        const double w = lo[i] / di[i - 1];
        di[i] -= w * up[i - 1];
        rhs[i] -= w * rhs[i - 1];
    }
    std::vector<double> x(n);
    x[n - 1] = rhs[n - 1] / di[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) x[i] = (rhs[i] - up[i] * x[i + 1]) / di[i];
    return x;
}

// Cyclic tridiagonal system (lo_0 couples x_{n−1}, up_{n−1} couples x_0), by Sherman-Morrison:
// the two tridiagonal solves share one elimination (the same operations, so the same values, as
// two separate solves).
std::vector<double> solveCyclicTridiagonal(const std::vector<double>& lo, std::vector<double> di,
                                           const std::vector<double>& up, std::vector<double> x) {
    const std::size_t n = di.size();
    const double gamma = -di[0], alpha = up[n - 1], beta = lo[0];
    di[0] -= gamma;
    di[n - 1] -= alpha * beta / gamma;
    std::vector<double> z(n, 0.0);
    z[0] = gamma, z[n - 1] = alpha;
    // lo_0 and up_{n−1} (the corner terms) are not read below
    for (std::size_t i = 1; i < n; ++i) {
        const double w = lo[i] / di[i - 1];
        di[i] -= w * up[i - 1];
        x[i] -= w * x[i - 1];
        z[i] -= w * z[i - 1];
    }
    x[n - 1] = x[n - 1] / di[n - 1];
    z[n - 1] = z[n - 1] / di[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) {
        x[i] = (x[i] - up[i] * x[i + 1]) / di[i];
        z[i] = (z[i] - up[i] * z[i + 1]) / di[i];
    }
    const double factor = (x[0] + beta * x[n - 1] / gamma) / (1 + z[0] + beta * z[n - 1] / gamma);
    for (std::size_t i = 0; i < n; ++i) x[i] -= factor * z[i];
    return x;
}
}  // namespace

double CubicSpline::wrap(double d, double period) {
    // fmod(d, T) = d exactly for |d| < T (fmod is exact), and for s = fl(d + T) the outer fmod
    // is s − T on [T, 2T) (exact by Sterbenz's lemma), s on [0, T) and 0 at s = 2T or s = T:
    // the same bits as the general formula, without the two divisions of fmod.
    if (d >= 0 && d < period) {
        const double s = d + period;
        return s < 2 * period ? s - period : 0.0;
    }
    if (d < 0 && d >= -period) {
        const double s = d + period;
        return s < period ? s : 0.0;
    }
    return std::fmod(std::fmod(d, period) + period, period);
}

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y, bool periodic, double period)
    : x_(std::move(x)), y_(std::move(y)), periodic_(periodic), period_(period) {
    if (x_.size() != y_.size())
        throw SettingError(
            "y", std::to_string(y_.size()) + " values",
            "CubicSpline: expected one per knot of {x} (" + std::to_string(x_.size()) + ")");
    if (x_.size() < 4)
        throw SettingError("x", std::to_string(x_.size()) + " knots",
                           "CubicSpline: needs at least 4 knots");
    for (std::size_t i = 1; i < x_.size(); ++i)
        if (!(x_[i] > x_[i - 1]))
            throw SettingError("x", "",
                               "CubicSpline: knots must increase strictly (knot " +
                                   std::to_string(i + 1) + " is " + formatNumber(x_[i]) +
                                   " after " + formatNumber(x_[i - 1]) + ")");
    if (periodic_) {
        if (!(period_ > x_.back() - x_.front()))
            throw SettingError("period", formatNumber(period_),
                               "CubicSpline: must exceed the span of {x} (" +
                                   formatNumber(x_.back() - x_.front()) + ")");
        x_.push_back(x_.front() + period_);
        y_.push_back(y_.front());
    }
    // Mean knot spacing, for locate()'s first guess.
    inverseStep_ = static_cast<double>(x_.size() - 1) / (x_.back() - x_.front());
    // Unknowns: second derivatives m_i at the knots. Interior equations (i = 1 … n−2)
    //   h_{i−1} m_{i−1} + 2(h_{i−1} + h_i) m_i + h_i m_{i+1} = 6(d_i − d_{i−1}),  d_i = Δy_i / h_i.
    const std::size_t n = x_.size();
    std::vector<double> h(n - 1), d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i)
        h[i] = x_[i + 1] - x_[i], d[i] = (y_[i + 1] - y_[i]) / h[i];
    m_.assign(n, 0.0);
    if (periodic_) {
        // m_{n−1} = m_0: a cyclic system in m_0 … m_{n−2}, wrapping h_{−1} = h_{n−2}.
        const std::size_t k = n - 1;
        std::vector<double> lo(k), di(k), up(k), rhs(k);
        for (std::size_t i = 0; i < k; ++i) {
            const std::size_t im = (i + k - 1) % k;
            lo[i] = h[im], di[i] = 2 * (h[im] + h[i]), up[i] = h[i], rhs[i] = 6 * (d[i] - d[im]);
        }
        const std::vector<double> m = solveCyclicTridiagonal(lo, di, up, rhs);
        std::copy(m.begin(), m.end(), m_.begin());
        m_[n - 1] = m_[0];
        return;
    }
    // Not-a-knot, (m_1 − m_0)/h_0 = (m_2 − m_1)/h_1, gives m_0 = ((h_0+h_1) m_1 − h_0 m_2)/h_1;
    // substituted into the first interior row (and likewise at the other end) this leaves a
    // diagonally dominant tridiagonal system in m_1 … m_{n−2}.
    const std::size_t k = n - 2;
    std::vector<double> lo(k, 0.0), di(k), up(k, 0.0), rhs(k);
    for (std::size_t r = 0; r < k; ++r) {
        const std::size_t i = r + 1;
        lo[r] = h[i - 1], di[r] = 2 * (h[i - 1] + h[i]), up[r] = h[i],
        rhs[r] = 6 * (d[i] - d[i - 1]);
    }
    const double h0 = h[0], h1 = h[1], ha = h[n - 3], hb = h[n - 2];
    di[0] += h0 * (h0 + h1) / h1, up[0] -= h0 * h0 / h1, lo[0] = 0;
    di[k - 1] += hb * (ha + hb) / ha, lo[k - 1] -= hb * hb / ha, up[k - 1] = 0;
    const std::vector<double> m = solveTridiagonal(lo, di, up, rhs);
    std::copy(m.begin(), m.end(), m_.begin() + 1);
    m_[0] = ((h0 + h1) * m_[1] - h0 * m_[2]) / h1;
    m_[n - 1] = ((ha + hb) * m_[n - 2] - hb * m_[n - 3]) / ha;
}

std::size_t CubicSpline::locate(double& x) const {
    if (periodic_) x = x_.front() + wrap(x - x_.front(), period_);
    // The last knot ≤ x (0 if none), as upper_bound would find it: guessed from the mean
    // spacing (exact on the uniform grids of strides and path tables) and corrected by walking a
    // few knots; binary search where the guess is far off (non-uniform knots) or x is not finite.
    const std::size_t n = x_.size();
    const double guess = (x - x_.front()) * inverseStep_;
    std::size_t i = 0;
    bool found = false;
    if (guess >= 0 && guess < static_cast<double>(n)) {
        i = static_cast<std::size_t>(guess);
        for (int walk = 0; walk < 4 && !found; ++walk) {
            if (x_[i] > x) {
                if (i == 0)
                    found = true;  // below the first knot
                else
                    --i;
            } else if (i + 1 < n && x_[i + 1] <= x) {
                ++i;
            } else {
                found = true;
            }
        }
    } else if (guess < 0) {
        found = true;  // i = 0
    }
    if (!found) {
        const auto it = std::upper_bound(x_.begin(), x_.end(), x);
        i = it == x_.begin() ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
    }
    return std::min(i, n - 2);
}

CubicSpline::Point CubicSpline::locatePoint(double x) const {
    const std::size_t i = locate(x);
    return {i, x};
}

double CubicSpline::valueAt(const Point& p) const {
    const std::size_t i = p.interval;
    const double x = p.x;
    const double h = x_[i + 1] - x_[i], s = x - x_[i], r = x_[i + 1] - x;
    return (m_[i] * r * r * r + m_[i + 1] * s * s * s) / (6 * h) + (y_[i] / h - m_[i] * h / 6) * r +
           (y_[i + 1] / h - m_[i + 1] * h / 6) * s;
}

double CubicSpline::derivativeAt(const Point& p) const {
    const std::size_t i = p.interval;
    const double x = p.x;
    const double h = x_[i + 1] - x_[i], s = x - x_[i], r = x_[i + 1] - x;
    return (m_[i + 1] * s * s - m_[i] * r * r) / (2 * h) + (y_[i + 1] - y_[i]) / h -
           (m_[i + 1] - m_[i]) * h / 6;
}

double CubicSpline::secondDerivativeAt(const Point& p) const {
    const std::size_t i = p.interval;
    const double h = x_[i + 1] - x_[i], s = p.x - x_[i];
    return m_[i] + (m_[i + 1] - m_[i]) * s / h;
}

double CubicSpline::operator()(double x) const { return valueAt(locatePoint(x)); }

double CubicSpline::derivative(double x) const { return derivativeAt(locatePoint(x)); }

double CubicSpline::secondDerivative(double x) const { return secondDerivativeAt(locatePoint(x)); }

std::vector<double> CubicSpline::operator()(const std::vector<double>& xs) const {
    std::vector<double> out(xs.size());
    std::transform(xs.begin(), xs.end(), out.begin(), [this](double x) { return (*this)(x); });
    return out;
}

PiecewiseCubic::PiecewiseCubic(const CubicSpline& spline) {
    const std::vector<double>& x = spline.knots();
    const std::vector<double>& y = spline.values();
    const std::vector<double>& m = spline.secondDerivatives();
    c_.resize(x.size() - 1);
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const double h = x[i + 1] - x[i];  // > 0: the knots increase strictly
        c_[i] = {x[i], y[i], (y[i + 1] - y[i]) / h - h * (2 * m[i] + m[i + 1]) / 6, m[i] / 2,
                 (m[i + 1] - m[i]) / (6 * h)};
    }
}

}  // namespace exotendon
