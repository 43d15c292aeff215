#include "exotendon/design/DesignEvaluator.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Units.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

void ConstrainedValues::takeWorst(const ConstrainedValues& o) {
    maxFascicleStrain = std::max(maxFascicleStrain, o.maxFascicleStrain);
    maxPassiveExcessMoment = std::max(maxPassiveExcessMoment, o.maxPassiveExcessMoment);
    maxForceDeficit = std::max(maxForceDeficit, o.maxForceDeficit);
}

namespace {
// The split's constrained quantities: each unit's fascicle strain and force deficit, the lumped
// replay's passive excess (`lumped`)
ConstrainedValues unitValues(const TricepsSummary& u, const StrideSummary& lumped) {
    return {std::max(u.soleus.maxFascicleStrain, u.gastrocnemius.maxFascicleStrain),
            lumped.maxPassiveExcessMoment,
            std::max(u.soleus.maxForceDeficit, u.gastrocnemius.maxForceDeficit)};
}

ClutchEventSpec eventSpec(ClutchEventSpec::Kind kind, double value) {
    ClutchEventSpec e;
    e.kind = kind;
    e.value = kind == ClutchEventSpec::Kind::Angle ? units::fromDegrees(value) : value;
    if (kind == ClutchEventSpec::Kind::Automatic) e.value = 0;
    return e;
}
}  // namespace

DesignEvaluator::DesignEvaluator(const AnkleModel& model, const ModelParams& params,
                                 const std::vector<Stride>& strides, const DesignSpec& spec,
                                 Warnings& warnings)
    : model_(model), params_(params), spec_(spec) {
    if (strides.empty()) throw InputError("no stride to design for");
    validate(spec_, "design");
    if (spec_.family.usesTableLaw())
        table_ = makeTableLaw(spec_.tableStretch, spec_.tableForce, "design: spring.table");
    ClutchOptions clutch;
    clutch.prominenceThreshold = spec_.prominenceThreshold;
    for (const Stride& s : strides)
        strides_.push_back(prepareStride(model, params.muscle, s, clutch, warnings));
    timings_.resize(strides_.size());
    if (spec_.compensation == Compensation::Muscle && !params.hasDorsiflexor)
        throw SettingError("compensation", "muscle",
                           "needs a dorsiflexor, and model '" + params.name +
                               "' has no dorsiflexor block (docs/model.md §12)");
    SummarizerOptions options{spec_.passiveExcess, spec_.metabolics, spec_.compensation,
                              spec_.pfShare,       params.body.mass, spec_.speed};
    options.deviceMass = spec_.deviceMass;
    for (const PreparedStride& p : strides_) {
        const InverseReplay& replay = p.replay;
        std::vector<double> omega;
        replay.difference().apply(p.stride().angle, omega);
        angularVelocity_.push_back(std::move(omega));
        std::vector<double> pct(p.stride().size());
        for (std::size_t i = 0; i < pct.size(); ++i) pct[i] = p.stride().percent(i);
        percent_.push_back(std::move(pct));
        summarizers_.push_back(std::make_unique<StrideSummarizer>(
            replay, params.hasDorsiflexor ? &params_.dorsiflexor : nullptr, p.dfLength,
            p.dfMomentArm, options));
        noExo_.push_back(summarizers_.back()->noExo());
    }
    if (spec_.triceps.split) addSplits(options);
    ConstrainedValues worst;
    for (std::size_t j = 0; j < strides_.size(); ++j) worst.takeWorst(noExoValues(j));
    noExoStatistics_ = summarizeStrides(noExo_);
    noExoEvaluation_.valid = true;
    noExoEvaluation_.statistics = noExoStatistics_;
    noExoEvaluation_.margins = marginsOf(0.0, worst);
    noExoEvaluation_.feasible =
        std::all_of(noExoEvaluation_.margins.begin(), noExoEvaluation_.margins.end(),
                    [](double m) { return m >= 0; });
}

void DesignEvaluator::addSplits(const SummarizerOptions& options) {
    const TricepsChoice& t = spec_.triceps;
    std::vector<const Stride*> strides;
    for (const PreparedStride& p : strides_) strides.push_back(&p.stride());
    checkTricepsChoice(t, strides);
    for (std::size_t j = 0; j < strides_.size(); ++j) {
        const StrideSummarizer& s = *summarizers_[j];
        splits_.push_back(std::make_unique<TricepsSplit>(
            params_, t.params, strides_[j].replay, t.kneeAngle[j], t.kneeMoment[j], t.knee, options,
            s.compensationCost(), s.noExoSeries(), s.noExo()));
        noExo_[j] = splits_.back()->noExo();
    }
}

ConstrainedValues DesignEvaluator::noExoValues(std::size_t j) const {
    const StrideSummary& s = noExo_[j];
    if (splits_.empty()) return {s.maxFascicleStrain, s.maxPassiveExcessMoment, s.maxForceDeficit};
    const TricepsSummary& u = splits_[j]->noExoUnitSummary();
    return unitValues(u, s);
}

const ClutchTiming& DesignEvaluator::timing(std::size_t j, const ClutchEventSpec& engage,
                                            const ClutchEventSpec& disengage) const {
    const TimingKey key{static_cast<int>(engage.kind), engage.value,
                        static_cast<int>(disengage.kind), disengage.value};
    std::lock_guard<std::mutex> lock(cacheMutex_);
    auto& cache = timings_[j];
    auto it = cache.find(key);
    if (it == cache.end()) {
        const Stride& s = strides_[j].stride();
        ClutchOptions options;
        options.prominenceThreshold = spec_.prominenceThreshold;
        options.engage = engage;
        options.disengage = disengage;
        it = cache
                 .emplace(key,
                          std::make_unique<ClutchTiming>(calcClutchTiming(
                              s.time, s.angle, s.periodic, s.period, options, strides_[j].label)))
                 .first;
    }
    return *it->second;  // entries are never removed: the reference stays valid
}

double DesignEvaluator::slackAtAngle(double thetaOn) const {
    std::lock_guard<std::mutex> lock(cacheMutex_);
    auto it = slackAtAngle_.find(thetaOn);
    if (it == slackAtAngle_.end())
        it = slackAtAngle_.emplace(thetaOn, calcGeometry(model_, {thetaOn}).length.at(0)).first;
    return it->second;
}

SpringDevice DesignEvaluator::springOf(const Design& d) const {
    SpringDevice device;
    device.leverRatio = d[DesignParam::Lever];
    device.law = springLawOf(spec_.family, d, params_.muscle.tendonStiffness, table_);
    return device;
}

ExoDevice DesignEvaluator::forwardDevice(const Design& d) const {
    using P = DesignParam;
    const std::string problem = checkDesign(spec_, d);
    if (!problem.empty()) throw InputError("design: " + problem);
    switch (spec_.family.engagement) {
        case Engagement::Powered:
            return ExoDevice::powered(poweredOf(d), "design");
        case Engagement::Angle: {
            const double thetaOn = units::fromDegrees(d[P::ThetaOn]);
            return ExoDevice::angleSpring(springOf(d), thetaOn, slackAtAngle(thetaOn), "design");
        }
        case Engagement::Ratchet:
            break;
    }
    return ExoDevice::ratchetSpring(springOf(d), "design");
}

PoweredProfile DesignEvaluator::poweredOf(const Design& d) const {
    using P = DesignParam;
    return {d[P::Onset], d[P::Peak], d[P::Release], d[P::Torque]};
}

ClutchOptions DesignEvaluator::clutchOptions(const Design& d) const {
    ClutchOptions options;
    options.prominenceThreshold = spec_.prominenceThreshold;
    if (spec_.family.engagement == Engagement::Ratchet) {
        options.engage = eventSpec(d.engageKind, d[DesignParam::Engage]);
        options.disengage = eventSpec(d.disengageKind, d[DesignParam::Disengage]);
    }
    return options;
}

void DesignEvaluator::assistance(const Design& d, std::size_t j, Scratch& scratch) const {
    using P = DesignParam;
    const InverseReplay& replay = strides_[j].replay;
    if (!spec_.family.isSpring()) {
        calcPoweredAssistance(poweredOf(d), percent_[j], replay.momentArm(), angularVelocity_[j],
                              scratch.exo);
        return;
    }
    const SpringDevice device = springOf(d);
    const std::size_t n = replay.mtuLength().size();
    double slack;
    if (spec_.family.engagement == Engagement::Angle) {
        const double thetaOn = units::fromDegrees(d[P::ThetaOn]);
        scratch.engaged = angleEngagement(replay.stride().angle, thetaOn);
        slack = slackAtAngle(thetaOn);
    } else {
        const ClutchTiming& t = timing(j, eventSpec(d.engageKind, d[P::Engage]),
                                       eventSpec(d.disengageKind, d[P::Disengage]));
        scratch.engaged.resize(n);
        for (std::size_t i = 0; i < n; ++i) scratch.engaged[i] = t.engaged(i);
        slack = t.engageIndex < n ? replay.mtuLength()[t.engageIndex] : 0.0;
    }
    calcSpringAssistance(device, replay.mtuLength(), replay.momentArm(), replay.mtuVelocity(),
                         scratch.engaged, slack, scratch.exo);
}

DesignEvaluation DesignEvaluator::evaluate(const Design& design) const {
    Scratch scratch;
    return evaluate(design, scratch);
}

ConstrainedValues DesignEvaluator::strideSummary(std::size_t j, double kFraction,
                                                 Scratch& scratch) const {
    scratch.summaries.push_back(summarizers_[j]->summarize(scratch.exo, kFraction, scratch.replay));
    StrideSummary& s = scratch.summaries.back();
    if (splits_.empty()) return {s.maxFascicleStrain, s.maxPassiveExcessMoment, s.maxForceDeficit};
    strides_[j].replay.run(scratch.exo, spec_.passiveExcess, scratch.lumped);
    splits_[j]->price(scratch.lumped, s, &scratch.units);
    return unitValues(scratch.units, s);
}

std::vector<double> DesignEvaluator::marginsOf(double peakExoMoment,
                                               const ConstrainedValues& v) const {
    const DesignConstraints& c = spec_.constraints;
    std::vector<double> margins;
    if (!std::isnan(c.maxExoTorque)) margins.push_back(c.maxExoTorque - peakExoMoment);
    if (!std::isnan(c.maxFascicleStrain))
        margins.push_back(c.maxFascicleStrain - v.maxFascicleStrain);
    if (!std::isnan(c.maxPassiveExcessMoment))
        margins.push_back(c.maxPassiveExcessMoment - v.maxPassiveExcessMoment);
    if (c.noForceDeficit) margins.push_back(-v.maxForceDeficit);
    return margins;
}

DesignEvaluation DesignEvaluator::evaluate(const Design& d, Scratch& scratch) const {
    DesignEvaluation e;
    e.invalid = checkDesign(spec_, d);
    e.valid = e.invalid.empty();
    if (!e.valid) return e;
    ConstrainedValues worst;
    scratch.summaries.clear();
    const double kFraction = spec_.family.hasStiffness() ? d[DesignParam::K] : 0.0;
    for (std::size_t j = 0; j < strides_.size(); ++j) {
        assistance(d, j, scratch);
        worst.takeWorst(strideSummary(j, kFraction, scratch));
        for (double m : scratch.exo.moment) e.peakExoMoment = std::max(e.peakExoMoment, m);
    }
    e.statistics = summarizeStrides(scratch.summaries);
    e.margins = marginsOf(e.peakExoMoment, worst);
    e.feasible = std::all_of(e.margins.begin(), e.margins.end(), [](double m) { return m >= 0; });
    return e;
}

std::vector<StrideSeries> DesignEvaluator::series(const Design& d) const {
    const std::string problem = checkDesign(spec_, d);
    if (!problem.empty()) throw InputError("design: " + problem);
    Scratch scratch;
    std::vector<StrideSeries> out(strides_.size());
    for (std::size_t j = 0; j < strides_.size(); ++j) {
        assistance(d, j, scratch);
        strides_[j].replay.run(scratch.exo, spec_.passiveExcess, out[j]);
    }
    return out;
}

std::vector<TricepsSeries> DesignEvaluator::tricepsSeries(const Design& d) const {
    std::vector<TricepsSeries> out;
    if (splits_.empty()) return out;
    const std::vector<StrideSeries> lumped = series(d);
    for (std::size_t j = 0; j < strides_.size(); ++j) {
        StrideSummary ignored;
        out.push_back(splits_[j]->price(lumped[j], ignored));
        out.back().netKneeMoment = splits_[j]->kneeMoment();
    }
    return out;
}

std::vector<ClutchTiming> DesignEvaluator::clutchTimings(const Design& d) const {
    std::vector<ClutchTiming> out;
    for (std::size_t j = 0; j < strides_.size(); ++j)
        out.push_back(spec_.family.engagement != Engagement::Ratchet
                          ? strides_[j].clutch()
                          : timing(j, eventSpec(d.engageKind, d[DesignParam::Engage]),
                                   eventSpec(d.disengageKind, d[DesignParam::Disengage])));
    return out;
}

}  // namespace exotendon
