#include "exotendon/core/Differences.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

DifferenceOperator::DifferenceOperator(const std::vector<double>& t, bool periodic, double period) {
    const std::size_t n = t.size();
    if (n < 3)
        throw SettingError("t", std::to_string(n) + " samples",
                           "DifferenceOperator: needs at least 3 samples");
    if (periodic && !(period > t.back() - t.front()))
        throw SettingError("period", formatNumber(period),
                           "DifferenceOperator: must exceed the span of {t} (" +
                               formatNumber(t.back() - t.front()) + ")");
    w0_.resize(n), w1_.resize(n), w2_.resize(n), j0_.resize(n), j1_.resize(n), j2_.resize(n);
    auto central = [&](std::size_t i, std::size_t im, std::size_t ip, double h1, double h2) {
        assert(h1 > 0 && h2 > 0);
        w0_[i] = -h2 / (h1 * (h1 + h2)), j0_[i] = im;
        w1_[i] = (h2 - h1) / (h1 * h2), j1_[i] = i;
        w2_[i] = h1 / (h2 * (h1 + h2)), j2_[i] = ip;
    };
    for (std::size_t i = 1; i + 1 < n; ++i)
        central(i, i - 1, i + 1, t[i] - t[i - 1], t[i + 1] - t[i]);
    if (periodic) {
        central(0, n - 1, 1, t[0] + period - t[n - 1], t[1] - t[0]);
        central(n - 1, n - 2, 0, t[n - 1] - t[n - 2], t[0] + period - t[n - 1]);
        return;
    }
    // One-sided: derivative at x0 of the parabola through (x0, x1, x2), offsets a = x1 − x0,
    // b = x2 − x0 (both of the same sign):  y' = −(a+b)/(ab)·y0 + b/(a(b−a))·y1 − a/(b(b−a))·y2.
    auto oneSided = [&](std::size_t i, std::size_t i1, std::size_t i2) {
        const double a = t[i1] - t[i], b = t[i2] - t[i];
        w0_[i] = -(a + b) / (a * b), j0_[i] = i;
        w1_[i] = b / (a * (b - a)), j1_[i] = i1;
        w2_[i] = -a / (b * (b - a)), j2_[i] = i2;
    };
    oneSided(0, 1, 2);
    oneSided(n - 1, n - 2, n - 3);
}

void DifferenceOperator::apply(const std::vector<double>& y, std::vector<double>& out) const {
    if (y.size() != w0_.size())
        throw SettingError("y", std::to_string(y.size()) + " samples",
                           "DifferenceOperator::apply: expected one per sample of the operator's "
                           "times (" +
                               std::to_string(w0_.size()) + ")");
    out.resize(y.size());
    for (std::size_t i = 0; i < y.size(); ++i)
        out[i] = w0_[i] * y[j0_[i]] + w1_[i] * y[j1_[i]] + w2_[i] * y[j2_[i]];
}

void DifferenceOperator::apply(const double* y, double* out) const {
    const std::size_t n = w0_.size();
    // The interior samples (j0 = i − 1, j1 = i, j2 = i + 1) without the index gathers; the same
    // products in the same order as the indexed form, so the same values bit for bit.
    out[0] = w0_[0] * y[j0_[0]] + w1_[0] * y[j1_[0]] + w2_[0] * y[j2_[0]];
    for (std::size_t i = 1; i + 1 < n; ++i)
        out[i] = w0_[i] * y[i - 1] + w1_[i] * y[i] + w2_[i] * y[i + 1];
    out[n - 1] =
        w0_[n - 1] * y[j0_[n - 1]] + w1_[n - 1] * y[j1_[n - 1]] + w2_[n - 1] * y[j2_[n - 1]];
}

void DifferenceOperator::apply(const double* y, double* out, std::size_t lo, std::size_t hi) const {
    const std::size_t n = w0_.size();
    assert(lo <= hi && hi <= n);
    for (std::size_t i = lo; i < hi; ++i)
        out[i] = i == 0 || i + 1 == n ? w0_[i] * y[j0_[i]] + w1_[i] * y[j1_[i]] + w2_[i] * y[j2_[i]]
                                      : w0_[i] * y[i - 1] + w1_[i] * y[i] + w2_[i] * y[i + 1];
}

std::vector<double> DifferenceOperator::apply(const std::vector<double>& y) const {
    std::vector<double> out;
    apply(y, out);
    return out;
}

namespace {
template <class F>
double trapezoid(const std::vector<double>& t, const std::vector<double>& y, bool periodic,
                 double period, F f) {
    if (t.size() != y.size())
        throw SettingError(
            "y", std::to_string(y.size()) + " samples",
            "integrateTrapezoid: expected one per time of {t} (" + std::to_string(t.size()) + ")");
    if (t.empty()) return 0;
    double sum = 0;
    for (std::size_t i = 1; i < t.size(); ++i)
        sum += 0.5 * (t[i] - t[i - 1]) * (f(y[i]) + f(y[i - 1]));
    if (periodic) sum += 0.5 * (t.front() + period - t.back()) * (f(y.front()) + f(y.back()));
    return sum;
}
}  // namespace

double integrateTrapezoid(const std::vector<double>& t, const std::vector<double>& y, bool periodic,
                          double period) {
    return trapezoid(t, y, periodic, period, [](double v) { return v; });
}

double integratePositivePart(const std::vector<double>& t, const std::vector<double>& y,
                             bool periodic, double period) {
    return trapezoid(t, y, periodic, period, [](double v) { return std::max(v, 0.0); });
}

double integrateNegativePart(const std::vector<double>& t, const std::vector<double>& y,
                             bool periodic, double period) {
    return trapezoid(t, y, periodic, period, [](double v) { return std::min(v, 0.0); });
}

}  // namespace exotendon
