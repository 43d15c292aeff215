#pragma once
/// @file
/// The soleus + gastrocnemius split of one stride under any device (§13.2–§13.4), the one place
/// a sweep (sweep/TricepsSweep.h) and a design (design/DesignEvaluator.h) price it. Set up once
/// per stride on its lumped replay without exo: both units' paths, and the units replayed on
/// that replay's demand, the knee's reference (K_EXO = 0). Then per lumped replay of a device
/// (its series, InverseReplay::run), both units are replayed on its demand (replayTriceps) and
/// priced with the knee against the reference (summarizeTriceps); the lumped replay's summary
/// takes the split's columns: W_met = W_met,SOL + W_met,GAS of the chosen model replaces the
/// lumped unit's (kept as lumpedWMet), W_comp,knee joins W_total, W_comp stays the lumped
/// replay's, and W_dev and the whole-body estimate are repriced from the split W_total(0).

#include <vector>

#include "exotendon/core/Triceps.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/inverse/TricepsReplay.h"

namespace exotendon {

class TricepsSplit {
  public:
    /// The split of the stride of `replay` (the lumped replay; it must outlive this) with the
    /// units `triceps`, the knee flexion `kneeAngle` [rad] and net knee moment `kneeMoment`
    /// [N·m] (flexion positive, one per sample), the knee priced by `knee` with the stride's C
    /// `compensationCost` [J/(N·m·s)], the rest by `options` (policy, metabolic model, body mass,
    /// speed, device mass, PF share, §12's whole-body estimate). `noExoSeries` and `noExo` are
    /// the lumped replay's series and summary at K_EXO = 0; `model` the lumped model (its
    /// skeleton gives the soleus's path). Throws as calcTricepsPaths and replayTriceps do.
    TricepsSplit(const ModelParams& model, const TricepsParams& triceps,
                 const InverseReplay& replay, const std::vector<double>& kneeAngle,
                 std::vector<double> kneeMoment, KneeCompensation knee,
                 const SummarizerOptions& options, double compensationCost,
                 const StrideSeries& noExoSeries, StrideSummary noExo);

    /// The split's K_EXO = 0 summary (the lumped one with §13.2's columns; W_comp,knee 0).
    const StrideSummary& noExo() const { return noExo_; }
    /// Both units replayed on the lumped no-exo demand: the knee's reference.
    const TricepsSeries& noExoUnits() const { return noExoUnits_; }
    /// Their summary against themselves (their fascicle strains, force deficits; knee 0).
    const TricepsSummary& noExoUnitSummary() const { return noExoUnitSummary_; }
    /// The net knee moment m_K per sample [N·m] (flexion positive).
    const std::vector<double>& kneeMoment() const { return kneeMoment_; }

    /// Both units on the demand of the lumped replay `pf` (any device's series, run()), priced
    /// against the reference: `summary`, the lumped summary of the same replay, takes §13.2's
    /// columns and its W_total, W_dev and whole-body estimate are repriced. `units` (if given)
    /// receives the units' summary (their fascicle strains and force deficits). Returns the
    /// units' replays. Safe to call from several threads at once.
    TricepsSeries price(const StrideSeries& pf, StrideSummary& summary,
                        TricepsSummary* units = nullptr) const;

  private:
    // `withExo`'s columns into `r`, its totals repriced against wTotalNoExo_
    TricepsSummary priceUnits(const TricepsSeries& withExo, StrideSummary& r) const;

    const InverseReplay& replay_;
    TricepsParams triceps_;
    TricepsPaths paths_;
    std::vector<double> kneeMoment_;
    KneeCompensation knee_;
    SummarizerOptions options_;
    double compensationCost_;
    TricepsSeries noExoUnits_;
    TricepsSummary noExoUnitSummary_;
    StrideSummary noExo_;
    double wTotalNoExo_ = 0;  // the split W_total(0) without the device
};

/// §13.2's columns of `r` from the units' summary `t` and replays `s` (`p` their parameters):
/// every per-unit column, ∫m_K,GAS, W_comp,knee (both prices) and W_met = t.wMet (the lumped
/// unit's kept in lumpedWMet). W_total is not recomputed here.
void setTricepsColumns(StrideSummary& r, const TricepsSummary& t, const TricepsSeries& s,
                       const TricepsParams& p);

}  // namespace exotendon
