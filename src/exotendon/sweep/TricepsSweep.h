#pragma once
/// @file
/// `--triceps split` in a sweep (§13.2, §13.3): at every stiffness of a stride the lumped
/// replay's demand is shared between the soleus and the gastrocnemius and each unit replayed
/// (replayTriceps), then priced with the knee (summarizeTriceps, K_EXO = 0 the reference). The
/// split's W_met = W_met,SOL + W_met,GAS replaces the lumped unit's in W_total, W_comp,knee
/// joins it, and W_dev and the whole-body estimate follow from the split W_total(0). The lumped
/// run (the default) is untouched.

#include <string>
#include <vector>

#include "exotendon/core/Triceps.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/inverse/TricepsReplay.h"
#include "exotendon/inverse/TricepsSplit.h"

namespace exotendon {

/// "lumped" or "split"; otherwise a SettingError of `triceps`.
bool parseTricepsSplit(const std::string& name);

/// Both units' replays of one stride at every stiffness.
struct StrideTriceps {
    std::vector<TricepsSeries> series;  ///< per stiffness (kept only with the series)
};

/// The split of one stride over its grid `kFractions`: replays both units on the lumped
/// replays `pf` (one per stiffness; an empty vector: replayed here from `prepared`), fills the
/// §13.2 columns of `summaries` (one per stiffness, K_EXO = 0 first) and reprices W_total,
/// W_dev and the whole-body estimate. `compensationCost` C of the stride. Returns the units'
/// series when `keepSeries`.
StrideTriceps sweepTriceps(const PreparedStride& prepared, const ModelParams& params,
                           const TricepsChoice& choice, std::size_t strideIndex,
                           const SummarizerOptions& options, const std::vector<double>& kFractions,
                           const std::vector<StrideSeries>& pf, double compensationCost,
                           std::vector<StrideSummary>& summaries, bool keepSeries);

}  // namespace exotendon
