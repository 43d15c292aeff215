// The uncertainty layer's sampling (batch/Sampling.h): the uniform stream is the standard's
// mt19937_64, the normal quantile matches published values, truncated distributions stay within
// their bounds, and Saltelli sampling with Jansen's estimators recovers the known Sobol' indices
// of the Ishigami function within their bootstrap confidence intervals.
#include "exotendon/batch/Sampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Errors.h"

namespace exotendon {
namespace {

TEST(Sampling, UniformStreamIsTheStandardsMt19937_64) {
    // C++ [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489) is
    // 9981545732273789042
    UniformStream s(5489);
    double v = 0;
    for (int i = 0; i < 10000; ++i) v = s.next();
    EXPECT_EQ(v, (static_cast<double>(9981545732273789042ull >> 11) + 0.5) / 9007199254740992.0);
    UniformStream a(7), b(7), c(8);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const double x = a.next();
        EXPECT_EQ(x, b.next());
        differs = differs || x != c.next();
        EXPECT_GT(x, 0);
        EXPECT_LT(x, 1);
    }
    EXPECT_TRUE(differs);
}

TEST(Sampling, NormalQuantileMatchesPublishedValues) {
    EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-13);
    EXPECT_NEAR(normalQuantile(0.5), 0, 1e-15);
    EXPECT_NEAR(normalQuantile(0.8413447460685429), 1.0, 1e-12);
    EXPECT_NEAR(normalQuantile(1e-10), -6.361340902404056, 1e-9);
    EXPECT_NEAR(normalQuantile(1 - 1e-6), 4.753424308822899, 1e-9);
    for (double p = 0.001; p < 1; p += 0.01) EXPECT_NEAR(normalCdf(normalQuantile(p)), p, 1e-14);
}

TEST(Sampling, DistributionsAndTheirBounds) {
    Distribution u;
    u.a = u.min = 2;
    u.b = u.max = 6;
    EXPECT_DOUBLE_EQ(u.quantile(0.25), 3);
    Distribution n;
    n.kind = Distribution::Kind::Normal;
    n.a = 10;
    n.b = 2;
    EXPECT_NEAR(n.quantile(0.975), 10 + 2 * 1.959963984540054, 1e-11);
    n.min = 9;
    n.max = 11;
    for (double p = 0.0005; p < 1; p += 0.001) {
        EXPECT_GE(n.quantile(p), 9);
        EXPECT_LE(n.quantile(p), 11);
    }
    EXPECT_NEAR(n.quantile(0.5), 10, 1e-12);  // symmetric truncation keeps the median
    Distribution l;
    l.kind = Distribution::Kind::LogNormal;
    l.a = 400e3;
    l.b = 1.5;
    l.min = 0;
    EXPECT_NEAR(l.quantile(0.5), 400e3, 1e-6);
    EXPECT_NEAR(l.quantile(normalCdf(1)), 600e3, 1e-5);  // one geometric SD above the median
    l.min = 190e3;
    l.max = 800e3;
    for (double p = 0.0005; p < 1; p += 0.001) {
        EXPECT_GE(l.quantile(p), 190e3);
        EXPECT_LE(l.quantile(p), 800e3);
    }
}

double ishigami(const std::vector<double>& u) {
    const double a = 7, b = 0.1;
    const double x1 = -M_PI + 2 * M_PI * u[0], x2 = -M_PI + 2 * M_PI * u[1],
                 x3 = -M_PI + 2 * M_PI * u[2];
    return std::sin(x1) + a * std::sin(x2) * std::sin(x2) + b * std::pow(x3, 4) * std::sin(x1);
}

TEST(Sampling, IshigamiIndicesRecoveredWithinTheirConfidenceIntervals) {
    // Known indices (a = 7, b = 0.1; Ishigami & Homma 1990; e.g. Saltelli et al. 2010):
    // V = a²/8 + bπ⁴/5 + b²π⁸/18 + 1/2, V1 = bπ⁴/5 + b²π⁸/50 + 1/2, V2 = a²/8, V3 = 0,
    // V13 = 8b²π⁸/225; S_Ti = (V_i + V_13 for i = 1, 3) / V.
    const double a = 7, b = 0.1, pi4 = std::pow(M_PI, 4), pi8 = pi4 * pi4;
    const double v = a * a / 8 + b * pi4 / 5 + b * b * pi8 / 18 + 0.5;
    const double v1 = b * pi4 / 5 + b * b * pi8 / 50 + 0.5, v2 = a * a / 8,
                 v13 = 8 * b * b * pi8 / 225;
    const std::vector<double> first = {v1 / v, v2 / v, 0};
    const std::vector<double> total = {(v1 + v13) / v, v2 / v, v13 / v};
    const std::size_t n = 8192, d = 3;
    const SaltelliDesign design = saltelliDesign(n, d, 20161);
    std::vector<double> f;
    for (const auto& row : design.rows()) f.push_back(ishigami(row));
    ASSERT_EQ(f.size(), n * (d + 2));
    const SobolIndices s = sobolJansen(f, n, d, 500, 0.95, 20161);
    EXPECT_NEAR(s.variance, v, 0.05 * v);
    for (std::size_t i = 0; i < d; ++i) {
        EXPECT_LE(s.firstLow[i], first[i]) << "S" << i + 1;
        EXPECT_GE(s.firstHigh[i], first[i]) << "S" << i + 1;
        EXPECT_LE(s.totalLow[i], total[i]) << "ST" << i + 1;
        EXPECT_GE(s.totalHigh[i], total[i]) << "ST" << i + 1;
        EXPECT_LT(s.firstHigh[i] - s.firstLow[i], 0.1) << "S" << i + 1;  // informative intervals
        EXPECT_LT(s.totalHigh[i] - s.totalLow[i], 0.1) << "ST" << i + 1;
        EXPECT_NEAR(s.first[i], first[i], 0.05) << "S" << i + 1;
        EXPECT_NEAR(s.total[i], total[i], 0.05) << "ST" << i + 1;
    }
    // the same seed gives the same indices, another seed others
    const SobolIndices again = sobolJansen(f, n, d, 500, 0.95, 20161);
    EXPECT_EQ(again.firstLow, s.firstLow);
    EXPECT_EQ(again.total, s.total);
    const SaltelliDesign other = saltelliDesign(n, d, 20162);
    EXPECT_NE(other.a[0], design.a[0]);
}

// An output that does not vary over the design has no variance to apportion: its indices are
// undefined (NaN, `varies` false), not 0 or 1. Rounding noise counts as not varying (an output
// that a parameter does not enter moves by ~1e-14 relative); a small but real effect does not.
TEST(Sampling, OutputThatDoesNotVaryHasUndefinedIndices) {
    const std::size_t n = 64, d = 2;
    const SaltelliDesign design = saltelliDesign(n, d, 7);
    std::vector<double> constant, noise, small;
    for (const auto& row : design.rows()) {
        constant.push_back(3.0);
        noise.push_back(3.0 + 3e-15 * (row[0] - 0.5));  // the last bits move
        small.push_back(3.0 * (1 + 1e-6 * row[0]));     // x1 explains all of it
    }
    for (const auto* f : {&constant, &noise}) {
        const SobolIndices s = sobolJansen(*f, n, d, 20, 0.9, 1);
        EXPECT_FALSE(s.varies);
        for (std::size_t i = 0; i < d; ++i) {
            EXPECT_TRUE(std::isnan(s.first[i]) && std::isnan(s.total[i])) << i;
            EXPECT_TRUE(std::isnan(s.firstLow[i]) && std::isnan(s.totalHigh[i])) << i;
        }
    }
    EXPECT_GT(sobolJansen(noise, n, d, 20, 0.9, 1).variance, 0);  // noise, not an exact 0
    const SobolIndices s = sobolJansen(small, n, d, 20, 0.9, 1);
    EXPECT_TRUE(s.varies);
    EXPECT_NEAR(s.first[0], 1, 0.05);
    EXPECT_NEAR(s.total[1], 0, 1e-12);
    EXPECT_THROW(sobolJansen(std::vector<double>(7), 10, 2, 20, 0.9, 1), SettingError);
}

}  // namespace
}  // namespace exotendon
