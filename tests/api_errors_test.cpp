// The façade's errors, messages and calls (issue 30): every error is an exotendon::Error of its
// specific class (InputError, SettingError, ParameterError); no message or warning reachable from
// the façade names a program's option or holds a raw `{name}` placeholder; the design
// specification's default prominence is the program's 1°; forward() of one condition runs only
// the simulations its summaries need and forwardSeries() one; two threads calling the façade at
// once get the results of the same calls made in turn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "exotendon/api.h"
#include "exotendon/output/SummaryTables.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

static_assert(std::is_base_of_v<std::runtime_error, Error>);
static_assert(std::is_base_of_v<Error, InputError>);
static_assert(std::is_base_of_v<InputError, SettingError>);
static_assert(std::is_base_of_v<Error, ParameterError>);
static_assert(!std::is_base_of_v<InputError, ParameterError>);
static_assert(std::is_base_of_v<Error, NumericalError>);
static_assert(std::is_base_of_v<Error, ConcurrentWriteError>);
static_assert(std::is_same_v<ModelParameterError, ParameterError>);  // the former name

/// Fails unless `text` (a message or a warning of the library) is in the library's words: no
/// option ("--periodic"), no raw placeholder ("{resample}"), no program's name.
void expectLibraryWords(const std::string& text) {
    EXPECT_EQ(text.find("--"), std::string::npos) << text;
    EXPECT_EQ(text.find('{'), std::string::npos) << text;
    EXPECT_EQ(text.find('}'), std::string::npos) << text;
    EXPECT_EQ(text.find("exotendon plot"), std::string::npos) << text;
}

/// The message of the exotendon::Error that `f` throws, which must be a `Specific` (fails if
/// it throws none, another class, or a message in a program's words).
template <class Specific, class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        EXPECT_NE(dynamic_cast<const Specific*>(&e), nullptr) << "another class: " << e.what();
        expectLibraryWords(e.what());
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an exotendon::Error: " << e.what();
        return "";
    }
    ADD_FAILURE() << "no error";
    return "";
}

const Model& calibratedModel() {
    static const Model model = Model::installed("default_stride_calibrated");
    return model;
}

/// The default stride as arrays (angle in rad, plantarflexion-positive moment).
ArrayTrial defaultArrays() {
    const Stride s = loadStrides(calibratedModel(), StrideFiles{}).strides.front();
    ArrayTrial a;
    a.time = s.time;
    a.angle = s.angle;
    a.moment = s.pfMoment;
    a.name = "arrays";
    return a;
}

StrideCutting periodicCut() {
    StrideCutting c;
    c.periodic = true;
    return c;
}

TEST(ApiErrors, BadInputsAreExotendonErrorsOfTheirClass) {
    test::TempDir tmp("exotendon_api_errors");
    const Model& model = calibratedModel();
    // a bad file: a stride that is not there
    StrideFiles missing;
    missing.stride = tmp / "missing.csv";
    EXPECT_NE(errorOf<InputError>([&] { loadStrides(model, missing); }).find("missing.csv"),
              std::string::npos);
    // a bad model parameter, in parameters and in a model file
    ModelParams p = model.parameters();
    p.muscle.maxIsometricForce = -1;
    EXPECT_NE(errorOf<ParameterError>([&] { Model::fromParameters(p); }).find("model parameter"),
              std::string::npos);
    const std::string modelText = test::readText(test::sourceFile("models/baseline.json"));
    const std::size_t key = modelText.find("\"max_isometric_force_N\"");
    ASSERT_NE(key, std::string::npos);
    const std::size_t colon = modelText.find(':', key), end = modelText.find_first_of(",}", colon);
    std::ofstream(tmp / "bad_model.json")
        << modelText.substr(0, colon + 1) << " -5" << modelText.substr(end);
    const std::string badFile = tmp / "bad_model.json";
    const std::string what = errorOf<ParameterError>([&] { Model::fromFile(badFile); });
    EXPECT_NE(what.find("bad_model.json"), std::string::npos) << what;
    EXPECT_NE(what.find("max_isometric_force_N"), std::string::npos) << what;
    // a NaN in an array
    ArrayTrial nan = defaultArrays();
    nan.angle[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(errorOf<InputError>([&] {
                  stridesFromArrays(model, nan, periodicCut());
              }).find("column angle"),
              std::string::npos);
    // bad settings: a share out of range, a stiffness not in the result, no strides
    const std::vector<Stride> strides = loadStrides(model, StrideFiles{}).strides;
    SweepSettings share;
    share.pfShare = 2;
    EXPECT_NE(errorOf<SettingError>([&] {
                  sweep(model, strides, {0, 0.5}, share);
              }).find("pfShare"),
              std::string::npos);
    const SweepRun run = sweep(model, strides, {0, 0.5});
    EXPECT_NE(errorOf<SettingError>([&] { run.at(0.25); }).find("stiffness = 0.25"),
              std::string::npos);
    ForwardOptions none;
    none.strideCount = 0;
    errorOf<SettingError>([&] { forward(model, strides.front(), 0.5, {}, none); });
    errorOf<SettingError>([&] { forwardSeries(model, strides.front(), -1, {}); });
    errorOf<InputError>([&] { sweep(model, {}); });
}

TEST(ApiErrors, MessagesOfTheCuttingNameParametersNotOptions) {
    const Model& model = calibratedModel();
    // periodic data that do not close the cycle: 60 % of a stride
    ArrayTrial part = defaultArrays();
    const std::size_t keep = part.time.size() * 6 / 10;
    part.time.resize(keep), part.angle.resize(keep), part.moment.resize(keep);
    try {
        stridesFromArrays(model, part, periodicCut());
        ADD_FAILURE() << "an open cycle taken as periodic";
    } catch (const SettingError& e) {
        expectLibraryWords(e.what());
        EXPECT_EQ(e.parameter(), "periodic");
        EXPECT_NE(std::string(e.what()).find("instead of periodic"), std::string::npos) << e.what();
        // the program renders its own option from the parameter
        const std::string shown = e.render([](const std::string& n) { return "--" + n; });
        EXPECT_NE(shown.find("--periodic: the data do not close the cycle"), std::string::npos)
            << shown;
    }
    // a periodic stride on a grid that is not uniform
    ArrayTrial uneven = defaultArrays();
    uneven.time[5] += 0.3 * (uneven.time[6] - uneven.time[5]);
    EXPECT_NE(errorOf<SettingError>([&] {
                  stridesFromArrays(model, uneven, periodicCut());
              }).find("(resample resamples"),
              std::string::npos);
    // a moment ten times too large
    ArrayTrial heavy = defaultArrays();
    for (double& m : heavy.moment) m *= 10;
    EXPECT_NE(errorOf<SettingError>([&] {
                  stridesFromArrays(model, heavy, periodicCut());
              }).find("heavier subject: scaleToMass"),
              std::string::npos);
}

TEST(ApiErrors, WarningsOfTheFacadeAreRecordsInTheLibrarysWords) {
    std::vector<Warning> all;
    const auto add = [&](const std::vector<Warning>& ws) {
        all.insert(all.end(), ws.begin(), ws.end());
    };
    // a sparse stride
    ArrayTrial sparse = defaultArrays(), every10;
    for (std::size_t i = 0; i < sparse.time.size(); i += 10) {
        every10.time.push_back(sparse.time[i]);
        every10.angle.push_back(sparse.angle[i]);
        every10.moment.push_back(sparse.moment[i]);
    }
    const LoadedStrides sparseIn = stridesFromArrays(calibratedModel(), every10, periodicCut());
    add(sparseIn.warnings());
    // the paper's model on this stride (its baseline conditions), on a grid whose edge is the
    // sweet spot
    const Model baseline = Model::installed("baseline");
    const LoadedStrides in = loadStrides(baseline, StrideFiles{});
    add(in.warnings());
    const SweepRun run = sweep(baseline, in.strides, {0, 0.1});
    add(run.warnings());
    add(sweep(calibratedModel(), sparseIn.strides, {0, 0.1}).warnings());
    add(forward(calibratedModel(), sparseIn.strides.front(), 0.1, {}).warnings);
    add(forwardSeries(calibratedModel(), sparseIn.strides.front(), 0.1, {}).warnings);
    add(toWarnings(design(calibratedModel(), in.strides).warnings));
    std::vector<std::string> codes;
    for (const Warning& w : all) {
        expectLibraryWords(w.text);
        codes.push_back(w.code);
    }
    const auto seen = [&](const std::string& code) {
        return std::find(codes.begin(), codes.end(), code) != codes.end();
    };
    EXPECT_TRUE(seen("sparse-stride"));
    EXPECT_TRUE(seen("sweet-spot-at-grid-edge"));
    // the raw warnings keep their placeholders for a program to render (the sweep's detail)
    for (const std::string& w : run.detail().warnings) {
        if (w.find("baseline conditions") != std::string::npos) {
            EXPECT_NE(w.find("{calibrate}"), std::string::npos) << w;
        }
    }
}

TEST(ApiErrors, TheDesignSpecificationsProminenceIsTheProgramsOneDegree) {
    const double programs = units::fromDegrees(kDefaults.prominenceDeg);
    EXPECT_EQ(DesignSpec{}.prominenceThreshold, programs);
    EXPECT_EQ(defaultDesignSpec().prominenceThreshold, programs);
    EXPECT_EQ(SweepSettings::defaultClutch().prominenceThreshold, programs);
    EXPECT_EQ(ClutchOptions{}.prominenceThreshold, programs);
    EXPECT_NEAR(programs, M_PI / 180, 1e-16);
}

TEST(ApiErrors, ForwardRunsTheSimulationsItsSummariesNeedAndForwardSeriesOne) {
    const Model& model = calibratedModel();
    const Stride stride = loadStrides(model, StrideFiles{}).strides.front();
    ActivationSource source;  // the inverse replay's activation at K_EXO = 0: no forward run
    const ForwardOutcome atZero = forward(model, stride, 0, source);
    EXPECT_EQ(atZero.simulations, 1u);
    const ForwardOutcome atHalf = forward(model, stride, 0.5, source);
    EXPECT_EQ(atHalf.simulations, 2u);  // and K_EXO = 0, which the summaries are priced against
    const ForwardSeries series = forwardSeries(model, stride, 0.5, source);
    const ForwardResult all = runForward(model.ankle(), model.parameters(), {stride}, {0, 0.5, 1},
                                         source, ForwardOptions{}, 0);
    EXPECT_EQ(all.simulations, 3u);
    const ForwardCondition& c = all.strides.front().conditions.at(1);
    ASSERT_EQ(series.run.strides.size(), 1u);
    EXPECT_EQ(series.kFraction, 0.5);
    EXPECT_EQ(series.run.strides.front().fascicleLength, c.run.strides.front().fascicleLength);
    EXPECT_EQ(series.run.strides.front().activation, c.run.strides.front().activation);
    EXPECT_EQ(series.run.stats.steps, c.run.stats.steps);
    EXPECT_EQ(series.run.strides.front().fascicleLength, atHalf.run.strides.front().fascicleLength);
    EXPECT_EQ(series.clutch.engageIndex, all.strides.front().clutch.engageIndex);
    // InverseSameK: the replay at the simulated stiffness drives it, still one simulation
    ActivationSource sameK;
    sameK.kind = ActivationSource::Kind::InverseSameK;
    const ForwardSeries same = forwardSeries(model, stride, 0.5, sameK);
    const ForwardResult allSame =
        runForward(model.ankle(), model.parameters(), {stride}, {0.5}, sameK, ForwardOptions{}, 0);
    EXPECT_EQ(same.run.strides.front().fascicleLength,
              allSame.strides.front().conditions.at(1).run.strides.front().fascicleLength);
}

/// The bits of `values` (NaN equal to NaN of the same bits).
std::vector<std::uint64_t> bitsOf(const std::vector<double>& values) {
    std::vector<std::uint64_t> bits(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(&bits[i], &values[i], 8);
    return bits;
}

/// Everything a sweep gives, as bits: per stiffness the statistics, the normalised means and
/// each stride's summary, and each stride's fascicle length and activation series.
std::vector<std::uint64_t> sweepBits(const SweepRun& run) {
    std::vector<double> values;
    const auto append = [&](const std::vector<double>& v) {
        values.insert(values.end(), v.begin(), v.end());
    };
    for (double k : run.stiffnesses()) {
        const SweepPoint p = run.at(k);
        append(summaryTableRow(*p.statistics, *p.normalized, false));
        for (const StrideSummary* s : p.strides) append(strideSummaryValues(*s, false));
    }
    for (const StrideSweep& s : run.detail().strides)
        for (const StrideSeries& series : s.series) {
            append(series.fascicleLength);
            append(series.activation);
        }
    values.push_back(run.sweetSpot().kFraction);
    return bitsOf(values);
}

std::vector<std::uint64_t> forwardBits(const ForwardOutcome& f) {
    std::vector<double> values = f.run.strides.front().fascicleLength;
    const std::vector<double> a = f.run.strides.front().activation;
    values.insert(values.end(), a.begin(), a.end());
    for (const StrideSummary& s : f.summaries) {
        const std::vector<double> v = strideSummaryValues(s, false);
        values.insert(values.end(), v.begin(), v.end());
    }
    return bitsOf(values);
}

TEST(ApiErrors, ConcurrentCallsGiveTheResultsOfCallsInTurn) {
    const Model& model = calibratedModel();
    const std::vector<Stride> strides = loadStrides(model, StrideFiles{}).strides;
    ActivationSource sameK;
    sameK.kind = ActivationSource::Kind::InverseSameK;
    const std::vector<double> grid = {0, 0.35, 0.7};
    // the calls in turn
    const std::vector<std::uint64_t> sweepA = sweepBits(sweep(model, strides));
    const std::vector<std::uint64_t> sweepB = sweepBits(sweep(model, strides, grid));
    const std::vector<std::uint64_t> forwardA = forwardBits(forward(model, strides[0], 0.5, {}));
    const std::vector<std::uint64_t> forwardB = forwardBits(forward(model, strides[0], 0.3, sameK));
    // the same calls in two threads at once, on the same model and strides
    std::vector<std::uint64_t> gotSweepA, gotSweepB, gotForwardA, gotForwardB;
    std::exception_ptr failA, failB;
    std::thread a([&] {
        try {
            gotSweepA = sweepBits(sweep(model, strides));
            gotForwardA = forwardBits(forward(model, strides[0], 0.5, {}));
        } catch (...) {
            failA = std::current_exception();
        }
    });
    std::thread b([&] {
        try {
            gotForwardB = forwardBits(forward(model, strides[0], 0.3, sameK));
            gotSweepB = sweepBits(sweep(model, strides, grid));
        } catch (...) {
            failB = std::current_exception();
        }
    });
    a.join();
    b.join();
    ASSERT_FALSE(failA || failB);
    ASSERT_FALSE(sweepA.empty());
    EXPECT_TRUE(gotSweepA == sweepA);
    EXPECT_TRUE(gotSweepB == sweepB);
    EXPECT_TRUE(gotForwardA == forwardA);
    EXPECT_TRUE(gotForwardB == forwardB);
    EXPECT_FALSE(sweepA == sweepB);  // the two threads did different work
}

}  // namespace
}  // namespace exotendon
