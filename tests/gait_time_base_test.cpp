// Issue 18, sanity of time bases: a stride in milliseconds and a jittered frame are refused
// naming the file and line; a time base offset by 1e9 s is judged by a relative step check;
// strides are cut in one pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/io/Table.h"

namespace exotendon {
namespace {

/// A sine-like trial of `strides` strides of 1.1 s, `perStride` samples each, times × `scale`.
Trial syntheticTrial(int strides, int perStride, double scale = 1, double offset = 0) {
    Trial t;
    t.timeFile = "trial.mot";
    t.source = "trial.mot [ankle_angle_r], trial_id.sto [ankle_angle_r_moment]";
    const int n = strides * perStride + 1;
    for (int i = 0; i < n; ++i) {
        const double phase = 2 * M_PI * i / perStride;
        t.time.push_back(offset + scale * 1.1 * i / perStride);
        t.angle.push_back(0.2 * std::sin(phase));
        t.pfMoment.push_back(80 * std::max(0.0, std::sin(phase)));
        t.lines.push_back(static_cast<std::size_t>(i) + 8);
    }
    return t;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

// Why: a stride whose time is in milliseconds swept with exit 0 and a wrong sweet spot.
TEST(GaitTimeBase, MillisecondStridesAreRefusedAndNamedSo) {
    const Trial ms = syntheticTrial(2, 100, 1000);
    Warnings w;
    const std::string cut = messageOf([&] { cutStrides(ms, {0, 1100, 2200}, 0, w); });
    EXPECT_NE(cut.find("trial.mot:108: stride 1 (heel strikes"), std::string::npos) << cut;
    EXPECT_NE(cut.find("the time looks like milliseconds"), std::string::npos) << cut;
    const std::string periodic = messageOf([&] {
        periodicStride(ms.time, ms.angle, ms.pfMoment, ms.source, w, ms.lines, ms.timeFile);
    });
    EXPECT_NE(periodic.find("trial.mot:208: the periodic stride lasts"), std::string::npos)
        << periodic;
    // 5 s of one stride is not milliseconds (5 ms is no stride): a different hint
    const Trial slow = syntheticTrial(1, 100, 5.0 / 1.1);
    const std::string s = messageOf([&] { cutStrides(slow, {0, 5}, 0, w); });
    EXPECT_NE(s.find("lasts at most 3.0 s"), std::string::npos) << s;
    EXPECT_EQ(s.find("milliseconds"), std::string::npos) << s;
    // in seconds, fine
    EXPECT_EQ(cutStrides(syntheticTrial(2, 100), {0, 1.1, 2.2}, 0, w).size(), 2u);
}

// Why: one extra sample 1e-9 s after its neighbour changed the result from 56.8 % to 31.0 %.
TEST(GaitTimeBase, AJitteredFrameIsRefusedNamingTheLine) {
    const std::string text =
        "time,ankle_angle,pf_moment\n0,0,0\n0.01,0.01,1\n0.02,0.02,2\n0.020000001,0.021,2.1\n"
        "0.03,0.03,3\n0.04,0.04,4\n";
    const Table t = parseTableText(text, "jitter.csv");
    EXPECT_EQ(t.rowLines, (std::vector<std::size_t>{2, 3, 4, 5, 6, 7}));
    const std::string m = messageOf([&] { checkTimeSteps(t); });
    EXPECT_NE(m.find("jitter.csv:5, column time: time 0.020000001 is only 1e-09 s after 0.02 on "
                     "line 4, less than 0.1 of the median step (0.01 s)"),
              std::string::npos)
        << m;
    // a uniform file, and one with a single longer gap, pass
    EXPECT_NO_THROW(
        checkTimeSteps(parseTableText("time,a\n0,1\n0.01,1\n0.02,1\n0.5,1\n", "x.csv")));
}

// Why: a 1e9-s time offset said "step is 0.001144 s, expected 0.001144 s".
TEST(GaitTimeBase, ATimeOffsetOf1e9sIsJudgedByARelativeStepCheck) {
    const Trial offset = syntheticTrial(1, 1000, 1, 1e9);
    Warnings w;
    const Stride s =
        periodicStride(offset.time, offset.angle, offset.pfMoment, offset.source, w, offset.lines);
    EXPECT_NEAR(s.period, 1.1, 1e-5);
    // a step really off the grid is named with the digits that differ
    Trial bad = syntheticTrial(1, 1000, 1, 1e9);
    bad.time[500] += 1e-4;
    const std::string m = messageOf([&] {
        periodicStride(bad.time, bad.angle, bad.pfMoment, bad.source, w, bad.lines, "t.mot");
    });
    EXPECT_NE(m.find("t.mot:508, column time: a periodic stride needs a uniform time grid: the "
                     "step to sample 501 is 0.001199"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("% off the mean step 0.0011"), std::string::npos) << m;
}

// The one-pass cut gives each stride exactly the samples between its heel strikes.
TEST(GaitTimeBase, OnePassCutKeepsTheSamplesBetweenHeelStrikes) {
    const Trial t = syntheticTrial(20, 100);
    std::vector<double> hs;
    for (int k = 0; k <= 20; ++k) hs.push_back(1.1 * k + (k % 2 ? 0.0005 : 0.0));
    Warnings w;
    const std::vector<Stride> strides = cutStrides(t, hs, 0, w);
    ASSERT_EQ(strides.size(), 20u);
    for (std::size_t k = 0; k < strides.size(); ++k) {
        std::size_t expected = 0;
        for (double x : t.time) expected += x >= hs[k] - 1e-12 && x <= hs[k + 1] + 1e-12;
        EXPECT_EQ(strides[k].size(), expected) << k;
        EXPECT_GE(strides[k].time.front(), hs[k] - 1e-12);
        EXPECT_LE(strides[k].time.back(), hs[k + 1] + 1e-12);
    }
}

}  // namespace
}  // namespace exotendon
