#include "exotendon/sweep/TricepsSweep.h"

#include "exotendon/core/Errors.h"

namespace exotendon {

bool parseTricepsSplit(const std::string& name) {
    if (name == "lumped") return false;
    if (name == "split") return true;
    throw SettingError("triceps", name, "expected lumped or split");
}

StrideTriceps sweepTriceps(const PreparedStride& prepared, const ModelParams& params,
                           const TricepsChoice& choice, std::size_t strideIndex,
                           const SummarizerOptions& o, const std::vector<double>& kFractions,
                           const std::vector<StrideSeries>& pf, double compensationCost,
                           std::vector<StrideSummary>& summaries, bool keepSeries) {
    const InverseReplay& replay = prepared.replay;
    const double kSee = params.muscle.tendonStiffness;
    StrideSeries scratch;
    // the lumped replay at stiffness j: the sweep's series, else replayed here
    const auto lumped = [&](std::size_t j) -> const StrideSeries& {
        if (!pf.empty()) return pf[j];
        replay.run(kFractions[j] * kSee, o.policy, scratch);
        return scratch;
    };
    const TricepsSplit split(params, choice.params, replay, choice.kneeAngle.at(strideIndex),
                             choice.kneeMoment.at(strideIndex), choice.knee, o, compensationCost,
                             lumped(0), summaries[0]);
    summaries[0] = split.noExo();
    std::vector<TricepsSeries> units(kFractions.size());
    units[0] = split.noExoUnits();
    for (std::size_t j = 1; j < kFractions.size(); ++j)
        units[j] = split.price(lumped(j), summaries[j]);
    StrideTriceps out;
    if (!keepSeries) return out;
    for (TricepsSeries& u : units) u.netKneeMoment = split.kneeMoment();
    out.series = std::move(units);
    return out;
}

}  // namespace exotendon
