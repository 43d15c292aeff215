#include "exotendon/sweep/Sweep.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/inverse/StridePreparation.h"

namespace exotendon {

SweepResult runSweep(const AnkleModel& model, const ModelParams& params,
                     const std::vector<Stride>& strides, const SweepOptions& options) {
    if (strides.empty()) throw InputError("no stride to sweep");
    SweepResult result;
    result.kFractions = normalizeStiffnessGrid(options.stiffnessFractions);
    result.tendonStiffness = params.muscle.tendonStiffness;
    result.passiveExcess = options.passiveExcess;
    const std::size_t nk = result.kFractions.size();

    for (const Stride& stride : strides) {
        const PreparedStride prepared =
            prepareStride(model, params.muscle, stride, options.clutch, result.warnings);
        const InverseReplay& replay = prepared.replay;
        StrideSweep strideSweep;
        strideSweep.stride = stride;
        strideSweep.clutch = prepared.clutch();
        strideSweep.exoSlackLength = replay.exoSlackLength();
        strideSweep.meanMomentArm = replay.meanMomentArm();
        StrideSeries scratch;  // reused when the series are not kept
        ReplayScratch fast;    // the summaries-only replay's working arrays
        if (options.keepSeries) strideSweep.series.resize(nk);
        for (std::size_t j = 0; j < nk; ++j) {
            const double kExo = result.kFractions[j] * params.muscle.tendonStiffness;
            if (!options.keepSeries && j > 0) {
                // K_EXO = 0 (j = 0) is replayed in full: the baseline conditions need its series.
                const SummaryContext context{result.kFractions[j], strideSweep.compensationCost,
                                             params.body.mass, options.speed};
                strideSweep.summaries.push_back(
                    replay.summarize(kExo, options.passiveExcess, context, fast));
                continue;
            }
            StrideSeries& series = options.keepSeries ? strideSweep.series[j] : scratch;
            replay.run(kExo, options.passiveExcess, series);
            const auto summarize = [&] {
                return summarizeStride(series, params.muscle, result.kFractions[j],
                                       strideSweep.meanMomentArm, strideSweep.compensationCost,
                                       params.body.mass, options.speed);
            };
            if (j == 0) {
                strideSweep.compensationCost = compensationCostOf(summarize());
                strideSweep.baseline =
                    calcBaselineConditions(series, params.muscle.optimalFascicleLength);
            }
            strideSweep.summaries.push_back(summarize());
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
