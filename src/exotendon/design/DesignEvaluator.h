#pragma once
/// @file
/// The cost of one design (§11) over every stride: the device's ExoAssistance on each stride
/// (core/ExoDevice.h), the inverse replay (§6) with it, the §7 summary of each stride (with the
/// stride's own compensation cost C from its no-exo replay), their mean ± SD, and the
/// constraints. A constraint holds for the design when it holds on every stride (its margin is
/// the worst stride's): peak exo torque max m_EXO ≤ limit, max L_CE/L_CE0 ≤ limit, peak
/// passive-excess moment ≤ limit, and (if asked) no force deficit. Margins are limit − value
/// (force deficit: −max deficit [N]); a design is feasible when every margin is ≥ 0.
///
/// Device per stride: ratchet springs take the clutch timing of calcClutchTiming with the
/// design's engage/disengage (automatic turning points, % stride or angle) and L_EXO0 = L_MTU at
/// engagement; angle springs act where θ > θ_on with L_EXO0 = L_MTU(θ_on) from the skeleton;
/// the powered profile uses θ̇ = D·θ (the stride's difference operator). Each stride's summary is
/// its StrideSummarizer's (inverse/StrideSummarizer.h: every §12 column, the spec's metabolic
/// model and compensation; the replay run only where the device acts).
///
/// With `spec.triceps.split` (§13.2, §13.3) each stride's summary is the split's, priced by the
/// sweep's own code (inverse/TricepsSplit.h): the lumped replay with the design's device in full
/// (InverseReplay::run), both units replayed on its demand and priced with the knee against the
/// no-exo units, W_total, W_dev and the whole-body estimate repriced from the split W_total(0).
/// The constraints on the muscle then hold for each unit: max L_CE/L_CE0 is the larger of the
/// soleus's and the gastrocnemius's, the force deficit the larger of theirs (each real muscle's
/// fascicle limit and force); the passive-excess moment stays the lumped replay's, as W_comp
/// (the dorsiflexors' compensation of §6.4) does.
///
/// evaluate() is safe to call from several threads at once, each with its own Scratch.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "exotendon/core/DesignSpace.h"
#include "exotendon/core/ExoDevice.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/energetics/SweepStatistics.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/inverse/StrideSummarizer.h"
#include "exotendon/inverse/TricepsSplit.h"

namespace exotendon {

class AnkleModel;

/// What one design gives over the strides.
struct DesignEvaluation {
    bool valid = false;            ///< the design's values are admissible (checkDesign)
    std::string invalid;           ///< why not
    SummaryStatistics statistics;  ///< §7 summary, mean ± SD over strides
    double peakExoMoment = 0;      ///< max over strides of max m_EXO [N·m]
    std::vector<double> margins;   ///< per constraintNames(), the worst stride's
    bool feasible = false;         ///< valid and every margin ≥ 0
};

/// The quantities a design's constraints bound, on one stride or the worst of them.
struct ConstrainedValues {
    double maxFascicleStrain = 0;       ///< max L_CE/L_CE0 [-] (split: of either unit)
    double maxPassiveExcessMoment = 0;  ///< [N·m] (the lumped replay's)
    double maxForceDeficit = 0;         ///< [N] (split: of either unit)
    /// the larger of each
    void takeWorst(const ConstrainedValues& o);
};

class DesignEvaluator {
  public:
    /// Per-thread buffers.
    struct Scratch {
        ExoAssistance exo;
        StrideSummarizer::Scratch replay;
        std::vector<char> engaged;
        std::vector<StrideSummary> summaries;
        StrideSeries lumped;   // the lumped replay with the device (split only)
        TricepsSummary units;  // its units' summary (split only)
    };

    /// Prepares every stride (prepareStride with the automatic clutch and the spec's prominence
    /// threshold; warnings appended to `warnings`; the dorsiflexor's path when the model has one),
    /// replays it without exo (StrideSummarizer) and keeps the model for L_MTU(θ_on). Throws
    /// InputError for no strides or an invalid spec, SettingError for `compensation = muscle`
    /// with a model that has no dorsiflexor and for a triceps choice checkTricepsChoice refuses.
    DesignEvaluator(const AnkleModel& model, const ModelParams& params,
                    const std::vector<Stride>& strides, const DesignSpec& spec, Warnings& warnings);

    /// The design's evaluation (see the file comment).
    DesignEvaluation evaluate(const Design& design, Scratch& scratch) const;
    DesignEvaluation evaluate(const Design& design) const;

    /// The time series of every stride with `design` (for output files and figures).
    std::vector<StrideSeries> series(const Design& design) const;
    /// The device of `design` for the forward simulation (core/ExoDevice.h; a ratchet's events
    /// come from clutchOptions and clutchTimings). Throws InputError for an invalid design.
    ExoDevice forwardDevice(const Design& design) const;
    /// The clutch options of `design`: the spec's prominence threshold and, for ratchet families,
    /// the design's engage/disengage placements (automatic, % stride, angle [rad]) — what
    /// clutchTimings() gives to calcClutchTiming and the forward simulation to its clutch rule.
    ClutchOptions clutchOptions(const Design& design) const;
    /// the clutch timing each stride takes with `design` (ratchet families; else automatic)
    std::vector<ClutchTiming> clutchTimings(const Design& design) const;

    /// Both units' replays of every stride with `design` (split only; empty with the lumped unit).
    std::vector<TricepsSeries> tricepsSeries(const Design& design) const;
    /// The no-exo condition as an evaluation: its summaries' mean ± SD and its margins (the
    /// exo-torque margin the limit itself).
    const DesignEvaluation& noExoEvaluation() const { return noExoEvaluation_; }
    /// each stride's split (split only; else empty)
    const std::vector<std::unique_ptr<TricepsSplit>>& splits() const { return splits_; }

    /// the no-exo summaries, one per stride
    const std::vector<StrideSummary>& noExo() const { return noExo_; }
    /// their mean ± SD over strides
    const SummaryStatistics& noExoStatistics() const { return noExoStatistics_; }
    const std::vector<PreparedStride>& strides() const { return strides_; }
    const DesignSpec& spec() const { return spec_; }

  private:
    // The assistance of `design` on stride j into scratch.exo.
    void assistance(const Design& design, std::size_t j, Scratch& scratch) const;
    // The spring of a spring design (law with its parameters in SI, lever).
    SpringDevice springOf(const Design& design) const;
    // The powered profile of a powered design.
    PoweredProfile poweredOf(const Design& design) const;
    const ClutchTiming& timing(std::size_t j, const ClutchEventSpec& engage,
                               const ClutchEventSpec& disengage) const;
    double slackAtAngle(double thetaOn) const;
    // Stride j's summary with the assistance in scratch.exo appended to scratch.summaries;
    // returns its constrained quantities.
    ConstrainedValues strideSummary(std::size_t j, double kFraction, Scratch& scratch) const;
    // spec.triceps.split: each stride's split, its summary the no-exo one (noExo_)
    void addSplits(const SummarizerOptions& options);
    // The constrained quantities of stride j without exo.
    ConstrainedValues noExoValues(std::size_t j) const;
    // The margins of `v` under the spec's constraints, with the peak exo moment `peakExoMoment`.
    std::vector<double> marginsOf(double peakExoMoment, const ConstrainedValues& v) const;

    const AnkleModel& model_;
    ModelParams params_;
    DesignSpec spec_;
    SpringLaw table_;  // the table law of the spec (scale 1)
    std::vector<PreparedStride> strides_;
    std::vector<std::unique_ptr<StrideSummarizer>> summarizers_;  // one per stride
    std::vector<std::unique_ptr<TricepsSplit>> splits_;           // one per stride (split)
    DesignEvaluation noExoEvaluation_;
    std::vector<std::vector<double>> angularVelocity_, percent_;
    std::vector<StrideSummary> noExo_;
    SummaryStatistics noExoStatistics_;
    using TimingKey = std::tuple<int, double, int, double>;
    mutable std::mutex cacheMutex_;
    mutable std::vector<std::map<TimingKey, std::unique_ptr<ClutchTiming>>> timings_;
    mutable std::map<double, double> slackAtAngle_;
};

}  // namespace exotendon
