#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "exotendon/gait/HeelStrikes.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/Table.h"
#include "support/Paths.h"

namespace exotendon {
namespace {

using test::kSubject01;
using test::rajagopal;
using test::sharedRaw;
constexpr double kDeg = M_PI / 180;
namespace fs = std::filesystem;

fs::path freshDir() {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir =
        fs::temp_directory_path() / ("exotendon_gait_" + test + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// An OpenSim Storage file with one data column besides time.
void writeStorage(const fs::path& path, const std::string& inDegrees, const std::string& label,
                  const std::vector<double>& time, const std::vector<double>& values) {
    std::ofstream out(path);
    out << path.stem().string() << "\nversion=1\nnRows=" << time.size()
        << "\nnColumns=2\ninDegrees=" << inDegrees << "\nendheader\ntime\t" << label << '\n';
    out.precision(17);
    for (std::size_t i = 0; i < time.size(); ++i) out << time[i] << '\t' << values[i] << '\n';
}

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
    const Trial trial = loadTrial(rajagopal("coordinates.sto"), rajagopal("id_walk.sto"), {});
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
    const Trial left = loadTrial(rajagopal("coordinates.sto"), rajagopal("id_walk.sto"), c);
    c.angleColumn = "/jointset/ankle_l/ankle_angle_l/value";
    const Trial byPath = loadTrial(rajagopal("coordinates.sto"), rajagopal("id_walk.sto"), c);
    EXPECT_EQ(left.angle, byPath.angle);
    c.side = 'x';
    EXPECT_THROW(loadTrial(rajagopal("coordinates.sto"), rajagopal("id_walk.sto"), c), InputError);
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
    EXPECT_NE(sparse.back().find("resampling ({resample} 1000)"), std::string::npos);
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

// Time stamps written with six decimals (a spreadsheet's export) are uniform but for their
// rounding: taken as the uniform grid of the period, said so; a grid off by more than its
// rounding, or stamps too coarse for the step, is still refused.
TEST(GaitStrides, RoundedTimeStampsAreTakenAsTheUniformGrid) {
    Warnings w0;
    const Stride exact = loadStrideCsv(test::sourceFile("data/default_stride.csv"), true, w0);
    std::vector<double> t;
    for (double x : exact.time) t.push_back(std::round(x * 1e6) / 1e6);
    Warnings w;
    const Stride s = periodicStride(t, exact.angle, exact.pfMoment, "six.csv", w);
    ASSERT_EQ(s.size(), exact.size());
    EXPECT_NEAR(s.period, exact.period, 2e-6);
    const double dt = s.period / static_cast<double>(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(s.time[i], s.time[0] + static_cast<double>(i) * dt) << i;
        EXPECT_NEAR(s.time[i], exact.time[i], 2e-6) << i;
        EXPECT_EQ(s.angle[i], exact.angle[i]) << i;
    }
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(
        w[0].find("six.csv: the time stamps are rounded to 1e-06 s; taken as the uniform grid"),
        std::string::npos)
        << w[0];
    // full-precision stamps 2e-6 s off the grid are not rounding: refused as before
    std::vector<double> jittered = exact.time;
    jittered[400] += 2e-6;
    EXPECT_THROW(periodicStride(jittered, exact.angle, exact.pfMoment, "j.csv", w), InputError);
    // stamps rounded to 1 ms, as coarse as the step: refused, saying so
    for (double& x : t) x = std::round(x * 1e3) / 1e3;
    try {
        periodicStride(t, exact.angle, exact.pfMoment, "ms.csv", w);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("rounded to 0.001 s, too coarse for the step"),
                  std::string::npos)
            << e.what();
    }
}

// Periodic data must close the cycle: part of a stride taken as a whole one is refused (its last
// sample jumps back to the first), the whole stride at any sampling is not.
TEST(GaitStrides, PeriodicDataMustCloseTheCycle) {
    Warnings w;
    const Stride full = loadStrideCsv(test::sourceFile("data/default_stride.csv"), true, w);
    const auto part = [&](std::size_t from, std::size_t to, std::size_t every) {
        std::vector<double> t, a, m;
        for (std::size_t i = from; i < to; i += every)
            t.push_back(full.time[i]), a.push_back(full.angle[i]), m.push_back(full.pfMoment[i]);
        return periodicStride(t, a, m, "part.csv", w);
    };
    for (std::size_t every : {1, 10, 25}) EXPECT_NO_THROW(part(0, 1000, every)) << every;
    for (std::size_t every : {1, 10}) {
        EXPECT_THROW(part(0, 600, every), InputError) << every;     // 60 % of a stride
        EXPECT_THROW(part(100, 1000, every), InputError) << every;  // from 10 %
    }
    EXPECT_THROW(part(0, 950, 1), InputError);
    try {
        part(0, 600, 1);
    } catch (const SettingError& e) {
        // the library names its parameter; a program renders its option from it
        EXPECT_NE(std::string(e.what()).find("periodic: the data do not close the cycle: the "
                                             "plantarflexion moment jumps by 34.43 N·m"),
                  std::string::npos)
            << e.what();
        EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
        const std::string shown = e.render([](const std::string& n) { return "--" + n; });
        EXPECT_NE(shown.find("--periodic: the data do not close the cycle"), std::string::npos)
            << shown;
        EXPECT_NE(shown.find("instead of --periodic"), std::string::npos) << shown;
    }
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

// Issue 31: the spread of the stride average is the sample standard deviation (n − 1). Three
// strides of the default stride shifted by 0, 0.1, 0.2 rad and scaled 1, 1.5, 2 in moment: at every
// point the angle's SD is 0.1 rad and the moment's 0.5·|m| (each ÷ (n − 1) = 2; ÷ n would give
// 0.0816 and 0.408·|m|).
TEST(GaitStrides, AverageSpreadIsTheSampleStandardDeviation) {
    Warnings w;
    const Stride s = loadStrideCsv(test::sourceFile("data/default_stride.csv"), true, w);
    std::vector<Stride> three;
    for (int k = 0; k < 3; ++k) {
        Stride x = s;
        x.index = k + 1;
        for (double& a : x.angle) a += 0.1 * k;
        for (double& m : x.pfMoment) m *= 1.0 + 0.5 * k;
        three.push_back(x);
    }
    const StrideAverage avg = averageStrides(three, 101);
    const StrideAverage one = averageStrides({s}, 101);
    for (std::size_t j = 0; j < 101; ++j) {
        EXPECT_NEAR(avg.angleSd[j], 0.1, 1e-12) << j;
        EXPECT_NEAR(avg.angleMean[j], one.angleMean[j] + 0.1, 1e-12) << j;
        EXPECT_NEAR(avg.momentSd[j], 0.5 * std::abs(one.momentMean[j]), 1e-9) << j;
    }
}

// Issue 31 (13): a periodic stride of 10⁶ samples with its time stamps written by `%.12g` (twelve
// significant digits: the decimals vary with the magnitude) was refused as non-uniform; the
// rounding of significant digits is now tolerated as that of fixed decimals is.
TEST(GaitStrides, StampsWithTwelveSignificantDigitsAreTheUniformGrid) {
    const std::size_t n = 1000000;
    const double period = 1.144435;
    std::vector<double> time(n), angle(n), moment(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = period * static_cast<double>(i) / static_cast<double>(n);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.12g", t);
        time[i] = std::stod(buf);
        angle[i] = 0.2 * std::sin(2 * M_PI * t / period);
        moment[i] = 60 + 50 * std::sin(2 * M_PI * t / period);
    }
    Warnings w;
    const Stride s = periodicStride(time, angle, moment, "stamps.csv", w);
    EXPECT_EQ(s.size(), n);
    EXPECT_NEAR(s.period, period, 1e-9);
    EXPECT_NEAR(s.time[n / 2] - s.time[n / 2 - 1], period / n, 1e-15);
    ASSERT_FALSE(w.empty());
    EXPECT_NE(w.back().find("the time stamps are rounded to 1e-11 s"), std::string::npos)
        << w.back();
}

// Mutation check survivors (issue 19): the tests below pin choices no other test sat on.

TEST(GaitTrial, InDegreesOnAMomentFileConvertsNothingAndWarns) {
    // §1: inDegrees=yes concerns rotational coordinates only, never a moment, even when an
    // inverse-dynamics file carries the flag. The moments must come through loadTrial as written
    // (m_PF = −file value), and the user is told the flag was not applied to them.
    const fs::path dir = freshDir();
    std::vector<double> time, angleDeg, moment;
    for (int i = 0; i < 12; ++i) {
        time.push_back(0.01 * i);
        angleDeg.push_back(-5.0 + 1.5 * i);  // −5° … 11.5°, degrees as the flag says
        moment.push_back(-10.0 * i + 3.25);  // dorsiflexion-positive, N·m
    }
    writeStorage(dir / "ik.mot", "yes", "ankle_angle_r", time, angleDeg);
    writeStorage(dir / "id.sto", "yes", "ankle_angle_r_moment", time, moment);
    const Trial trial = loadTrial((dir / "ik.mot").string(), (dir / "id.sto").string(), {});
    ASSERT_EQ(trial.time.size(), time.size());
    for (std::size_t i = 0; i < time.size(); ++i) {
        EXPECT_EQ(trial.pfMoment[i], -moment[i]) << i;  // unconverted, exactly
        EXPECT_DOUBLE_EQ(trial.angle[i], angleDeg[i] * kDeg) << i;
    }
    std::size_t flagWarnings = 0;
    for (const std::string& w : trial.warnings) {
        if (w.find("inDegrees") == std::string::npos) continue;
        ++flagWarnings;
        EXPECT_NE(w.find("id.sto"), std::string::npos) << w;
        EXPECT_NE(w.find("coordinates"), std::string::npos) << w;
    }
    EXPECT_EQ(flagWarnings, 1u);  // the moment file only: on the kinematics the flag is right
    // A moment file flagged inDegrees=no gives no such warning.
    const Trial plain = loadTrial(rajagopal("coordinates.sto"), rajagopal("id_walk.sto"), {});
    for (const std::string& w : plain.warnings) EXPECT_EQ(w.find("inDegrees"), std::string::npos);
    fs::remove_all(dir);
}

TEST(GaitHeelStrikes, LinearRampGivesTheExactCrossingTime) {
    // §10: heel strikes are the threshold crossings linearly interpolated between samples. On a
    // force that is linear between samples the interpolation is exact: 2000 N/s ramps starting
    // at 0.3037 s and 1.4113 s cross 20 N at 0.3137 s and 1.4213 s, between the 100 Hz samples.
    std::vector<double> t, f;
    for (int i = 0; i <= 200; ++i) {
        const double x = 0.01 * i;
        t.push_back(x);
        const auto stance = [&](double on, double off) {
            return std::clamp(std::min(2000 * (x - on), 2000 * (off - x)), 0.0, 800.0);
        };
        f.push_back(std::max(stance(0.3037, 0.95), stance(1.4113, 2.05)));
    }
    const auto r = detectHeelStrikes(t, f);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0], 0.3137, 1e-9);
    EXPECT_NEAR(r[1], 1.4213, 1e-9);
    // With another threshold the crossing moves along the ramp: 0.3037 + 300/2000.
    HeelStrikeOptions o;
    o.threshold = 300;
    const auto high = detectHeelStrikes(t, f, o);
    ASSERT_EQ(high.size(), 2u);
    EXPECT_NEAR(high[0], 0.4537, 1e-9);
}

TEST(GaitHeelStrikes, ShortContactsAndDipsDoNotMakeStrides) {
    // §10: a contact shorter than the minimum stance (0.2 s: a 30 ms tap in swing) is no heel
    // strike, and a dip below the threshold shorter than the minimum swing (0.05 s: 20 ms in
    // mid-stance) does not end the stance. Two strides' heel strikes, nothing else.
    std::vector<double> t, f;
    for (int i = 0; i <= 2500; ++i) {
        const double x = 0.001 * i;
        t.push_back(x);
        const bool stance = (x > 0.3 && x < 0.95) || (x > 1.5 && x < 2.1 && !(x > 1.7 && x < 1.72));
        const bool tap = x > 1.2 && x < 1.23;
        f.push_back(stance ? 700.0 : tap ? 100.0 : 0.0);
    }
    const auto r = detectHeelStrikes(t, f);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0], 0.3, 0.001);
    EXPECT_NEAR(r[1], 1.5, 0.001);
}

// The text of `path` with every line that starts with `from` starting with `to` instead.
std::string replacedLines(const std::string& path, const std::string& from, const std::string& to) {
    std::ifstream in(path);
    std::string text, line;
    while (std::getline(in, line)) {
        if (line.rfind(from, 0) == 0) line = to + line.substr(from.size());
        text += line + '\n';
    }
    return text;
}

TEST(GaitTrial, RadiansLabelledAsDegreesAreRefused) {
    // §1 and the mirror of the > 90° check: an angle claimed in degrees whose whole range is
    // below 2° is radians labelled as degrees, refused naming the file, the column and the range.
    const fs::path dir = freshDir();
    {
        std::ofstream(dir / "coordinates_deg.sto")
            << replacedLines(rajagopal("coordinates.sto"), "inDegrees=no", "inDegrees=yes");
    }
    try {
        loadTrial((dir / "coordinates_deg.sto").string(), rajagopal("id_walk.sto"), {});
        ADD_FAILURE() << "radians labelled as degrees accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "coordinates_deg.sto").string());
        EXPECT_EQ(e.column(), "/jointset/ankle_r/ankle_angle_r/value");
        const std::string what = e.what();
        EXPECT_NE(what.find("spans only 0.57 deg"), std::string::npos) << what;
        EXPECT_NE(what.find("(-0.2868 to 0.2837 deg)"), std::string::npos) << what;
        EXPECT_NE(what.find("inDegrees=yes"), std::string::npos) << what;
        EXPECT_NE(what.find("radians labelled as degrees"), std::string::npos) << what;
    }
    // The same values in a stride CSV's ankle_angle_deg column; and in degrees they pass.
    const Table src = readCsv(test::sourceFile("data/default_stride.csv"));
    const std::vector<double>& rad = src.column("ankle_angle");
    std::vector<double> deg = rad;
    for (double& a : deg) a /= kDeg;
    writeCsv((dir / "rad.csv").string(), {"time", "ankle_angle_deg", "pf_moment"},
             {&src.time(), &rad, &src.column("pf_moment")});
    writeCsv((dir / "deg.csv").string(), {"time", "ankle_angle_deg", "pf_moment"},
             {&src.time(), &deg, &src.column("pf_moment")});
    Warnings w;
    try {
        loadStrideCsv((dir / "rad.csv").string(), true, w);
        ADD_FAILURE() << "radians in ankle_angle_deg accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.column(), "ankle_angle_deg");
        EXPECT_NE(std::string(e.what()).find("radians labelled as degrees"), std::string::npos);
    }
    const Stride s = loadStrideCsv((dir / "deg.csv").string(), true, w);
    for (std::size_t i = 0; i < s.size(); i += 97) EXPECT_NEAR(s.angle[i], rad[i], 1e-12) << i;
    // A range of exactly 2° passes: the bound is a strict "less than".
    std::vector<double> time, twoDeg;
    for (int i = 0; i < 12; ++i) time.push_back(0.1 * i), twoDeg.push_back(i % 2 ? 2.0 : 0.0);
    writeStorage(dir / "two.mot", "yes", "ankle_angle_r", time, twoDeg);
    const Table two = readTable((dir / "two.mot").string());
    EXPECT_NEAR(angleInRadians(two, "ankle_angle_r")[1], 2 * kDeg, 1e-15);
    std::vector<double> below = twoDeg;
    for (double& v : below) v = v == 2.0 ? 1.999 : v;
    writeStorage(dir / "below.mot", "yes", "ankle_angle_r", time, below);
    EXPECT_THROW(angleInRadians(readTable((dir / "below.mot").string()), "ankle_angle_r"),
                 InputError);
    fs::remove_all(dir);
}

TEST(GaitTrial, FlippedMomentSignIsRefused) {
    // §1: a moment whose largest magnitude is dorsiflexing has its sign flipped; refused naming
    // the file and column, for OpenSim's ID moment (m_PF = −value) and a stride CSV's pf_moment.
    const fs::path dir = freshDir();
    const Table id = readTable(rajagopal("id_walk.sto"));
    std::vector<double> flipped = id.column("ankle_angle_r_moment");
    for (double& m : flipped) m = -m;
    writeStorage(dir / "id_flipped.sto", "no", "ankle_angle_r_moment", id.time(), flipped);
    try {
        loadTrial(rajagopal("coordinates.sto"), (dir / "id_flipped.sto").string(), {});
        ADD_FAILURE() << "flipped moment accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "id_flipped.sto").string());
        EXPECT_EQ(e.column(), "ankle_angle_r_moment");
        const std::string what = e.what();
        EXPECT_NE(what.find("largest at +144.5 N m"), std::string::npos) << what;
        EXPECT_NE(what.find("sign looks flipped"), std::string::npos) << what;
    }
    // the file as recorded passes, its m_PF peak positive
    const Trial ok = loadTrial(rajagopal("coordinates.sto"), rajagopal("id_walk.sto"), {});
    EXPECT_GT(*std::max_element(ok.pfMoment.begin(), ok.pfMoment.end()), 140.0);
    // a stride CSV with pf_moment negated
    const Table src = readCsv(test::sourceFile("data/default_stride.csv"));
    std::vector<double> negated = src.column("pf_moment");
    for (double& m : negated) m = -m;
    writeCsv((dir / "flipped.csv").string(), {"time", "ankle_angle", "pf_moment"},
             {&src.time(), &src.column("ankle_angle"), &negated});
    Warnings w;
    try {
        loadStrideCsv((dir / "flipped.csv").string(), true, w);
        ADD_FAILURE() << "flipped pf_moment accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.column(), "pf_moment");
        EXPECT_NE(std::string(e.what()).find("sign looks flipped"), std::string::npos);
    }
    // the check itself: the largest magnitude decides, a small dorsiflexion dip is no fault
    EXPECT_NO_THROW(checkPlantarflexionSign({0, 1, 2}, {-10, 5, 100}, "f.csv", "pf_moment", false));
    EXPECT_THROW(checkPlantarflexionSign({0, 1, 2}, {10, -5, -100}, "f.csv", "pf_moment", false),
                 InputError);
    EXPECT_NO_THROW(checkPlantarflexionSign({0, 1}, {0, 0}, "f.csv", "pf_moment", false));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace exotendon
