#include "exotendon/sweep/Sweep.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/inverse/DorsiflexorDemand.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

namespace {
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

SweepResult runSweep(const AnkleModel& model, const ModelParams& params,
                     const std::vector<Stride>& strides, const SweepOptions& options) {
    if (strides.empty()) throw InputError("no stride to sweep");
    if (options.compensation == Compensation::Muscle && !params.hasDorsiflexor)
        throw ParameterError("compensation", "muscle",
                             "needs a dorsiflexor, and model '" + params.name +
                                 "' has no dorsiflexor block (docs/model.md §12)");
    if (!(options.pfShare >= 0 && options.pfShare <= 1))
        throw ParameterError("pfShare", formatNumber(options.pfShare),
                             "the plantarflexors' share of whole-body cost must lie in [0, 1]");
    SweepResult result;
    result.tendonStiffness = params.muscle.tendonStiffness;
    result.passiveExcess = options.passiveExcess;
    result.metabolics = options.metabolics;
    result.compensation = options.compensation;
    result.hasDorsiflexor = params.hasDorsiflexor;
    result.pfShare = options.pfShare;

    std::vector<PreparedStride> prepared;
    std::vector<Geometry> dfGeometry;
    for (const Stride& stride : strides) {
        prepared.push_back(
            prepareStride(model, params.muscle, stride, options.clutch, result.warnings));
        if (params.hasDorsiflexor)
            dfGeometry.push_back(calcDorsiflexorGeometry(model, stride.angle));
    }
    double rSum = 0;
    for (const PreparedStride& p : prepared) rSum += p.replay.meanMomentArm();
    result.meanMomentArm = rSum / static_cast<double>(prepared.size());
    result.kFractions =
        normalizeStiffnessGrid(options.stiffnessRotational.empty()
                                   ? options.stiffnessFractions
                                   : fractionsOf(options.stiffnessRotational, result.meanMomentArm,
                                                 params.muscle.tendonStiffness));
    const std::size_t nk = result.kFractions.size();

    for (std::size_t si = 0; si < prepared.size(); ++si) {
        const InverseReplay& replay = prepared[si].replay;
        StrideSweep ss;
        ss.stride = strides[si];
        ss.clutch = prepared[si].clutch();
        ss.exoSlackLength = replay.exoSlackLength();
        ss.meanMomentArm = replay.meanMomentArm();
        StrideSeries scratch;    // reused when the series are not kept
        StrideSeries dfScratch;  // the dorsiflexor's replay, reused
        if (options.keepSeries) ss.series.resize(nk);
        for (std::size_t j = 0; j < nk; ++j) {
            const double kExo = result.kFractions[j] * params.muscle.tendonStiffness;
            StrideSeries& series = options.keepSeries ? ss.series[j] : scratch;
            replay.run(kExo, options.passiveExcess, series);
            const auto summarize = [&] {
                return summarizeStride(series, params.muscle, result.kFractions[j],
                                       ss.meanMomentArm, ss.compensationCost, params.body.mass,
                                       options.speed, options.metabolics);
            };
            if (j == 0) {
                ss.compensationCost = compensationCostOf(summarize());
                ss.baseline = calcBaselineConditions(series, params.muscle.optimalFascicleLength);
            }
            StrideSummary summary = summarize();
            if (params.hasDorsiflexor) {
                // Without compensation the demand is the data's own, as at K_EXO = 0: the same
                // replay, so its results are copied rather than recomputed.
                const bool noCompensation =
                    j > 0 && std::all_of(series.dfMomentMtu.begin(), series.dfMomentMtu.end(),
                                         [](double m) { return m == 0; });
                if (noCompensation) {
                    copyDorsiflexor(summary, ss.summaries.front());
                } else {
                    replayDorsiflexor(params.dorsiflexor, ss.stride, series, dfGeometry[si].length,
                                      dfGeometry[si].momentArm, ss.clutch, dfScratch);
                    addDorsiflexor(summary, dfScratch, params.dorsiflexor.muscle,
                                   options.metabolics);
                }
                if (j == 0) ss.dfWMetNoExo = summary.dfWMet;
            }
            applyCompensation(summary, ss.dfWMetNoExo, options.compensation, params.body.mass,
                              options.speed);
            setWholeBodyChange(summary, j == 0 ? summary.wTotal : ss.summaries.front().wTotal,
                               options.pfShare);
            ss.summaries.push_back(summary);
        }
        result.strides.push_back(std::move(ss));
    }

    std::vector<std::vector<StrideSummary>> perStiffness(nk);
    for (std::size_t j = 0; j < nk; ++j)
        for (const StrideSweep& ss : result.strides) perStiffness[j].push_back(ss.summaries[j]);
    StiffnessSummary summary = summarizeStiffnessGrid(result.kFractions, perStiffness);
    result.statistics = std::move(summary.statistics);
    result.normalized = std::move(summary.normalized);
    result.sweetSpot = summary.sweetSpot;
    for (const StrideSweep& ss : result.strides) {
        const std::string broken = describeBrokenConditions(ss.baseline);
        if (broken.empty()) continue;
        std::string text = "model '" + params.name +
                           "' breaks the baseline conditions of §9 at "
                           "K_EXO = 0 on stride " +
                           std::to_string(ss.stride.index) + ": ";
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
