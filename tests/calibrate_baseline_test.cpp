// §9: a calibration of M_bio on the default stride meets the baseline conditions at K_EXO = 0,
// M_bio itself breaks them there, and the committed calibrated model (the main job's) is what a
// fresh calibration gives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "exotendon/calibrate/Calibration.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/io/ModelFile.h"
#include "support/Paths.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

using test::defaultStride;

const CalibrationResult& defaultCalibration() {
    static const CalibrationResult r =
        calibrate(loadModelFile(test::sourceFile("models/baseline.json")), {defaultStride()},
                  nullptr, CalibrationOptions{});
    return r;
}

TEST(CalibrateBaseline, MBioBreaksTheConditionsOnTheDefaultStride) {
    const std::vector<BaselineConditions> c = checkBaselineConditions(
        loadModelFile(test::sourceFile("models/baseline.json")), {defaultStride()});
    ASSERT_EQ(c.size(), 1u);
    EXPECT_FALSE(c[0].met());
    EXPECT_FALSE(c[0].ascendingLimbMet());
    EXPECT_GT(c[0].maxStanceStrain, 1.05);
    EXPECT_FALSE(c[0].noPassiveExcessMet());
    EXPECT_GT(c[0].passiveExcessSamples, 100);
    EXPECT_NE(describeBrokenConditions(c[0]).find("passive excess on"), std::string::npos);
    // The calibration's own report of its start says the same.
    EXPECT_FALSE(defaultCalibration().startConditions.at(0).met());
}

TEST(CalibrateBaseline, CalibrationOnTheDefaultStrideMeetsTheConditions) {
    const CalibrationResult& r = defaultCalibration();
    ASSERT_EQ(r.conditions.size(), 1u);
    const BaselineConditions& c = r.conditions[0];
    std::printf(
        "fitted: K_SEE %.1f N/mm, L_CE0 %.5f m, L_SEE0 %.5f m; stance strain %.3f, "
        "moment RMS %.2f %% of peak\n",
        r.fitted.muscle.tendonStiffness / 1000, r.fitted.muscle.optimalFascicleLength,
        r.fitted.muscle.tendonSlackLength, c.maxStanceStrain, 100 * r.terms.momentRmsRelative);
    EXPECT_TRUE(c.met()) << describeBrokenConditions(c);
    EXPECT_LE(c.maxStanceStrain, 1.0);
    EXPECT_EQ(c.passiveExcessSamples, 0);
    EXPECT_EQ(c.forceDeficitSamples, 0);
    // L_SEE0 is fitted: the model leaves L_CE0 + L_SEE0 = L_MTU0.
    EXPECT_GT(std::abs(r.fitted.muscle.optimalFascicleLength + r.fitted.muscle.tendonSlackLength -
                       r.fitted.geometry.mtuRestLength),
              1e-4);
    EXPECT_LT(r.terms.momentRmsRelative, 0.05);
    // The fitted model is a valid model file (it round-trips through the loader's checks).
    EXPECT_NO_THROW(parseModelJson(modelToJson(r.fitted), "fitted.json"));
}

// The committed models/default_stride_calibrated.json was made by `exotendon calibrate` with its
// defaults on the default stride from models/baseline.json (models/README.md). The calibration is
// deterministic (fixed start, no random restarts, finite-difference gradients, a fixed budget),
// so a build reproduces it bit for bit (x86-64 SSE arithmetic without fast-math gives the same
// results at every optimisation level, the sanitizer build's included). The optimum is flat (the
// identifiability report gives uncertainties of 15–30 %), and the optimiser's path amplifies any
// change: a change of 1e-8 in the replay's fully active stretches moved it by 0.09 %. So the
// parameters are compared to 1e-6 relative: any change to the replay or the calibration that
// moves the committed model fails here, and the model is re-made (models/README.md).
TEST(CalibrateBaseline, CommittedCalibratedModelMatchesAFreshCalibration) {
    const ModelParams committed =
        loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
    const ModelParams& fresh = defaultCalibration().fitted;
    const auto expectClose = [](double a, double b, const char* what) {
        EXPECT_NEAR(a, b, 1e-6 * std::abs(b)) << what;
    };
    expectClose(committed.muscle.tendonStiffness, fresh.muscle.tendonStiffness, "K_SEE");
    expectClose(committed.muscle.optimalFascicleLength, fresh.muscle.optimalFascicleLength,
                "L_CE0");
    expectClose(committed.muscle.tendonSlackLength, fresh.muscle.tendonSlackLength, "L_SEE0");
    expectClose(committed.muscle.maxShorteningVelocity, fresh.muscle.maxShorteningVelocity,
                "V_max");
    expectClose(committed.geometry.mtuRestLength, fresh.geometry.mtuRestLength, "L_MTU0");
    EXPECT_EQ(committed.muscle.maxIsometricForce, fresh.muscle.maxIsometricForce);
    EXPECT_EQ(committed.body.mass, fresh.body.mass);
    EXPECT_EQ(committed.name, fresh.name);
}

}  // namespace
}  // namespace exotendon
