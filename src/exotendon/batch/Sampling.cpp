#include "exotendon/batch/Sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "exotendon/batch/Population.h"
#include "exotendon/core/Errors.h"

namespace exotendon {

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normalQuantile(double p) {
    if (!(p > 0)) return -std::numeric_limits<double>::infinity();
    if (!(p < 1)) return std::numeric_limits<double>::infinity();
    // Acklam's coefficients
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                               -2.759285104469687e+02, 1.383577518672690e+02,
                               -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                               -1.556989798598866e+02, 6.680131188771972e+01,
                               -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                               -2.400758277161838e+00, -2.549732539343734e+00,
                               4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    const double low = 0.02425;
    double x;
    if (p < low) {
        const double q = std::sqrt(-2 * std::log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else if (p <= 1 - low) {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    } else {
        const double q = std::sqrt(-2 * std::log1p(-p));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    // one Halley step: e = Φ(x) − p, u = e·√(2π)·exp(x²/2), x ← x − u / (1 + x·u/2)
    const double e = normalCdf(x) - p;
    const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
    return x - u / (1 + x * u / 2);
}

double Distribution::quantile(double u) const {
    switch (kind) {
        case Kind::Uniform:
            return a + u * (b - a);
        case Kind::Normal: {
            const double lo = normalCdf((min - a) / b), hi = normalCdf((max - a) / b);
            return std::clamp(a + b * normalQuantile(lo + u * (hi - lo)), min, max);
        }
        case Kind::LogNormal: {
            const double s = std::log(b), m = std::log(a);
            const double lo = min > 0 ? normalCdf((std::log(min) - m) / s) : 0.0;
            const double hi = normalCdf((std::log(max) - m) / s);
            return std::clamp(a * std::pow(b, normalQuantile(lo + u * (hi - lo))), min, max);
        }
    }
    return a;
}

std::string Distribution::kindName() const {
    switch (kind) {
        case Kind::Uniform:
            return "uniform";
        case Kind::Normal:
            return "normal";
        case Kind::LogNormal:
            return "lognormal";
    }
    return "";
}

SaltelliDesign saltelliDesign(std::size_t n, std::size_t d, std::uint64_t seed) {
    SaltelliDesign s;
    s.n = n;
    s.d = d;
    UniformStream stream(seed);
    for (std::size_t j = 0; j < n; ++j) {
        std::vector<double> ra(d), rb(d);
        for (double& v : ra) v = stream.next();
        for (double& v : rb) v = stream.next();
        s.a.push_back(std::move(ra));
        s.b.push_back(std::move(rb));
    }
    return s;
}

std::vector<std::vector<double>> SaltelliDesign::rows() const {
    std::vector<std::vector<double>> all = a;
    all.insert(all.end(), b.begin(), b.end());
    for (std::size_t i = 0; i < d; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            std::vector<double> r = a[j];
            r[i] = b[j][i];
            all.push_back(std::move(r));
        }
    return all;
}

namespace {
/// S_i and ST_i from the rows `idx` (indices into 0 … N−1, repeats allowed)
/// (false, NaN indices when the rows do not vary beyond rounding: `noise` bounds √V)
bool estimate(const std::vector<double>& f, std::size_t n, std::size_t d,
              const std::vector<std::size_t>& idx, double noise, std::vector<double>& first,
              std::vector<double>& total, double& variance) {
    const double m = static_cast<double>(idx.size());
    double sum = 0;
    for (std::size_t j : idx) sum += f[j] + f[n + j];
    const double mean = sum / (2 * m);
    double ss = 0;
    for (std::size_t j : idx)
        ss += (f[j] - mean) * (f[j] - mean) + (f[n + j] - mean) * (f[n + j] - mean);
    variance = 2 * m > 1 ? ss / (2 * m - 1) : 0;
    first.assign(d, std::numeric_limits<double>::quiet_NaN());
    total.assign(d, std::numeric_limits<double>::quiet_NaN());
    if (!(variance > 0) || std::sqrt(variance) <= noise) return false;
    for (std::size_t i = 0; i < d; ++i) {
        const std::size_t off = (2 + i) * n;
        double sb = 0, sa = 0;
        for (std::size_t j : idx) {
            const double ab = f[off + j];
            sb += (f[n + j] - ab) * (f[n + j] - ab);
            sa += (f[j] - ab) * (f[j] - ab);
        }
        first[i] = (variance - sb / (2 * m)) / variance;
        total[i] = sa / (2 * m) / variance;
    }
    return true;
}
}  // namespace

SobolIndices sobolJansen(const std::vector<double>& f, std::size_t n, std::size_t d,
                         std::size_t resamples, double confidence, std::uint64_t seed) {
    if (n < 2 || f.size() != n * (d + 2))
        throw SettingError("f", std::to_string(f.size()) + " outputs",
                           "sobolJansen: expected {n}({d} + 2) = " + std::to_string(n * (d + 2)) +
                               " outputs with {n} >= 2 (n = " + std::to_string(n) + ")");
    SobolIndices s;
    std::vector<std::size_t> all(n);
    for (std::size_t j = 0; j < n; ++j) all[j] = j;
    double largest = 0;
    for (double v : f) largest = std::max(largest, std::abs(v));
    const double noise = kSobolNoiseFraction * largest;
    s.varies = estimate(f, n, d, all, noise, s.first, s.total, s.variance);
    std::vector<std::vector<double>> bf(d), bt(d);
    UniformStream stream(seed + 1);
    std::vector<std::size_t> idx(n);
    for (std::size_t r = 0; r < resamples; ++r) {
        for (std::size_t& j : idx)
            j = std::min(n - 1, static_cast<std::size_t>(stream.next() * static_cast<double>(n)));
        std::vector<double> first, total;
        double v = 0;
        if (!s.varies || !estimate(f, n, d, idx, noise, first, total, v)) continue;
        for (std::size_t i = 0; i < d; ++i) bf[i].push_back(first[i]), bt[i].push_back(total[i]);
    }
    const double lo = (1 - confidence) / 2, hi = (1 + confidence) / 2;
    for (std::size_t i = 0; i < d; ++i) {
        if (bf[i].empty()) {  // no resamples, or an output that does not vary
            s.firstLow.push_back(s.first[i]), s.firstHigh.push_back(s.first[i]);
            s.totalLow.push_back(s.total[i]), s.totalHigh.push_back(s.total[i]);
            continue;
        }
        std::sort(bf[i].begin(), bf[i].end());
        std::sort(bt[i].begin(), bt[i].end());
        s.firstLow.push_back(quantileSorted(bf[i], lo));
        s.firstHigh.push_back(quantileSorted(bf[i], hi));
        s.totalLow.push_back(quantileSorted(bt[i], lo));
        s.totalHigh.push_back(quantileSorted(bt[i], hi));
    }
    return s;
}

}  // namespace exotendon
