// The façade (<exotendon/api.h>): its results are the program's, bit for bit (summary.csv and
// strides.csv written by `exotendon sweep` against the façade's in-memory results formatted the
// same way), on the embedded default stride and on the Apache-2.0 Rajagopal trial; forward() of
// one condition is runForward's condition; a stiffness is looked up by value (K_EXO = 0 inserted
// shifts no index); arrays get loadTrial's checks; messages and warnings name no program option.
#include "exotendon/api.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "exotendon/core/Format.h"
#include "exotendon/output/SummaryTables.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

using test::quote;
using test::runApp;
using test::TempDir;

/// The lines of a CSV file after its label line.
std::vector<std::string> dataLines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    std::string line;
    std::getline(in, line);  // labels
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

/// The default run gives no walking speed: its cost per distance is unknown (an empty cell).
constexpr bool kSpeedKnown = false;

std::string csvLine(const std::vector<double>& values) {
    std::string line;
    // an unknown value (kUnknownCell: the cost per distance without a speed) is an empty cell
    for (std::size_t i = 0; i < values.size(); ++i)
        line += (i ? "," : "") + (std::isnan(values[i]) ? std::string() : formatNumber(values[i]));
    return line;
}

/// summary.csv's and strides.csv's rows of `run`, as the program writes them.
void expectProgramTables(const SweepRun& run, const std::string& dir, bool speedKnown) {
    const std::vector<std::string> summary = dataLines(dir + "/summary.csv");
    const std::vector<std::string> strides = dataLines(dir + "/strides.csv");
    ASSERT_EQ(summary.size(), run.stiffnesses().size());
    std::size_t row = 0;
    for (std::size_t j = 0; j < run.stiffnesses().size(); ++j) {
        const SweepPoint p = run.at(run.stiffnesses()[j]);
        EXPECT_EQ(csvLine(summaryTableRow(*p.statistics, *p.normalized, speedKnown)), summary[j])
            << "k " << j;
    }
    for (const StrideSweep& s : run.detail().strides)
        for (std::size_t j = 0; j < run.stiffnesses().size(); ++j, ++row) {
            std::vector<double> values = {static_cast<double>(s.stride.index)};
            for (double v : strideSummaryValues(
                     *run.at(run.stiffnesses()[j])
                          .strides.at(static_cast<std::size_t>(&s - run.detail().strides.data())),
                     speedKnown))
                values.push_back(v);
            ASSERT_LT(row, strides.size());
            EXPECT_EQ(csvLine(values), strides[row]) << "stride row " << row;
        }
    EXPECT_EQ(row, strides.size());
}

TEST(Api, SweepOfTheDefaultStrideIsTheProgramsBitForBit) {
    TempDir tmp("exotendon-api");
    const test::AppRun app = runApp("sweep --no-plots --out " + quote(tmp / "out"));
    ASSERT_EQ(app.exitCode, 0) << app.output;
    const Model model = Model::installed("default_stride_calibrated");
    const LoadedStrides in = loadStrides(model, StrideFiles{});
    ASSERT_EQ(in.strides.size(), 1u);
    const SweepRun run = sweep(model, in.strides);
    expectProgramTables(run, tmp / "out", kSpeedKnown);
    EXPECT_NE(
        app.output.find("sweet spot: k = " + formatValue("%.3f", run.sweetSpot().refinedKFraction)),
        std::string::npos)
        << app.output;
}

TEST(Api, SweepOfTheRajagopalTrialIsTheProgramsBitForBit) {
    TempDir tmp("exotendon-api");
    const std::string ik = test::rajagopal("coordinates.sto"), id = test::rajagopal("id_walk.sto");
    const test::AppRun app = runApp("sweep --kinematics " + quote(ik) + " --moments " + quote(id) +
                                    " --heel-strikes 0.48,1.61 --stiffness 0:0.25:1 --speed 1.2 "
                                    "--no-plots --out " +
                                    quote(tmp / "out"));
    ASSERT_EQ(app.exitCode, 0) << app.output;
    const Model model = Model::installed("baseline");
    StrideFiles files;
    files.kinematics = ik;
    files.moments = id;
    files.cutting.heelStrikes = {0.48, 1.61};
    const LoadedStrides in = loadStrides(model, files);
    SweepSettings settings;
    settings.speed = 1.2;
    const SweepRun run = sweep(model, in.strides, {0, 0.25, 0.5, 0.75, 1}, settings);
    expectProgramTables(run, tmp / "out", true);  // --speed 1.2
}

TEST(Api, AStiffnessIsLookedUpByValueNotByPosition) {
    const Model model = Model::installed("default_stride_calibrated");
    const LoadedStrides in = loadStrides(model, StrideFiles{});
    SweepSettings settings;
    settings.keepSeries = false;
    const SweepRun run = sweep(model, in.strides, {1.0, 0.5}, settings);  // K_EXO = 0 inserted
    ASSERT_EQ(run.stiffnesses(), (std::vector<double>{0, 0.5, 1.0}));
    const SweepPoint half = run.at(0.5);
    EXPECT_EQ(half.kFraction, 0.5);
    EXPECT_EQ(half.statistics, &run.detail().statistics[1]);
    EXPECT_EQ(half.strides.front(), &run.detail().strides.front().summaries[1]);
    EXPECT_LT(run.at(0.5).statistics->mean.wTotal, run.at(0).statistics->mean.wTotal);
    try {
        run.at(0.3);
        FAIL() << "0.3 is not in the grid";
    } catch (const SettingError& e) {
        EXPECT_EQ(e.parameter(), "stiffness");
        EXPECT_NE(std::string(e.what()).find("0, 0.5, 1"), std::string::npos) << e.what();
    }
}

TEST(Api, ForwardOfOneConditionIsRunForwardsCondition) {
    const Model model = Model::installed("default_stride_calibrated");
    const LoadedStrides in = loadStrides(model, StrideFiles{});
    ActivationSource source;  // the inverse replay's activation at K_EXO = 0
    const ForwardOutcome one = forward(model, in.strides.front(), 0.5, source);
    const ForwardResult all = runForward(model.ankle(), model.parameters(), in.strides, {0, 0.5, 1},
                                         source, ForwardOptions{}, 0);
    const ForwardCondition& c = all.strides.front().conditions.at(1);
    ASSERT_EQ(c.kFraction, 0.5);
    EXPECT_EQ(one.kFraction, 0.5);
    ASSERT_EQ(one.summaries.size(), c.summaries.size());
    EXPECT_EQ(csvLine(strideSummaryValues(one.summaries.front(), kSpeedKnown)),
              csvLine(strideSummaryValues(c.summaries.front(), kSpeedKnown)));
    ASSERT_EQ(one.run.strides.size(), 1u);
    EXPECT_EQ(one.run.strides.front().fascicleLength, c.run.strides.front().fascicleLength);
    EXPECT_EQ(one.clutch.engageIndex, all.strides.front().clutch.engageIndex);
}

/// A periodic stride of n samples in arrays: the default stride's, angle in `unit`.
ArrayTrial defaultStrideArrays(AngleUnit unit) {
    const Model model = Model::installed("default_stride_calibrated");
    const Stride s = loadStrides(model, StrideFiles{}).strides.front();
    ArrayTrial a;
    a.time = s.time;
    a.angle = s.angle;
    if (unit == AngleUnit::Degrees)
        for (double& x : a.angle) x = units::toDegrees(x);
    a.angleUnit = unit;
    a.moment = s.pfMoment;
    a.name = "my arrays";
    return a;
}

/// The message of the InputError `f` throws (fails if it throws none), checked for flags.
template <class F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find("--"), std::string::npos) << what;
        EXPECT_EQ(what.find('{'), std::string::npos) << what;
        return what;
    }
    ADD_FAILURE() << "no InputError";
    return "";
}

TEST(Api, ArraysAreCheckedAsFilesAre) {
    const Model model = Model::installed("default_stride_calibrated");
    StrideCutting periodic;
    periodic.periodic = true;
    const LoadedStrides ok =
        stridesFromArrays(model, defaultStrideArrays(AngleUnit::Radians), periodic);
    const LoadedStrides deg =
        stridesFromArrays(model, defaultStrideArrays(AngleUnit::Degrees), periodic);
    ASSERT_EQ(ok.strides.size(), 1u);
    ASSERT_EQ(deg.strides.front().angle.size(), ok.strides.front().angle.size());
    for (std::size_t i = 0; i < ok.strides.front().angle.size(); ++i)
        EXPECT_NEAR(deg.strides.front().angle[i], ok.strides.front().angle[i], 1e-12);

    ArrayTrial nan = defaultStrideArrays(AngleUnit::Radians);
    nan.moment[7] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(inputErrorOf([&] {
                  stridesFromArrays(model, nan, periodic);
              }).find("my arrays, column moment: sample 8 is nan"),
              std::string::npos);
    ArrayTrial shorter = defaultStrideArrays(AngleUnit::Radians);
    shorter.angle.pop_back();
    EXPECT_NE(inputErrorOf([&] {
                  stridesFromArrays(model, shorter, periodic);
              }).find("column angle: has"),
              std::string::npos);
    ArrayTrial degreesAsRadians = defaultStrideArrays(AngleUnit::Degrees);
    degreesAsRadians.angleUnit = AngleUnit::Radians;
    EXPECT_NE(inputErrorOf([&] {
                  stridesFromArrays(model, degreesAsRadians, periodic);
              }).find("look like degrees labelled as radians"),
              std::string::npos);
    ArrayTrial radiansAsDegrees = defaultStrideArrays(AngleUnit::Radians);
    radiansAsDegrees.angleUnit = AngleUnit::Degrees;
    EXPECT_NE(inputErrorOf([&] {
                  stridesFromArrays(model, radiansAsDegrees, periodic);
              }).find("look like radians labelled as degrees"),
              std::string::npos);
    ArrayTrial flipped = defaultStrideArrays(AngleUnit::Radians);
    flipped.momentSign = MomentSign::OpenSim;  // a plantarflexion-positive moment called OpenSim's
    inputErrorOf([&] { stridesFromArrays(model, flipped, periodic); });
}

TEST(Api, MessagesAndWarningsNameNoProgramOption) {
    const Model model = Model::installed("default_stride_calibrated");
    StrideFiles half;
    half.kinematics = test::rajagopal("coordinates.sto");
    EXPECT_NE(
        inputErrorOf([&] { loadStrides(model, half); }).find("kinematics and moments go together"),
        std::string::npos);
    StrideFiles both = half;
    both.moments = test::rajagopal("id_walk.sto");
    inputErrorOf([&] { loadStrides(model, both); });  // neither periodic nor heel strikes
    // a sparse stride warns, naming the parameter that mends it
    ArrayTrial sparse = defaultStrideArrays(AngleUnit::Radians);
    ArrayTrial every10;
    for (std::size_t i = 0; i < sparse.time.size(); i += 10) {
        every10.time.push_back(sparse.time[i]);
        every10.angle.push_back(sparse.angle[i]);
        every10.moment.push_back(sparse.moment[i]);
    }
    StrideCutting cut;
    cut.heelStrikes = {every10.time.front(), every10.time.back()};
    const LoadedStrides s = stridesFromArrays(model, every10, cut);
    bool sparseSeen = false;
    for (const Warning& w : s.warnings()) {
        EXPECT_EQ(w.text.find("--"), std::string::npos) << w.text;
        EXPECT_EQ(w.text.find('{'), std::string::npos) << w.text;
        if (w.code == "sparse-stride") {
            sparseSeen = true;
            EXPECT_EQ(w.parameter, "resample");
            EXPECT_NE(w.text.find("(resample 1000)"), std::string::npos) << w.text;
        }
    }
    EXPECT_TRUE(sparseSeen);
}

TEST(Api, DefaultsAreTheProgramsInOnePlace) {
    EXPECT_EQ(kDefaults.threads, 1u);
    EXPECT_EQ(defaultCalibrationOptions().threads, 1u);
    EXPECT_EQ(defaultDesignSpec().prominenceThreshold, units::fromDegrees(kDefaults.prominenceDeg));
    EXPECT_NEAR(defaultDesignSpec().prominenceThreshold, units::fromDegrees(1.0), 1e-15);
    EXPECT_EQ(defaultStiffnessGrid().size(), 11u);
    EXPECT_EQ(SweepSettings{}.clutch.prominenceThreshold,
              units::fromDegrees(kDefaults.prominenceDeg));
}

}  // namespace
}  // namespace exotendon
