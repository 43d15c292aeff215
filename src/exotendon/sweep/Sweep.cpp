#include "exotendon/sweep/Sweep.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

namespace {
// The grid in N·m/rad as fractions of K_SEE: k_frac = k_rot/(K_SEE·r̄²).
std::vector<double> fractionsOf(const std::vector<double>& rotational, double meanMomentArm,
                                double tendonStiffness) {
    if (rotational.empty())
        throw ParameterError("stiffnessRotational", "", "the rotational stiffness grid is empty");
    const double perFraction = tendonStiffness * meanMomentArm * meanMomentArm;  // N·m/rad
    if (!(perFraction > 0)) throw InputError("the mean moment arm is 0: no rotational stiffness");
    std::vector<double> k;
    for (double v : rotational) {
        if (!std::isfinite(v) || v < 0)
            throw ParameterError("stiffnessRotational", formatNumber(v),
                                 "rotational stiffnesses must be finite and >= 0 N m/rad");
        k.push_back(v / perFraction);
    }
    return k;
}
}  // namespace

std::vector<StrideGeometry> prepareStrideGeometry(const AnkleModel& model,
                                                  const std::vector<Stride>& strides,
                                                  const ClutchOptions& clutch, Warnings& warnings) {
    std::vector<StrideGeometry> out;
    for (const Stride& stride : strides) {
        checkStride(stride, 4);
        const std::string label = "stride " + std::to_string(stride.index);
        StrideGeometry g;
        g.stride = stride;
        g.clutch = calcClutchTiming(stride.time, stride.angle, stride.periodic, stride.period,
                                    clutch, label);
        warnings.insert(warnings.end(), g.clutch.warnings.begin(), g.clutch.warnings.end());
        Geometry path = calcGeometry(model, stride.angle);
        g.mtuLength = std::move(path.length);
        g.momentArm = std::move(path.momentArm);
        if (model.getParams().hasDorsiflexor) {
            Geometry df = calcDorsiflexorGeometry(model, stride.angle);
            g.dfLength = std::move(df.length);
            g.dfMomentArm = std::move(df.momentArm);
        }
        out.push_back(std::move(g));
    }
    return out;
}

SweepResult runSweep(const AnkleModel& model, const ModelParams& params,
                     const std::vector<Stride>& strides, const SweepOptions& options) {
    if (strides.empty()) throw InputError("no stride to sweep");
    Warnings warnings;
    const std::vector<StrideGeometry> prepared =
        prepareStrideGeometry(model, strides, options.clutch, warnings);
    return runSweep(prepared, params, options, warnings);
}

SweepResult runSweep(const std::vector<StrideGeometry>& strides, const ModelParams& params,
                     const SweepOptions& options, const Warnings& warnings) {
    if (strides.empty()) throw InputError("no stride to sweep");
    if (options.compensation == Compensation::Muscle && !params.hasDorsiflexor)
        throw ParameterError("compensation", "muscle",
                             "needs a dorsiflexor, and model '" + params.name +
                                 "' has no dorsiflexor block (docs/model.md §12)");
    if (!options.section12 && (options.metabolics != MetabolicModel::MinettiAlexander ||
                               options.compensation != Compensation::Constant))
        throw ParameterError("section12", "false",
                             "the summaries-only sweep has minetti-alexander and the constant "
                             "compensation only");
    if (!(options.pfShare >= 0 && options.pfShare <= 1))
        throw ParameterError("pfShare", formatNumber(options.pfShare),
                             "the plantarflexors' share of whole-body cost must lie in [0, 1]");
    for (const StrideGeometry& g : strides)
        if (params.hasDorsiflexor && g.dfLength.size() != g.stride.size())
            throw InputError("stride " + std::to_string(g.stride.index) +
                             " was prepared without the dorsiflexor's path (prepare it with a "
                             "model that has the dorsiflexor block)");
    SweepResult result;
    result.warnings = warnings;
    result.tendonStiffness = params.muscle.tendonStiffness;
    result.passiveExcess = options.passiveExcess;
    result.metabolics = options.metabolics;
    result.compensation = options.compensation;
    result.hasDorsiflexor = params.hasDorsiflexor;
    result.pfShare = options.pfShare;

    // Every replay set up first: a grid in N·m/rad needs the mean moment arm over strides.
    std::vector<InverseReplay> replays;
    for (const StrideGeometry& g : strides)
        replays.emplace_back(params.muscle, g.stride, g.mtuLength, g.momentArm, g.clutch);
    double rSum = 0;  // as summarizeStiffnessGrid averages them
    for (const InverseReplay& r : replays) rSum += r.meanMomentArm();
    const double meanMomentArm = rSum / static_cast<double>(replays.size());
    result.kFractions =
        normalizeStiffnessGrid(options.stiffnessRotational.empty()
                                   ? options.stiffnessFractions
                                   : fractionsOf(options.stiffnessRotational, meanMomentArm,
                                                 params.muscle.tendonStiffness));
    const std::size_t nk = result.kFractions.size();

    for (std::size_t si = 0; si < strides.size(); ++si) {
        const StrideGeometry& g = strides[si];
        const InverseReplay& replay = replays[si];
        StrideSweep strideSweep;
        strideSweep.stride = g.stride;
        strideSweep.clutch = replay.clutch();
        strideSweep.exoSlackLength = replay.exoSlackLength();
        strideSweep.meanMomentArm = replay.meanMomentArm();
        if (options.keepSeries) strideSweep.series.resize(nk);
        const auto kExoAt = [&](std::size_t j) {
            return result.kFractions[j] * params.muscle.tendonStiffness;
        };
        if (!options.keepSeries && !options.section12) {
            // The summaries-only replay without §12's columns (they stay 0); K_EXO = 0 (j = 0) is
            // replayed in full: the baseline conditions need its series.
            StrideSeries series;
            ReplayScratch fast;
            replay.run(0.0, options.passiveExcess, series);
            const auto summarize = [&] {
                return summarizeStride(series, params.muscle, result.kFractions[0],
                                       strideSweep.meanMomentArm, strideSweep.compensationCost,
                                       params.body.mass, options.speed, options.metabolics);
            };
            strideSweep.compensationCost = compensationCostOf(summarize());
            strideSweep.baseline =
                calcBaselineConditions(series, params.muscle.optimalFascicleLength);
            StrideSummary summary = summarize();
            for (const auto& field : strideSummaryFields())
                if (isSection12Field(field.second)) summary.*(field.second) = 0;
            strideSweep.summaries.push_back(summary);
            for (std::size_t j = 1; j < nk; ++j) {
                const SummaryContext context{result.kFractions[j], strideSweep.compensationCost,
                                             params.body.mass, options.speed};
                strideSweep.summaries.push_back(
                    replay.summarize(kExoAt(j), options.passiveExcess, context, fast));
            }
            result.strides.push_back(std::move(strideSweep));
            continue;
        }
        // Every column of §12: the K_EXO = 0 row from its series, the others replayed only where
        // the spring acts (inverse/StrideSummarizer.h), or in full when the series are kept.
        const SummarizerOptions summarizerOptions{options.passiveExcess, options.metabolics,
                                                  options.compensation,  options.pfShare,
                                                  params.body.mass,      options.speed};
        const StrideSummarizer summarizer(replay,
                                          params.hasDorsiflexor ? &params.dorsiflexor : nullptr,
                                          g.dfLength, g.dfMomentArm, summarizerOptions);
        strideSweep.compensationCost = summarizer.compensationCost();
        strideSweep.dfWMetNoExo = summarizer.noExo().dfWMet;
        strideSweep.baseline =
            calcBaselineConditions(summarizer.noExoSeries(), params.muscle.optimalFascicleLength);
        StrideSummary noExo = summarizer.noExo();
        noExo.kFraction = result.kFractions[0];
        strideSweep.summaries.push_back(noExo);
        if (options.keepSeries) strideSweep.series[0] = summarizer.noExoSeries();
        StrideSummarizer::Scratch scratch;
        StrideSeries dfScratch;
        for (std::size_t j = 1; j < nk; ++j) {
            if (options.keepSeries) {
                replay.run(kExoAt(j), options.passiveExcess, strideSweep.series[j]);
                strideSweep.summaries.push_back(summarizer.summarizeSeries(
                    strideSweep.series[j], result.kFractions[j], dfScratch));
                continue;
            }
            strideSweep.summaries.push_back(
                summarizer.summarize(kExoAt(j), result.kFractions[j], scratch));
        }
        result.strides.push_back(std::move(strideSweep));
    }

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
    return result;
}

}  // namespace exotendon
