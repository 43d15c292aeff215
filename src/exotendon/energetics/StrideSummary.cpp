#include "exotendon/energetics/StrideSummary.h"

#include <algorithm>
#include <array>
#include <tuple>

#include "exotendon/core/Differences.h"
#include "exotendon/core/Errors.h"

namespace exotendon {

namespace {
using S = StrideSummary;
// The columns before the per-model ones, those between, and those after (strideSummaryFields).
const std::vector<std::pair<const char*, double S::*>> kLeadingFields = {
    {"k_frac", &S::kFraction},
    {"k_exo_N_per_m", &S::kExo},
    {"k_rot_Nm_per_rad", &S::kRotational},
    {"peak_total_force_N", &S::peakTotalForce},
    {"peak_exo_force_N", &S::peakExoForce},
    {"peak_ce_active_force_N", &S::peakActiveForce},
    {"peak_ce_passive_force_N", &S::peakPassiveForce},
    {"max_ce_strain", &S::maxFascicleStrain},
    {"int_activation", &S::intActivation},
    {"w_pos_mtu_J", &S::wPosMtu},
    {"w_pos_ce_J", &S::wPosCe},
    {"w_pos_see_J", &S::wPosSee},
    {"w_pos_exo_J", &S::wPosExo},
    {"w_met_J", &S::wMet},
    {"w_comp_J", &S::wComp},
    {"w_total_J", &S::wTotal},
    {"n_infeasible", &S::nInfeasible},
    {"n_passive_excess", &S::nPassiveExcess},
    {"w_neg_mtu_J", &S::wNegMtu},
    {"w_neg_ce_J", &S::wNegCe},
    {"w_neg_see_J", &S::wNegSee},
    {"w_neg_exo_J", &S::wNegExo},
    {"int_pf_moment_mtu_Nms", &S::intPfMomentMtu},
    {"int_df_moment_mtu_Nms", &S::intDfMomentMtu},
    {"met_power_W", &S::metPower},
    {"met_power_W_per_kg", &S::metPowerPerKg},
    {"met_cost_J_per_kg_m", &S::costOfTransport},
    {"infeasible_duration_s", &S::infeasibleDuration},
    {"passive_excess_duration_s", &S::passiveExcessDuration},
    {"max_force_deficit_N", &S::maxForceDeficit},
    {"max_passive_excess_N", &S::maxPassiveExcess},
    {"max_passive_excess_moment_Nm", &S::maxPassiveExcessMoment},
    {"int_passive_excess_moment_Nms", &S::intPassiveExcessMoment},
    {"stride_duration_s", &S::strideDuration},
};
// (§12) after w_met_<model>_J
const std::vector<std::pair<const char*, double S::*>> kCompensationFields = {
    {"w_comp_constant_J", &S::wCompConstant},
    {"w_comp_muscle_J", &S::wCompMuscle},
    {"df_w_met_J", &S::dfWMet},
    {"df_w_met_no_exo_J", &S::dfWMetNoExo},
};
// (§12) after df_w_met_<model>_J
const std::vector<std::pair<const char*, double S::*>> kDorsiflexorFields = {
    {"df_int_activation", &S::dfIntActivation},
    {"df_peak_activation", &S::dfPeakActivation},
    {"df_int_moment_Nms", &S::dfIntMoment},
    {"df_n_infeasible", &S::dfNInfeasible},
    {"df_max_force_deficit_N", &S::dfMaxForceDeficit},
    {"whole_body_change", &S::wholeBodyChange},
};
// (§13.4) last: the cost of wearing the device, part of W_total in every sweep
const std::vector<std::pair<const char*, double S::*>> kDeviceFields = {
    {"w_device_J", &S::wDevice},
};

// (§13.2, §13.3) a `--triceps split` run only, after the device: the two units and the knee;
// each unit's W_met per model after its block
const std::vector<std::pair<const char*, double S::*>> kTricepsFields = {
    {"lumped_w_met_J", &S::lumpedWMet},
    {"sol_peak_force_N", &S::solPeakForce},
    {"gas_peak_force_N", &S::gasPeakForce},
    {"sol_max_ce_strain", &S::solMaxStrain},
    {"gas_max_ce_strain", &S::gasMaxStrain},
    {"sol_min_ce_strain", &S::solMinStrain},
    {"gas_min_ce_strain", &S::gasMinStrain},
    {"sol_max_ce_shortening_m_per_s", &S::solMaxShortening},
    {"gas_max_ce_shortening_m_per_s", &S::gasMaxShortening},
    {"sol_int_activation", &S::solIntActivation},
    {"gas_int_activation", &S::gasIntActivation},
    {"sol_peak_activation", &S::solPeakActivation},
    {"gas_peak_activation", &S::gasPeakActivation},
    {"sol_mean_activation", &S::solMeanActivation},
    {"gas_mean_activation", &S::gasMeanActivation},
    {"sol_w_pos_ce_J", &S::solWPosCe},
    {"gas_w_pos_ce_J", &S::gasWPosCe},
    {"sol_w_neg_ce_J", &S::solWNegCe},
    {"gas_w_neg_ce_J", &S::gasWNegCe},
    {"sol_w_pos_mtu_J", &S::solWPosMtu},
    {"gas_w_pos_mtu_J", &S::gasWPosMtu},
    {"sol_w_neg_mtu_J", &S::solWNegMtu},
    {"gas_w_neg_mtu_J", &S::gasWNegMtu},
    {"sol_n_infeasible", &S::solNInfeasible},
    {"gas_n_infeasible", &S::gasNInfeasible},
    {"sol_w_met_J", &S::solWMet},
    {"gas_w_met_J", &S::gasWMet},
    {"int_gas_knee_moment_Nms", &S::intGasKneeMoment},
    {"w_comp_knee_J", &S::wCompKnee},
    {"w_comp_knee_constant_J", &S::wCompKneeConstant},
};

std::vector<SummaryField> makeSummaryFields(bool triceps) {
    std::vector<SummaryField> fields;
    const auto add = [&](const std::vector<std::pair<const char*, double S::*>>& rows, bool s12) {
        for (const auto& [name, member] : rows) fields.push_back({name, member, nullptr, 0, s12});
    };
    const auto perModel = [&](const char* prefix, std::array<double, kMaxMetabolicModels> S::*m,
                              bool s12) {
        for (MetabolicModel model : metabolicModels())
            fields.push_back(
                {prefix + metabolicModelColumn(model) + "_J", nullptr, m, model.index(), s12});
    };
    add(kLeadingFields, false);
    perModel("w_met_", &S::wMetModel, true);
    add(kCompensationFields, true);
    perModel("df_w_met_", &S::dfWMetModel, true);
    add(kDorsiflexorFields, true);
    add(kDeviceFields, false);
    if (!triceps) return fields;
    const std::size_t first = fields.size();
    add(kTricepsFields, false);
    perModel("sol_w_met_", &S::solWMetModel, false);
    perModel("gas_w_met_", &S::gasWMetModel, false);
    for (std::size_t i = first; i < fields.size(); ++i) fields[i].triceps = true;
    return fields;
}
}  // namespace

const std::vector<SummaryField>& strideSummaryFields() { return strideSummaryFields(false); }

const std::vector<SummaryField>& strideSummaryFields(bool triceps) {
    // made again when a metabolic model was registered since (registration precedes any run)
    static std::vector<SummaryField> fields[2] = {makeSummaryFields(false),
                                                  makeSummaryFields(true)};
    static std::size_t models = metabolicModelTable().size();
    if (models != metabolicModelTable().size()) {
        fields[0] = makeSummaryFields(false);
        fields[1] = makeSummaryFields(true);
        models = metabolicModelTable().size();
    }
    return fields[triceps ? 1 : 0];
}

void clearSection12(StrideSummary& r) {
    for (const SummaryField& f : strideSummaryFields())
        if (f.section12) f(r) = 0;
}

namespace {
double maxOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// Number of samples where v > 0, and the time they cover: each sample owns half of each
// neighbouring interval (closed around the cycle when periodic).
std::pair<double, double> countAndDuration(const StrideSeries& s, const std::vector<double>& v) {
    const std::size_t n = s.size();
    double count = 0, duration = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(v[i] > 0)) continue;
        count += 1;
        const double left = i > 0 ? s.time[i] - s.time[i - 1]
                                  : (s.periodic ? s.time[0] + s.period - s.time[n - 1] : 0.0);
        const double right = i + 1 < n ? s.time[i + 1] - s.time[i]
                                       : (s.periodic ? s.time[0] + s.period - s.time[n - 1] : 0.0);
        duration += 0.5 * (left + right);
    }
    return {count, duration};
}
}  // namespace

double metabolicWork(const StrideSeries& s, const MuscleParams& muscle, MetabolicModel model) {
    return metabolicWorks(s, muscle)[model.index()];
}

std::array<double, kMaxMetabolicModels> metabolicWorks(const StrideSeries& s,
                                                       const MuscleParams& muscle) {
    const std::vector<MetabolicModelRow>& table = metabolicModelTable();
    std::array<double, kMaxMetabolicModels> w{};
    w[0] = integrateTrapezoid(s.time, s.metabolicPower, s.periodic, s.period);  // the series' own
    std::vector<double> power(s.size());
    for (std::size_t m = 1; m < table.size(); ++m) {
        for (std::size_t i = 0; i < s.size(); ++i) {
            const MetabolicSample x{s.activation[i],       s.activation[i],  s.fascicleLength[i],
                                    s.fascicleVelocity[i], s.activeForce[i], s.passiveForce[i],
                                    s.forceLength[i]};
            power[i] = table[m].power(muscle, x);
        }
        w[m] = integrateTrapezoid(s.time, power, s.periodic, s.period);
    }
    return w;
}

namespace {
// W_total from W_met and W_comp, and the mean powers and cost per distance of it.
void setTotals(StrideSummary& r, double bodyMass, double speed) {
    r.wTotal = totalWithoutDevice(r) + r.wDevice;
    r.metPower = r.strideDuration > 0 ? r.wTotal / r.strideDuration : 0.0;
    r.metPowerPerKg = bodyMass > 0 ? r.metPower / bodyMass : 0.0;
    r.costOfTransport = speed > 0 && bodyMass > 0 && r.strideDuration > 0
                            ? r.wTotal / (bodyMass * speed * r.strideDuration)
                            : 0.0;
}
}  // namespace

double totalWithoutDevice(const StrideSummary& r) { return r.wMet + r.wComp + r.wCompKnee; }

void setDeviceCost(StrideSummary& r, double wDevice, double bodyMass, double speed) {
    r.wDevice = wDevice;
    setTotals(r, bodyMass, speed);
}

double metabolicWorkOf(const StrideSummary& r, MetabolicModel model, bool dorsiflexor) {
    return (dorsiflexor ? r.dfWMetModel : r.wMetModel)[model.index()];
}

void addDorsiflexor(StrideSummary& r, const StrideSeries& df, const MuscleParams& dfMuscle,
                    MetabolicModel metabolics) {
    r.dfWMetModel = metabolicWorks(df, dfMuscle);
    r.dfWMet = r.dfWMetModel[metabolics.index()];
    r.dfIntActivation = integrateTrapezoid(df.time, df.activation, df.periodic, df.period);
    r.dfPeakActivation = maxOf(df.activation);
    r.dfIntMoment = integrateTrapezoid(df.time, df.pfMomentTotal, df.periodic, df.period);
    r.dfNInfeasible = countAndDuration(df, df.forceDeficit).first;
    r.dfMaxForceDeficit = maxOf(df.forceDeficit);
}

void copyDorsiflexor(StrideSummary& r, const StrideSummary& from) {
    r.dfWMetModel = from.dfWMetModel;
    r.dfWMet = from.dfWMet;
    r.dfIntActivation = from.dfIntActivation;
    r.dfPeakActivation = from.dfPeakActivation;
    r.dfIntMoment = from.dfIntMoment;
    r.dfNInfeasible = from.dfNInfeasible;
    r.dfMaxForceDeficit = from.dfMaxForceDeficit;
}

void applyCompensation(StrideSummary& r, double dfWMetNoExo, Compensation compensation,
                       double bodyMass, double speed) {
    r.dfWMetNoExo = dfWMetNoExo;
    r.wCompMuscle = r.dfWMet - dfWMetNoExo;
    r.wComp = compensation == Compensation::Muscle ? r.wCompMuscle : r.wCompConstant;
    setTotals(r, bodyMass, speed);
}

void setWholeBodyChange(StrideSummary& r, double wTotalNoExo, double pfShare) {
    r.wholeBodyChange = wTotalNoExo != 0 ? pfShare * (r.wTotal / wTotalNoExo - 1) : 0.0;
}

void finishSummary(StrideSummary& r, const SummaryContext& context, double meanMomentArm,
                   MetabolicModel metabolics) {
    r.kFraction = context.kFraction;
    r.kRotational = r.kExo * meanMomentArm * meanMomentArm;
    r.wMet = r.wMetModel[metabolics.index()];
    r.wCompConstant = context.compensationCost * r.intDfMomentMtu;
    r.wComp = r.wCompConstant;
    setTotals(r, context.bodyMass, context.speed);
}

StrideSummary summarizeStride(const StrideSeries& s, const MuscleParams& muscle, double kFraction,
                              double meanMomentArm, double compensationCost, double bodyMass,
                              double speed, MetabolicModel metabolics) {
    const auto integrate = [&](const std::vector<double>& y) {
        return integrateTrapezoid(s.time, y, s.periodic, s.period);
    };
    const auto positive = [&](const std::vector<double>& y) {
        return integratePositivePart(s.time, y, s.periodic, s.period);
    };
    const auto negative = [&](const std::vector<double>& y) {
        return integrateNegativePart(s.time, y, s.periodic, s.period);
    };
    StrideSummary r;
    r.kExo = s.exoStiffness;
    for (std::size_t i = 0; i < s.size(); ++i) {
        r.peakTotalForce = std::max(r.peakTotalForce, s.mtuForce[i] + s.exoForce[i]);
        r.maxFascicleStrain =
            std::max(r.maxFascicleStrain, s.fascicleLength[i] / muscle.optimalFascicleLength);
    }
    r.peakExoForce = maxOf(s.exoForce);
    r.peakActiveForce = maxOf(s.activeForce);
    r.peakPassiveForce = maxOf(s.passiveForce);
    r.intActivation = integrate(s.activation);
    r.wPosMtu = positive(s.mtuPower), r.wNegMtu = negative(s.mtuPower);
    r.wPosCe = positive(s.fasciclePower), r.wNegCe = negative(s.fasciclePower);
    r.wPosSee = positive(s.tendonPower), r.wNegSee = negative(s.tendonPower);
    r.wPosExo = positive(s.exoPower), r.wNegExo = negative(s.exoPower);
    r.wMetModel = metabolicWorks(s, muscle);
    r.intPfMomentMtu = integrate(s.pfMomentMtu);
    r.intDfMomentMtu = integrate(s.dfMomentMtu);
    std::tie(r.nInfeasible, r.infeasibleDuration) = countAndDuration(s, s.forceDeficit);
    std::tie(r.nPassiveExcess, r.passiveExcessDuration) = countAndDuration(s, s.passiveExcess);
    r.maxForceDeficit = maxOf(s.forceDeficit);
    r.maxPassiveExcess = maxOf(s.passiveExcess);
    r.maxPassiveExcessMoment = maxOf(s.passiveExcessMoment);
    r.intPassiveExcessMoment = integrate(s.passiveExcessMoment);
    r.strideDuration = s.period;
    finishSummary(r, {kFraction, compensationCost, bodyMass, speed}, meanMomentArm, metabolics);
    return r;
}

double compensationCostOf(const StrideSummary& noExo) {
    return noExo.intPfMomentMtu > 0 ? noExo.wMet / noExo.intPfMomentMtu : 0.0;
}

}  // namespace exotendon
