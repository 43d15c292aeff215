// Tests of the ankle skeleton and MTU path (§3): model/AnkleModel.h, model/Geometry.h.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/AnkleModelSimbody.h"
#include "exotendon/model/Geometry.h"
#include "support/TestParams.h"

namespace exotendon {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using test::baselineParams;

std::vector<double> anglesMinus30To30() {  // every 0.5°
    std::vector<double> angle;
    for (int i = -60; i <= 60; ++i) angle.push_back(0.5 * i * kDeg);
    return angle;
}

/// Expects constructing an AnkleModel to throw a ParameterError naming `key`.
void expectRejected(const ModelParams& params, const std::string& key) {
    try {
        AnkleModel model(params);
        ADD_FAILURE() << "no ParameterError for " << key;
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.key(), key) << e.what();
        EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
}

TEST(ModelAnkleGeometry, SimbodyPathEqualsClosedForm) {
    const ModelParams params = baselineParams();
    const AnkleModel model(params);
    const std::vector<double> angle = anglesMinus30To30();
    const Geometry geometry = calcGeometry(model, angle);
    ASSERT_EQ(geometry.length.size(), angle.size());
    ASSERT_EQ(geometry.momentArm.size(), angle.size());
    for (std::size_t i = 0; i < angle.size(); ++i) {
        const double length = closedFormLength(params.geometry, angle[i]);
        const double momentArm = closedFormMomentArm(params.geometry, angle[i]);
        EXPECT_NEAR(geometry.length[i], length, 1e-12) << "θ = " << angle[i] / kDeg << "°";
        EXPECT_NEAR(geometry.momentArm[i], momentArm, 1e-12) << "θ = " << angle[i] / kDeg << "°";
        const PathKinematics k = model.calcPathKinematics(angle[i], 0.0);
        EXPECT_NEAR(k.length, length, 1e-12) << "θ = " << angle[i] / kDeg << "°";
        EXPECT_NEAR(k.momentArm, momentArm, 1e-12) << "θ = " << angle[i] / kDeg << "°";
        EXPECT_EQ(k.lengtheningVelocity, 0.0);
    }
}

// The moment arm from the pin's hinge column equals ê·(J_I − J_O)·e_u with Simbody's station
// Jacobian, for the plantarflexor's and the dorsiflexor's stations (to rounding); calcGeometry's
// values are those of the Simbody system realized to Stage::Position at each sample.
TEST(ModelAnkleGeometry, HingeColumnMomentArmEqualsTheStationJacobian) {
    const ModelParams params = baselineParams();
    ASSERT_TRUE(params.hasDorsiflexor);
    const AnkleModel model(params);
    const AnkleModelSimbody& simbody = model.getSimbody();
    SimTK::State state = simbody.getDefaultState();
    auto jacobianMomentArm = [&](const SimTK::Vec3& origin, const SimTK::Vec3& insertion) {
        const SimTK::MobilizedBodyIndex bodies[2] = {simbody.getFootIndex(),
                                                     simbody.getShankIndex()};
        const SimTK::Vec3 stations[2] = {insertion, origin};
        SimTK::Vector unitSpeed(state.getNU(), 0.0);
        unitSpeed[simbody.getFoot().getFirstUIndex(state)] = 1.0;
        SimTK::Vector_<SimTK::Vec3> v;
        simbody.getMatter().multiplyByStationJacobian(
            state, SimTK::ArrayViewConst_<SimTK::MobilizedBodyIndex>(bodies, bodies + 2),
            SimTK::ArrayViewConst_<SimTK::Vec3>(stations, stations + 2), unitSpeed, v);
        const SimTK::Vec3 path = simbody.getFoot().findStationLocationInGround(state, insertion) -
                                 simbody.getShank().findStationLocationInGround(state, origin);
        return SimTK::dot(path / path.norm(), v[0] - v[1]);
    };
    const std::vector<double> angles = anglesMinus30To30();
    // calcGeometry realizes the position kinematics only: the same values as a full realize
    const Geometry geometry = calcGeometry(model, angles);
    const Geometry dfGeometry = calcDorsiflexorGeometry(model, angles);
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const double angle = angles[i];
        simbody.getFoot().setOneQ(state, 0, angle);
        simbody.getSystem().realize(state, SimTK::Stage::Position);
        EXPECT_EQ(geometry.length[i], simbody.calcPathGeometry(state).length);
        EXPECT_EQ(geometry.momentArm[i], simbody.calcPathGeometry(state).momentArm);
        EXPECT_EQ(dfGeometry.length[i], simbody.calcDorsiflexorPathGeometry(state).length);
        EXPECT_EQ(dfGeometry.momentArm[i], simbody.calcDorsiflexorPathGeometry(state).momentArm);
        const double pf =
            jacobianMomentArm(simbody.getOriginInShank(), simbody.getInsertionInFoot());
        EXPECT_NEAR(simbody.calcPathGeometry(state).momentArm, pf, 1e-15 * std::abs(pf))
            << "θ = " << angle / kDeg << "°";
        const double df = jacobianMomentArm(simbody.getDorsiflexorOriginInShank(),
                                            simbody.getDorsiflexorInsertionInFoot());
        EXPECT_NEAR(simbody.calcDorsiflexorPathGeometry(state).momentArm, -df, 1e-15 * std::abs(df))
            << "θ = " << angle / kDeg << "°";
    }
}

TEST(ModelAnkleGeometry, RestLengthAndMomentArmAtZero) {
    const ModelParams params = baselineParams();
    const AnkleModel model(params);
    const PathKinematics k = model.calcPathKinematics(0.0, 0.0);
    EXPECT_NEAR(k.length, params.geometry.mtuRestLength, 1e-12);
    EXPECT_NEAR(k.momentArm, 0.0407, 1e-4);
    const double h = params.geometry.originHeight();
    const double d = params.geometry.insertionPosterior;
    EXPECT_NEAR(k.momentArm, h * d / params.geometry.mtuRestLength, 1e-12);
    EXPECT_NEAR(model.getOriginHeight(), 0.3637, 1e-4);
    EXPECT_DOUBLE_EQ(model.getOriginHeight(), h);
    EXPECT_DOUBLE_EQ(model.getInsertionPosterior(), d);
}

TEST(ModelAnkleGeometry, DorsiflexionLengthensThePath) {
    const AnkleModel model(baselineParams());
    const double rest = model.calcPathKinematics(0.0, 0.0).length;
    EXPECT_GT(model.calcPathKinematics(10 * kDeg, 0.0).length, rest);
    EXPECT_LT(model.calcPathKinematics(-10 * kDeg, 0.0).length, rest);
    for (double angle : anglesMinus30To30())
        EXPECT_GT(model.calcPathKinematics(angle, 0.0).momentArm, 0.0);
}

TEST(ModelAnkleGeometry, DorsiflexionLowersTheHeelAndRaisesTheToes) {
    const AnkleModel model(baselineParams());
    const AnkleModelSimbody& simbody = model.getSimbody();
    SimTK::State state = simbody.getDefaultState();
    simbody.getFoot().setOneQ(state, 0, 10 * kDeg);
    simbody.getSystem().realize(state, SimTK::Stage::Position);
    const SimTK::Vec3 heel =
        simbody.getFoot().findStationLocationInGround(state, simbody.getInsertionInFoot());
    const SimTK::Vec3 toes = simbody.getFoot().findStationLocationInGround(
        state, SimTK::Vec3(model.getFootLength(), 0, 0));
    EXPECT_LT(heel[1], 0.0);
    EXPECT_LT(heel[0], 0.0);
    EXPECT_GT(toes[1], 0.0);
    EXPECT_GT(toes[0], 0.0);
}

TEST(ModelAnkleKinematics, MomentArmIsTheDerivativeOfLength) {
    const AnkleModel model(baselineParams());
    const double step = 1e-6;
    for (double angle : {-25 * kDeg, -5 * kDeg, 0.0, 12 * kDeg, 28 * kDeg}) {
        const double derivative = (model.calcPathKinematics(angle + step, 0.0).length -
                                   model.calcPathKinematics(angle - step, 0.0).length) /
                                  (2 * step);
        EXPECT_NEAR(model.calcPathKinematics(angle, 0.0).momentArm, derivative, 1e-9);
    }
}

TEST(ModelAnkleKinematics, LengtheningVelocityIsMomentArmTimesAngularVelocity) {
    const AnkleModel model(baselineParams());
    for (double angle : {-20 * kDeg, 0.0, 15 * kDeg})
        for (double omega : {-6.0, -0.5, 0.25, 1.0, 4.0}) {
            const PathKinematics k = model.calcPathKinematics(angle, omega);
            EXPECT_NEAR(k.lengtheningVelocity, k.momentArm * omega, 1e-12)
                << "θ = " << angle / kDeg << "°, ω = " << omega;
            EXPECT_NEAR(k.momentArm, closedFormMomentArm(model.getParams().geometry, angle), 1e-12);
        }
    // dorsiflexing (ω > 0) lengthens
    EXPECT_GT(model.calcPathKinematics(0.0, 1.0).lengtheningVelocity, 0.0);
}

TEST(ModelAnkleInertia, MatchesTheTableFractions) {
    const AnkleModel model(baselineParams());
    // Winter (2009) Table 4.1 fractions of models/baseline.json, by hand.
    const double shankMass = 0.0465 * 70.0;            // 3.255 kg
    const double shankComHeight = (1 - 0.433) * 0.40;  // 0.2268 m above the ankle
    const double shankInertia = shankMass * std::pow(0.302 * 0.40, 2);
    const double footLength = 0.152 * 1.70;    // 0.2584 m
    const double footMass = 0.0145 * 70.0;     // 1.015 kg
    const double footCom = 0.50 * footLength;  // 0.1292 m
    const double footInertia = footMass * std::pow(0.475 * footLength, 2);
    const double footInertiaAnkle = footInertia + footMass * footCom * footCom;  // ≈ 0.03223

    EXPECT_NEAR(model.getShankLength(), 0.40, 1e-15);
    EXPECT_NEAR(model.getShankMass(), shankMass, 1e-12);
    EXPECT_NEAR(model.getShankComHeight(), shankComHeight, 1e-12);
    EXPECT_NEAR(model.getShankInertiaAboutCom(), shankInertia, 1e-12);
    EXPECT_NEAR(model.getFootLength(), footLength, 1e-12);
    EXPECT_NEAR(model.getFootMass(), footMass, 1e-12);
    EXPECT_NEAR(model.getFootComAnterior(), footCom, 1e-12);
    EXPECT_NEAR(model.getFootInertiaAboutCom(), footInertia, 1e-12);
    EXPECT_NEAR(model.getFootInertiaAboutAnkle(), footInertiaAnkle, 1e-12);
    EXPECT_NEAR(model.getFootInertiaAboutAnkle(), 0.03223, 1e-5);

    // Simbody's view: the 1×1 mass matrix is the foot's inertia about the pin, at any θ, and the
    // COMs sit where the table puts them.
    const AnkleModelSimbody& simbody = model.getSimbody();
    SimTK::State state = simbody.getDefaultState();
    for (double angle : {0.0, 20 * kDeg}) {
        simbody.getFoot().setOneQ(state, 0, angle);
        simbody.getSystem().realize(state, SimTK::Stage::Position);
        SimTK::Matrix massMatrix;
        simbody.getMatter().calcM(state, massMatrix);
        ASSERT_EQ(massMatrix.nrow(), 1);
        EXPECT_NEAR(massMatrix(0, 0), footInertiaAnkle, 1e-12);
    }
    simbody.getFoot().setOneQ(state, 0, 0.0);
    simbody.getSystem().realize(state, SimTK::Stage::Position);
    const SimTK::Vec3 footComInGround = simbody.getFoot().findMassCenterLocationInGround(state);
    const SimTK::Vec3 shankComInGround = simbody.getShank().findMassCenterLocationInGround(state);
    EXPECT_NEAR((footComInGround - SimTK::Vec3(footCom, 0, 0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((shankComInGround - SimTK::Vec3(0, shankComHeight, 0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR(simbody.getFoot().getBodyMass(state), footMass, 1e-12);
    EXPECT_NEAR(simbody.getShank().getBodyMass(state), shankMass, 1e-12);
}

TEST(ModelAnkleParams, RejectsNonsensicalValuesNamingTheKey) {
    ModelParams p = baselineParams();
    p.geometry.insertionPosterior = p.geometry.mtuRestLength;
    expectRejected(p, "geometry.insertion_posterior_m");

    p = baselineParams();
    p.geometry.insertionPosterior = 0.5;
    expectRejected(p, "geometry.insertion_posterior_m");

    p = baselineParams();
    p.geometry.insertionPosterior = -0.041;
    expectRejected(p, "geometry.insertion_posterior_m");

    p = baselineParams();
    p.geometry.mtuRestLength = 0.45;  // origin above the knee
    expectRejected(p, "geometry.mtu_rest_length_m");

    p = baselineParams();
    p.body.mass = 0.0;
    expectRejected(p, "body.mass_kg");

    p = baselineParams();
    p.body.footGyrationFraction = std::numeric_limits<double>::quiet_NaN();
    expectRejected(p, "body.foot_gyration_fraction");

    p = baselineParams();
    p.body.shankComFraction = 1.2;
    expectRejected(p, "body.shank_com_fraction_from_knee");
}

TEST(ModelAnkleGeometry, RejectsNonFiniteAngles) {
    const AnkleModel model(baselineParams());
    EXPECT_THROW(calcGeometry(model, {0.0, std::numeric_limits<double>::quiet_NaN()}), InputError);
    EXPECT_TRUE(calcGeometry(model, {}).length.empty());
}

TEST(ModelAnkleSimbody, KeepsWorkingAfterAForceElementIsAdded) {
    AnkleModel model(baselineParams());
    AnkleModelSimbody& simbody = model.updSimbody();
    const SimTK::State before = simbody.getDefaultState();
    SimTK::Force::MobilityLinearSpring(simbody.updForces(), simbody.getFoot(),
                                       SimTK::MobilizerQIndex(0), 100.0, 0.0);
    EXPECT_FALSE(simbody.getSystem().systemTopologyHasBeenRealized());
    // the model re-realizes topology by itself
    const PathKinematics k = model.calcPathKinematics(10 * kDeg, 2.0);
    EXPECT_NEAR(k.length, closedFormLength(model.getParams().geometry, 10 * kDeg), 1e-12);
    EXPECT_NEAR(k.lengtheningVelocity, 2.0 * k.momentArm, 1e-12);
    EXPECT_NE(simbody.getDefaultState().getSystemTopologyStageVersion(),
              before.getSystemTopologyStageVersion());
    EXPECT_NEAR(calcGeometry(model, {0.0}).length[0], model.getParams().geometry.mtuRestLength,
                1e-12);
    // and the force element is live in the refreshed state
    SimTK::State state = simbody.getDefaultState();
    simbody.getFoot().setOneQ(state, 0, 0.1);
    simbody.getSystem().realize(state, SimTK::Stage::Acceleration);
    EXPECT_NEAR(simbody.getFoot().getOneUDot(state, 0),
                -100.0 * 0.1 / model.getFootInertiaAboutAnkle(), 1e-9);
}

TEST(ModelAnkleFile, BaselineFileGivesTheHandTypedModel) {
    const ModelParams file =
        loadModelFile(std::string(EXOTENDON_SOURCE_DIR) + "/models/baseline.json");
    const ModelParams hand = baselineParams();
    const AnkleModel fromFile(file);
    const AnkleModel fromHand(hand);
    EXPECT_EQ(file.geometry.mtuRestLength, hand.geometry.mtuRestLength);
    EXPECT_EQ(file.geometry.insertionPosterior, hand.geometry.insertionPosterior);
    EXPECT_EQ(fromFile.getFootInertiaAboutAnkle(), fromHand.getFootInertiaAboutAnkle());
    EXPECT_EQ(fromFile.getShankInertiaAboutCom(), fromHand.getShankInertiaAboutCom());
    EXPECT_EQ(fromFile.getShankComHeight(), fromHand.getShankComHeight());
    EXPECT_EQ(fromFile.getFootComAnterior(), fromHand.getFootComAnterior());
    EXPECT_EQ(fromFile.getFootMass(), fromHand.getFootMass());
    EXPECT_EQ(fromFile.getShankMass(), fromHand.getShankMass());
    const std::vector<double> angle = anglesMinus30To30();
    EXPECT_EQ(calcGeometry(fromFile, angle).momentArm, calcGeometry(fromHand, angle).momentArm);
}

TEST(ModelAnkleSimbody, IsMovable) {
    AnkleModel a(baselineParams());
    AnkleModel b(std::move(a));
    EXPECT_NEAR(b.calcPathKinematics(0.0, 0.0).length, 0.366, 1e-12);
    AnkleModel c(baselineParams());
    c = std::move(b);
    EXPECT_NEAR(calcGeometry(c, {0.0}).length[0], 0.366, 1e-12);
}

}  // namespace
}  // namespace exotendon
