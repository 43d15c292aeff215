#include "exotendon/sweep/TricepsSweep.h"

#include <algorithm>

#include "exotendon/core/Compensation.h"
#include "exotendon/core/Differences.h"
#include "exotendon/core/Errors.h"

namespace exotendon {

bool parseTricepsSplit(const std::string& name) {
    if (name == "lumped") return false;
    if (name == "split") return true;
    throw SettingError("triceps", name, "expected lumped or split");
}

void checkTricepsChoice(const TricepsChoice& choice, const std::vector<const Stride*>& strides) {
    if (!choice.split) {
        if (choice.knee != KneeCompensation::None)
            throw SettingError("kneeCompensation", toString(choice.knee),
                               "prices the gastrocnemius's knee moment, which needs {triceps} "
                               "split (the lumped unit crosses the ankle only)");
        return;
    }
    if (choice.kneeAngle.size() != strides.size() || choice.kneeMoment.size() != strides.size())
        throw SettingError("triceps", "split", "needs the knee angle and moment of every stride");
    for (std::size_t i = 0; i < strides.size(); ++i)
        if (choice.kneeAngle[i].size() != strides[i]->size() ||
            choice.kneeMoment[i].size() != strides[i]->size())
            throw SettingError("triceps", "split",
                               "the knee series of stride " + std::to_string(strides[i]->index) +
                                   " have another length than the stride");
}

namespace {
double maxOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}
double minOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
}
double maxShortening(const std::vector<double>& fascicleVelocity) {
    double m = 0;
    for (double v : fascicleVelocity) m = std::max(m, -v);
    return m;
}

// The §13.2 columns of `r` from the units' summaries and series (`p` their parameters).
void setTricepsColumns(StrideSummary& r, const TricepsSummary& t, const TricepsSeries& s,
                       const TricepsParams& p) {
    r.lumpedWMet = r.wMet;
    r.solMinStrain = minOf(s.soleus.fascicleLength) / p.soleus.optimalFascicleLength;
    r.gasMinStrain = minOf(s.gastrocnemius.fascicleLength) / p.gastrocnemius.optimalFascicleLength;
    r.solMeanActivation = t.soleus.intActivation / t.soleus.strideDuration;
    r.gasMeanActivation = t.gastrocnemius.intActivation / t.gastrocnemius.strideDuration;
    r.solWPosMtu = t.soleus.wPosMtu, r.gasWPosMtu = t.gastrocnemius.wPosMtu;
    r.solWNegMtu = t.soleus.wNegMtu, r.gasWNegMtu = t.gastrocnemius.wNegMtu;
    r.solPeakForce = maxOf(s.soleus.mtuForce), r.gasPeakForce = maxOf(s.gastrocnemius.mtuForce);
    r.solMaxStrain = t.soleus.maxFascicleStrain, r.gasMaxStrain = t.gastrocnemius.maxFascicleStrain;
    r.solMaxShortening = maxShortening(s.soleus.fascicleVelocity);
    r.gasMaxShortening = maxShortening(s.gastrocnemius.fascicleVelocity);
    r.solIntActivation = t.soleus.intActivation, r.gasIntActivation = t.gastrocnemius.intActivation;
    r.solPeakActivation = maxOf(s.soleus.activation);
    r.gasPeakActivation = maxOf(s.gastrocnemius.activation);
    r.solWPosCe = t.soleus.wPosCe, r.gasWPosCe = t.gastrocnemius.wPosCe;
    r.solWNegCe = t.soleus.wNegCe, r.gasWNegCe = t.gastrocnemius.wNegCe;
    r.solWMet = t.soleus.wMet, r.gasWMet = t.gastrocnemius.wMet;
    r.solWMetModel = t.soleus.wMetModel, r.gasWMetModel = t.gastrocnemius.wMetModel;
    r.solNInfeasible = t.soleus.nInfeasible, r.gasNInfeasible = t.gastrocnemius.nInfeasible;
    r.intGasKneeMoment = t.intGastrocnemiusKneeMoment;
    r.wCompKneeConstant = t.wCompKneeConstant;
    r.wCompKnee = t.wCompKnee;
    r.wMet = t.wMet;  // W_met,SOL + W_met,GAS of the chosen model
}
}  // namespace

StrideTriceps sweepTriceps(const PreparedStride& prepared, const ModelParams& params,
                           const TricepsChoice& choice, std::size_t strideIndex,
                           const SummarizerOptions& o, const std::vector<double>& kFractions,
                           const std::vector<StrideSeries>& pf, double compensationCost,
                           std::vector<StrideSummary>& summaries, bool keepSeries) {
    const InverseReplay& replay = prepared.replay;
    const Stride& stride = prepared.stride();
    const TricepsPaths paths =
        calcTricepsPaths(params, choice.params, stride, choice.kneeAngle.at(strideIndex));
    std::vector<TricepsSeries> units(kFractions.size());
    StrideSeries scratch;
    for (std::size_t j = 0; j < kFractions.size(); ++j) {
        if (pf.empty())
            replay.run(kFractions[j] * params.muscle.tendonStiffness, o.policy, scratch);
        units[j] = replayTriceps(choice.params, stride, pf.empty() ? scratch : pf[j], paths,
                                 replay.clutch(), o.policy);
    }
    for (std::size_t j = 0; j < kFractions.size(); ++j)
        setTricepsColumns(
            summaries[j],
            summarizeTriceps(choice.params, units[j], units[0], choice.kneeMoment.at(strideIndex),
                             choice.knee, compensationCost, o.bodyMass, o.metabolics),
            units[j], choice.params);
    // W_total(0) of the split prices the device and is the whole-body estimate's normal walking
    const double wTotalNoExo = totalWithoutDevice(summaries[0]);
    for (StrideSummary& r : summaries) {
        setDeviceCost(r, deviceMassWork(o.deviceMass, wTotalNoExo, o.pfShare), o.bodyMass, o.speed);
        if (o.section12) setWholeBodyChange(r, wTotalNoExo, o.pfShare);
    }
    StrideTriceps out;
    if (!keepSeries) return out;
    for (TricepsSeries& u : units) u.netKneeMoment = choice.kneeMoment.at(strideIndex);
    out.series = std::move(units);
    return out;
}

}  // namespace exotendon
