// The lumped dorsiflexor of §12 (its path, its replay, its price as compensation), the metabolic
// model choice, the whole-body estimate and the stiffness grid in device units (§5).
#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Muscle.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/inverse/DorsiflexorDemand.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/AnkleModelSimbody.h"
#include "exotendon/model/Geometry.h"
#include "exotendon/sweep/Sweep.h"
#include "support/Paths.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

constexpr double kDeg = M_PI / 180;

ModelParams calibratedModel() {
    return loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
}

SweepOptions options(std::vector<double> fractions) {
    SweepOptions o;
    o.stiffnessFractions = std::move(fractions);
    o.clutch.prominenceThreshold = 1 * kDeg;
    o.keepSeries = true;
    return o;
}

TEST(DorsiflexorGeometry, SimbodyPathEqualsClosedForm) {
    const ModelParams p = test::baselineParams();
    const AnkleModel model(p);
    std::vector<double> angle;
    for (int i = -60; i <= 60; ++i) angle.push_back(0.5 * i * kDeg);
    const Geometry g = calcDorsiflexorGeometry(model, angle);
    ASSERT_EQ(g.length.size(), angle.size());
    const double h = std::sqrt(0.36608 * 0.36608 - 0.04 * 0.04), d = 0.04;
    for (std::size_t i = 0; i < angle.size(); ++i) {
        // law of cosines with the insertion (d cos θ, d sin θ) and the origin (0, h)
        const double l = std::sqrt(h * h + d * d - 2 * h * d * std::sin(angle[i]));
        EXPECT_NEAR(g.length[i], l, 1e-12) << angle[i] / kDeg;
        EXPECT_NEAR(g.momentArm[i], h * d * std::cos(angle[i]) / l, 1e-12) << angle[i] / kDeg;
        EXPECT_NEAR(g.length[i], closedFormDorsiflexorLength(p.dorsiflexor, angle[i]), 1e-12);
        EXPECT_NEAR(g.momentArm[i], closedFormDorsiflexorMomentArm(p.dorsiflexor, angle[i]), 1e-12);
    }
    // the moment arm is −dL/dθ (central difference of the Simbody lengths)
    for (std::size_t i = 1; i + 1 < angle.size(); ++i)
        EXPECT_NEAR(g.momentArm[i], -(g.length[i + 1] - g.length[i - 1]) / (1.0 * kDeg), 1e-6);
}

TEST(DorsiflexorGeometry, MomentArmSignAndValueAtZero) {
    const ModelParams p = test::baselineParams();
    const AnkleModel model(p);
    const Geometry g = calcDorsiflexorGeometry(model, {0.0, 10 * kDeg, -10 * kDeg});
    EXPECT_NEAR(g.length[0], 0.36608, 1e-12);  // L_DF0
    // r_DF(0) = h·d/L_DF0 = 0.363891·0.04/0.36608 = 0.039761 m, positive
    EXPECT_GT(g.momentArm[0], 0.0);
    EXPECT_NEAR(g.momentArm[0], std::sqrt(0.36608 * 0.36608 - 0.0016) * 0.04 / 0.36608, 1e-12);
    EXPECT_NEAR(g.momentArm[0], 0.03976, 1e-5);
    EXPECT_LT(g.length[1], g.length[0]);  // dorsiflexion shortens it
    EXPECT_GT(g.length[2], g.length[0]);
    // the stations: on the shank axis, and anterior of the ankle at the joint's height
    EXPECT_NEAR(model.getSimbody().getDorsiflexorOriginInShank()[1],
                std::sqrt(0.36608 * 0.36608 - 0.0016), 1e-15);
    EXPECT_EQ(model.getSimbody().getDorsiflexorInsertionInFoot()[0], 0.04);
}

TEST(DorsiflexorGeometry, AModelWithoutOneRefusesNamingTheBlock) {
    ModelParams p = test::baselineParams();
    p.hasDorsiflexor = false;
    const AnkleModel model(p);
    try {
        calcDorsiflexorGeometry(model, {0.0});
        FAIL() << "no error";
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.key(), "dorsiflexor");
    }
    // and a sweep priced by the muscle says which model lacks it
    SweepOptions o = options({0, 0.5});
    o.compensation = Compensation::Muscle;
    EXPECT_THROW(runSweep(model, p, {test::defaultStride()}, o), InputError);
}

TEST(DorsiflexorReplay, IdentitiesOfForceAndLength) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    const Stride stride = test::defaultStride();
    Warnings w;
    const PreparedStride prepared = prepareStride(model, p.muscle, stride, options({}).clutch, w);
    const Geometry g = calcDorsiflexorGeometry(model, stride.angle);
    const MuscleParams& m = p.dorsiflexor.muscle;
    for (double kFrac : {0.0, 0.6, 1.2}) {
        const StrideSeries pf = prepared.replay.run(kFrac * p.muscle.tendonStiffness);
        const StrideSeries df =
            replayDorsiflexor(p.dorsiflexor, stride, pf, g.length, g.momentArm, prepared.clutch());
        ASSERT_EQ(df.size(), stride.size());
        std::size_t checked = 0;
        for (std::size_t i = 0; i < df.size(); ++i) {
            const double demand = std::max(0.0, -stride.pfMoment[i]) + pf.dfMomentMtu[i];
            EXPECT_NEAR(df.pfMomentTotal[i], demand, 1e-12 * (1 + demand));
            EXPECT_EQ(df.momentArm[i], g.momentArm[i]);
            // length: L_CE + L_SEE = L_DF; force: F_MTU = K_SEE,DF·(L_SEE − L_SEE0)
            EXPECT_NEAR(df.fascicleLength[i] + df.tendonLength[i], g.length[i], 1e-12);
            EXPECT_NEAR(df.mtuForce[i], tendonForce(m, df.tendonLength[i]),
                        1e-9 * (1 + df.mtuForce[i]));
            if (df.passiveExcess[i] == 0 && df.forceDeficit[i] == 0) {
                // the unit carries the demand: r_DF·F_MTU = m_DF_total
                EXPECT_NEAR(df.momentArm[i] * df.mtuForce[i], demand, 1e-9 * (1 + demand));
                if (df.activation[i] > 0) {
                    ++checked;
                    EXPECT_NEAR(contractileForce(m, df.activation[i], df.fascicleLength[i],
                                                 df.fascicleVelocity[i]),
                                df.mtuForce[i], 1e-9 * df.mtuForce[i]);
                }
            }
        }
        EXPECT_GT(checked, df.size() / 20) << kFrac;  // the dorsiflexors work in swing
    }
}

TEST(DorsiflexorCompensation, MuscleAtZeroStiffnessCostsNothingAndRisesWithTheMoment) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    SweepOptions o = options({0, 0.4, 0.8, 1.2, 1.6});
    o.compensation = Compensation::Muscle;
    const SweepResult r = runSweep(model, p, {test::defaultStride()}, o);
    const std::vector<StrideSummary>& s = r.strides[0].summaries;
    ASSERT_EQ(s.size(), 5u);
    EXPECT_EQ(s[0].wCompMuscle, 0.0);
    EXPECT_EQ(s[0].wComp, 0.0);
    EXPECT_EQ(s[0].intDfMomentMtu, 0.0);
    EXPECT_GT(s[0].dfWMetNoExo, 0.0);  // the dorsiflexors' own cost of unassisted walking
    EXPECT_EQ(s[0].dfWMetNoExo, s[0].dfWMet);
    // the grid reaches compensation, and its price rises with the compensatory moment
    EXPECT_GT(s.back().intDfMomentMtu, 0.0);
    for (std::size_t j = 1; j < s.size(); ++j) {
        EXPECT_EQ(s[j].wComp, s[j].wCompMuscle);
        EXPECT_EQ(s[j].wCompMuscle, s[j].dfWMet - s[0].dfWMet);
        EXPECT_NEAR(s[j].wTotal, s[j].wMet + s[j].wCompMuscle, 1e-12);
        EXPECT_GE(s[j].intDfMomentMtu, s[j - 1].intDfMomentMtu);
        if (s[j].intDfMomentMtu > s[j - 1].intDfMomentMtu) {
            EXPECT_GT(s[j].wCompMuscle, s[j - 1].wCompMuscle) << j;
            EXPECT_GT(s[j].dfIntActivation, s[j - 1].dfIntActivation) << j;
        }
        EXPECT_GE(s[j].dfIntMoment, s[0].dfIntMoment);
    }
    // both prices are reported whichever drives W_total
    EXPECT_GT(s.back().wCompConstant, 0.0);
    EXPECT_NEAR(s.back().wCompConstant, r.strides[0].compensationCost * s.back().intDfMomentMtu,
                1e-12 * s.back().wCompConstant);
}

TEST(DorsiflexorCompensation, ConstantIsTheDefaultAndKeepsThePapersPrice) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    const SweepResult r = runSweep(model, p, {test::defaultStride()}, options({0, 0.8, 1.6}));
    EXPECT_EQ(r.compensation, Compensation::Constant);
    EXPECT_EQ(r.metabolics, MetabolicModel::MinettiAlexander);
    for (const StrideSummary& s : r.strides[0].summaries) {
        EXPECT_EQ(s.wComp, s.wCompConstant);
        EXPECT_EQ(s.wMet, s.wMetModel[MetabolicModel::MinettiAlexander.index()]);
        EXPECT_EQ(s.wTotal, s.wMet + s.wComp);
        EXPECT_GT(s.dfWMet, 0.0);  // the dorsiflexor is replayed and reported anyway
    }
}

TEST(MetabolicChoice, TheChosenModelDrivesCostAndCompensationCoefficient) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    for (MetabolicModel m : metabolicModels()) {
        SweepOptions o = options({0, 0.5, 1});
        o.metabolics = m;
        const SweepResult r = runSweep(model, p, {test::defaultStride()}, o);
        const StrideSummary& noExo = r.strides[0].summaries[0];
        const double chosen = noExo.wMetModel[m.index()];
        EXPECT_EQ(noExo.wMet, chosen) << metabolicModelName(m);
        EXPECT_NEAR(r.strides[0].compensationCost, chosen / noExo.intPfMomentMtu, 1e-12)
            << metabolicModelName(m);
        // every model is reported, and they differ
        EXPECT_GT(noExo.wMetModel[MetabolicModel::Umberger2010.index()], 0.0);
        EXPECT_GT(noExo.wMetModel[MetabolicModel::Bhargava2004.index()], 0.0);
        EXPECT_NE(noExo.wMetModel[MetabolicModel::Umberger2010.index()],
                  noExo.wMetModel[MetabolicModel::Bhargava2004.index()]);
        EXPECT_NE(noExo.wMetModel[MetabolicModel::Umberger2010.index()],
                  noExo.wMetModel[MetabolicModel::MinettiAlexander.index()]);
        for (const StrideSummary& s : r.strides[0].summaries)
            EXPECT_EQ(s.wTotal, s.wMet + s.wComp) << metabolicModelName(m);
    }
}

TEST(WholeBodyEstimate, ShareTimesTheRelativeChange) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    for (double share : {0.27, 0.5}) {
        SweepOptions o = options({0, 0.3, 0.6});
        o.pfShare = share;
        const SweepResult r = runSweep(model, p, {test::defaultStride()}, o);
        const std::vector<StrideSummary>& s = r.strides[0].summaries;
        EXPECT_EQ(s[0].wholeBodyChange, 0.0);
        for (const StrideSummary& x : s)
            EXPECT_NEAR(x.wholeBodyChange, share * (x.wTotal / s[0].wTotal - 1), 1e-15);
        EXPECT_LT(s[1].wholeBodyChange, 0.0);  // the exo saves at 0.3 K_SEE
        // the mean row and its normalisation keep it as it is
        EXPECT_NEAR(r.statistics[1].mean.wholeBodyChange, s[1].wholeBodyChange, 1e-15);
        EXPECT_EQ(r.normalized[1].wholeBodyChange, r.statistics[1].mean.wholeBodyChange);
    }
    SweepOptions bad = options({0, 0.5});
    bad.pfShare = 1.5;
    EXPECT_THROW(runSweep(model, p, {test::defaultStride()}, bad), InputError);
}

// The same rows from the N·m/rad grid as from the fraction grid at equal stiffnesses.
void expectSameRows(const SweepResult& a, const SweepResult& b) {
    ASSERT_EQ(a.kFractions.size(), b.kFractions.size());
    ASSERT_EQ(a.strides.size(), b.strides.size());
    for (std::size_t j = 0; j < a.kFractions.size(); ++j) {
        EXPECT_NEAR(a.kFractions[j], b.kFractions[j], 1e-12 * (1 + a.kFractions[j]));
        for (const SummaryField& member : strideSummaryFields()) {
            const std::string& name = member.name;
            const double x = member(a.statistics[j].mean), y = member(b.statistics[j].mean);
            EXPECT_NEAR(x, y, 1e-7 * (1 + std::abs(x))) << name << " at row " << j;
        }
    }
}

TEST(StiffnessInDeviceUnits, RotationalGridGivesTheFractionGridsRows) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    const std::vector<Stride> strides = {test::defaultStride()};
    const SweepResult byFraction = runSweep(model, p, strides, options({0, 0.25, 0.5, 0.75}));
    const double perFraction =
        p.muscle.tendonStiffness * byFraction.meanMomentArm * byFraction.meanMomentArm;
    SweepOptions o = options({});
    for (double k : {0.0, 0.25, 0.5, 0.75}) o.stiffnessRotational.push_back(k * perFraction);
    const SweepResult byRotation = runSweep(model, p, strides, o);
    expectSameRows(byFraction, byRotation);
    // one stride: the k_rot column is the requested value
    for (std::size_t j = 0; j < byRotation.kFractions.size(); ++j)
        EXPECT_NEAR(byRotation.statistics[j].mean.kRotational, o.stiffnessRotational[j],
                    1e-9 * (1 + o.stiffnessRotational[j]));
    // 180 N·m/rad (Collins et al. 2015's best) is k = 180/(K_SEE·r̄²)
    SweepOptions one = options({});
    one.stiffnessRotational = {180};
    const SweepResult r180 = runSweep(model, p, strides, one);
    ASSERT_EQ(r180.kFractions.size(), 2u);  // 0 added
    EXPECT_NEAR(r180.kFractions[1], 180 / perFraction, 1e-12);
    SweepOptions negative = options({});
    negative.stiffnessRotational = {-5};
    EXPECT_THROW(runSweep(model, p, strides, negative), InputError);
}

TEST(StiffnessInDeviceUnits, SeveralStridesConvertWithTheMeanMomentArm) {
    // the Rajagopal trial's gait cycle of OpenSim's Moco examples (0.48-1.61 s; the files hold
    // no complete right stride) cut in two: two "strides" whose time-mean moment arms differ
    const Trial trial =
        loadTrial(test::rajagopal("coordinates.sto"), test::rajagopal("id_walk.sto"), {});
    Warnings w;
    const std::vector<Stride> strides = cutStrides(trial, {0.48, 1.04, 1.61}, 0, w);
    ASSERT_EQ(strides.size(), 2u);
    const ModelParams p = test::baselineParams();
    const AnkleModel model(p);
    const SweepResult byFraction = runSweep(model, p, strides, options({0, 0.3, 0.6}));
    ASSERT_NE(byFraction.strides[0].meanMomentArm, byFraction.strides[1].meanMomentArm);
    const double rBar =
        0.5 * (byFraction.strides[0].meanMomentArm + byFraction.strides[1].meanMomentArm);
    EXPECT_NEAR(byFraction.meanMomentArm, rBar, 1e-15);
    SweepOptions o = options({});
    for (double k : {0.0, 0.3, 0.6})
        o.stiffnessRotational.push_back(k * p.muscle.tendonStiffness * rBar * rBar);
    const SweepResult byRotation = runSweep(model, p, strides, o);
    expectSameRows(byFraction, byRotation);
}

}  // namespace
}  // namespace exotendon

namespace exotendon {
namespace {
TEST(Section12Columns, TheSummariesOnlySweepGivesTheSameSection7Rows) {
    const ModelParams p = calibratedModel();
    const AnkleModel model(p);
    SweepOptions full = options({0, 0.4, 0.8});
    full.keepSeries = false;
    SweepOptions fast = full;
    fast.section12 = false;
    const SweepResult a = runSweep(model, p, {test::defaultStride()}, full);
    const SweepResult b = runSweep(model, p, {test::defaultStride()}, fast);
    for (std::size_t j = 0; j < a.kFractions.size(); ++j)
        for (const SummaryField& member : strideSummaryFields()) {
            const std::string& name = member.name;
            const double x = member(a.strides[0].summaries[j]);
            const double y = member(b.strides[0].summaries[j]);
            if (member.section12)
                EXPECT_EQ(y, 0.0) << name;
            else
                EXPECT_NEAR(x, y, 1e-12 * std::max(std::abs(x), std::abs(y))) << name << " " << j;
        }
    fast.metabolics = MetabolicModel::Bhargava2004;
    EXPECT_THROW(runSweep(model, p, {test::defaultStride()}, fast), SettingError);
}
}  // namespace
}  // namespace exotendon
