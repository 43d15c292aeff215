#pragma once
/// @file
/// A design map and its optimum (§11): every design of a grid evaluated in parallel (a pool of
/// std::threads taking designs in turn; each result is stored at its design's index, so the
/// results are the same, bit for bit, for any number of threads), the best feasible grid design
/// (lowest mean W_total), a bounded derivative-free optimiser (NLopt's COBYLA, deterministic)
/// started there over the mapped dimensions within their grid's bounds, and the best linear
/// auto-clutch spring (§5) under the same constraints for comparison.
///
/// Optimiser: variables are the mapped parameters, bounds the first and last grid value of each,
/// initial steps the grid spacing (a tenth of the range for a one-value grid); objective the mean
/// W_total [J] divided by its no-exo value; constraints −margin/scale ≤ 0 for each
/// constraint (scale: the limit, or 1 N for the force deficit); a design whose values are not
/// admissible (e.g. onset ≥ peak) counts as infeasible by 1. Budget DesignSpec::maxEvaluations,
/// relative x tolerance 1e-4. The result reported is the best feasible design it evaluated, so it
/// is never worse than its start.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "exotendon/core/DesignSpace.h"
#include "exotendon/design/DesignEvaluator.h"
#include "exotendon/design/DesignForward.h"
#include "exotendon/forward/ForwardModel.h"

namespace exotendon {

class AnkleModel;

/// One evaluated design.
struct DesignRow {
    Design design;
    DesignEvaluation evaluation;
};

/// How a map runs.
struct DesignMapOptions {
    unsigned threads = 0;  ///< 0: std::thread::hardware_concurrency(); 1: in the calling thread
    /// called now and then from the calling thread with (designs done, designs in all)
    std::function<void(std::size_t, std::size_t)> progress;
};

/// Evaluates `designs` with `evaluator` (see the file comment); rows in the order of `designs`.
std::vector<DesignRow> evaluateDesigns(const DesignEvaluator& evaluator,
                                       const std::vector<Design>& designs,
                                       const DesignMapOptions& options);

/// Index of the feasible row of lowest mean W_total (the first of equals); rows.size() if none.
std::size_t bestFeasible(const std::vector<DesignRow>& rows);

/// What the optimiser did.
struct OptimiserResult {
    bool ran = false;       ///< false: nothing mapped, or no feasible start
    std::string algorithm;  ///< "NLopt LN_COBYLA"
    std::string status;     ///< NLopt's result code, as text
    int evaluations = 0;    ///< designs evaluated
    DesignRow start;        ///< the best grid design
    DesignRow result;       ///< the best feasible design evaluated (no worse than start)
    DesignRow last;         ///< the optimiser's own final point
};

/// Runs the optimiser from `start` (a feasible grid design) over `spec.dimensions`.
OptimiserResult optimiseDesign(const DesignEvaluator& evaluator, const DesignRow& start);

/// The whole design run.
struct DesignResult {
    DesignSpec spec;
    std::vector<DesignRow> rows;      ///< the map, valid designs only
    std::size_t skipped = 0;          ///< grid designs not admissible (e.g. onset ≥ peak)
    std::string firstSkipReason;      ///< why the first was skipped
    std::size_t best = 0;             ///< index into rows of the best feasible (rows.size(): none)
    OptimiserResult optimiser;        ///< ran only with spec.optimise
    DesignRow optimum;                ///< optimiser's result if it ran, else the best grid row
    DesignRow bestLinear;             ///< best feasible linear auto-clutch spring
    bool bestLinearFeasible = false;  ///< false: none feasible; bestLinear is the cheapest
    std::vector<StrideSeries> optimumSeries, bestLinearSeries;  ///< per stride
    std::vector<ClutchTiming> optimumClutch, bestLinearClutch;  ///< per stride
    /// spec.triceps.split: both units' replays of the two designs per stride (else empty)
    std::vector<TricepsSeries> optimumTriceps, bestLinearTriceps;
    std::vector<StrideSummary> noExo;  ///< per stride
    SummaryStatistics noExoStatistics;
    DesignEvaluation noExoEvaluation;  ///< the no-exo condition's statistics and margins
    double tendonStiffness = 0;        ///< K_SEE [N/m]
    /// the optimum's forward simulation (checkOptimumForward): per stride, its inverse and
    /// forward summaries; empty unless checked
    std::vector<StrideSummary> forwardInverse, forwardSummaries;
    std::vector<double> forwardMeanMomentArm;           ///< r̄ per stride [m]
    ForwardMode forwardMode = ForwardMode::Prescribed;  ///< the forward check's kinematics
    /// per stride: max |θ − θ_data| of the forward check and where [rad, s] (0 when prescribed)
    std::vector<double> forwardMaxAngleDeviation, forwardMaxAngleDeviationTime;
    /// spec.triceps.split, prescribed (else empty): each unit's forward check
    UnitForwardCheck forwardSoleus, forwardGastrocnemius;
    std::string
        forwardError;  ///< why the forward check could not run ("" if it ran or was not asked)
    Warnings warnings;
};

/// Maps `spec` on `strides` with the skeleton of `model`, optimises if asked, finds the best
/// linear auto-clutch spring over spec.linearGrid (default 0:0.01:1) and keeps the series of both.
DesignResult runDesign(const AnkleModel& model, const ModelParams& params,
                       const std::vector<Stride>& strides, const DesignSpec& spec,
                       const DesignMapOptions& options);

/// Simulates the optimum forward (design/DesignForward.h: prescribed kinematics or the free ankle
/// as `mode` says, its own inverse activation) and stores both summaries and the angle's
/// departure from the data in `result`; a design the forward simulation fails on is recorded in
/// forwardError, not thrown.
void checkOptimumForward(DesignResult& result, const AnkleModel& model, const ModelParams& params,
                         const std::vector<Stride>& strides,
                         ForwardMode mode = ForwardMode::Prescribed);

/// The largest |forward − inverse| / scale over the §7 quantities of one stride (the rule of
/// §8's consistency check, tests/forward_summary_roundtrip_test.cpp): the scale is the larger of
/// the quantity's inverse value and its no-exo value `noExo`; quantities that vanish without exo
/// take what they deviate from (force-deficit and passive-excess peaks the no-exo peak total
/// force, the excess moment r̄ times it, its integral and ∫m_DF_mtu the no-exo ∫m_PF_mtu, W_comp
/// the no-exo W_met, the exo's force and work the no-exo peak total force and W⁺_MTU), sample
/// counts the stride's `samples` and durations its duration.
double maxRelativeDeviation(const StrideSummary& inverse, const StrideSummary& forward,
                            const StrideSummary& noExo, std::size_t samples, double meanMomentArm);

}  // namespace exotendon
