#include "exotendon/inverse/TricepsSplit.h"

#include <algorithm>

#include "exotendon/core/Compensation.h"

namespace exotendon {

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

}  // namespace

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

TricepsSplit::TricepsSplit(const ModelParams& model, const TricepsParams& triceps,
                           const InverseReplay& replay, const std::vector<double>& kneeAngle,
                           std::vector<double> kneeMoment, KneeCompensation knee,
                           const SummarizerOptions& options, double compensationCost,
                           const StrideSeries& noExoSeries, StrideSummary noExo)
    : replay_(replay),
      triceps_(triceps),
      paths_(calcTricepsPaths(model, triceps, replay.stride(), kneeAngle)),
      kneeMoment_(std::move(kneeMoment)),
      knee_(knee),
      options_(options),
      compensationCost_(compensationCost),
      noExo_(std::move(noExo)) {
    noExoUnits_ = replayTriceps(triceps_, replay_.stride(), noExoSeries, paths_, replay_.clutch(),
                                options_.policy);
    // W_total(0) of the split prices the device and is the whole-body estimate's normal walking
    noExoUnitSummary_ = summarizeTriceps(triceps_, noExoUnits_, noExoUnits_, kneeMoment_, knee_,
                                         compensationCost_, options_.bodyMass, options_.metabolics);
    setTricepsColumns(noExo_, noExoUnitSummary_, noExoUnits_, triceps_);
    wTotalNoExo_ = totalWithoutDevice(noExo_);
    const SummarizerOptions& o = options_;
    setDeviceCost(noExo_, deviceMassWork(o.deviceMass, wTotalNoExo_, o.pfShare), o.bodyMass,
                  o.speed);
    if (o.section12) setWholeBodyChange(noExo_, wTotalNoExo_, o.pfShare);
}

TricepsSummary TricepsSplit::priceUnits(const TricepsSeries& withExo, StrideSummary& r) const {
    const SummarizerOptions& o = options_;
    const TricepsSummary t = summarizeTriceps(triceps_, withExo, noExoUnits_, kneeMoment_, knee_,
                                              compensationCost_, o.bodyMass, o.metabolics);
    setTricepsColumns(r, t, withExo, triceps_);
    setDeviceCost(r, deviceMassWork(o.deviceMass, wTotalNoExo_, o.pfShare), o.bodyMass, o.speed);
    if (o.section12) setWholeBodyChange(r, wTotalNoExo_, o.pfShare);
    return t;
}

TricepsSeries TricepsSplit::price(const StrideSeries& pf, StrideSummary& summary,
                                  TricepsSummary* units) const {
    TricepsSeries withExo =
        replayTriceps(triceps_, replay_.stride(), pf, paths_, replay_.clutch(), options_.policy);
    const TricepsSummary t = priceUnits(withExo, summary);
    if (units) *units = t;
    return withExo;
}

}  // namespace exotendon
