#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "exotendon/core/CubicSpline.h"
#include "exotendon/core/Differences.h"

namespace exotendon {
namespace {

std::vector<double> grid(std::size_t n, double dt) {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
    return t;
}

TEST(CoreDifferences, ExactForQuadraticsOnNonUniformGrid) {
    std::vector<double> t = {0.0, 0.1, 0.25, 0.3, 0.5, 0.56, 0.7};
    std::vector<double> y;
    for (double x : t) y.push_back(3 * x * x - 2 * x + 1);
    const std::vector<double> d = DifferenceOperator(t, false, 0.7).apply(y);
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(d[i], 6 * t[i] - 2, 1e-12) << i;
}

TEST(CoreDifferences, PeriodicSineIsSecondOrder) {
    double previousError = 0;
    for (std::size_t n : {100u, 200u, 400u}) {
        const double period = 1.2;
        const std::vector<double> t = grid(n, period / static_cast<double>(n));
        std::vector<double> y;
        for (double x : t) y.push_back(std::sin(2 * M_PI * x / period));
        const std::vector<double> d = DifferenceOperator(t, true, period).apply(y);
        double error = 0;
        for (std::size_t i = 0; i < n; ++i)
            error = std::max(
                error, std::abs(d[i] - 2 * M_PI / period * std::cos(2 * M_PI * t[i] / period)));
        if (previousError > 0) {
            EXPECT_NEAR(previousError / error, 4.0, 0.05);
        }
        previousError = error;
    }
}

TEST(CoreDifferences, LinearSoSumsAreKept) {
    const std::vector<double> t = grid(50, 0.01);
    std::vector<double> a, b, sum;
    for (double x : t) {
        a.push_back(std::exp(x) * 0.3);
        b.push_back(std::cos(7 * x) * 1e-3);
        sum.push_back(a.back() + b.back());
    }
    const DifferenceOperator d(t, false, 0);
    const auto da = d.apply(a), db = d.apply(b), ds = d.apply(sum);
    for (std::size_t i = 0; i < t.size(); ++i)
        EXPECT_NEAR(ds[i], da[i] + db[i], 1e-12 * std::abs(ds[i]) + 1e-15);
}

TEST(CoreDifferences, TrapezoidClosesPeriodicCycle) {
    const std::vector<double> t = grid(4, 0.25);
    const std::vector<double> y = {1, 2, 3, 4};
    EXPECT_DOUBLE_EQ(integrateTrapezoid(t, y, false, 0.75), 0.25 * (1.5 + 2.5 + 3.5));
    EXPECT_DOUBLE_EQ(integrateTrapezoid(t, y, true, 1.0), 0.25 * (1.5 + 2.5 + 3.5 + 2.5));
    const std::vector<double> p = {-1, 1, -1, 1};
    // pieces: max(p,0) = 0,1,0,1 → 0.25·(0.5·4) closed = 0.5
    EXPECT_DOUBLE_EQ(integratePositivePart(t, p, true, 1.0), 0.5);
    EXPECT_DOUBLE_EQ(integrateNegativePart(t, p, true, 1.0), -0.5);
}

TEST(CoreDifferences, PeriodicWrapUsesTheSeamGapNotTheStep) {
    // §6.3: on one periodic stride the samples before t_0 and after t_{N−1} are t_{N−1} − period
    // and t_0 + period. Here the seam gap t_0 + period − t_{N−1} = 0.3 s is three steps; the
    // three-point formula is exact for a parabola through the three samples it uses, so the
    // derivative at each seam sample is known exactly.
    const std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4};
    const double period = 0.7;
    const DifferenceOperator d(t, true, period);
    const auto q = [](double x) { return 3 * x * x - 2 * x + 1; };  // q' = 6x − 2
    // Sample 0: neighbours at −0.3 (sample 4, wrapped) and 0.1.
    std::vector<double> y = {q(0.0), q(0.1), 7.0, -5.0, q(-0.3)};
    EXPECT_NEAR(d.apply(y)[0], -2.0, 1e-12);
    // Sample 4: neighbours at 0.3 and 0.7 (sample 0, wrapped).
    y = {q(0.7), 11.0, -3.0, q(0.3), q(0.4)};
    EXPECT_NEAR(d.apply(y)[4], 6 * 0.4 - 2, 1e-12);
    // Interior samples are not touched by the wrap: sample 1 uses samples 0 and 2 only.
    y = {q(0.0), q(0.1), q(0.2), 100.0, -100.0};
    EXPECT_NEAR(d.apply(y)[1], 6 * 0.1 - 2, 1e-12);
    // A constant has no derivative anywhere, the seam included.
    for (double v : d.apply(std::vector<double>(5, 4.2))) EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(CoreSpline, ReproducesCubicWithNotAKnotEnds) {
    std::vector<double> x = {0.0, 0.3, 0.35, 0.9, 1.4, 2.0};
    std::vector<double> y;
    auto f = [](double v) { return 2 * v * v * v - v * v + 0.5 * v - 3; };
    for (double v : x) y.push_back(f(v));
    const CubicSpline s(x, y);
    for (double v = 0; v <= 2.0; v += 0.01) {
        EXPECT_NEAR(s(v), f(v), 1e-11);
        EXPECT_NEAR(s.derivative(v), 6 * v * v - 2 * v + 0.5, 1e-10);
        EXPECT_NEAR(s.secondDerivative(v), 12 * v - 2, 1e-9);
    }
}

TEST(CoreSpline, PeriodicSplineWrapsSmoothly) {
    const std::size_t n = 64;
    const double period = 2.0;
    const std::vector<double> x = grid(n, period / n);
    std::vector<double> y;
    for (double v : x)
        y.push_back(std::sin(2 * M_PI * v / period) + 0.2 * std::cos(6 * M_PI * v / period));
    const CubicSpline s(x, y, true, period);
    for (double v = -1.0; v <= 3.0; v += 0.013) {
        const double exact =
            std::sin(2 * M_PI * v / period) + 0.2 * std::cos(6 * M_PI * v / period);
        EXPECT_NEAR(s(v), exact, 2e-4) << v;
    }
    EXPECT_NEAR(s.derivative(period - 1e-12), s.derivative(0.0), 1e-8);
    EXPECT_NEAR(s.secondDerivative(period - 1e-12), s.secondDerivative(0.0), 1e-6);
}

// The periodic wrap without fmod (CubicSpline::wrap) gives the bits of fmod(fmod(d, T) + T, T):
// at the edges of [−T, T] (where the rounding of d + T decides), inside, and beyond.
TEST(CoreSpline, PeriodicWrapEqualsTheFmodFormulaBitForBit) {
    for (const double period : {1.1417, 2.0, 0.03, 1e-3 * 1141.7}) {
        const auto reference = [&](double d) {
            return std::fmod(std::fmod(d, period) + period, period);
        };
        std::vector<double> cases = {0.0,
                                     -0.0,
                                     period,
                                     -period,
                                     std::nextafter(period, 0.0),
                                     std::nextafter(-period, 0.0),
                                     std::nextafter(0.0, 1.0),
                                     std::nextafter(0.0, -1.0),
                                     -1e-17,
                                     -1e-300,
                                     1e-17,
                                     2.5 * period,
                                     -2.5 * period,
                                     7 * period};
        for (int k = -3000; k <= 3000; ++k) cases.push_back(period * k / 1000.0 + 1e-15 * k);
        for (const double d : cases) {
            const double w = CubicSpline::wrap(d, period), r = reference(d);
            EXPECT_EQ(std::signbit(w), std::signbit(r)) << d;
            EXPECT_EQ(w, r) << "d = " << d << ", T = " << period;
        }
    }
}

// The periodic spline's second derivatives at the knots are those of the textbook construction
// (cyclic tridiagonal system by Sherman-Morrison, two separate Thomas solves), bit for bit: the
// spline solves both right-hand sides in one elimination with the same operations.
TEST(CoreSpline, PeriodicSecondDerivativesEqualTwoSeparateSolvesBitForBit) {
    const std::size_t n = 997;
    const double period = 1.1417;
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = 0.25 + period * static_cast<double>(i) / static_cast<double>(n) +
               1e-5 * std::sin(3.0 * static_cast<double>(i));  // slightly non-uniform
        y[i] = std::sin(2 * M_PI * x[i] / period) + 0.1 * std::cos(17.0 * x[i]);
    }
    const CubicSpline spline(x, y, true, period);
    // reference: knots with the closing one, h, d; rows of the cyclic system
    std::vector<double> xs = x, ys = y;
    xs.push_back(x.front() + period), ys.push_back(y.front());
    std::vector<double> h(n), d(n);
    for (std::size_t i = 0; i < n; ++i) h[i] = xs[i + 1] - xs[i], d[i] = (ys[i + 1] - ys[i]) / h[i];
    std::vector<double> lo(n), di(n), up(n), rhs(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t im = (i + n - 1) % n;
        lo[i] = h[im], di[i] = 2 * (h[im] + h[i]), up[i] = h[i], rhs[i] = 6 * (d[i] - d[im]);
    }
    const auto thomas = [](std::vector<double> l, std::vector<double> m, std::vector<double> u,
                           std::vector<double> r) {
        const std::size_t k = m.size();
        for (std::size_t i = 1; i < k; ++i) {
            const double w = l[i] / m[i - 1];
            m[i] -= w * u[i - 1];
            r[i] -= w * r[i - 1];
        }
        std::vector<double> out(k);
        out[k - 1] = r[k - 1] / m[k - 1];
        for (std::size_t i = k - 1; i-- > 0;) out[i] = (r[i] - u[i] * out[i + 1]) / m[i];
        return out;
    };
    const double gamma = -di[0], alpha = up[n - 1], beta = lo[0];
    di[0] -= gamma;
    di[n - 1] -= alpha * beta / gamma;
    std::vector<double> u(n, 0.0);
    u[0] = gamma, u[n - 1] = alpha;
    std::vector<double> loT = lo, upT = up;
    loT[0] = 0, upT[n - 1] = 0;
    const std::vector<double> a = thomas(loT, di, upT, rhs), z = thomas(loT, di, upT, u);
    const double factor = (a[0] + beta * a[n - 1] / gamma) / (1 + z[0] + beta * z[n - 1] / gamma);
    std::vector<double> m(n + 1);
    for (std::size_t i = 0; i < n; ++i) m[i] = a[i] - factor * z[i];
    m[n] = m[0];
    for (std::size_t i = 0; i < n; ++i) {
        for (const double q : {x[i], 0.5 * (xs[i] + xs[i + 1])}) {
            const CubicSpline::Point p = spline.locatePoint(q);
            const std::size_t k = p.interval;
            const double expected = m[k] + (m[k + 1] - m[k]) * (p.x - xs[k]) / (xs[k + 1] - xs[k]);
            EXPECT_EQ(spline.secondDerivativeAt(p), expected) << i;
        }
    }
}

// The polynomial form gives the spline's cubic to rounding: values, first and second derivatives
// at every knot, midpoint and a point near each interval's end, periodic and not-a-knot.
TEST(CoreSpline, PolynomialFormEqualsTheSplineToRounding) {
    const std::size_t n = 400;
    for (const bool periodic : {true, false}) {
        const double period = 1.1417;
        std::vector<double> x(n), y(n);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = period * static_cast<double>(i) / static_cast<double>(n);
            y[i] = 0.3 * std::sin(2 * M_PI * x[i] / period) + 0.05 * std::cos(11.0 * x[i]) - 0.1;
        }
        const CubicSpline spline(x, y, periodic, period);
        const PiecewiseCubic poly(spline);
        double maxValue = 0, maxSlope = 0, maxCurvature = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const CubicSpline::Point p = spline.locatePoint(x[i]);
            maxValue = std::max(maxValue, std::abs(spline.valueAt(p)));
            maxSlope = std::max(maxSlope, std::abs(spline.derivativeAt(p)));
            maxCurvature = std::max(maxCurvature, std::abs(spline.secondDerivativeAt(p)));
        }
        for (std::size_t i = 0; i + 1 < n; ++i) {
            for (const double q : {x[i], 0.5 * (x[i] + x[i + 1]), x[i + 1] - 1e-9}) {
                const CubicSpline::Point p = spline.locatePoint(q);
                EXPECT_NEAR(poly.valueAt(p), spline.valueAt(p), 1e-15 * maxValue) << q;
                EXPECT_NEAR(poly.derivativeAt(p), spline.derivativeAt(p), 1e-13 * maxSlope) << q;
                EXPECT_NEAR(poly.secondDerivativeAt(p), spline.secondDerivativeAt(p),
                            1e-12 * maxCurvature)
                    << q;
            }
        }
    }
}

}  // namespace
}  // namespace exotendon
