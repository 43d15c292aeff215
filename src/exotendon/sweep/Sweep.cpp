#include "exotendon/sweep/Sweep.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/model/AnkleModel.h"

namespace exotendon {

namespace {
// The grid in N·m/rad as fractions of K_SEE: k_frac = k_rot/(K_SEE·r̄²).
std::vector<double> fractionsOf(const std::vector<double>& rotational, double meanMomentArm,
                                double tendonStiffness) {
    if (rotational.empty())
        throw SettingError("stiffnessRotational", "", "the rotational stiffness grid is empty");
    const double perFraction = tendonStiffness * meanMomentArm * meanMomentArm;  // N·m/rad
    if (!(perFraction > 0)) throw InputError("the mean moment arm is 0: no rotational stiffness");
    std::vector<double> k;
    for (double v : rotational) {
        if (!std::isfinite(v) || v < 0)
            throw SettingError("stiffnessRotational", formatNumber(v),
                               "rotational stiffnesses must be finite and >= 0 N m/rad");
        k.push_back(v / perFraction);
    }
    return k;
}

// One stride over the grid `kFractions` (K_EXO = 0 first): the K_EXO = 0 row from its series
// (the baseline conditions need them), the others by the replay's series sink when the series
// are kept, else by its totals sink (only where the spring acts, inverse/StrideSummarizer.h).
StrideSweep sweepStride(const PreparedStride& p, const ModelParams& params,
                        const SummarizerOptions& options, const std::vector<double>& kFractions,
                        bool keepSeries, const TricepsChoice& triceps, std::size_t strideIndex) {
    const InverseReplay& replay = p.replay;
    const StrideSummarizer summarizer(replay, params.hasDorsiflexor ? &params.dorsiflexor : nullptr,
                                      p.dfLength, p.dfMomentArm, options);
    StrideSweep out;
    out.stride = p.stride();
    out.clutch = replay.clutch();
    out.exoSlackLength = replay.exoSlackLength();
    out.meanMomentArm = replay.meanMomentArm();
    out.compensationCost = summarizer.compensationCost();
    out.dfWMetNoExo = summarizer.noExo().dfWMet;
    out.baseline =
        calcBaselineConditions(summarizer.noExoSeries(), params.muscle.optimalFascicleLength);
    out.summaries.push_back(summarizer.noExo());
    out.summaries.back().kFraction = kFractions[0];
    if (keepSeries) {
        out.series.resize(kFractions.size());
        out.series[0] = summarizer.noExoSeries();
    }
    StrideSummarizer::Scratch scratch;
    StrideSeries dfScratch;
    for (std::size_t j = 1; j < kFractions.size(); ++j) {
        const double kExo = kFractions[j] * params.muscle.tendonStiffness;
        if (!keepSeries) {
            out.summaries.push_back(summarizer.summarize(kExo, kFractions[j], scratch));
            continue;
        }
        replay.run(kExo, options.policy, out.series[j]);
        out.summaries.push_back(
            summarizer.summarizeSeries(out.series[j], kFractions[j], dfScratch));
    }
    if (triceps.split)
        out.triceps = sweepTriceps(p, params, triceps, strideIndex, options, kFractions, out.series,
                                   out.compensationCost, out.summaries, keepSeries)
                          .series;
    return out;
}
}  // namespace

SweepResult runSweep(const AnkleModel& model, const ModelParams& params,
                     const std::vector<Stride>& strides, const SweepOptions& options) {
    if (strides.empty()) throw InputError("no stride to sweep");
    Warnings warnings;
    const std::vector<StrideGeometry> prepared =
        prepareStrideGeometry(model, strides, options.clutch, warnings);
    return runSweep(prepared, params, options, warnings);
}

namespace {

/// Refuses options and strides the sweep cannot run (SettingError, InputError)
void checkSweepInputs(const std::vector<StrideGeometry>& strides, const ModelParams& params,
                      const SweepOptions& options) {
    if (strides.empty()) throw InputError("no stride to sweep");
    if (options.compensation == Compensation::Muscle && !params.hasDorsiflexor)
        throw SettingError("compensation", "muscle",
                           "needs a dorsiflexor, and model '" + params.name +
                               "' has no dorsiflexor block (docs/model.md §12)");
    if (!(options.pfShare >= 0 && options.pfShare <= 1))
        throw SettingError("pfShare", formatNumber(options.pfShare),
                           "the plantarflexors' share of whole-body cost must lie in [0, 1]");
    checkDeviceMass(options.deviceMass, options.pfShare);
    std::vector<const Stride*> strideList;
    for (const StrideGeometry& g : strides) strideList.push_back(&g.stride);
    checkTricepsChoice(options.triceps, strideList);
    for (const StrideGeometry& g : strides)
        if (params.hasDorsiflexor && g.dfLength.size() != g.stride.size())
            throw InputError("stride " + std::to_string(g.stride.index) +
                             " was prepared without the dorsiflexor's path (prepare it with a "
                             "model that has the dorsiflexor block)");
}

/// The warnings of a finished sweep: broken baseline conditions per stride, a sweet spot at the
/// grid's edge
void addSweepWarnings(SweepResult& result, const ModelParams& params) {
    const std::size_t nk = result.kFractions.size();
    for (const StrideSweep& strideSweep : result.strides) {
        const std::string broken = describeBrokenConditions(strideSweep.baseline);
        if (broken.empty()) continue;
        std::string text = "model '" + params.name +
                           "' breaks the baseline conditions of §9 at "
                           "K_EXO = 0 on stride " +
                           std::to_string(strideSweep.stride.index) + ": ";
        for (char c : broken) text += c == '\n' ? std::string("; ") : std::string(1, c);
        result.warnings.push_back(text +
                                  "its results at K_EXO > 0 rest on a baseline the paper's model "
                                  "does not have; fit the model to this walking first with "
                                  "{calibrate}");
    }
    if (result.sweetSpot.atGridEdge && nk > 1)
        result.warnings.push_back(
            "the minimum total metabolic cost lies at the edge of the stiffness grid (k_frac = " +
            std::to_string(result.sweetSpot.kFraction) + "); widen the grid to bracket it");
}

}  // namespace

SweepResult runSweep(const std::vector<StrideGeometry>& strides, const ModelParams& params,
                     const SweepOptions& options, const Warnings& warnings) {
    checkSweepInputs(strides, params, options);
    SweepResult result;
    result.warnings = warnings;
    result.tendonStiffness = params.muscle.tendonStiffness;
    result.passiveExcess = options.passiveExcess;
    result.metabolics = options.metabolics;
    result.compensation = options.compensation;
    result.hasDorsiflexor = params.hasDorsiflexor;
    result.pfShare = options.pfShare;
    result.deviceMass = options.deviceMass;
    result.tricepsSplit = options.triceps.split;
    result.kneeCompensation = options.triceps.knee;

    // Every replay set up first: a grid in N·m/rad needs the mean moment arm over strides.
    std::vector<PreparedStride> prepared;
    for (const StrideGeometry& g : strides) prepared.push_back(prepareStride(g, params.muscle));
    double rSum = 0;  // as summarizeStiffnessGrid averages them
    for (const PreparedStride& p : prepared) rSum += p.replay.meanMomentArm();
    const double meanMomentArm = rSum / static_cast<double>(prepared.size());
    result.kFractions =
        normalizeStiffnessGrid(options.stiffnessRotational.empty()
                                   ? options.stiffnessFractions
                                   : fractionsOf(options.stiffnessRotational, meanMomentArm,
                                                 params.muscle.tendonStiffness));
    const std::size_t nk = result.kFractions.size();

    const SummarizerOptions summarizerOptions{
        options.passiveExcess, options.metabolics, options.compensation, options.pfShare,
        params.body.mass,      options.speed,      options.section12,    options.deviceMass};
    for (std::size_t si = 0; si < strides.size(); ++si)
        result.strides.push_back(sweepStride(prepared[si], params, summarizerOptions,
                                             result.kFractions, options.keepSeries, options.triceps,
                                             si));

    std::vector<double> momentArms;
    for (const StrideSweep& strideSweep : result.strides)
        momentArms.push_back(strideSweep.meanMomentArm);
    std::vector<std::vector<StrideSummary>> perStiffness(nk);
    for (std::size_t j = 0; j < nk; ++j)
        for (const StrideSweep& strideSweep : result.strides)
            perStiffness[j].push_back(strideSweep.summaries[j]);
    StiffnessSummary summary = summarizeStiffnessGrid(result.kFractions, perStiffness, momentArms);
    result.meanMomentArm = summary.meanMomentArm;
    result.statistics = std::move(summary.statistics);
    result.normalized = std::move(summary.normalized);
    result.sweetSpot = summary.sweetSpot;
    addSweepWarnings(result, params);
    return result;
}

}  // namespace exotendon
