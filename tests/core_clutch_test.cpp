#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

}  // namespace
}  // namespace exotendon
