#pragma once
/// @file
/// The published stiffness studies (Experiment.h) against the model (§13): every study's
/// stiffnesses, in device units, run through the stiffness sweep (runSweep, K_EXO = k_rot/r̄² with
/// the sweep's own r̄, as `--stiffness-rot`) on the given strides, once per model choice that
/// changes the answer (compensation constant|muscle × the three metabolic models), and each
/// measured value put beside the prediction at its stiffness. Nothing is fitted to the studies'
/// outcomes: the model is the one given (on the default stride, calibrated on that unassisted
/// stride, §9).

#include <string>
#include <vector>

#include "exotendon/core/Compensation.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/sweep/Sweep.h"
#include "exotendon/validate/Experiment.h"

namespace exotendon {

class AnkleModel;

/// One way of pricing the model's answer (§12).
struct ModelChoice {
    Compensation compensation = Compensation::Constant;
    MetabolicModel metabolics = MetabolicModel::MinettiAlexander;
    /// e.g. "constant/minetti-alexander"
    std::string name() const;
};

/// Every choice that changes the answer: both compensations (muscle only with a dorsiflexor in
/// the model) × the three metabolic models.
std::vector<ModelChoice> modelChoices(bool hasDorsiflexor);

/// One choice's sweep, reduced to what the comparison needs.
struct ChoiceCurve {
    ModelChoice choice;
    std::vector<double> stiffnessRot;         ///< grid [N·m/rad] (K_EXO·r̄²), increasing from 0
    std::vector<double> wholeBodyChange;      ///< [%] per grid point (100 × whole_body_change)
    std::vector<double> plantarflexorChange;  ///< [%] per grid point (100 × (W_met/W_met(0) − 1))
    double bestStiffness = 0;                 ///< the sweet spot [N·m/rad]
    double bestWholeBodyChange = 0;           ///< [%] at the sweet spot's grid point
    bool bestAtGridEdge = false;
};

/// One measured value beside the model.
struct ComparisonRow {
    std::string study, condition, quantity;
    double stiffness = 0;  ///< [N·m/rad]; for best_stiffness the measured best
    double measured = 0;
    bool hasSpread = false;
    double spread = 0;
    std::string spreadKind;
    bool predicted = false;          ///< the model predicts this quantity
    std::vector<double> prediction;  ///< per choice (ValidationResult::curves order)
    std::string source;              ///< of the measured value
};

struct ValidationOptions {
    /// Stiffnesses of the model's curves [N·m/rad] besides the studies' own (0 is always added).
    std::vector<double> curveGrid;
    SweepOptions sweep;  ///< clutch, pf share, passive excess (the grid and choice are set here)
    /// the choices to run; empty: every one of modelChoices
    std::vector<ModelChoice> choices;
};

struct ValidationResult {
    std::vector<Experiment> experiments;
    std::vector<ChoiceCurve> curves;  ///< per choice
    std::vector<ComparisonRow> rows;
    double meanMomentArm = 0;    ///< r̄ [m] of the sweep
    double tendonStiffness = 0;  ///< K_SEE [N/m]
    bool tricepsSplit = false;   ///< the sweeps split the triceps (§13.2; options.sweep.triceps)
    KneeCompensation kneeCompensation = KneeCompensation::None;  ///< §13.3, with the split
    Warnings warnings;                                           ///< of the sweeps (each once)
};

/// The choices of modelChoices(hasDorsiflexor) with compensation `compensation` and metabolic
/// model `metabolics` ("all": any); throws SettingError naming the option
/// ("compensation", "metabolics") for an unknown name or "muscle" without a dorsiflexor.
std::vector<ModelChoice> selectModelChoices(bool hasDorsiflexor, const std::string& compensation,
                                            const std::string& metabolics);

/// The default curve grid: 0 to 600 N·m/rad in steps of 10.
std::vector<double> defaultCurveGrid();

/// Runs the studies on `strides` with the model `params` (and its skeleton `model`).
ValidationResult runValidation(const AnkleModel& model, const ModelParams& params,
                               const std::vector<Stride>& strides,
                               const std::vector<Experiment>& experiments,
                               const ValidationOptions& options);

/// The prediction of `curve` for `quantity` at grid point `index` [%]; throws std::logic_error
/// for a quantity the model does not predict.
double predictionAt(const ChoiceCurve& curve, const std::string& quantity, std::size_t index);

/// Index of `stiffness` [N·m/rad] in `grid` (sorted, each once): exact match; throws
/// std::logic_error if absent.
std::size_t gridIndexOf(const std::vector<double>& grid, double stiffness);

/// The measured range of the whole-body change over `experiments` [%] (min and max of the
/// values minus and plus their spread); false when no study gives one.
bool measuredWholeBodyRange(const std::vector<Experiment>& experiments, double& low, double& high);

}  // namespace exotendon
