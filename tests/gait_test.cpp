#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/gait/HeelStrikes.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/io/Table.h"
#include "support/Paths.h"

namespace exotendon {
namespace {

using test::kSubject01;
using test::rajagopal;
using test::sharedRaw;
constexpr double kDeg = M_PI / 180;

TEST(GaitHeelStrikes, RajagopalGrfGivesTheSourcesTimes) {
    const Table grf = readTable(rajagopal("grf_walk.mot"));
    const std::string right = defaultGrfColumn(grf, 'r');
    EXPECT_EQ(right, "ground_force_r_vy");
    const auto r = detectHeelStrikes(grf.time(), grf.column(right));
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0], 0.2668, 0.005);
    EXPECT_NEAR(r[1], 1.4112, 0.005);
    const auto l = detectHeelStrikes(grf.time(), grf.column(defaultGrfColumn(grf, 'l')));
    ASSERT_EQ(l.size(), 1u);
    EXPECT_NEAR(l[0], 0.8355, 0.005);
}

TEST(GaitHeelStrikes, Subject01GrfFlaggedInDegreesKeepsForcesUnconverted) {
    EXOTENDON_REQUIRE_UNLICENSED(sharedRaw(kSubject01 + "subject01_walk_grf.mot"));
    const Table grf = readTable(sharedRaw(kSubject01 + "subject01_walk_grf.mot"));
    ASSERT_TRUE(grf.inDegrees.has_value());
    EXPECT_TRUE(*grf.inDegrees);
    const std::string right = defaultGrfColumn(grf, 'r');
    EXPECT_EQ(right, "ground_force_vy");
    const auto& f = grf.column(right);
    // Body weight of a 72.6 kg subject is ≈ 712 N; forces must not be scaled by π/180.
    EXPECT_GT(*std::max_element(f.begin(), f.end()), 600.0);
    const auto r = detectHeelStrikes(grf.time(), f);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0], 0.6182, 0.005);
    EXPECT_NEAR(r[1], 1.8522, 0.005);
    const auto l = detectHeelStrikes(grf.time(), grf.column(defaultGrfColumn(grf, 'l')));
    ASSERT_EQ(l.size(), 2u);
    EXPECT_NEAR(l[0], 1.2452, 0.005);
    EXPECT_NEAR(l[1], 2.4588, 0.005);
}

TEST(GaitHeelStrikes, NoiseAroundTheThresholdMakesNoFalseStrikes) {
    std::vector<double> t, f;
    for (int i = 0; i < 3000; ++i) {
        const double x = i * 0.001;
        t.push_back(x);
        // stance 0.5-1.1 s and 1.7-2.3 s, with a 25 N wiggle at 2 ms period in swing
        const bool stance = (x > 0.5 && x < 1.1) || (x > 1.7 && x < 2.3);
        f.push_back(stance ? 700.0 : 10.0 + 15.0 * std::sin(2 * M_PI * x / 0.002 + 0.3));
    }
    const auto r = detectHeelStrikes(t, f);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0], 0.5, 0.002);
    EXPECT_NEAR(r[1], 1.7, 0.002);
}

TEST(GaitTrial, RajagopalLoadsInRadiansWithPlantarflexionPositiveMoment) {
    const Trial trial = loadTrial(rajagopal("coordinates.sto"),
                                  rajagopal("id_walk.sto"), {});
    EXPECT_EQ(trial.time.size(), 1350u);
    const auto peak = std::max_element(trial.pfMoment.begin(), trial.pfMoment.end());
    EXPECT_NEAR(*peak, 144.5, 1.0);  // SOURCES.md: −144.5 N·m in OpenSim's sign
    const auto dfPeak = std::max_element(trial.angle.begin(), trial.angle.end());
    EXPECT_NEAR(*dfPeak / kDeg, 16.3, 0.3);
}

TEST(GaitTrial, Subject01ConvertsDegreesForTheAngleOnly) {
    EXOTENDON_REQUIRE_UNLICENSED(sharedRaw(kSubject01 + "subject01_walk_IK.mot"),
                                 sharedRaw(kSubject01 + "subject01_walk_ID.sto"));
    const Trial trial = loadTrial(sharedRaw(kSubject01 + "subject01_walk_IK.mot"),
                                  sharedRaw(kSubject01 + "subject01_walk_ID.sto"), {});
    EXPECT_EQ(trial.time.size(), 151u);
    // Right stride: peak dorsiflexion 12.0°, peak plantarflexion moment 130.3 N·m.
    double maxAngle = -1, maxMoment = -1;
    for (std::size_t i = 0; i < trial.time.size(); ++i) {
        if (trial.time[i] < 0.6182 || trial.time[i] > 1.8522) continue;
        maxAngle = std::max(maxAngle, trial.angle[i]);
        maxMoment = std::max(maxMoment, trial.pfMoment[i]);
    }
    EXPECT_NEAR(maxAngle / kDeg, 12.0, 0.2);
    EXPECT_NEAR(maxMoment, 130.3, 0.5);
}

TEST(GaitTrial, FullPathColumnNamesAndLeftSide) {
    TrialColumns c;
    c.side = 'l';
    const Trial left = loadTrial(rajagopal("coordinates.sto"),
                                 rajagopal("id_walk.sto"), c);
    c.angleColumn = "/jointset/ankle_l/ankle_angle_l/value";
    const Trial byPath = loadTrial(rajagopal("coordinates.sto"),
                                   rajagopal("id_walk.sto"), c);
    EXPECT_EQ(left.angle, byPath.angle);
    c.side = 'x';
    EXPECT_THROW(loadTrial(rajagopal("coordinates.sto"),
                           rajagopal("id_walk.sto"), c),
                 InputError);
}

TEST(GaitStrides, Subject01CutsOneResampledStride) {
    EXOTENDON_REQUIRE_UNLICENSED(sharedRaw(kSubject01 + "subject01_walk_IK.mot"),
                                 sharedRaw(kSubject01 + "subject01_walk_ID.sto"));
    const Trial trial = loadTrial(sharedRaw(kSubject01 + "subject01_walk_IK.mot"),
                                  sharedRaw(kSubject01 + "subject01_walk_ID.sto"), {});
    Warnings w;
    const auto strides = cutStrides(trial, {0.6182, 1.8522}, 1000, w);
    ASSERT_EQ(strides.size(), 1u);
    const Stride& s = strides[0];
    EXPECT_EQ(s.size(), 1000u);
    EXPECT_DOUBLE_EQ(s.time.front(), 0.6182);
    EXPECT_DOUBLE_EQ(s.time.back(), 1.8522);
    EXPECT_NEAR(s.duration(), 1.234, 1e-9);
    EXPECT_FALSE(s.periodic);
    EXPECT_NEAR(s.angle.front() / kDeg, -0.6, 0.2);  // SOURCES.md: −0.6° at heel strike
    // Without resampling the 60-Hz samples are kept and a warning recommends resampling.
    Warnings sparse;
    const auto raw = cutStrides(trial, {0.6182, 1.8522}, 0, sparse);
    EXPECT_EQ(raw[0].size(), 74u);
    ASSERT_FALSE(sparse.empty());
    EXPECT_NE(sparse.back().find("--resample"), std::string::npos);
    EXPECT_THROW(cutStrides(trial, {0.6182}, 0, sparse), InputError);
}

TEST(GaitStrides, DefaultStrideIsPeriodicAndResamplesPeriodically) {
    Warnings w;
    const Stride s = loadStrideCsv(test::sourceFile("data/default_stride.csv"), true, w);
    EXPECT_TRUE(s.periodic);
    EXPECT_EQ(s.size(), 1000u);
    EXPECT_NEAR(s.period, 1.1444, 0.0005);
    EXPECT_TRUE(w.empty());
    const Stride r = resampleStride(s, 500);
    EXPECT_EQ(r.size(), 500u);
    EXPECT_NEAR(r.period, s.period, 1e-15);
    EXPECT_NEAR(r.angle[250], s.angle[500], 1e-6);
}

TEST(GaitStrides, RepeatedLastSampleIsDroppedWithWarning) {
    std::vector<double> t, a, m;
    for (int i = 0; i <= 100; ++i) {
        t.push_back(0.01 * i);
        a.push_back(std::sin(2 * M_PI * i / 100.0));
        m.push_back(std::cos(2 * M_PI * i / 100.0));
    }
    a.back() = a.front(), m.back() = m.front();
    Warnings w;
    const Stride s = periodicStride(t, a, m, "test", w);
    EXPECT_EQ(s.size(), 100u);
    EXPECT_NEAR(s.period, 1.0, 1e-12);
    ASSERT_EQ(w.size(), 2u);  // dropped sample + sparse-data advice
    EXPECT_NE(w[0].find("repeats the first"), std::string::npos);
}

TEST(GaitStrides, AverageOfIdenticalStridesHasZeroSpread) {
    Warnings w;
    const Stride s = loadStrideCsv(test::sourceFile("data/default_stride.csv"), true, w);
    Stride s2 = s;
    s2.index = 2;
    const StrideAverage avg = averageStrides({s, s2}, 101);
    EXPECT_EQ(avg.percent.size(), 101u);
    EXPECT_NEAR(avg.angleMean[0], s.angle[0], 1e-12);
    for (double sd : avg.momentSd) EXPECT_NEAR(sd, 0.0, 1e-12);
}

}  // namespace
}  // namespace exotendon
