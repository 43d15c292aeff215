#include "exotendon/energetics/StrideSummary.h"

#include <algorithm>
#include <array>
#include <tuple>

#include "exotendon/core/Differences.h"
#include "exotendon/core/Errors.h"

namespace exotendon {

const std::vector<std::pair<const char*, double StrideSummary::*>>& strideSummaryFields() {
    using S = StrideSummary;
    static const std::vector<std::pair<const char*, double S::*>> fields = {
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
        {"w_met_minetti_alexander_J", &S::wMetMinettiAlexander},
        {"w_met_umberger2010_J", &S::wMetUmberger2010},
        {"w_met_bhargava2004_J", &S::wMetBhargava2004},
        {"w_comp_constant_J", &S::wCompConstant},
        {"w_comp_muscle_J", &S::wCompMuscle},
        {"df_w_met_J", &S::dfWMet},
        {"df_w_met_no_exo_J", &S::dfWMetNoExo},
        {"df_w_met_minetti_alexander_J", &S::dfWMetMinettiAlexander},
        {"df_w_met_umberger2010_J", &S::dfWMetUmberger2010},
        {"df_w_met_bhargava2004_J", &S::dfWMetBhargava2004},
        {"df_int_activation", &S::dfIntActivation},
        {"df_peak_activation", &S::dfPeakActivation},
        {"df_int_moment_Nms", &S::dfIntMoment},
        {"df_n_infeasible", &S::dfNInfeasible},
        {"df_max_force_deficit_N", &S::dfMaxForceDeficit},
        {"whole_body_change", &S::wholeBodyChange},
    };
    return fields;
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

bool isSection12Field(double StrideSummary::*member) {
    using S = StrideSummary;
    static const std::vector<double S::*> fields = {
        &S::wMetMinettiAlexander, &S::wMetUmberger2010,
        &S::wMetBhargava2004,     &S::wCompConstant,
        &S::wCompMuscle,          &S::dfWMet,
        &S::dfWMetNoExo,          &S::dfWMetMinettiAlexander,
        &S::dfWMetUmberger2010,   &S::dfWMetBhargava2004,
        &S::dfIntActivation,      &S::dfPeakActivation,
        &S::dfIntMoment,          &S::dfNInfeasible,
        &S::dfMaxForceDeficit,    &S::wholeBodyChange};
    return std::find(fields.begin(), fields.end(), member) != fields.end();
}

double metabolicWork(const StrideSeries& s, const MuscleParams& muscle, MetabolicModel model) {
    const std::array<double, 3> w = metabolicWorks(s, muscle);
    return model == MetabolicModel::Umberger2010   ? w[1]
           : model == MetabolicModel::Bhargava2004 ? w[2]
                                                   : w[0];
}

std::array<double, 3> metabolicWorks(const StrideSeries& s, const MuscleParams& muscle) {
    std::vector<double> umberger(s.size()), bhargava(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const MetabolicSample x{s.activation[i],       s.activation[i],  s.fascicleLength[i],
                                s.fascicleVelocity[i], s.activeForce[i], s.passiveForce[i],
                                s.forceLength[i]};
        const MetabolicPowers p = metabolicPowers(muscle, x);
        umberger[i] = p.umberger2010;
        bhargava[i] = p.bhargava2004;
    }
    return {integrateTrapezoid(s.time, s.metabolicPower, s.periodic, s.period),
            integrateTrapezoid(s.time, umberger, s.periodic, s.period),
            integrateTrapezoid(s.time, bhargava, s.periodic, s.period)};
}

namespace {
// The member holding W_met of model `m` (of the dorsiflexor with `dorsiflexor`).
double StrideSummary::*modelMember(MetabolicModel m, bool dorsiflexor) {
    using S = StrideSummary;
    switch (m) {
        case MetabolicModel::Umberger2010:
            return dorsiflexor ? &S::dfWMetUmberger2010 : &S::wMetUmberger2010;
        case MetabolicModel::Bhargava2004:
            return dorsiflexor ? &S::dfWMetBhargava2004 : &S::wMetBhargava2004;
        case MetabolicModel::MinettiAlexander:
            break;
    }
    return dorsiflexor ? &S::dfWMetMinettiAlexander : &S::wMetMinettiAlexander;
}
double& modelField(StrideSummary& r, MetabolicModel m, bool dorsiflexor) {
    return r.*modelMember(m, dorsiflexor);
}

// W_total from W_met and W_comp, and the mean powers and cost per distance of it.
void setTotals(StrideSummary& r, double bodyMass, double speed) {
    r.wTotal = r.wMet + r.wComp;
    r.metPower = r.strideDuration > 0 ? r.wTotal / r.strideDuration : 0.0;
    r.metPowerPerKg = bodyMass > 0 ? r.metPower / bodyMass : 0.0;
    r.costOfTransport = speed > 0 && bodyMass > 0 && r.strideDuration > 0
                            ? r.wTotal / (bodyMass * speed * r.strideDuration)
                            : 0.0;
}
}  // namespace

double metabolicWorkOf(const StrideSummary& r, MetabolicModel model, bool dorsiflexor) {
    return r.*modelMember(model, dorsiflexor);
}

void addDorsiflexor(StrideSummary& r, const StrideSeries& df, const MuscleParams& dfMuscle,
                    MetabolicModel metabolics) {
    const std::array<double, 3> w = metabolicWorks(df, dfMuscle);
    r.dfWMetMinettiAlexander = w[0], r.dfWMetUmberger2010 = w[1], r.dfWMetBhargava2004 = w[2];
    r.dfWMet = modelField(r, metabolics, true);
    r.dfIntActivation = integrateTrapezoid(df.time, df.activation, df.periodic, df.period);
    r.dfPeakActivation = maxOf(df.activation);
    r.dfIntMoment = integrateTrapezoid(df.time, df.pfMomentTotal, df.periodic, df.period);
    r.dfNInfeasible = countAndDuration(df, df.forceDeficit).first;
    r.dfMaxForceDeficit = maxOf(df.forceDeficit);
}

void copyDorsiflexor(StrideSummary& r, const StrideSummary& from) {
    r.dfWMetMinettiAlexander = from.dfWMetMinettiAlexander;
    r.dfWMetUmberger2010 = from.dfWMetUmberger2010;
    r.dfWMetBhargava2004 = from.dfWMetBhargava2004;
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
    r.kFraction = kFraction;
    r.kExo = s.exoStiffness;
    r.kRotational = s.exoStiffness * meanMomentArm * meanMomentArm;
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
    const std::array<double, 3> w = metabolicWorks(s, muscle);
    r.wMetMinettiAlexander = w[0], r.wMetUmberger2010 = w[1], r.wMetBhargava2004 = w[2];
    r.wMet = modelField(r, metabolics, false);
    r.intPfMomentMtu = integrate(s.pfMomentMtu);
    r.intDfMomentMtu = integrate(s.dfMomentMtu);
    r.wCompConstant = compensationCost * r.intDfMomentMtu;
    r.wComp = r.wCompConstant;
    r.wTotal = r.wMet + r.wComp;
    std::tie(r.nInfeasible, r.infeasibleDuration) = countAndDuration(s, s.forceDeficit);
    std::tie(r.nPassiveExcess, r.passiveExcessDuration) = countAndDuration(s, s.passiveExcess);
    r.maxForceDeficit = maxOf(s.forceDeficit);
    r.maxPassiveExcess = maxOf(s.passiveExcess);
    r.maxPassiveExcessMoment = maxOf(s.passiveExcessMoment);
    r.intPassiveExcessMoment = integrate(s.passiveExcessMoment);
    r.strideDuration = s.period;
    r.metPower = r.wTotal / s.period;
    r.metPowerPerKg = r.metPower / bodyMass;
    r.costOfTransport = speed > 0 ? r.wTotal / (bodyMass * speed * s.period) : 0.0;
    return r;
}

double compensationCostOf(const StrideSummary& noExo) {
    return noExo.intPfMomentMtu > 0 ? noExo.wMet / noExo.intPfMomentMtu : 0.0;
}

}  // namespace exotendon
