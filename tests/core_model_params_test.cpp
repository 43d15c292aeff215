// core/ModelParams.h validate(): the muscle parameters are checked wherever they come from (a
// model file, a calibration, code), naming the model-file key; the constructors call it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "exotendon/calibrate/Calibration.h"
#include "exotendon/core/Errors.h"
#include "exotendon/inverse/InverseReplay.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

std::string keyOf(const MuscleParams& m) {
    try {
        validate(m);
    } catch (const ParameterError& e) {
        return e.key();
    }
    return "";
}

TEST(CoreModelParams, ValidateNamesTheKeyOfTheFirstFault) {
    const MuscleParams good = test::baselineParams().muscle;
    EXPECT_NO_THROW(validate(good));
    MuscleParams m = good;
    m.maxIsometricForce = -6000;
    EXPECT_EQ(keyOf(m), "muscle.max_isometric_force_N");
    m = good;
    m.tendonStiffness = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(keyOf(m), "muscle.tendon_stiffness_N_per_m");
    m = good;
    m.tendonSlackLength = 0;
    EXPECT_EQ(keyOf(m), "muscle.tendon_slack_length_m");
    m = good;
    m.curves.flResidual = 1.0;
    EXPECT_EQ(keyOf(m), "muscle.curves.force_length_residual");
    m = good;
    m.curves.fvEccentricN = 1.0;
    EXPECT_EQ(keyOf(m), "muscle.curves.force_velocity_eccentric_N");
    m = good;
    m.curves.curveSet = "millard2012";
    EXPECT_EQ(keyOf(m), "muscle.curves.set");
}

TEST(CoreModelParams, ConstructorsAndCalibrationCheckTheParameters) {
    MuscleParams bad = test::baselineParams().muscle;
    bad.maxShorteningVelocity = 0;
    const Stride stride = test::flatFourSampleStride();
    EXPECT_THROW(InverseReplay(bad, stride, {0.366, 0.366, 0.366, 0.366}, {0.04, 0.04, 0.04, 0.04},
                               ClutchTiming{}),
                 ParameterError);
    // A calibration's morphology that breaks a rule is refused, not returned.
    const ModelParams start = test::baselineParams();
    EXPECT_THROW(applyMorphology(start, -1.0, 0.108, 0.366, 1.0), ParameterError);
    EXPECT_NO_THROW(applyMorphology(start, 315400, 0.108, 0.366, 1.0));
}

}  // namespace
}  // namespace exotendon
