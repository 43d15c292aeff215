#pragma once
/// @file
/// The summary of one stride (§7, with every column of §12) under many devices, each at a
/// fraction of a full replay's cost. Set up once per stride: the replay without exo in full
/// (run(): its series give C, the dorsiflexor's own cost W_met,DF(0) and W_total(0), exactly as
/// a sweep's K_EXO = 0 row), and the baselines of the plantarflexor replay and of the
/// dorsiflexor's (InverseReplay::calcBaseline). Then per device, InverseReplay::calcTotals
/// replays only the samples the device changes; the dorsiflexor's demand
///   m_DF_total = max(0, −m_PF) + m_DF_mtu
/// changes only where the device's m_DF_mtu differs from the no-exo one, and the dorsiflexor is
/// replayed only there. The summary equals the full path's — run(), summarizeStride(), the
/// dorsiflexor's replayDorsiflexor() and addDorsiflexor(), applyCompensation() and
/// setWholeBodyChange() — to 1e-12 relative (tests/stride_summarizer_test.cpp).
///
/// Example (a stiffness grid on one prepared stride):
/// @code
/// SummarizerOptions o;  // policy, metabolic model, compensation, PF share, mass, speed
/// const StrideSummarizer summarizer(prepared.replay, nullptr, {}, {}, o);
/// StrideSummarizer::Scratch scratch;  // one per thread
/// for (double k : {0.2, 0.4, 0.6})
///     rows.push_back(summarizer.summarize(k * params.muscle.tendonStiffness, k, scratch));
/// @endcode

#include <memory>
#include <optional>
#include <vector>

#include "exotendon/core/ExoAssistance.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/inverse/InverseReplay.h"

namespace exotendon {

/// How a stride's summaries are priced (§7, §12).
struct SummarizerOptions {
    PassiveExcessPolicy policy = PassiveExcessPolicy::Deviate;     ///< §6.4
    MetabolicModel metabolics = MetabolicModel::MinettiAlexander;  ///< drives W_met and C
    Compensation compensation = Compensation::Constant;            ///< prices W_comp
    double pfShare = kDefaultPfShare;  ///< plantarflexors' share of whole-body cost [-]
    double bodyMass = 1;               ///< [kg], > 0
    double speed = 0;                  ///< walking speed [m/s]; ≤ 0 = unknown
    /// §12's columns (every metabolic model, the dorsiflexor, both compensation prices, the
    /// whole-body estimate); false: summaries only, those columns 0 (SummaryField::section12),
    /// the dorsiflexor not replayed, minetti-alexander and the constant compensation only.
    bool section12 = true;
    /// §13.4: the device's mass per leg [kg], priced by deviceMassWork in W_total (W_dev) and the
    /// whole-body estimate; 0 = not worn (the paper)
    double deviceMass = 0;
};

class StrideSummarizer {
  public:
    /// Per-thread working arrays (no allocation after the first call on a stride size).
    class Scratch {
      private:
        friend class StrideSummarizer;
        ReplayScratch pf, df;
        std::vector<double> dfDemand;
        ExoAssistance linear;
    };

    /// `replay` (the plantarflexors' replay of the stride) must outlive the summarizer.
    /// `dorsiflexor` (nullptr: none; copied) with its path per sample of the stride, `dfLength`
    /// L_DF [m] and `dfMomentArm` r_DF > 0 [m] (calcDorsiflexorGeometry). Throws InputError for a
    /// path of another size, SettingError for `compensation = muscle` without a dorsiflexor.
    StrideSummarizer(const InverseReplay& replay, const DorsiflexorParams* dorsiflexor,
                     std::vector<double> dfLength, std::vector<double> dfMomentArm,
                     const SummarizerOptions& options);

    /// The K_EXO = 0 summary (every column).
    const StrideSummary& noExo() const { return noExo_; }
    /// Its series (for §9's baseline conditions).
    const StrideSeries& noExoSeries() const { return noExoSeries_; }
    /// C of the stride [J/(N·m·s)]
    double compensationCost() const { return compensationCost_; }

    /// The summary with the device `exo` (n values per series), StrideSummary::kFraction =
    /// `kFraction` [-]. Throws InputError for series of another size than the stride.
    StrideSummary summarize(const ExoAssistance& exo, double kFraction, Scratch& scratch) const;
    /// The same for the linear spring of §5 at K_EXO = `exoStiffness` [N/m].
    StrideSummary summarize(double exoStiffness, double kFraction, Scratch& scratch) const;
    /// The full path on the series `pf` of the plantarflexors' replay (run()): summarizeStride,
    /// the dorsiflexor replayed in `dfScratch`, the compensation priced. What summarize() equals.
    StrideSummary summarizeSeries(const StrideSeries& pf, double kFraction,
                                  StrideSeries& dfScratch) const;

    const InverseReplay& replay() const { return replay_; }
    const SummarizerOptions& options() const { return options_; }

  private:
    /// W_total(0) without the device: the whole-body estimate's normal walking (§13.4)
    double noExoWithoutDevice() const { return totalWithoutDevice(noExo_); }
    /// W_dev (§13.4) into W_total of `r`, then its whole-body estimate against `wTotalNoExo`
    void addDeviceAndWholeBody(StrideSummary& r, double wTotalNoExo) const;

    const InverseReplay& replay_;
    SummarizerOptions options_;
    std::optional<DorsiflexorParams> dorsiflexor_;  // a copy
    std::vector<double> dfLength_, dfMomentArm_;
    std::unique_ptr<InverseReplay> dfReplay_;  // the dorsiflexor's replay of the no-exo demand
    ReplayBaseline pfBaseline_, dfBaseline_;
    std::vector<double> dfData_, dfMtuNoExo_, dfDemandNoExo_;  // per sample [N·m]
    StrideSeries noExoSeries_;
    StrideSummary noExo_;
    double compensationCost_ = 0;
};

}  // namespace exotendon
