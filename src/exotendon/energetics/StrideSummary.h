#pragma once
/// @file
/// Per-stride energetics and summary values (§7) of one StrideSeries.
///
/// Work: W⁺ = ∫max(P, 0) dt and W⁻ = ∫min(P, 0) dt by the trapezoid rule (closed around the
/// cycle when periodic), for P = force × shortening velocity of the MTU, CE, SEE and EXO.
/// Metabolic: W_met = ∫P_met dt. Compensation: W_comp = C·∫m_DF_mtu dt, with the cost
/// coefficient C = W_met(K_EXO = 0) / ∫m_PF_mtu(K_EXO = 0) dt [J/(N·m·s)] of the same stride;
/// total W_total = W_met + W_comp.

#include <utility>
#include <vector>

#include "exotendon/core/ModelParams.h"
#include "exotendon/core/StrideSeries.h"

namespace exotendon {

/// One stride at one stiffness: the row of strides.csv.
struct StrideSummary {
    double kFraction = 0;          ///< K_EXO / K_SEE [-]
    double kExo = 0;               ///< K_EXO [N/m]
    double kRotational = 0;        ///< K_EXO·r̄², r̄ the time-mean moment arm [N·m/rad]
    double peakTotalForce = 0;     ///< max(F_MTU + F_EXO) [N]
    double peakExoForce = 0;       ///< max F_EXO [N]
    double peakActiveForce = 0;    ///< max a·F_max·f_L·f_V [N]
    double peakPassiveForce = 0;   ///< max F_PE [N]
    double maxFascicleStrain = 0;  ///< max L_CE/L_CE0 [-]
    double intActivation = 0;      ///< ∫a dt [s]
    double wPosMtu = 0, wPosCe = 0, wPosSee = 0, wPosExo = 0;  ///< positive work [J]
    double wNegMtu = 0, wNegCe = 0, wNegSee = 0, wNegExo = 0;  ///< negative work (≤ 0) [J]
    double wMet = 0;                                           ///< W_met [J]
    double wComp = 0;                                          ///< W_comp [J]
    double wTotal = 0;                                         ///< W_met + W_comp [J]
    double nInfeasible = 0;      ///< samples with a force deficit [samples]
    double nPassiveExcess = 0;   ///< samples with passive excess [samples]
    double intPfMomentMtu = 0;   ///< ∫m_PF_mtu dt [N·m·s]
    double intDfMomentMtu = 0;   ///< ∫m_DF_mtu dt [N·m·s]
    double metPower = 0;         ///< W_total / stride duration [W]
    double metPowerPerKg = 0;    ///< metPower / body mass [W/kg]
    double costOfTransport = 0;  ///< W_total / (mass·speed·duration) [J/(kg·m)], 0 if no speed
    double infeasibleDuration = 0;      ///< time with a force deficit [s]
    double passiveExcessDuration = 0;   ///< time with passive excess [s]
    double maxForceDeficit = 0;         ///< [N]
    double maxPassiveExcess = 0;        ///< peak passive excess force [N]
    double maxPassiveExcessMoment = 0;  ///< peak passive excess moment r·(F_MTU − demand) [N·m]
    double intPassiveExcessMoment = 0;  ///< ∫ passive excess moment dt [N·m·s]
    double strideDuration = 0;          ///< [s]
};

/// Names (with units, as written in summary.csv/strides.csv) and members of StrideSummary, in
/// output order: the columns the issue requires first, then the others.
const std::vector<std::pair<const char*, double StrideSummary::*>>& strideSummaryFields();

/// Summary of one stride at one stiffness. `compensationCost` is C [J/(N·m·s)] of the stride
/// (compensationCostOf its K_EXO = 0 summary; the W_met and ∫m_PF_mtu that C needs do not depend
/// on C, so the K_EXO = 0 condition is summarised once with any C, then again with its own).
/// `speed` [m/s] ≤ 0 means unknown.
StrideSummary summarizeStride(const StrideSeries& s, const MuscleParams& muscle, double kFraction,
                              double meanMomentArm, double compensationCost, double bodyMass,
                              double speed);

/// C = W_met / ∫m_PF_mtu dt of the K_EXO = 0 summary [J/(N·m·s)] (0 if the integral is 0).
double compensationCostOf(const StrideSummary& noExo);

}  // namespace exotendon
