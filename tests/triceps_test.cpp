// The triceps surae as soleus + gastrocnemius (§13.2): the gastrocnemius's path over ankle and
// knee, the soleus's path, the triceps file, equal-stress sharing, and the knee's compensation
// (§13.3).
#include "exotendon/core/Triceps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/gait/StrideKnee.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/Paths.h"
#include "support/RunApp.h"
#include "support/TestParams.h"

namespace exotendon {
namespace {

constexpr double kDeg = M_PI / 180;

TricepsParams projectTriceps() {
    return loadTricepsFile(test::sourceFile(kDefaultTricepsFile), test::baselineParams());
}

// A path whose condyle circle lies far anterior: the straight line from P to Q never touches it.
GastrocnemiusPath straightPath(double above) { return {0.40, {0, above}, {0.5, 0}, 0.01, 0.041}; }

TEST(GastrocnemiusGeometry, StraightPathAgainstHandWorkedAnklePositions) {
    // P = (0, H + a), Q = (−d·cos θ, −d·sin θ): L² = h'² + d² + 2·h'·d·sin θ with h' = H + a;
    // r_A = h'·d·cos θ/L; r_K = a·d·cos θ/L (the perpendicular from the knee to PQ).
    const double a = 0.03, H = 0.40, d = 0.041, hp = H + a;
    for (double deg : {-20.0, 0.0, 15.0}) {
        const double th = deg * kDeg;
        const double L = std::sqrt(hp * hp + d * d + 2 * hp * d * std::sin(th));
        const GastrocnemiusGeometry g = gastrocnemiusGeometry(straightPath(a), th, 0);
        EXPECT_FALSE(g.wrapped);
        EXPECT_NEAR(g.length, L, 1e-14) << deg;
        EXPECT_NEAR(g.ankleMomentArm, hp * d * std::cos(th) / L, 1e-14) << deg;
        EXPECT_NEAR(g.kneeMomentArm, a * d * std::cos(th) / L, 1e-14) << deg;
    }
}

TEST(GastrocnemiusGeometry, StraightPathAgainstHandWorkedKneePositions) {
    // θ_A = 0, flexion φ: P = (−a·sin φ, H + a·cos φ), Q = (−d, 0):
    // L² = (d − a·sin φ)² + (H + a·cos φ)², −∂L/∂φ = a·(d·cos φ + H·sin φ)/L.
    const double a = 0.03, H = 0.40, d = 0.041;
    for (double deg : {0.0, 30.0, 60.0}) {
        const double f = deg * kDeg;
        const double L = std::hypot(d - a * std::sin(f), H + a * std::cos(f));
        const GastrocnemiusGeometry g = gastrocnemiusGeometry(straightPath(a), 0, f);
        EXPECT_NEAR(g.length, L, 1e-14) << deg;
        EXPECT_NEAR(g.kneeMomentArm, a * (d * std::cos(f) + H * std::sin(f)) / L, 1e-14) << deg;
        EXPECT_NEAR(g.ankleMomentArm, H * d / L + a * d * std::cos(f) / L, 1e-14) << deg;
    }
}

TEST(GastrocnemiusGeometry, WrapAroundACircleAtTheKneeHasTheRadiusAsKneeMomentArm) {
    // Circle of radius R centred at the knee, P straight above it, Q at the ankle centre (d = 0):
    // L = √(a² − R²) + √(H² − R²) + R·(π − acos(R/a) − acos(R/H)); the path is tangent to a
    // circle about the knee, so r_K = R at every flexion; Q on the ankle axis: r_A = 0.
    const double a = 0.03, H = 0.40, R = 0.02;
    const GastrocnemiusPath path{H, {0, a}, {0, 0}, R, 0};
    const GastrocnemiusGeometry g = gastrocnemiusGeometry(path, 0.1, 0);
    EXPECT_TRUE(g.wrapped);
    const double L = std::sqrt(a * a - R * R) + std::sqrt(H * H - R * R) +
                     R * (M_PI - std::acos(R / a) - std::acos(R / H));
    EXPECT_NEAR(g.length, L, 1e-14);
    EXPECT_NEAR(g.kneeMomentArm, R, 1e-14);
    EXPECT_NEAR(g.ankleMomentArm, 0, 1e-14);
    // flexing by φ winds φ·R more of the string onto the circle: L(φ) = L(0) − R·φ
    EXPECT_NEAR(gastrocnemiusGeometry(path, 0.1, 0.4).length, L - 0.4 * R, 1e-14);
    EXPECT_NEAR(gastrocnemiusGeometry(path, 0.1, 0.4).kneeMomentArm, R, 1e-14);
}

TEST(GastrocnemiusGeometry, MomentArmsAreTheDerivativesOfTheLength) {
    const GastrocnemiusPath path = projectTriceps().gastrocnemiusPath;
    const double h = 1e-6;
    for (double ankle : {-20.0, 0.0, 15.0}) {
        for (double knee : {0.0, 20.0, 60.0}) {
            const double A = ankle * kDeg, K = knee * kDeg;
            const GastrocnemiusGeometry g = gastrocnemiusGeometry(path, A, K);
            // the femoral origin swings behind the condyles with flexion: wrapped when extended
            EXPECT_EQ(g.wrapped, knee < 30) << ankle << " " << knee;
            const double dA = (gastrocnemiusGeometry(path, A + h, K).length -
                               gastrocnemiusGeometry(path, A - h, K).length) /
                              (2 * h);
            const double dK = (gastrocnemiusGeometry(path, A, K + h).length -
                               gastrocnemiusGeometry(path, A, K - h).length) /
                              (2 * h);
            EXPECT_NEAR(g.ankleMomentArm, dA, 1e-8) << ankle << " " << knee;
            EXPECT_NEAR(g.kneeMomentArm, -dK, 1e-8) << ankle << " " << knee;
            EXPECT_GT(g.ankleMomentArm, 0.03);  // plantarflexor
            EXPECT_GT(g.kneeMomentArm, 0.005);  // knee flexor
        }
    }
}

TEST(GastrocnemiusGeometry, PathAndKneeMomentArmAreContinuousWhereTheWrapLetsGo) {
    // The path leaves the condyles at ≈ 50.5° of flexion (neutral ankle); there the arc has
    // shrunk to nothing and the tangent is the straight line: no step in L or in r_K.
    const GastrocnemiusPath path = projectTriceps().gastrocnemiusPath;
    int releases = 0;
    GastrocnemiusGeometry previous = gastrocnemiusGeometry(path, 0, 0);
    for (int i = 1; i <= 750; ++i) {
        const GastrocnemiusGeometry g = gastrocnemiusGeometry(path, 0, 0.1 * i * kDeg);
        releases += previous.wrapped && !g.wrapped;
        EXPECT_LT(std::abs(g.length - previous.length), 0.0001) << 0.1 * i;
        EXPECT_LT(std::abs(g.kneeMomentArm - previous.kneeMomentArm), 0.0001) << 0.1 * i;
        previous = g;
    }
    EXPECT_EQ(releases, 1);
}

TEST(GastrocnemiusGeometry, RajagopalPathAtTheNeutralPosture) {
    // Worked by hand from the file's numbers (H = 0.40 m, d = 0.041 m): P = (0.012396, 0.428287),
    // C = (0.01309, 0.39796), R = 0.025, Q = (−0.041, 0). |P−C| = 0.0303349, |Q−C| = 0.401619;
    // the string leaves P's side at β_P + acos(R/|P−C|) = 91.311° + 34.499° = 125.810° and
    // reaches Q's at β_Q − acos(R/|Q−C|) = 262.260° − 86.431° = 175.829°: an arc of 50.018°.
    // L = 0.0171816 + 0.025·0.872987 + 0.400840 = 0.439847 m.
    const GastrocnemiusGeometry g = gastrocnemiusGeometry(projectTriceps().gastrocnemiusPath, 0, 0);
    EXPECT_TRUE(g.wrapped);
    EXPECT_NEAR(g.length, 0.439847, 1e-6);
}

TEST(SoleusGeometry, EqualsTheLumpedPathGivenTheLumpedParameters) {
    const ModelParams model = test::baselineParams();
    TricepsParams triceps = projectTriceps();
    triceps.soleusPath = model.geometry;
    triceps.soleus = model.muscle;
    const std::vector<double> angles = {-25 * kDeg, -5 * kDeg, 0, 10 * kDeg, 20 * kDeg};
    const Geometry soleus = calcSoleusGeometry(model, triceps, angles);
    const Geometry lumped = calcGeometry(AnkleModel(model), angles);
    EXPECT_EQ(soleus.length, lumped.length);
    EXPECT_EQ(soleus.momentArm, lumped.momentArm);
}

TEST(SoleusGeometry, ItsOwnRestLengthAtTheNeutralAnkle) {
    const ModelParams model = test::baselineParams();
    const TricepsParams triceps = projectTriceps();
    const Geometry soleus = calcSoleusGeometry(model, triceps, {0.0, 0.2});
    EXPECT_NEAR(soleus.length[0], 0.320756, 1e-12);
    EXPECT_NEAR(soleus.length[1], closedFormLength(triceps.soleusPath, 0.2), 1e-12);
    EXPECT_NEAR(soleus.momentArm[1], closedFormMomentArm(triceps.soleusPath, 0.2), 1e-9);
}

TEST(TricepsFile, ReadsTheRajagopalValues) {
    const TricepsParams t = projectTriceps();
    EXPECT_EQ(t.soleus.maxIsometricForce, 6194.84);
    EXPECT_EQ(t.gastrocnemius.maxIsometricForce, 4690.57);
    EXPECT_EQ(t.soleus.metabolics.slowTwitchFraction, 0.8);
    EXPECT_EQ(t.gastrocnemiusPath.wrapRadius, 0.025);
    EXPECT_EQ(t.gastrocnemiusPath.kneeHeight, test::baselineParams().body.shankLength);
    EXPECT_EQ(t.soleusPath.insertionPosterior, test::baselineParams().geometry.insertionPosterior);
    EXPECT_EQ(t.soleus.curves.curveSet, "geyer2010");
    // K_SEE = F_max/(0.049·L_SEE0), as the dorsiflexor's (§12)
    EXPECT_NEAR(t.gastrocnemius.tendonStiffness,
                t.gastrocnemius.maxIsometricForce / (0.049 * t.gastrocnemius.tendonSlackLength),
                0.1);
    EXPECT_NEAR(t.soleus.tendonStiffness,
                t.soleus.maxIsometricForce / (0.049 * t.soleus.tendonSlackLength), 0.1);
    // §13.3's knee muscles: biceps femoris short head, and the three vasti lumped
    ASSERT_TRUE(t.hasKneeMuscles);
    EXPECT_EQ(t.kneeFlexor.muscle.maxIsometricForce, 557.115);
    EXPECT_EQ(t.kneeExtensor.muscle.maxIsometricForce, 9593.95);
    EXPECT_EQ(t.kneeExtensor.momentArm, 0.057125);
    EXPECT_EQ(t.kneeFlexor.muscle.curves.curveSet, "geyer2010");
    for (const KneeMuscleParams* k : {&t.kneeFlexor, &t.kneeExtensor}) {
        const MuscleParams& m = k->muscle;
        EXPECT_NEAR(m.tendonStiffness, m.maxIsometricForce / (0.049 * m.tendonSlackLength), 0.1);
        EXPECT_NEAR(m.maxShorteningVelocity, 10 * m.optimalFascicleLength, 1e-12);
    }
}

TEST(KneeMuscle, ConstantMomentArmPaths) {
    KneeMuscleParams k;
    k.momentArm = 0.02, k.lengthAtExtension = 0.3;
    const std::vector<double> flexion = {0.0, 0.5, 1.0};
    const std::vector<double> flexor = kneeMuscleLength(k, true, flexion);
    const std::vector<double> extensor = kneeMuscleLength(k, false, flexion);
    EXPECT_DOUBLE_EQ(flexor[1], 0.29);  // flexion shortens the flexor
    EXPECT_DOUBLE_EQ(flexor[2], 0.28);
    EXPECT_DOUBLE_EQ(extensor[1], 0.31);  // and lengthens the extensor
    EXPECT_EQ(extensor[0], 0.3);
}

std::string tricepsText() { return detail::readText(test::sourceFile(kDefaultTricepsFile)); }

void expectRefused(const std::string& text, const std::string& key) {
    try {
        parseTricepsJson(text, "t.json", test::baselineParams());
        ADD_FAILURE() << "accepted; expected a refusal naming " << key;
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.key(), key) << e.what();
        EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos) << e.what();
    }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

TEST(TricepsFile, RefusesBadKeysNamingThem) {
    const std::string t = tricepsText();
    expectRefused(replaced(t, "\"condyle_radius_m\": 0.025", "\"condyle_radius_m\": -0.025"),
                  "gastrocnemius.condyle_radius_m");
    expectRefused(replaced(t, "\"slow_twitch_fraction\": 0.8", "\"slow_twitch_fraction\": 1.8"),
                  "soleus.metabolics.slow_twitch_fraction");
    expectRefused(replaced(t, "\"condyle_radius_m\"", "\"condyle_radius\""),
                  "gastrocnemius.condyle_radius");
    expectRefused(replaced(t, "\"mtu_rest_length_m\": 0.320756", "\"mtu_rest_length_m\": 0.6"),
                  "soleus.tendon_slack_length_m");
    expectRefused(
        replaced(t, "\"tendon_slack_length_m\": 0.391112", "\"tendon_slack_length_m\": 0.2"),
        "gastrocnemius.tendon_slack_length_m");
    expectRefused(replaced(t, "\"knee_moment_arm_m\": 0.057125", "\"knee_moment_arm_m\": -0.05"),
                  "knee_extensor.knee_moment_arm_m");
    expectRefused(
        replaced(t, "\"tendon_slack_length_m\": 0.105817", "\"tendon_slack_length_m\": 0.2"),
        "knee_flexor.tendon_slack_length_m");
    expectRefused(replaced(t, "\"mtu_length_at_extension_m\": 0.23783", "\"lever_m\": 0.23783"),
                  "knee_flexor.lever_m");
    // the knee blocks come both or neither: one alone is refused naming the other's first key
    const std::size_t extensor = t.find(",\n  \"knee_extensor\"");
    ASSERT_NE(extensor, std::string::npos);
    expectRefused(t.substr(0, extensor) + "\n}\n", "knee_extensor.max_isometric_force_N");
    const std::size_t flexor = t.find(",\n  \"knee_flexor\"");
    ASSERT_NE(flexor, std::string::npos);
    const TricepsParams neither =
        parseTricepsJson(t.substr(0, flexor) + "\n}\n", "t.json", test::baselineParams());
    EXPECT_FALSE(neither.hasKneeMuscles);
}

TEST(EqualStress, MomentsSumToTheDemandAtEqualStress) {
    for (double demand : {0.0, 12.5, 140.0}) {
        const TricepsShare s = shareByEqualStress(demand, 6194.84, 0.041, 4690.57, 0.043);
        EXPECT_NEAR(s.soleusForce * 0.041 + s.gastrocnemiusForce * 0.043, demand, 1e-12);
        EXPECT_DOUBLE_EQ(s.soleusForce / 6194.84, s.gastrocnemiusForce / 4690.57);
        EXPECT_DOUBLE_EQ(s.stress, demand / (6194.84 * 0.041 + 4690.57 * 0.043));
    }
    EXPECT_THROW(shareByEqualStress(10, 6000, 0, 4000, 0), SettingError);
}

TEST(KneeCompensation, DecompositionIntoOtherFlexorsAndExtensors) {
    EXPECT_EQ(decomposeKneeMoment(20, 15).flexors, 5);
    EXPECT_EQ(decomposeKneeMoment(20, 15).extensors, 0);
    EXPECT_EQ(decomposeKneeMoment(-10, 15).flexors, 0);
    EXPECT_EQ(decomposeKneeMoment(-10, 15).extensors, 25);
}

TEST(KneeCompensation, ConstantPricingIsZeroWithoutChangeAndFollowsTheDecomposition) {
    // 4 samples, dt = 0.25 s, periodic: a flexing phase (m_K = 20 N·m) then an extending one
    // (m_K = −10 N·m); the gastrocnemius's knee moment falls 15 → 10 N·m with the exo.
    const std::vector<double> t = {0, 0.25, 0.5, 0.75};
    const double C = 2.0;  // J/(N·m·s)
    const std::vector<double> flexing = {20, 20, 20, 20}, extending = {-10, -10, -10, -10};
    const std::vector<double> before = {15, 15, 15, 15}, after = {10, 10, 10, 10};
    EXPECT_EQ(kneeCompensationConstant(t, flexing, before, before, true, 1.0, C), 0);
    EXPECT_EQ(kneeCompensationConstant(t, extending, before, before, true, 1.0, C), 0);
    // flexing: the other flexors supply 5 N·m more for 1 s: +C·5
    EXPECT_DOUBLE_EQ(kneeCompensationConstant(t, flexing, before, after, true, 1.0, C), 10.0);
    // extending: the extensors work 5 N·m less against the gastrocnemius: −C·5
    EXPECT_DOUBLE_EQ(kneeCompensationConstant(t, extending, before, after, true, 1.0, C), -10.0);
    // half and half (a stride that flexes, then extends): the two cancel
    const std::vector<double> mixed = {20, 20, -10, -10};
    EXPECT_NEAR(kneeCompensationConstant(t, mixed, before, after, true, 1.0, C), 0, 1e-12);
    EXPECT_THROW(kneeCompensationConstant(t, {1, 2}, before, after, true, 1.0, C), SettingError);
}

TEST(KneeCompensation, ChoicesByName) {
    for (KneeCompensation k :
         {KneeCompensation::None, KneeCompensation::Constant, KneeCompensation::Muscle})
        EXPECT_EQ(parseKneeCompensation(toString(k)), k);
    EXPECT_THROW(parseKneeCompensation("linear"), SettingError);
}

TEST(StrideKnee, TheDefaultStrideCarriesBothColumns) {
    const std::string path = test::sourceFile("data/default_stride.csv");
    Warnings w;
    const Stride stride = loadStrideCsv(path, true, w);
    const std::optional<StrideKnee> knee = loadStrideKnee(path, stride);
    ASSERT_TRUE(knee.has_value());
    ASSERT_EQ(knee->angle.size(), stride.size());
    const Table t = readCsv(path);
    EXPECT_EQ(knee->angle, t.column("knee_angle"));
    EXPECT_EQ(knee->moment, t.column("knee_moment"));
    // data/README.md: 0 … 72.2° of flexion, −58.5 … 30.8 N·m
    EXPECT_NEAR(*std::max_element(knee->angle.begin(), knee->angle.end()) / kDeg, 72.24, 0.01);
    EXPECT_NEAR(*std::min_element(knee->moment.begin(), knee->moment.end()), -58.52, 0.01);
}

TEST(StrideKnee, NoneBothOrARefusalNamingTheMissingColumn) {
    test::TempDir tmp("exotendon-knee");
    const Table t = readCsv(test::sourceFile("data/default_stride.csv"));
    std::vector<double> deg = t.column("knee_angle");
    for (double& a : deg) a /= kDeg;
    const std::string plain = tmp / "plain.csv", degrees = tmp / "deg.csv", half = tmp / "half.csv";
    writeCsv(plain, {"time", "ankle_angle", "pf_moment"},
             {&t.time(), &t.column("ankle_angle"), &t.column("pf_moment")});
    writeCsv(degrees, {"time", "ankle_angle", "pf_moment", "knee_angle_deg", "knee_moment"},
             {&t.time(), &t.column("ankle_angle"), &t.column("pf_moment"), &deg,
              &t.column("knee_moment")});
    writeCsv(
        half, {"time", "ankle_angle", "pf_moment", "knee_angle"},
        {&t.time(), &t.column("ankle_angle"), &t.column("pf_moment"), &t.column("knee_angle")});
    Warnings w;
    EXPECT_FALSE(loadStrideKnee(plain, loadStrideCsv(plain, true, w)).has_value());
    const std::optional<StrideKnee> k = loadStrideKnee(degrees, loadStrideCsv(degrees, true, w));
    ASSERT_TRUE(k.has_value());
    for (std::size_t i = 0; i < k->angle.size(); i += 97)
        EXPECT_NEAR(k->angle[i], t.column("knee_angle")[i], 1e-12);
    try {
        loadStrideKnee(half, loadStrideCsv(half, true, w));
        ADD_FAILURE() << "a knee angle without knee_moment was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("knee_moment"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("half.csv"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace exotendon
