// §8 consistency for the devices of §11: prescribed kinematics driven by a design's own inverse
// activation reproduces every §7 quantity of the design's inverse replay within 1 % — for the
// optimum of a design map (bilinear law with a lever, automatic ratchet), an angle-engaged
// progressive spring, a table spring and a powered profile, on the default stride with the model
// calibrated on it. "Within 1 %" as in tests/forward_summary_roundtrip_test.cpp: against the
// larger of the quantity's value with the device and without exo; deviations that vanish without
// exo against what they deviate from, sample counts and durations against the stride.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "exotendon/design/DesignForward.h"
#include "exotendon/design/DesignMap.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"
#include "support/Paths.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

using P = DesignParam;

ModelParams calibratedDefaultModel() {
    return loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
}

void expectForwardReproducesInverse(const DesignEvaluator& evaluator, const AnkleModel& model,
                                    const ModelParams& params, const Design& design,
                                    const std::string& label) {
    const DesignForwardResult r = simulateDesign(evaluator, model, params, design);
    ASSERT_EQ(r.forward.size(), 1u);
    const StrideSummary& a = r.inverse[0];
    const StrideSummary& b = r.forward[0];
    const StrideSummary& zero = evaluator.noExo()[0];
    const Stride& stride = evaluator.strides()[0].stride();
    const double meanArm = evaluator.strides()[0].replay.meanMomentArm();
    const std::map<std::string, double> deviationScale = {
        {"max_force_deficit_N", zero.peakTotalForce},
        {"max_passive_excess_N", zero.peakTotalForce},
        {"max_passive_excess_moment_Nm", zero.peakTotalForce * meanArm},
        {"int_passive_excess_moment_Nms", zero.intPfMomentMtu},
        {"w_comp_J", zero.wMet},
        {"int_df_moment_mtu_Nms", zero.intPfMomentMtu},
        {"peak_exo_force_N", zero.peakTotalForce},
        {"w_pos_exo_J", zero.wPosMtu},
        {"w_neg_exo_J", zero.wPosMtu},
        {"n_infeasible", static_cast<double>(stride.size())},
        {"n_passive_excess", static_cast<double>(stride.size())},
        {"infeasible_duration_s", stride.period},
        {"passive_excess_duration_s", stride.period}};
    for (const auto& [name, member] : strideSummaryFields()) {
        double scale = std::max(std::abs(a.*member), std::abs(zero.*member));
        const auto it = deviationScale.find(name);
        if (it != deviationScale.end()) scale = std::max(scale, it->second);
        EXPECT_LE(std::abs(b.*member - a.*member), 0.01 * scale)
            << label << ": " << name << " forward " << b.*member << " inverse " << a.*member;
    }
    EXPECT_GT(a.wPosExo, 1.0) << label << ": the device does work";
    EXPECT_LT(a.wTotal, zero.wTotal) << label << ": the device helps";
    std::printf("%s: W_total inverse %.4f J, forward %.4f J (no exo %.4f J)\n", label.c_str(),
                a.wTotal, b.wTotal, zero.wTotal);
}

TEST(DesignForward, OptimumOfABilinearMapWithALever) {
    const ModelParams params = calibratedDefaultModel();
    const AnkleModel model(params);
    DesignSpec spec;
    spec.family = DeviceFamily::Bilinear;
    spec.prominenceThreshold = M_PI / 180;
    spec.dimensions = {parseMapDimension("k=0.2:0.2:1.2", "test"),
                       parseMapDimension("knee=2:3:11", "test"),
                       parseMapDimension("lever=0.8:0.2:1.2", "test")};
    spec.base[P::K2] = 0.4;
    spec.constraints.maxExoTorque = 60;
    spec.optimise = true;
    spec.maxEvaluations = 40;
    const DesignResult r = runDesign(model, params, {test::defaultStride()}, spec, {2, {}});
    ASSERT_TRUE(r.optimiser.ran) << r.optimiser.status;
    Warnings w;
    const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
    expectForwardReproducesInverse(evaluator, model, params, r.optimum.design, "bilinear optimum");
}

TEST(DesignForward, AngleEngagedProgressiveSpring) {
    const ModelParams params = calibratedDefaultModel();
    const AnkleModel model(params);
    DesignSpec spec;
    spec.family = DeviceFamily::Angle;
    spec.angleLaw = SpringLaw::Kind::Progressive;
    spec.prominenceThreshold = M_PI / 180;
    Warnings w;
    const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
    Design d = defaultDesign();
    d[P::K] = 0.3;
    d[P::Xref] = 8;
    d[P::Lever] = 1.1;
    d[P::ThetaOn] = 2;
    expectForwardReproducesInverse(evaluator, model, params, d, "angle progressive");
}

TEST(DesignForward, TableSpringBehindTheRatchet) {
    const ModelParams params = calibratedDefaultModel();
    const AnkleModel model(params);
    DesignSpec spec;
    spec.family = DeviceFamily::Table;
    spec.tableStretch = {0, 0.002, 0.005, 0.01};
    spec.tableForce = {0, 150, 600, 1400};
    spec.prominenceThreshold = M_PI / 180;
    Warnings w;
    const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
    Design d = defaultDesign();
    d[P::Scale] = 0.9;
    expectForwardReproducesInverse(evaluator, model, params, d, "table");
}

TEST(DesignForward, PoweredProfileAsAPrescribedTorque) {
    const ModelParams params = calibratedDefaultModel();
    const AnkleModel model(params);
    DesignSpec spec;
    spec.family = DeviceFamily::Powered;
    spec.prominenceThreshold = M_PI / 180;
    Warnings w;
    const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
    Design d = defaultDesign();
    d[P::Onset] = 25;
    d[P::Peak] = 50;
    d[P::Release] = 62;
    d[P::Torque] = 40;
    expectForwardReproducesInverse(evaluator, model, params, d, "powered");
}

// The Simbody system of record (ClutchSpringForce with the device) integrates the same equations
// as the fast model: at rtol 1e-7 their summaries agree to 1e-4 of each quantity's scale (as
// ForwardEngines.FastAndSimbodyAgree for the linear spring), for a ratchet spring with a lever,
// an angle spring and the powered profile (force-deficit and passive-excess peaks, which vanish
// without exo, against the peak total force, as in tests/forward_summary_roundtrip_test.cpp).
TEST(DesignForward, FastAndSimbodyEnginesAgreeForEveryDeviceKind) {
    const ModelParams params = calibratedDefaultModel();
    const AnkleModel model(params);
    ForwardOptions fo;
    fo.integrator.relativeTolerance = 1e-7;
    fo.integrator.absoluteTolerance = 1e-9;
    struct Case {
        DeviceFamily family;
        Design design;
    };
    std::vector<Case> cases;
    Design bilinear = defaultDesign();
    bilinear[P::K] = 0.8, bilinear[P::K2] = 0.3, bilinear[P::Knee] = 4, bilinear[P::Lever] = 1.2;
    cases.push_back({DeviceFamily::Bilinear, bilinear});
    Design angle = defaultDesign();
    angle[P::K] = 0.4, angle[P::ThetaOn] = 3;
    cases.push_back({DeviceFamily::Angle, angle});
    Design powered = defaultDesign();
    powered[P::Onset] = 25, powered[P::Peak] = 50, powered[P::Release] = 62,
    powered[P::Torque] = 40;
    cases.push_back({DeviceFamily::Powered, powered});
    for (const Case& c : cases) {
        DesignSpec spec;
        spec.family = c.family;
        spec.prominenceThreshold = M_PI / 180;
        Warnings w;
        const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
        fo.engine = ForwardEngine::Fast;
        const DesignForwardResult fast = simulateDesign(evaluator, model, params, c.design, fo);
        fo.engine = ForwardEngine::Simbody;
        const DesignForwardResult sb = simulateDesign(evaluator, model, params, c.design, fo);
        const StrideSummary& a = fast.forward.at(0);
        const StrideSummary& b = sb.forward.at(0);
        const StrideSummary& zero = evaluator.noExo()[0];
        // deviations that vanish without exo against what they deviate from (the peak total
        // force), as in the round trip: the angle spring leaves a deficit of < 1 N in push-off
        const std::map<std::string, double> deviationScale = {
            {"max_force_deficit_N", zero.peakTotalForce},
            {"max_passive_excess_N", zero.peakTotalForce}};
        for (const auto& [name, member] : strideSummaryFields()) {
            double scale = std::max({std::abs(a.*member), std::abs(zero.*member), 1e-9});
            const auto it = deviationScale.find(name);
            if (it != deviationScale.end()) scale = std::max(scale, it->second);
            EXPECT_LE(std::abs(a.*member - b.*member), 1e-4 * scale)
                << toString(c.family) << ": " << name << " fast " << a.*member << " simbody "
                << b.*member;
        }
        EXPECT_GT(b.wPosExo, 1.0) << toString(c.family);
    }
}

TEST(DesignForward, RatchetPlacedByPercentIsRefused) {
    const ModelParams params = calibratedDefaultModel();
    const AnkleModel model(params);
    DesignSpec spec;
    spec.prominenceThreshold = M_PI / 180;
    Warnings w;
    const DesignEvaluator evaluator(model, params, {test::defaultStride()}, spec, w);
    Design d = defaultDesign();
    d.engageKind = ClutchEventSpec::Kind::Percent;
    d[P::Engage] = 10;
    EXPECT_THROW(simulateDesign(evaluator, model, params, d), InputError);
}

}  // namespace
}  // namespace exotendon
