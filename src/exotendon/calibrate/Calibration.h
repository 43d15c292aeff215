#pragma once
/// @file
/// Baseline calibration (§9): the morphological parameters of the plantarflexor MTU and a
/// low-dimensional activation pattern such that the forward simulation in prescribed-kinematics
/// mode (§8) reproduces a trial's plantarflexion moment (and, when given, measured fascicle
/// lengths). docs/calibration.md describes the choices; in short:
///
/// Parameters (scaled to z ∈ [0, 1] between their bounds for the optimiser):
///   K_SEE [N/m]                    bounds 188–805 N/mm (in-vivo Achilles tendon stiffness range);
///   ρ = L_CE0/L_MTU0 [-]           bounds 0.06–0.20;
///   L_MTU0 [m] (only if fitRestLength; fixed by default) bounds 0.30 m to the largest rest
///                                  length whose origin lies on the shank, sqrt(L_SHANK² + d²);
///   u = (L_MTU0 − L_SEE0)/L_CE0 [-] (unless fitTendonSlackLength is off) bounds 0.5–1.5 (§2: the
///                                  unloaded fascicle length at θ = 0, in L_CE0; M_bio has 1);
///   N activation nodes a_k ∈ [0, 1] (calibrate/ActivationPattern.h), hard bounds.
/// Tied: L_CE0 = ρ·L_MTU0, L_SEE0 = L_MTU0 − u·L_CE0, V_max = (V_max/L_CE0)_start·L_CE0
/// (the ratio of the start model is kept). Everything else comes from the start model. When
/// L_MTU0 changes, the skeleton (origin height) and its PathTable are rebuilt (cached per value).
///
/// Objective (every stride simulated with its own clutch timing at K_EXO = 0, activation input,
/// initial L_CE from the data's force at heel strike: L_CE = L_MTU − L_SEE0 − max(0,
/// m_PF)/(r·K_SEE)):
///   J = e_M² + w_L·e_L² + w_asc·P_asc + w_iso·P_iso + w_s·R_s + w_b·P_b + w_p·P_p
///                                                                       (all dimensionless)
///   e_M = RMS_i(r·F_SEE − max(0, m_PF)) / max_i max(0, m_PF)          moment error / peak
///   e_L = RMS over samples with fascicle data of (L_CE − L_meas)/L_CE0,start   (lengths in m)
///         or of (L_CE/L_CE0 − ℓ_meas)                                  (normalised data)
///   P_asc = mean over loaded samples of max(0, L_CE/L_CE0 − 1 − μ)²    (ascending limb; μ =
///           0.1 by default: f_L ≥ 0.98 up to 1.1·L_CE0, so only the descending limb proper costs)
///   P_iso = mean over loaded samples of (V_CE/V_max)²                  (near-isometric stance)
///   R_s = mean_k (a_{k−1} − 2a_k + a_{k+1})²                           (node smoothness)
///   P_b = mean_i (s₁ᵢ² + s₂ᵢ² + s₃ᵢ²)      the baseline conditions of §9 (BaselineConditions.h)
///         on the inverse replay at K_EXO = 0 of the candidate model (every stride, every
///         sample i; x⁺ = max(0, x), L_CE the replay's fascicle length, F its force, F_PE, f_L,
///         f_V, margin μ_b):
///         s₁ = (L_CE/L_CE0 − (1 − μ_b))⁺ in stance                          (ascending limb)
///         s₂ = ((L_CE − L_CE0)/L_CE0 − w·√(F/F_max) + μ_b)⁺  (F_PE(L_CE) ≤ F: no passive excess)
///         s₃ = (F − F_PE − (1 − μ_b)·F_max·f_L·max(f_V, 0))⁺/F_max        (no force deficit)
///         The margin makes the strict conditions hold at the optimum of a penalised J.
///   P_p = mean over the fitted morphological parameters of (z − z_start)², z scaled to [0, 1]
///         between the bounds: a weak prior towards the start model (M_bio) that decides what
///         the data leave undetermined (with the moment alone, K_SEE, ρ and u trade off), so
///         the fit changes M_bio only as far as the data and the conditions ask.
/// "Loaded" samples: max(0, m_PF) ≥ loadedFraction·peak (stance while the plantarflexors carry
/// load). The squares make J smooth at a perfect fit (the RMS itself has a kink there), so the
/// gradient and the curvature (Identifiability.h) are well defined; its minimiser with the
/// moment term alone is that of the RMS. Activation ∈ [0, 1] and the parameter ranges are hard
/// bounds (constraints); the ascending limb, near-isometric stance and smoothness are penalties.
/// A simulation that fails (NumericalError) scores J = kFailedObjective.
///
/// Optimiser: SimTK::Optimizer with LBFGSB (bound-constrained quasi-Newton), gradient by central
/// differences of J in scaled coordinates (step 1e-3; one-sided next to a bound), deterministic.
/// Budget: maxEvaluations objective evaluations (gradients included) and/or a wall-clock time;
/// the best point evaluated is the result. `restarts` > 0 adds starts with the morphological
/// parameters drawn uniformly (std::mt19937 seeded with `seed`) and keeps the best.

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "exotendon/calibrate/ActivationPattern.h"
#include "exotendon/calibrate/Identifiability.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/FascicleSeries.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/energetics/BaselineConditions.h"
#include "exotendon/forward/ForwardSimulation.h"

namespace exotendon {

/// J of a forward simulation that failed.
inline constexpr double kFailedObjective = 1e3;

/// Literature ranges of the fitted parameters (docs/calibration.md gives the sources).
struct CalibrationBounds {
    double unloadedFascicleMin = 0.5;   ///< (L_MTU0 − L_SEE0)/L_CE0 [-] (§2)
    double unloadedFascicleMax = 1.5;   ///< (L_MTU0 − L_SEE0)/L_CE0 [-] (§2)
    double tendonStiffnessMin = 188e3;  ///< K_SEE [N/m] (188 N/mm)
    double tendonStiffnessMax = 805e3;  ///< K_SEE [N/m] (805 N/mm)
    double fascicleFractionMin = 0.06;  ///< L_CE0/L_MTU0 [-]
    double fascicleFractionMax = 0.20;  ///< L_CE0/L_MTU0 [-]
    double restLengthMin = 0.30;        ///< L_MTU0 [m]
    /// L_MTU0 [m]; also capped at sqrt(L_SHANK² + d²) (origin at the knee)
    double restLengthMax = 0.45;
};

struct CalibrationWeights {
    double fascicle = 1.0;       ///< w_L
    double ascendingLimb = 1.0;  ///< w_asc
    double isometric = 0.0;      ///< w_iso (off by default: it biases a fit that data determine)
    double smoothness = 1e-4;    ///< w_s
    double baseline = 1e3;       ///< w_b (the baseline conditions of §9)
    double prior = 1e-3;         ///< w_p (towards the start model)
};

struct CalibrationOptions {
    bool fitRestLength = false;        ///< also fit L_MTU0 (fixed by default)
    bool fitTendonSlackLength = true;  ///< fit L_SEE0 (through u = (L_MTU0 − L_SEE0)/L_CE0)
    double baselineMargin = 0.01;      ///< μ_b of P_b [-]
    std::size_t nodeCount = 8;         ///< activation nodes
    CalibrationBounds bounds;
    CalibrationWeights weights;
    double loadedFraction = 0.05;       ///< "loaded" samples: m_PF ≥ this × peak
    double ascendingMargin = 0.1;       ///< μ of P_asc [L_CE0]
    std::size_t maxEvaluations = 3000;  ///< objective evaluations of the optimisation (≥ 1)
    double timeBudget = 0;              ///< wall-clock limit of the optimisation [s]; 0 = none
    int restarts = 0;                   ///< extra random starts (morphological parameters)
    unsigned seed = 1;                  ///< seed of the restarts
    double gradientStep = 1e-3;         ///< central-difference step in scaled coordinates
    /// Threads that evaluate a gradient's finite-difference points concurrently; 0 = one per
    /// core. The result does not depend on it (the points are independent, and they are booked
    /// in the serial order).
    unsigned threads = 0;
    bool analyzeIdentifiability = true;
    IdentifiabilityOptions identifiability;
    ForwardOptions forward;  ///< mode is forced to Prescribed; strideCount to 1
    /// The start pattern; empty (0 nodes) = sampled from the inverse replay of the first stride
    /// at the start parameters (ActivationPattern::fromSamples).
    std::vector<double> startNodes;

    CalibrationOptions() {
        forward.integrator.relativeTolerance = 1e-7;
        forward.integrator.absoluteTolerance = 1e-9;
    }
};

/// One fitted morphological parameter.
struct CalibrationParameter {
    std::string name;  ///< "K_SEE", "L_CE0/L_MTU0", "L_MTU0"
    std::string unit;  ///< "N/m", "-", "m"
    double start = 0, value = 0, lower = 0, upper = 0;
    bool fitted = true;  ///< false: held at its start value
};

/// The terms of J at one point.
struct CalibrationTerms {
    double objective = 0;          ///< J
    double momentRms = 0;          ///< RMS moment error [N·m]
    double momentRmsRelative = 0;  ///< e_M (RMS / peak)
    double fascicleRms = 0;        ///< e_L (0 without fascicle data)
    double ascendingPenalty = 0;   ///< P_asc
    double isometricPenalty = 0;   ///< P_iso
    double smoothness = 0;         ///< R_s
    double baselinePenalty = 0;    ///< P_b
    double priorPenalty = 0;       ///< P_p
    bool failed = false;           ///< a simulation failed
};

/// The simulated stride at the fitted parameters, on the stride's samples.
struct StrideFit {
    Stride stride;
    std::vector<double> pfMomentTotal;     ///< max(0, m_PF) [N·m]
    std::vector<double> modelMoment;       ///< r·F_SEE [N·m]
    std::vector<double> activation;        ///< [-]
    std::vector<double> fascicleLength;    ///< L_CE [m]
    std::vector<double> fascicleStrain;    ///< L_CE/L_CE0 [-]
    std::vector<double> fascicleVelocity;  ///< V_CE [m/s]
    /// measured L_CE [m] (or L_CE/L_CE0 if normalised) on the samples; NaN where none
    std::vector<double> measuredFascicle;
};

/// Simulates `stride` with `params` driven by `pattern` (prescribed kinematics, K_EXO = 0,
/// initial L_CE from the data's force at heel strike as for J). The forward model a calibration
/// evaluates; also how tests generate synthetic data.
StrideFit simulateCalibrationStride(const ModelParams& params, const Stride& stride,
                                    const ActivationPattern& pattern,
                                    const ForwardOptions& forward);

/// One progress report (after every gradient, i.e. every optimiser iteration).
struct CalibrationProgress {
    int start = 0;                ///< 0 = the given start, 1… = restarts
    std::size_t iteration = 0;    ///< gradients so far (all starts)
    std::size_t evaluations = 0;  ///< objective evaluations so far
    double seconds = 0;           ///< elapsed wall-clock time
    double objective = 0;         ///< J at the current iterate
    CalibrationTerms best;        ///< terms at the best point so far
    std::vector<CalibrationParameter> bestParameters;
};
using CalibrationProgressFn = std::function<void(const CalibrationProgress&)>;

struct CalibrationResult {
    ModelParams start, fitted;
    std::vector<CalibrationParameter> parameters;  ///< morphological, fitted or held
    ActivationPattern startPattern, pattern;
    CalibrationTerms startTerms, terms;
    std::vector<StrideFit> fits;  ///< per stride, at the fitted point
    IdentifiabilityReport identifiability;
    /// §9's baseline conditions per stride at K_EXO = 0 (inverse replay, Simbody geometry), for
    /// the start model and the fitted one
    std::vector<BaselineConditions> startConditions, conditions;
    double peakMoment = 0;              ///< max of max(0, m_PF) over all strides [N·m]
    std::size_t evaluations = 0;        ///< of the optimisation
    std::size_t iterations = 0;         ///< gradients
    std::size_t failedEvaluations = 0;  ///< simulations that failed
    double seconds = 0;                 ///< wall-clock time of the optimisation
    double identifiabilitySeconds = 0;  ///< of the curvature analysis
    bool budgetExhausted = false;       ///< stopped by maxEvaluations or timeBudget
    std::string status;                 ///< how the optimiser ended
    Warnings warnings;
};

/// Fits `start`'s morphological parameters and an activation pattern to `strides` (and
/// `fascicle`, may be null). Throws InputError for unusable input (no stride, a start outside
/// the bounds, fascicle data that overlap no stride), ParameterError for a start model the
/// skeleton rejects.
CalibrationResult calibrate(const ModelParams& start, const std::vector<Stride>& strides,
                            const FascicleSeries* fascicle, const CalibrationOptions& options,
                            const CalibrationProgressFn& progress = {});

/// The model with the morphological parameters (K_SEE [N/m], ρ = L_CE0/L_MTU0 [-], L_MTU0 [m],
/// u = (L_MTU0 − L_SEE0)/L_CE0 [-]) applied to `start`: L_CE0 = ρ·L_MTU0,
/// L_SEE0 = L_MTU0 − u·L_CE0, V_max scaled with L_CE0 (ratio of `start` kept).
ModelParams applyMorphology(const ModelParams& start, double tendonStiffness,
                            double fascicleFraction, double restLength,
                            double unloadedFascicleFraction);

/// §9's baseline conditions of `params` on each of `strides` at K_EXO = 0: the inverse replay
/// with the Simbody geometry, as a sweep computes it.
std::vector<BaselineConditions> checkBaselineConditions(const ModelParams& params,
                                                        const std::vector<Stride>& strides,
                                                        double loadedFraction = 0.05);

}  // namespace exotendon
