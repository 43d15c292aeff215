#include "exotendon/inverse/StrideSummarizer.h"

#include <algorithm>

#include "exotendon/core/Errors.h"
#include "exotendon/inverse/DorsiflexorDemand.h"

namespace exotendon {

StrideSummarizer::StrideSummarizer(const InverseReplay& replay,
                                   const DorsiflexorParams* dorsiflexor,
                                   std::vector<double> dfLength, std::vector<double> dfMomentArm,
                                   const SummarizerOptions& options)
    : replay_(replay),
      options_(options),
      dfLength_(std::move(dfLength)),
      dfMomentArm_(std::move(dfMomentArm)) {
    const std::size_t n = replay_.stride().size();
    if (!options_.section12 && (options_.metabolics != MetabolicModel::MinettiAlexander ||
                                options_.compensation != Compensation::Constant))
        throw SettingError("section12", "false",
                           "summaries without §12's columns have minetti-alexander and the "
                           "constant compensation only");
    checkDeviceMass(options_.deviceMass, options_.pfShare);
    if (dorsiflexor && options_.section12) dorsiflexor_ = *dorsiflexor;
    if (options_.compensation == Compensation::Muscle && !dorsiflexor_)
        throw SettingError("compensation", "muscle", "needs a dorsiflexor (§12)");
    if (dorsiflexor_ && (dfLength_.size() != n || dfMomentArm_.size() != n))
        throw InputError(replay_.stride().source, 0, "",
                         "the dorsiflexor's path has another sample count than the stride");
    replay_.run(0.0, options_.policy, noExoSeries_);
    // C from the no-exo W_met and ∫m_PF_mtu, which do not depend on C (as a sweep forms it)
    compensationCost_ = compensationCostOf(
        summarizeStride(noExoSeries_, replay_.muscle(), 0.0, replay_.meanMomentArm(), 0.0,
                        options_.bodyMass, options_.speed, options_.metabolics));
    pfBaseline_ = replay_.calcBaseline();
    if (dorsiflexor_) {
        dfData_ = noExoSeries_.dfMomentData;
        dfMtuNoExo_ = noExoSeries_.dfMomentMtu;
        const Stride dfStride = dorsiflexorStride(replay_.stride(), noExoSeries_);
        dfReplay_ = std::make_unique<InverseReplay>(dorsiflexor_->muscle, dfStride, dfLength_,
                                                    dfMomentArm_, replay_.clutch());
        dfDemandNoExo_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            dfDemandNoExo_[i] = std::max(0.0, dfStride.pfMoment[i]);  // its m_PF_total
        dfBaseline_ = dfReplay_->calcBaseline();
    }
    StrideSeries dfScratch;
    noExo_ = summarizeSeries(noExoSeries_, 0.0, dfScratch);
}

StrideSummary StrideSummarizer::summarizeSeries(const StrideSeries& series, double kFraction,
                                                StrideSeries& dfScratch) const {
    const SummarizerOptions& o = options_;
    // The no-exo summary is being made when noExo_ has no duration yet.
    const bool making = !(noExo_.strideDuration > 0);
    StrideSummary summary =
        summarizeStride(series, replay_.muscle(), kFraction, replay_.meanMomentArm(),
                        compensationCost_, o.bodyMass, o.speed, o.metabolics);
    double dfNoExo = noExo_.dfWMet;
    if (dorsiflexor_) {
        // Without compensation beyond the no-exo one the demand is the no-exo demand: the same
        // replay, its results copied.
        if (!making && series.dfMomentMtu == dfMtuNoExo_) {
            copyDorsiflexor(summary, noExo_);
        } else {
            replayDorsiflexor(*dorsiflexor_, replay_.stride(), series, dfLength_, dfMomentArm_,
                              replay_.clutch(), dfScratch);
            addDorsiflexor(summary, dfScratch, dorsiflexor_->muscle, o.metabolics);
        }
        if (making) dfNoExo = summary.dfWMet;
    }
    applyCompensation(summary, dfNoExo, o.compensation, o.bodyMass, o.speed);
    addDeviceAndWholeBody(summary, making ? totalWithoutDevice(summary) : noExoWithoutDevice());
    if (!o.section12) clearSection12(summary);
    return summary;
}

void StrideSummarizer::addDeviceAndWholeBody(StrideSummary& r, double wTotalNoExo) const {
    const SummarizerOptions& o = options_;
    setDeviceCost(r, deviceMassWork(o.deviceMass, wTotalNoExo, o.pfShare), o.bodyMass, o.speed);
    setWholeBodyChange(r, wTotalNoExo, o.pfShare);
}

StrideSummary StrideSummarizer::summarize(double exoStiffness, double kFraction,
                                          Scratch& scratch) const {
    replay_.linearSpringAssistance(exoStiffness, scratch.linear);
    return summarize(scratch.linear, kFraction, scratch);
}

StrideSummary StrideSummarizer::summarize(const ExoAssistance& exo, double kFraction,
                                          Scratch& scratch) const {
    const SummarizerOptions& o = options_;
    const std::size_t n = replay_.stride().size();
    if (exo.moment.size() != n || exo.force.size() != n || exo.power.size() != n)
        throw InputError(replay_.stride().source, 0, "",
                         "exoskeleton assistance has another sample count than the stride");
    using T = ReplayTotals;
    const T t = replay_.calcTotals(exo.moment.data(), exo.force.data(), exo.power.data(), nullptr,
                                   o.policy, o.section12, &pfBaseline_, scratch.pf);
    if (replay_.replayedRange(scratch.pf).second == 0) {
        // the device changes nothing: the no-exo row itself (its series' sums)
        StrideSummary r = noExo_;
        r.kFraction = kFraction;
        r.kExo = exo.stiffness;
        r.kRotational = exo.stiffness * replay_.meanMomentArm() * replay_.meanMomentArm();
        return r;
    }
    const SummaryContext context{kFraction, compensationCost_, o.bodyMass, o.speed};
    StrideSummary r = replay_.summaryOf(t, exo.stiffness, o.policy, context, o.metabolics);
    if (dorsiflexor_) {
        // The dorsiflexor's demand where the plantarflexor replay ran; elsewhere the no-exo one.
        const auto [first, last] = replay_.replayedRange(scratch.pf);
        const std::vector<double>& dfMtu = replay_.dfMomentMtu(scratch.pf);
        bool changed = false;
        for (std::size_t i = first; i < last && !changed; ++i) changed = dfMtu[i] != dfMtuNoExo_[i];
        if (!changed) {
            copyDorsiflexor(r, noExo_);
        } else {
            std::vector<double>& demand = scratch.dfDemand;
            demand = dfDemandNoExo_;
            // as dorsiflexorStride and the replay's m_PF_total form it
            for (std::size_t i = first; i < last; ++i)
                demand[i] = std::max(0.0, dfData_[i] + dfMtu[i]);
            const T d =
                dfReplay_->calcTotals(nullptr, nullptr, nullptr, demand.data(),
                                      PassiveExcessPolicy::Deviate, true, &dfBaseline_, scratch.df);
            r.dfWMetModel = d.metabolic;
            r.dfWMet = d.metabolic[o.metabolics.index()];
            r.dfIntActivation = d.sum[T::Activation];
            r.dfPeakActivation = d.peak[T::ActivationPeak] + 0.0;
            r.dfIntMoment = d.sum[T::Demand];
            r.dfNInfeasible = d.sum[T::InfeasibleCount];
            r.dfMaxForceDeficit = d.peak[T::Deficit] + 0.0;
        }
    }
    applyCompensation(r, noExo_.dfWMet, o.compensation, o.bodyMass, o.speed);
    addDeviceAndWholeBody(r, noExoWithoutDevice());
    if (!o.section12) clearSection12(r);
    return r;
}

}  // namespace exotendon
