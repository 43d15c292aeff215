#pragma once
/// @file
/// The façade's pipelines, one call each: sweep (the inverse replay over a stiffness grid, §5-§7),
/// forward (one condition simulated forward, §8), design (the design map of §11) and calibrate
/// (§9). Defaults are the program's (api/Defaults.h); every call runs in the calling thread
/// unless `threads` asks for more. Nothing is printed or written.
///
/// Thread safety: every call here may run in several threads at once, on the same or on different
/// Models and strides (they are only read; a call builds its own scratch state, its own Simbody
/// system where it needs one, and its own integrator), and gives the same result, bit for bit,
/// as alone (test Api.ConcurrentCallsGiveTheResultsOfCallsInTurn); a result is an independent
/// value. Not safe: registering a metabolic model or a spring law (core/Metabolics.h,
/// core/ExoDevice.h) while a call runs. Each call states its own below.

#include <cstddef>
#include <string>
#include <vector>

#include "exotendon/api/Defaults.h"
#include "exotendon/api/Inputs.h"
#include "exotendon/api/Warning.h"
#include "exotendon/calibrate/Calibration.h"
#include "exotendon/core/DesignSpace.h"
#include "exotendon/design/DesignMap.h"
#include "exotendon/forward/ForwardSimulation.h"
#include "exotendon/sweep/Sweep.h"

namespace exotendon {

/// The sweep's settings besides the grid, the program's defaults (exotendon sweep's options).
struct SweepSettings {
    MetabolicModel metabolics = kDefaults.metabolics;
    Compensation compensation = kDefaults.compensation;
    double pfShare = kDefaults.pfShare;
    /// the clutch rule (§5): minimum prominence units::fromDegrees(kDefaults.prominenceDeg),
    /// automatic engagement and disengagement
    ClutchOptions clutch = defaultClutch();
    double speed = 0;        ///< walking speed [m/s]; ≤ 0 = unknown
    bool keepSeries = true;  ///< keep every time series
    PassiveExcessPolicy passiveExcess = kDefaults.passiveExcess;
    /// a grid in device units, K_EXO·r̄² [N·m/rad], each ≥ 0; when not empty it replaces the
    /// grid argument (SweepOptions::stiffnessRotational, `exotendon sweep --stiffness-rot`)
    std::vector<double> stiffnessRotational;

    static ClutchOptions defaultClutch();
};

/// The stiffness grid K_EXO / K_SEE of the program's default (0, 0.1, …, 1).
std::vector<double> defaultStiffnessGrid();

/// One stiffness of a sweep: the statistics over strides, the normalised means and each
/// stride's summary.
struct SweepPoint {
    double kFraction = 0;                       ///< K_EXO / K_SEE [-]
    const SummaryStatistics* statistics;        ///< mean and SD over strides
    const StrideSummary* normalized;            ///< means / means at K_EXO = 0
    std::vector<const StrideSummary*> strides;  ///< per stride, in input order
};

/// A sweep's result. The grid always holds K_EXO = 0 (inserted if not asked for): look a
/// stiffness up by its value with at(), never by position.
class SweepRun {
  public:
    explicit SweepRun(SweepResult result) : result_(std::move(result)) {}
    /// the sorted grid, K_EXO = 0 first [K_SEE fractions]
    const std::vector<double>& stiffnesses() const { return result_.kFractions; }
    /// The point at `kFraction` (a grid value, matched to 1e-12); throws SettingError
    /// (parameter "stiffness") naming the grid for another value.
    SweepPoint at(double kFraction) const;
    const SweetSpot& sweetSpot() const { return result_.sweetSpot; }
    std::vector<Warning> warnings() const { return toWarnings(result_.warnings); }
    /// everything the layers computed (sweep/Sweep.h)
    const SweepResult& detail() const { return result_; }

  private:
    SweepResult result_;
};

/// The sweep of `strides` over `grid` (K_EXO / K_SEE, each ≥ 0; K_EXO = 0 added) with `model`:
/// what `exotendon sweep` computes with the same options, bit for bit. Thread-safe (above); runs
/// in the calling thread.
SweepRun sweep(const Model& model, const std::vector<Stride>& strides,
               const std::vector<double>& grid = defaultStiffnessGrid(),
               const SweepSettings& settings = {});

/// One forward condition of one stride: the run, its summaries per simulated stride and the
/// clutch timing and warnings of the stride.
struct ForwardOutcome {
    double kFraction = 0;                  ///< K_EXO / K_SEE [-]
    ForwardRun run;                        ///< the time series and integrator statistics
    std::vector<StrideSummary> summaries;  ///< per simulated stride
    ClutchTiming clutch;
    double meanMomentArm = 0;  ///< r̄ [m]
    std::vector<Warning> warnings;
    /// forward simulations run: 1 at K_EXO = 0, else 2 (the summaries are priced against the
    /// simulated K_EXO = 0: its compensation cost C and its W_total; forwardSeries runs one)
    std::size_t simulations = 0;
};

/// `stride` simulated forward at K_EXO = kFraction·K_SEE, driven by `activation`, with `options`
/// (§8; prescribed kinematics by default). Equals the matching condition of runForward on the
/// same stride: for kFraction > 0 it simulates K_EXO = 0 too, because the summaries are priced
/// against it (not for the activation: an inverse source's activation is the inverse replay's).
/// Thread-safe (above); runs in the calling thread.
ForwardOutcome forward(const Model& model, const Stride& stride, double kFraction,
                       const ActivationSource& activation, const ForwardOptions& options = {},
                       double speed = 0);

/// One forward condition's time series without the summaries.
struct ForwardSeries {
    double kFraction = 0;      ///< K_EXO / K_SEE [-]
    ForwardRun run;            ///< the time series and integrator statistics
    ClutchTiming clutch;       ///< of the data
    double meanMomentArm = 0;  ///< r̄ [m]
    std::vector<Warning> warnings;
};

/// `stride` simulated forward at K_EXO = kFraction·K_SEE only (one simulation, whatever
/// `activation`): the run of forward() and of runForward's condition, bit for bit, without the
/// summaries priced against K_EXO = 0 (forward/ForwardSimulation.h runForwardCondition).
/// Thread-safe (above); runs in the calling thread.
ForwardSeries forwardSeries(const Model& model, const Stride& stride, double kFraction,
                            const ActivationSource& activation, const ForwardOptions& options = {});

/// The program's design specification: DesignSpec's defaults with the clutch's prominence of
/// kDefaults (1°).
DesignSpec defaultDesignSpec();

/// The design map of `spec` on `strides` (design/DesignMap.h runDesign) on `threads` threads
/// (kDefaults.threads: the calling thread; 0: one per core). Thread-safe (above), and the same
/// result for any `threads`.
DesignResult design(const Model& model, const std::vector<Stride>& strides,
                    const DesignSpec& spec = defaultDesignSpec(),
                    unsigned threads = kDefaults.threads);

/// The calibration's defaults with threads = kDefaults.threads.
CalibrationOptions defaultCalibrationOptions();

/// The model fitted to `strides` (§9, calibrate/Calibration.h) and the fit's record.
struct CalibrationRun {
    Model model;
    CalibrationResult detail;
    std::vector<Warning> warnings;
};
/// Thread-safe (above); on options.threads threads (the default: the calling thread).
CalibrationRun calibrate(const Model& start, const std::vector<Stride>& strides,
                         const CalibrationOptions& options = defaultCalibrationOptions());

}  // namespace exotendon
