#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/energetics/BaselineConditions.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/energetics/SweepStatistics.h"
#include "support/TestParams.h"

namespace exotendon {
namespace {

// A 4-sample periodic series with simple numbers (period 1 s, dt = 0.25 s).
StrideSeries tinySeries() {
    StrideSeries s;
    s.time = {0, 0.25, 0.5, 0.75};
    s.periodic = true;
    s.period = 1.0;
    s.exoStiffness = 1000;
    const std::size_t n = 4;
    for (auto* v : {&s.angle,
                    &s.pfMomentTotal,
                    &s.dfMomentData,
                    &s.exoMoment,
                    &s.pfMomentMtu,
                    &s.dfMomentMtu,
                    &s.momentArm,
                    &s.mtuLength,
                    &s.tendonLength,
                    &s.fascicleLength,
                    &s.mtuVelocity,
                    &s.tendonVelocity,
                    &s.fascicleVelocity,
                    &s.exoEngaged,
                    &s.exoForce,
                    &s.mtuForce,
                    &s.passiveForce,
                    &s.activeForce,
                    &s.forceLength,
                    &s.forceVelocity,
                    &s.activation,
                    &s.passiveExcess,
                    &s.forceDeficit,
                    &s.mtuPower,
                    &s.fasciclePower,
                    &s.tendonPower,
                    &s.exoPower,
                    &s.metabolicPower,
                    &s.pfMomentDemand,
                    &s.passiveExcessMoment})
        v->assign(n, 0.0);
    s.mtuForce = {100, 300, 200, 0};
    s.exoForce = {0, 50, 10, 0};
    s.activeForce = {90, 310, 180, 0};
    s.passiveForce = {10, 0, 20, 5};
    s.fascicleLength = {0.039528, 0.041, 0.040, 0.038};
    s.activation = {0.1, 0.5, 0.3, 0.0};
    s.mtuPower = {10, -20, 30, 0};
    s.fasciclePower = {-5, 5, 5, -5};
    s.exoPower = {0, 4, -4, 0};
    s.metabolicPower = {20, 60, 40, 0};
    s.pfMomentMtu = {4, 12, 8, 0};
    s.dfMomentMtu = {0, 0, 2, 2};
    s.forceDeficit = {0, 7, 0, 0};
    s.passiveExcess = {0, 0, 0, 5};
    s.passiveExcessMoment = {0, 0, 0, 0.2};
    return s;
}

TEST(Energetics, SummaryByHand) {
    const MuscleParams p = test::baselineParams().muscle;
    const StrideSeries s = tinySeries();
    // C = 2 J/(N·m·s); r̄ = 0.04 m.
    const StrideSummary r = summarizeStride(s, p, 0.5, 0.04, 2.0, 70.0, 1.25);
    EXPECT_DOUBLE_EQ(r.kRotational, 1000 * 0.04 * 0.04);
    EXPECT_DOUBLE_EQ(r.peakTotalForce, 350);
    EXPECT_DOUBLE_EQ(r.peakExoForce, 50);
    EXPECT_DOUBLE_EQ(r.peakActiveForce, 310);
    EXPECT_DOUBLE_EQ(r.peakPassiveForce, 20);
    EXPECT_DOUBLE_EQ(r.maxFascicleStrain, 0.041 / 0.039528);
    // Closed trapezoid with dt = 0.25 equals 0.25·Σ: ∫a = 0.25·0.9
    EXPECT_DOUBLE_EQ(r.intActivation, 0.25 * 0.9);
    EXPECT_DOUBLE_EQ(r.wPosMtu, 0.25 * 40);
    EXPECT_DOUBLE_EQ(r.wNegMtu, -0.25 * 20);
    EXPECT_DOUBLE_EQ(r.wPosCe, 0.25 * 10);
    EXPECT_DOUBLE_EQ(r.wPosExo, 1.0);
    EXPECT_DOUBLE_EQ(r.wNegExo, -1.0);
    EXPECT_DOUBLE_EQ(r.wMet, 0.25 * 120);
    EXPECT_DOUBLE_EQ(r.intPfMomentMtu, 0.25 * 24);
    EXPECT_DOUBLE_EQ(r.intDfMomentMtu, 0.25 * 4);
    EXPECT_DOUBLE_EQ(r.wComp, 2.0 * 0.25 * 4);
    EXPECT_DOUBLE_EQ(r.wTotal, 30 + 2);
    EXPECT_EQ(r.nInfeasible, 1);
    EXPECT_DOUBLE_EQ(r.infeasibleDuration, 0.25);
    EXPECT_EQ(r.nPassiveExcess, 1);
    EXPECT_DOUBLE_EQ(r.maxPassiveExcess, 5);
    EXPECT_DOUBLE_EQ(r.maxPassiveExcessMoment, 0.2);
    EXPECT_DOUBLE_EQ(r.intPassiveExcessMoment, 0.25 * 0.2);
    EXPECT_DOUBLE_EQ(r.maxForceDeficit, 7);
    EXPECT_DOUBLE_EQ(r.metPower, 32);
    EXPECT_DOUBLE_EQ(r.metPowerPerKg, 32 / 70.0);
    EXPECT_DOUBLE_EQ(r.costOfTransport, 32 / (70 * 1.25));
    EXPECT_DOUBLE_EQ(compensationCostOf(r), 30 / 6.0);
}

TEST(Energetics, NonUniformOpenSeriesIntegratesByTrapezoid) {
    // §7: W_met = ∫P_met dt by the trapezoid rule; a stride that is not periodic is not closed.
    // On a non-uniform grid with non-zero ends the trapezoid differs from left and right
    // rectangles and from a closed sum: intervals 0.1, 0.2, 0.3 s,
    //   W_met = 0.1·(20+60)/2 + 0.2·(60+40)/2 + 0.3·(40+10)/2 = 4 + 10 + 7.5 = 21.5 J
    //   (left rectangles 26 J, right 17 J).
    const MuscleParams p = test::baselineParams().muscle;
    StrideSeries s = tinySeries();
    s.time = {0, 0.1, 0.3, 0.6};
    s.periodic = false;
    s.period = 0.6;
    s.metabolicPower = {20, 60, 40, 10};
    s.activation = {0.2, 0.6, 0.4, 0.1};  // ∫a = 0.04 + 0.1 + 0.075
    s.mtuPower = {10, -20, 30, 5};  // W⁺ = 0.1·5 + 0.2·15 + 0.3·17.5; W⁻ = −0.1·10 − 0.2·10
    s.pfMomentMtu = {4, 12, 8, 2};
    s.dfMomentMtu = {1, 0, 2, 3};
    const StrideSummary r = summarizeStride(s, p, 0.5, 0.04, 2.0, 70.0, 1.25);
    EXPECT_NEAR(r.wMet, 21.5, 1e-12);
    EXPECT_NEAR(r.intActivation, 0.215, 1e-12);
    EXPECT_NEAR(r.wPosMtu, 0.5 + 3 + 5.25, 1e-12);
    EXPECT_NEAR(r.wNegMtu, -3.0, 1e-12);
    EXPECT_NEAR(r.intPfMomentMtu, 0.8 + 2 + 1.5, 1e-12);
    EXPECT_NEAR(r.intDfMomentMtu, 0.05 + 0.2 + 0.75, 1e-12);
    EXPECT_NEAR(r.wComp, 2.0 * 1.0, 1e-12);
    EXPECT_NEAR(r.wTotal, 23.5, 1e-12);
    EXPECT_NEAR(r.metPower, 23.5 / 0.6, 1e-12);
    EXPECT_NEAR(compensationCostOf(r), 21.5 / 4.3, 1e-12);
    // Each flagged sample owns half of each neighbouring interval, none beyond an open end:
    // the deficit at sample 1 lasts (0.1 + 0.2)/2, the passive excess at the last (0.3 + 0)/2.
    EXPECT_NEAR(r.infeasibleDuration, 0.15, 1e-12);
    EXPECT_NEAR(r.passiveExcessDuration, 0.15, 1e-12);
}

TEST(Energetics, StatisticsAndNormalisation) {
    StrideSummary a, b;
    a.wTotal = 10, b.wTotal = 14;
    a.kFraction = b.kFraction = 0.3;
    const SummaryStatistics st = summarizeStrides({a, b});
    EXPECT_EQ(st.strideCount, 2);
    EXPECT_DOUBLE_EQ(st.mean.wTotal, 12);
    EXPECT_DOUBLE_EQ(st.sd.wTotal, std::sqrt(8.0));
    EXPECT_DOUBLE_EQ(st.mean.kFraction, 0.3);
    StrideSummary base;
    base.wTotal = 20;
    const StrideSummary rel = normalizeTo(st.mean, base);
    EXPECT_DOUBLE_EQ(rel.wTotal, 0.6);
    EXPECT_DOUBLE_EQ(rel.kFraction, 0.3);    // stiffness columns are kept
    EXPECT_DOUBLE_EQ(rel.nInfeasible, 1.0);  // 0/0 → 1
    StrideSummary withExo = st.mean;
    withExo.wComp = 4, withExo.peakExoForce = 300;
    base.peakTotalForce = 3000;
    const StrideSummary relExo = normalizeTo(withExo, base);
    EXPECT_DOUBLE_EQ(relExo.wComp, 4.0 / 20);             // by W_total at K_EXO = 0
    EXPECT_DOUBLE_EQ(relExo.peakExoForce, 300.0 / 3000);  // by the peak total force
}

TEST(Energetics, SweetSpotParabolaFindsTheVertex) {
    // c(k) = 3(k − 0.37)² + 1 on a non-uniform grid: the parabola is exact.
    const std::vector<double> k = {0.0, 0.1, 0.25, 0.4, 0.6, 1.0};
    std::vector<double> c;
    for (double v : k) c.push_back(3 * (v - 0.37) * (v - 0.37) + 1);
    const SweetSpot s = findSweetSpot(k, c, c[0]);
    EXPECT_EQ(s.gridIndex, 3u);
    EXPECT_TRUE(s.refined);
    EXPECT_NEAR(s.refinedKFraction, 0.37, 1e-12);
    EXPECT_NEAR(s.refinedCost, 1.0, 1e-12);
    EXPECT_NEAR(s.refinedCostRelative, 1.0 / c[0], 1e-12);
    EXPECT_FALSE(s.atGridEdge);
    const SweetSpot edge = findSweetSpot({0, 0.5, 1}, {3, 2, 1}, 3);
    EXPECT_TRUE(edge.atGridEdge);
    EXPECT_FALSE(edge.refined);
    EXPECT_DOUBLE_EQ(edge.kFraction, 1.0);
}

TEST(EnergeticsBaseline, ConditionsByHand) {
    // §9 on six samples: the demand peaks at 100 N·m; stance ends at the last sample with at
    // least 5 % of it (sample 3, 4 N·m is below). The fascicle is at L_CE0 at most in stance and
    // beyond it only in swing (samples 4 and 5), which condition 1 does not judge.
    const double l0 = 0.04;
    StrideSeries s;
    s.time = {0, 0.1, 0.2, 0.3, 0.4, 0.5};
    s.pfMomentTotal = {10, 50, 100, 40, 4, 0};
    s.fascicleLength = {0.95 * l0, 0.98 * l0, 1.0 * l0, 0.99 * l0, 1.2 * l0, 1.1 * l0};
    s.passiveExcess = {0, 0, 3, 0, 0, 0};
    s.passiveExcessMoment = {0, 0, 0.12, 0, 0, 0};
    s.forceDeficit = {0, 5, 0, 0, 0, 0};
    BaselineConditions c = calcBaselineConditions(s, l0);
    EXPECT_DOUBLE_EQ(c.stanceEndTime, 0.3);
    EXPECT_DOUBLE_EQ(c.maxStanceStrain, 1.0);
    EXPECT_DOUBLE_EQ(c.maxStanceStrainTime, 0.2);
    EXPECT_TRUE(c.ascendingLimbMet());
    EXPECT_EQ(c.passiveExcessSamples, 1);
    EXPECT_DOUBLE_EQ(c.maxPassiveExcessMoment, 0.12);
    EXPECT_FALSE(c.noPassiveExcessMet());
    EXPECT_EQ(c.forceDeficitSamples, 1);
    EXPECT_DOUBLE_EQ(c.maxForceDeficit, 5);
    EXPECT_FALSE(c.feasibleMet());
    EXPECT_FALSE(c.met());
    const std::string broken = describeBrokenConditions(c);
    EXPECT_EQ(broken.find("fascicles reach"), std::string::npos) << broken;
    EXPECT_NE(broken.find("passive excess on 1 samples"), std::string::npos) << broken;
    EXPECT_NE(broken.find("force deficit on 1 samples"), std::string::npos) << broken;
    // Beyond L_CE0 in stance (sample 1) breaks condition 1; nothing else broken: met() is the
    // conjunction.
    s.fascicleLength[1] = 1.02 * l0;
    s.passiveExcess.assign(6, 0.0);
    s.forceDeficit.assign(6, 0.0);
    c = calcBaselineConditions(s, l0);
    EXPECT_DOUBLE_EQ(c.maxStanceStrain, 1.02);
    EXPECT_DOUBLE_EQ(c.maxStanceStrainTime, 0.1);
    EXPECT_FALSE(c.ascendingLimbMet());
    EXPECT_TRUE(c.noPassiveExcessMet() && c.feasibleMet());
    EXPECT_FALSE(c.met());
    EXPECT_NE(describeBrokenConditions(c).find("fascicles reach 1.020 L_CE0"), std::string::npos);
    s.fascicleLength[1] = 0.98 * l0;
    EXPECT_TRUE(calcBaselineConditions(s, l0).met());
    EXPECT_EQ(describeBrokenConditions(calcBaselineConditions(s, l0)), "");
}

}  // namespace
}  // namespace exotendon
