#pragma once
/// @file
/// Per-stride energetics and summary values (§7) of one StrideSeries.
///
/// Work: W⁺ = ∫max(P, 0) dt and W⁻ = ∫min(P, 0) dt by the trapezoid rule (closed around the
/// cycle when periodic), for P = force × shortening velocity of the MTU, CE, SEE and EXO.
/// Metabolic: W_met = ∫P_met dt. Compensation: W_comp = C·∫m_DF_mtu dt, with the cost
/// coefficient C = W_met(K_EXO = 0) / ∫m_PF_mtu(K_EXO = 0) dt [J/(N·m·s)] of the same stride;
/// total W_total = W_met + W_comp.
///
/// §12: W_met of every metabolic model (core/Metabolics.h) is reported; one of them (W_met, the
/// `metabolics` argument) drives C, W_total and the sweet spot. With a modelled dorsiflexor
/// (addDorsiflexor) its own W_met,DF is reported, and applyCompensation prices the compensation
/// either by C (`constant`, §7) or as W_comp = W_met,DF(K_EXO) − W_met,DF(0) (`muscle`).

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "exotendon/core/Compensation.h"
#include "exotendon/core/Metabolics.h"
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
    // --- §12: every metabolic model, the dorsiflexor, the compensation choices
    /// W_met by each metabolic model, at its MetabolicModel::index() [J]
    std::array<double, kMaxMetabolicModels> wMetModel{};
    double wCompConstant = 0;  ///< C·∫m_DF_mtu dt [J]
    double wCompMuscle = 0;    ///< W_met,DF(K_EXO) − W_met,DF(0) [J] (0 without a DF)
    double dfWMet = 0;         ///< dorsiflexor W_met,DF, the chosen model [J]
    double dfWMetNoExo = 0;    ///< W_met,DF(0): the dorsiflexors' own cost [J]
    /// W_met,DF by each metabolic model, at its MetabolicModel::index() [J]
    std::array<double, kMaxMetabolicModels> dfWMetModel{};
    double dfIntActivation = 0;    ///< ∫a_DF dt [s]
    double dfPeakActivation = 0;   ///< max a_DF [-]
    double dfIntMoment = 0;        ///< ∫m_DF_total dt, the dorsiflexors' demand [N·m·s]
    double dfNInfeasible = 0;      ///< DF samples with a force deficit [samples]
    double dfMaxForceDeficit = 0;  ///< [N]
    double wholeBodyChange = 0;  ///< PF share × (W_total/W_total(0) − 1), whole-body estimate [-]
    // --- §13.4: wearing the device
    double wDevice = 0;  ///< W_dev, the device mass's cost (deviceMassWork), in W_total [J]
    // --- §13.2, §13.3: soleus + gastrocnemius (`--triceps split` only; 0 otherwise). With the
    // split, W_met is W_met,SOL + W_met,GAS and W_comp,knee is part of W_total.
    double lumpedWMet = 0;                      ///< the lumped unit's W_met, the chosen model [J]
    double solPeakForce = 0, gasPeakForce = 0;  ///< max F_MTU of each unit [N]
    double solMaxStrain = 0, gasMaxStrain = 0;  ///< max L_CE/L_CE0 [-]
    double solMinStrain = 0, gasMinStrain = 0;  ///< min L_CE/L_CE0 [-]
    double solMaxShortening = 0, gasMaxShortening = 0;    ///< max −v_CE [m/s]
    double solIntActivation = 0, gasIntActivation = 0;    ///< ∫a dt [s]
    double solPeakActivation = 0, gasPeakActivation = 0;  ///< max a [-]
    double solMeanActivation = 0, gasMeanActivation = 0;  ///< ∫a dt / stride duration [-]
    double solWPosMtu = 0, gasWPosMtu = 0;                ///< positive MTU work [J]
    double solWNegMtu = 0, gasWNegMtu = 0;                ///< negative MTU work (≤ 0) [J]
    double solWPosCe = 0, gasWPosCe = 0;                  ///< positive fascicle work [J]
    double solWNegCe = 0, gasWNegCe = 0;                  ///< negative fascicle work (≤ 0) [J]
    double solWMet = 0, gasWMet = 0;                      ///< each unit's W_met, chosen model [J]
    /// each unit's W_met by each metabolic model, at its MetabolicModel::index() [J]
    std::array<double, kMaxMetabolicModels> solWMetModel{}, gasWMetModel{};
    double solNInfeasible = 0, gasNInfeasible = 0;  ///< samples with a force deficit
    double intGasKneeMoment = 0;   ///< ∫m_K,GAS dt, the gastrocnemius's knee flexion [N·m·s]
    double wCompKnee = 0;          ///< W_comp,knee of the chosen pricing, in W_total [J]
    double wCompKneeConstant = 0;  ///< W_comp,knee priced constant, whatever the choice [J]
};

/// One column of strides.csv and summary.csv: a member of StrideSummary, or one model's entry
/// of a per-model member (wMetModel, dfWMetModel).
struct SummaryField {
    std::string name;                         ///< the column name, with its unit
    double StrideSummary::*member = nullptr;  ///< the value, or (nullptr) …
    std::array<double, kMaxMetabolicModels> StrideSummary::*perModel = nullptr;  ///< … this one's
    std::size_t model = 0;  ///< entry (MetabolicModel::index())
    /// §12's columns (every metabolic model, both compensation prices, the dorsiflexor, the
    /// whole-body estimate): the summaries-only sweep (SweepOptions::section12 false) leaves
    /// them 0.
    bool section12 = false;
    /// §13.2's columns (soleus, gastrocnemius, the knee): written only by a `--triceps split`
    /// run (strideSummaryFields(true))
    bool triceps = false;

    double& operator()(StrideSummary& s) const { return member ? s.*member : (s.*perModel)[model]; }
    double operator()(const StrideSummary& s) const {
        return member ? s.*member : (s.*perModel)[model];
    }
};

/// The columns of StrideSummary in output order: the columns the issue requires first, then the
/// others; the per-model columns (w_met_<stem>_J, df_w_met_<stem>_J) one per row of
/// metabolicModelTable(), so that a registered model has its columns in every output.
const std::vector<SummaryField>& strideSummaryFields();
/// The same, followed with `triceps` by §13.2's block (SummaryField::triceps: sol_…, gas_…,
/// the knee's columns): the columns of a `--triceps split` run.
const std::vector<SummaryField>& strideSummaryFields(bool triceps);

/// Sets every §12 column (SummaryField::section12) of `r` to 0.
void clearSection12(StrideSummary& r);

/// W_met [J] of `model` over the stride: ∫P_met dt with the excitation equal to the activation
/// (the inverse replay, §12); minetti-alexander takes s.metabolicPower as it is.
double metabolicWork(const StrideSeries& s, const MuscleParams& muscle, MetabolicModel model);
/// W_met [J] of every model at once, at MetabolicModel::index() (one pass over the samples).
std::array<double, kMaxMetabolicModels> metabolicWorks(const StrideSeries& s,
                                                       const MuscleParams& muscle);

/// What turns a stride's measured values into its summary besides them.
struct SummaryContext {
    double kFraction = 0;         ///< K_EXO / K_SEE, copied to StrideSummary::kFraction [-]
    double compensationCost = 0;  ///< C of the stride [J/(N·m·s)] (0 for the K_EXO = 0 pass)
    double bodyMass = 1;          ///< [kg], > 0
    double speed = 0;             ///< walking speed [m/s]; ≤ 0 = unknown
};

/// The derived columns of a summary whose measured ones are set (integrals, peaks, counts, W_met
/// of every model, ∫m_DF_mtu, kExo, strideDuration): kFraction, K_EXO·r̄² with `meanMomentArm` r̄
/// [m], W_met of `metabolics`, W_comp = W_comp,constant = C·∫m_DF_mtu dt, W_total and the mean
/// powers and cost per distance (0 where the duration, mass or speed is not positive). Every
/// path to a StrideSummary ends here: summarizeStride (series), InverseReplay::summaryOf
/// (totals), StrideSummarizer (both).
void finishSummary(StrideSummary& r, const SummaryContext& context, double meanMomentArm,
                   MetabolicModel metabolics);

/// Summary of one stride at one stiffness. `compensationCost` is C [J/(N·m·s)] of the stride
/// (compensationCostOf its K_EXO = 0 summary; the W_met and ∫m_PF_mtu that C needs do not depend
/// on C, so the K_EXO = 0 condition is summarised once with any C, then again with its own).
/// `speed` [m/s] ≤ 0 means unknown.
/// `metabolics` picks the model that gives W_met (and so C and W_total).
StrideSummary summarizeStride(const StrideSeries& s, const MuscleParams& muscle, double kFraction,
                              double meanMomentArm, double compensationCost, double bodyMass,
                              double speed,
                              MetabolicModel metabolics = MetabolicModel::MinettiAlexander);

/// Fills the dorsiflexor's columns of `r` from its replay `df` (the demand m_DF_total =
/// df.pfMomentTotal): W_met,DF of every model (`metabolics` the chosen one), ∫a, peak a,
/// ∫m_DF_total, force deficits.
void addDorsiflexor(StrideSummary& r, const StrideSeries& df, const MuscleParams& dfMuscle,
                    MetabolicModel metabolics);

/// The W_met of `model` in `r`: its entry of wMetModel, or
/// with `dorsiflexor` the dorsiflexor's dfWMet… columns [J].
double metabolicWorkOf(const StrideSummary& r, MetabolicModel model, bool dorsiflexor);

/// Copies the dorsiflexor's columns (those addDorsiflexor fills) from `from` to `r`.
void copyDorsiflexor(StrideSummary& r, const StrideSummary& from);

/// W_met + W_comp + W_comp,knee: W_total without the device mass's cost W_dev [J] (W_total(0) of
/// the whole-body estimate: normal walking, neither exo nor device).
double totalWithoutDevice(const StrideSummary& r);

/// Sets r.wDevice = `wDevice` [J] and W_total = W_met + W_comp + W_dev with the mean powers and
/// cost per distance that follow from it. `speed` [m/s] ≤ 0 means unknown.
void setDeviceCost(StrideSummary& r, double wDevice, double bodyMass, double speed);

/// Sets W_met,DF(0) = `dfWMetNoExo`, W_comp by the muscle = r.dfWMet − dfWMetNoExo, W_comp by
/// `compensation`, and W_total with the mean powers and cost per distance that follow from it.
/// `speed` [m/s] ≤ 0 means unknown.
void applyCompensation(StrideSummary& r, double dfWMetNoExo, Compensation compensation,
                       double bodyMass, double speed);

/// The whole-body estimate (§12): r.wholeBodyChange = pfShare·(W_total/W_total(0) − 1), 0 when
/// W_total(0) = 0; `wTotalNoExo` W_total(0) without the device (totalWithoutDevice), so that a
/// device's mass counts against normal walking (§13.4).
void setWholeBodyChange(StrideSummary& r, double wTotalNoExo, double pfShare);

/// C = W_met / ∫m_PF_mtu dt of the K_EXO = 0 summary [J/(N·m·s)] (0 if the integral is 0).
double compensationCostOf(const StrideSummary& noExo);

}  // namespace exotendon
