// `exotendon calibrate` on the default cycle and on subject01's stride (issue 7): the run ends
// with a feasible activation and a reported moment RMS error, and the fitted model file loads
// and sweeps. Runs the real program (EXOTENDON_APP) with a modest evaluation budget.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "exotendon/calibrate/Calibration.h"
#include "exotendon/io/FascicleFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Table.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

void checkOutput(const test::TempDir& dir, const std::string& inputArgs) {
    const std::string out = dir / "cal";
    const test::AppRun run = test::runApp(
        "calibrate " + inputArgs + " --max-evaluations 300 --no-plots --out " + test::quote(out));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("moment RMS error"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("[iter "), std::string::npos) << run.output;  // progress lines

    const nlohmann::json j = nlohmann::json::parse(test::readText(out + "/calibration.json"));
    EXPECT_TRUE(j.at("activation_feasible").get<bool>());
    const double rms = j.at("moment_rms_percent_of_peak").get<double>();
    std::printf("%s: moment RMS %.3g %% of peak, %d evaluations\n", inputArgs.c_str(), rms,
                j.at("evaluations").get<int>());
    EXPECT_GT(rms, 0.0);
    EXPECT_LT(rms, j.at("start").at("moment_rms_percent_of_peak").get<double>());
    EXPECT_LE(j.at("evaluations").get<int>(), 300);
    // K_SEE, L_CE0/L_MTU0, L_MTU0 (held) and (L_MTU0 − L_SEE0)/L_CE0 (§9: L_SEE0 fitted)
    ASSERT_EQ(j.at("parameters").size(), 4u);
    EXPECT_EQ(j.at("parameters")[3].at("name"), "(L_MTU0-L_SEE0)/L_CE0");
    EXPECT_TRUE(j.at("parameters")[3].at("fitted").get<bool>());
    EXPECT_TRUE(j.at("identifiability").at("parameters").size() > 3);
    // The baseline conditions are reported for the start and the fitted model, with the numbers.
    const auto& fittedConditions = j.at("baseline_conditions").at("fitted");
    ASSERT_EQ(fittedConditions.size(), 1u);
    EXPECT_TRUE(fittedConditions[0].contains("max_stance_strain"));
    EXPECT_NE(run.output.find("baseline conditions at K_EXO = 0"), std::string::npos);

    const ModelParams fitted = loadModelFile(out + "/model.json");
    EXPECT_EQ(fitted.name, "M_bio calibrated");
    const double unloaded = (fitted.geometry.mtuRestLength - fitted.muscle.tendonSlackLength) /
                            fitted.muscle.optimalFascicleLength;
    EXPECT_NEAR(unloaded, j.at("parameters")[3].at("value").get<double>(), 1e-9);
    const Table fit = readTable(out + "/activation_pattern.csv");
    for (double a : fit.column("activation")) {
        EXPECT_GE(a, 0.0);
        EXPECT_LE(a, 1.0);
    }

    const test::AppRun sweep =
        test::runApp("sweep " + inputArgs + " --no-plots --stiffness 0,0.5 --model " +
                     test::quote(out + "/model.json") + " --out " + test::quote(dir / "sweep"));
    EXPECT_EQ(sweep.exitCode, 0) << sweep.output;
    EXPECT_NE(sweep.output.find("sweet spot"), std::string::npos) << sweep.output;
}

TEST(CalibrateApp, DefaultCycle) {
    const test::TempDir dir("exotendon-calibrate-default");
    checkOutput(dir, "");
    // `exotendon plot` redraws a calibration folder with its own figures and report, result
    // first (the fit's error in the headline)
    const test::AppRun plot = test::runApp("plot --svg " + test::quote(dir / "cal"));
    ASSERT_EQ(plot.exitCode, 0) << plot.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "cal/figures/moment_fit.svg")) << plot.output;
    EXPECT_NE(plot.output.find("report.html"), std::string::npos) << plot.output;
    const std::string report = test::readText(dir / "cal/report.html");
    EXPECT_NE(report.find("id=\"headline\">Moment fit: RMS error"), std::string::npos);
    // a second plot replaces the report it wrote (recorded as the program's)
    EXPECT_EQ(test::runApp("plot " + test::quote(dir / "cal")).exitCode, 0);
}

TEST(CalibrateApp, Subject01Stride) {
    const test::TempDir dir("exotendon-calibrate-s01");
    const std::string s = test::sharedRaw(test::kSubject01);
    EXOTENDON_REQUIRE_UNLICENSED(s + "subject01_walk_IK.mot", s + "subject01_walk_ID.sto");
    checkOutput(dir, "--kinematics " + test::quote(s + "subject01_walk_IK.mot") + " --moments " +
                         test::quote(s + "subject01_walk_ID.sto") +
                         " --heel-strikes 0.6182,1.8522 --resample 1000");
}

TEST(CalibrateApp, FasciclesNeedTheirColumnAndUnits) {
    const test::TempDir dir("exotendon-calibrate-bad");
    const test::AppRun run =
        test::runApp("calibrate --fascicle x.csv --no-plots --out " + test::quote(dir / "cal"));
    EXPECT_EQ(run.exitCode, 2) << run.output;
}

// The ultrasound example: normalised fibre lengths (≈ 0.9); read as metres it is refused.
TEST(CalibrateFascicleFile, NormalisedUltrasoundFile) {
    const std::string f =
        test::sharedRaw("luis-exo-calibration/DataDigitalized/ultrasoundFiles.mot");
    EXOTENDON_REQUIRE_UNLICENSED(f);
    const FascicleSeries s = loadFascicleSeries(f, "soleus", true);
    EXPECT_EQ(s.time.size(), s.value.size());
    EXPECT_GT(s.time.size(), 100u);
    EXPECT_NEAR(s.value.front(), 0.8847457627, 1e-9);
    EXPECT_THROW(loadFascicleSeries(f, "soleus", false), InputError);
    EXPECT_THROW(loadFascicleSeries(f, "nope", true), InputError);
}

}  // namespace
}  // namespace exotendon
