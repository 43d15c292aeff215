#include "exotendon/energetics/StrideSummary.h"

#include <algorithm>
#include <tuple>

#include "exotendon/core/Differences.h"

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

StrideSummary summarizeStride(const StrideSeries& s, const MuscleParams& muscle, double kFraction,
                              double meanMomentArm, double compensationCost, double bodyMass,
                              double speed) {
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
    r.wMet = integrate(s.metabolicPower);
    r.intPfMomentMtu = integrate(s.pfMomentMtu);
    r.intDfMomentMtu = integrate(s.dfMomentMtu);
    r.wComp = compensationCost * r.intDfMomentMtu;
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
