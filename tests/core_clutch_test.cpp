#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "exotendon/core/Clutch.h"

namespace exotendon {
namespace {

constexpr double kDeg = M_PI / 180;

// A stride-like angle: early-stance plantarflexion to a minimum near 8 %, dorsiflexion to a peak
// near 50 %, push-off minimum near 67 %, swing.
std::vector<double> strideAngle(const std::vector<double>& pct) {
    std::vector<double> a;
    for (double p : pct) {
        const double x = p / 100;
        a.push_back(kDeg * (2 - 5 * std::sin(M_PI * std::min(x / 0.16, 1.0)) * (x < 0.16) +
                            15 * std::sin(M_PI * std::clamp((x - 0.08) / 0.5, 0.0, 1.0)) *
                                (x > 0.08 && x < 0.58) -
                            16 * std::sin(M_PI * std::clamp((x - 0.55) / 0.3, 0.0, 1.0)) *
                                (x > 0.55 && x < 0.85)));
    }
    return a;
}

TEST(CoreClutch, ProminenceMatchesScipyDefinition) {
    // −θ peaks: θ = [0, -3, -1, -2, 0, -4, 0]; minima at 1 (prominence 3 − 0 ... walk left to
    // index 0 (−θ = 0), right until θ < −3 at index 5 → bases min(0) and min(1, 2, 0) = 0 → 3).
    const std::vector<double> angle = {0, -3, -1, -2, 0, -4, 0};
    const auto minima = findAngleMinima(angle, false);
    ASSERT_EQ(minima.size(), 3u);
    EXPECT_EQ(minima[0].index, 1u);
    EXPECT_DOUBLE_EQ(minima[0].prominence, 3.0);
    EXPECT_EQ(minima[1].index, 3u);
    EXPECT_DOUBLE_EQ(minima[1].prominence, 1.0);  // bases: −θ=1 left (index 2), 0 right (index 4)
    EXPECT_EQ(minima[2].index, 5u);
    EXPECT_DOUBLE_EQ(minima[2].prominence, 4.0);
}

TEST(CoreClutch, PeriodicMinimumAcrossTheSeamIsFound) {
    const std::vector<double> angle = {-2, -1, 1, 3, 1, -1, -3, -2.5};
    const auto minima = findAngleMinima(angle, true);
    ASSERT_EQ(minima.size(), 1u);
    EXPECT_EQ(minima[0].index, 6u);
    EXPECT_DOUBLE_EQ(minima[0].prominence, 6.0);
    EXPECT_TRUE(findAngleMinima(angle, false).empty() ||
                findAngleMinima(angle, false)[0].index == 6u);
}

TEST(CoreClutch, FlatMinimumTakesItsMiddle) {
    const std::vector<double> angle = {1, 0, -1, -1, -1, 0, 1};
    const auto minima = findAngleMinima(angle, false);
    ASSERT_EQ(minima.size(), 1u);
    EXPECT_EQ(minima[0].index, 3u);
}

TEST(CoreClutch, NoisyAngleIgnoresSubThresholdWiggles) {
    const std::size_t n = 1000;
    std::vector<double> pct(n), time(n);
    for (std::size_t i = 0; i < n; ++i) pct[i] = 100.0 * i / n, time[i] = 1.1 * i / n;
    std::vector<double> angle = strideAngle(pct);
    std::mt19937 rng(42);
    std::normal_distribution<double> noise(0, 0.05 * kDeg);
    for (double& a : angle) a += noise(rng);
    ClutchOptions options;
    options.prominenceThreshold = 1 * kDeg;
    const ClutchTiming t = calcClutchTiming(time, angle, true, 1.1, options, "stride 1");
    EXPECT_GT(t.rejected.size(), 50u);  // the noise makes many tiny minima
    ASSERT_GE(t.accepted.size(), 2u);
    EXPECT_FALSE(t.engagedAtHeelStrike);
    EXPECT_NEAR(pct[t.engageIndex], 8, 1.5);
    EXPECT_NEAR(pct[t.disengageIndex], 70, 2.0);
    for (const AngleMinimum& m : t.rejected) EXPECT_LT(m.prominence, 1 * kDeg);
    EXPECT_TRUE(t.engaged(t.engageIndex));
    EXPECT_FALSE(t.engaged(t.disengageIndex));
    EXPECT_TRUE(t.warnings.empty());
}

TEST(CoreClutch, WithoutEarlyStanceMinimumEngagesAtHeelStrikeWithWarning) {
    const std::size_t n = 200;
    std::vector<double> time(n), angle(n);
    for (std::size_t i = 0; i < n; ++i) {
        time[i] = 0.005 * i;
        const double x = static_cast<double>(i) / n;
        angle[i] = kDeg * 10 * std::sin(2 * M_PI * (x - 0.1));  // minimum at 85 %
    }
    ClutchOptions options;
    options.prominenceThreshold = 1 * kDeg;
    const ClutchTiming t = calcClutchTiming(time, angle, true, 1.0, options, "stride 3");
    EXPECT_TRUE(t.engagedAtHeelStrike);
    EXPECT_EQ(t.engageIndex, 0u);
    EXPECT_NEAR(static_cast<double>(t.disengageIndex) / n, 0.85, 0.01);
    ASSERT_FALSE(t.warnings.empty());
    EXPECT_NE(t.warnings[0].find("stride 3"), std::string::npos);
}

TEST(CoreClutch, UserPlacedEventsByPercentAndAngle) {
    const std::size_t n = 1000;
    std::vector<double> pct(n), time(n);
    for (std::size_t i = 0; i < n; ++i) pct[i] = 100.0 * i / n, time[i] = 1.0 * i / n;
    const std::vector<double> angle = strideAngle(pct);
    ClutchOptions options;
    options.prominenceThreshold = 1 * kDeg;
    options.engage = {ClutchEventSpec::Kind::Percent, 20};
    options.disengage = {ClutchEventSpec::Kind::Percent, 60};
    ClutchTiming t = calcClutchTiming(time, angle, true, 1.0, options, "stride 1");
    EXPECT_EQ(t.engageIndex, 200u);
    EXPECT_EQ(t.disengageIndex, 600u);
    options.engage = {ClutchEventSpec::Kind::Angle, 5 * kDeg};
    options.disengage = {ClutchEventSpec::Kind::Angle, 0.0};
    t = calcClutchTiming(time, angle, true, 1.0, options, "stride 1");
    EXPECT_GE(angle[t.engageIndex], 5 * kDeg);
    EXPECT_LT(angle[t.engageIndex - 1], 5 * kDeg);
    EXPECT_LE(angle[t.disengageIndex], 0.0);
    EXPECT_GT(angle[t.disengageIndex - 1], 0.0);
    EXPECT_GT(t.disengageIndex, t.engageIndex);
}

TEST(CoreClutch, SpringIsSlackBelowSlackLengthAndOffWhenDisengaged) {
    EXPECT_EQ(exoSpringForce(1000, 0.30, 0.31, true), 0.0);
    EXPECT_NEAR(exoSpringForce(1000, 0.32, 0.31, true), 10.0, 1e-12);
    EXPECT_EQ(exoSpringForce(1000, 0.32, 0.31, false), 0.0);
}

// Mutation check survivors (issue 19): the two boundaries of the clutch rule (§5).

// A periodic stride of 1000 samples over 1 s, piecewise linear through (percent, degrees) knots;
// each knot is a sample, so an interior knot lower than its neighbours is a minimum there.
std::vector<double> piecewiseAngle(const std::vector<std::pair<double, double>>& knots) {
    std::vector<double> a;
    for (int i = 0; i < 1000; ++i) {
        const double p = i / 10.0;
        std::size_t k = 1;
        while (knots[k].first < p) ++k;
        const auto [p0, a0] = knots[k - 1];
        const auto [p1, a1] = knots[k];
        a.push_back(kDeg * (a0 + (a1 - a0) * (p - p0) / (p1 - p0)));
    }
    return a;
}

std::vector<double> millisecondGrid() {
    std::vector<double> t(1000);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.001 * static_cast<double>(i);
    return t;
}

TEST(CoreClutch, EngageGuardSitsAtThirtyPercentOfTheStride) {
    // §5: the engaging minimum has to lie within the first 30 % of the stride. An early-stance
    // minimum at 28 % engages the clutch there; one at 32 % is too late: the clutch engages at
    // heel strike, with a warning naming the stride and the 30 %.
    const std::vector<double> time = millisecondGrid();
    for (const double at : {28.0, 32.0}) {
        const std::vector<double> angle =
            piecewiseAngle({{0, 2}, {at, -3}, {50, 12}, {65, -15}, {100, 2}});
        const ClutchTiming t =
            calcClutchTiming(time, angle, true, 1.0, ClutchOptions{}, "stride 7");
        ASSERT_GE(t.accepted.size(), 2u) << at;
        EXPECT_EQ(t.accepted[0].index, static_cast<std::size_t>(10 * at)) << at;
        if (at < 30) {
            EXPECT_FALSE(t.engagedAtHeelStrike);
            EXPECT_EQ(t.engageIndex, 280u);
            EXPECT_EQ(t.disengageIndex, 650u);
            EXPECT_TRUE(t.warnings.empty());
        } else {
            EXPECT_TRUE(t.engagedAtHeelStrike);
            EXPECT_EQ(t.engageIndex, 0u);
            ASSERT_EQ(t.warnings.size(), 1u);
            EXPECT_NE(t.warnings[0].find("stride 7"), std::string::npos);
            EXPECT_NE(t.warnings[0].find("30 %"), std::string::npos) << t.warnings[0];
        }
    }
}

TEST(CoreClutch, ProminenceEqualToTheThresholdIsAccepted) {
    // §5: a minimum counts if its prominence *reaches* the threshold (>=). The early minimum is
    // θ = −threshold between samples at θ = 0, so its prominence is the threshold exactly (the
    // bases are 0 on both sides); one a hair shallower is rejected.
    const double threshold = ClutchOptions{}.prominenceThreshold;  // the default 1°
    EXPECT_DOUBLE_EQ(threshold, 1 * kDeg);
    const std::vector<double> time = millisecondGrid();
    for (const double depth : {threshold, std::nextafter(threshold, 0.0)}) {
        std::vector<double> angle(1000, 0.0);
        angle[99] = angle[101] = -0.5 * depth;
        angle[100] = -depth;
        for (int i = 550; i <= 750; ++i) angle[i] = -10 * kDeg * (1 - std::abs(i - 650) / 100.0);
        const ClutchTiming t = calcClutchTiming(time, angle, false, 0.999, {}, "stride 1");
        const auto minima = findAngleMinima(angle, false);
        ASSERT_EQ(minima.size(), 2u);
        EXPECT_EQ(minima[0].index, 100u);
        EXPECT_EQ(minima[0].prominence, depth);  // exactly: −(−depth) − max(0, 0)
        if (depth == threshold) {
            ASSERT_EQ(t.accepted.size(), 2u);
            EXPECT_TRUE(t.rejected.empty());
            EXPECT_FALSE(t.engagedAtHeelStrike);
            EXPECT_EQ(t.engageIndex, 100u);
            EXPECT_EQ(t.disengageIndex, 650u);
        } else {
            ASSERT_EQ(t.accepted.size(), 1u);
            ASSERT_EQ(t.rejected.size(), 1u);
            EXPECT_EQ(t.rejected[0].index, 100u);
            EXPECT_TRUE(t.engagedAtHeelStrike);
        }
    }
}

}  // namespace
}  // namespace exotendon
