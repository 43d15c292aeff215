#pragma once
/// @file
/// Inverse replay of one stride (§6): kinematics θ(t) and the unassisted plantarflexion
/// moment are held invariant; for a given exoskeleton stiffness K_EXO every sample is solved for
/// the muscle state that supplies what the spring does not.
///
/// Per sample i (L_MTU, r from the Simbody skeleton, computed once per stride), §6:
///   F_EXO = K_EXO·(L_MTU − L_EXO0)⁺ while the clutch is engaged, m_EXO = F_EXO·r;
///   m_PF_total = max(0, m_PF); the demand on the MTU is m_PF_total − m_EXO where positive, else 0
///   and the dorsiflexors supply the compensation m_EXO − m_PF_total;
///   the unit state carrying F = demand/r (core/PassiveExcess.h, calcUnitState):
///     L_SEE = L_SEE0 + F/K_SEE, L_CE = L_MTU − L_SEE, or, where F_PE(L_CE) > F, the passive
///     equilibrium F_MTU = F_SEE = F_PE > F (a = 0; the excess r·(F_MTU − F) is reported and,
///     under PassiveExcessPolicy::Compensate, joins m_DF_mtu);
///   m_PF_mtu = r·F_MTU (what the unit delivers);
///   V_x = D·L_x with the one DifferenceOperator of the stride (so V_MTU = V_SEE + V_CE);
///   a from solveActivation; where the demand exceeds what a = 1 gives (infeasible), the muscle
///     does its most: from the last feasible sample L_CE integrates the fully active contraction
///     (a = 1, core/ContractionDynamics.h's active branch, RK4 on L_MTU interpolated linearly
///     between samples) until it has caught up with the demand state (L_CE ≤ the demand's L_CE
///     at a feasible sample); on those samples F_MTU = F_SEE(L_MTU − L_CE) < demand, the force
///     deficit demand − F_MTU is reported, and velocities are differenced again — the state a
///     forward simulation driven by this activation reaches (§8);
///   powers P = F·(−V) and the CE metabolic power P_met = a·F_max·V_max·f_met.

#include <vector>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/Differences.h"
#include "exotendon/core/ExoAssistance.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/StrideSeries.h"
#include "exotendon/energetics/StrideSummary.h"

namespace exotendon {

/// What InverseReplay::summarize() needs besides the replay to fill a StrideSummary (the
/// arguments of summarizeStride other than the series and r̄).
struct SummaryContext {
    double kFraction = 0;         ///< K_EXO / K_SEE, copied to StrideSummary::kFraction [-]
    double compensationCost = 0;  ///< C of the stride [J/(N·m·s)] (0 for the K_EXO = 0 pass)
    double bodyMass = 1;          ///< [kg], > 0
    double speed = 0;             ///< walking speed [m/s]; ≤ 0 = unknown
};

/// Reusable working arrays of InverseReplay::summarize(): one per thread; after the first call
/// on a stride of a given size no call allocates. Opaque.
class ReplayScratch {
  private:
    friend class InverseReplay;
    void resize(std::size_t n);
    std::vector<double> exoMoment, exoForce, exoPower;  // the linear spring's, per sample
    std::vector<double> demand, force, fascicle, tendon, excess;
    std::vector<double> fascicleVelocity, tendonVelocity;
    std::vector<double> activation, activeForce, passiveForce, deficit, metabolic;
    std::vector<double> passiveMask;  // 1 on the passive branch, else 0
    std::vector<char> fullyActive, touched;
};

/// The replay of one stride, set up once (geometry, clutch timing, difference operator) and run
/// at any number of stiffnesses.
///
/// Example:
/// @code
/// const ModelParams params = loadModelFile("models/baseline.json");
/// const AnkleModel model(params);
/// Warnings warnings;
/// const Stride stride = loadStrideCsv("data/default_stride.csv", true, warnings);
/// const Geometry g = calcGeometry(model, stride.angle);
/// const ClutchTiming clutch = calcClutchTiming(stride.time, stride.angle, stride.periodic,
///                                              stride.period, ClutchOptions{}, "stride 1");
/// const InverseReplay replay(params.muscle, stride, g.length, g.momentArm, clutch);
/// const StrideSeries noExo = replay.run(0.0);
/// const StrideSeries half = replay.run(0.5 * params.muscle.tendonStiffness);  // K_EXO [N/m]
/// // half.activation, half.mtuForce, half.exoForce, ...: one value per sample of the stride
/// @endcode
class InverseReplay {
  public:
    /// `mtuLength` [m] and `momentArm` [m] per sample of `stride` (from the skeleton); the moment
    /// arm must be positive everywhere. Throws InputError on mismatched sizes or r ≤ 0.
    InverseReplay(const MuscleParams& muscle, const Stride& stride, std::vector<double> mtuLength,
                  std::vector<double> momentArm, const ClutchTiming& clutch);

    /// Every §6/§7 time series at exoskeleton stiffness `exoStiffness` [N/m] ≥ 0, with the
    /// passive excess treated by `policy`.
    StrideSeries run(double exoStiffness,
                     PassiveExcessPolicy policy = PassiveExcessPolicy::Deviate) const;
    /// Same, reusing the buffers of `out`.
    void run(double exoStiffness, PassiveExcessPolicy policy, StrideSeries& out) const;
    /// Every §6/§7 time series with any device's assistance `exo` (one value per sample; its
    /// moment replaces the linear spring's m_EXO, its force and power are reported as F_EXO and
    /// P_EXO). run(K_EXO, …) is run(linearSpringAssistance(K_EXO), …), bit for bit. Throws
    /// InputError if a series of `exo` has another size than the stride.
    void run(const ExoAssistance& exo, PassiveExcessPolicy policy, StrideSeries& out) const;

    /// The summary of §7 (StrideSummary) at exoskeleton stiffness `exoStiffness` [N/m] without the
    /// time series, at a fraction of the cost: summarizeStride(run(exoStiffness, policy), muscle,
    /// context.kFraction, meanMomentArm(), context.compensationCost, context.bodyMass,
    /// context.speed) to 1e-12 relative. The per-sample arithmetic is run()'s operation for
    /// operation; the trapezoid sums are taken per sample instead of per interval, which moves an
    /// integral by a few units in the last place (tests/inverse_fast_summary_test.cpp,
    /// docs/performance.md). C of a stride: compensationCostOf(summarize(0, policy, {0, 0, …})).
    /// The hot path of the sweep.
    StrideSummary summarize(double exoStiffness, PassiveExcessPolicy policy,
                            const SummaryContext& context, ReplayScratch& scratch) const;
    /// The same with any device's assistance `exo` (core/ExoAssistance.h; its moment, force and
    /// power are used, `engaged` is not): summarizeStride(run(exo, policy, s), …) to 1e-12, with
    /// StrideSummary::kExo = exo.stiffness. For design-space searches: one ReplayScratch per
    /// thread, the replay itself shared read-only (const, no mutable state). Throws InputError if
    /// a series of `exo` has another size than the stride.
    ///
    /// Example (many devices on one stride; with threads, one ReplayScratch per thread):
    /// @code
    /// std::vector<ExoAssistance> devices = ...;  // one per design, made once
    /// ReplayScratch scratch;                     // reused: no allocation after the first call
    /// const SummaryContext c{0.0, compensationCost, params.body.mass, speed};
    /// for (const ExoAssistance& d : devices) {
    ///     const StrideSummary s = replay.summarize(d, PassiveExcessPolicy::Deviate, c, scratch);
    ///     // s.wTotal, s.nInfeasible, ...
    /// }
    /// @endcode
    StrideSummary summarize(const ExoAssistance& exo, PassiveExcessPolicy policy,
                            const SummaryContext& context, ReplayScratch& scratch) const;

    /// The linear ratchet-clutched spring of §5 at `exoStiffness` [N/m]:
    ///   F_EXO = K_EXO·(L_MTU − L_EXO0)⁺ while engaged, m_EXO = F_EXO·r, P_EXO = −F_EXO·V_MTU.
    ExoAssistance linearSpringAssistance(double exoStiffness) const;

    /// L_MTU per sample [m] (from the skeleton)
    const std::vector<double>& mtuLength() const { return mtuLength_; }
    /// r per sample [m]
    const std::vector<double>& momentArm() const { return momentArm_; }
    /// V_MTU = D·L_MTU per sample [m/s], the stride's difference operator
    const std::vector<double>& mtuVelocity() const { return mtuVelocity_; }
    /// the stride's difference operator (§6.3)
    const DifferenceOperator& difference() const { return difference_; }

    /// time-mean moment arm r̄ over the stride [m] (for the rotational stiffness K_EXO·r̄²)
    double meanMomentArm() const { return meanMomentArm_; }
    /// the spring's slack length L_EXO0 = L_MTU at engagement [m] (NaN if never engaged)
    double exoSlackLength() const { return exoSlackLength_; }
    const ClutchTiming& clutch() const { return clutch_; }
    const Stride& stride() const { return stride_; }

  private:
    // Activation, forces and powers of the samples marked in `which` (velocities differenced).
    void solveActivations(StrideSeries& s, const std::vector<char>& passive,
                          const std::vector<char>& fullyActive,
                          const std::vector<char>& which) const;
    // Replaces each stretch of samples with a force deficit by the fully active state (see the
    // file comment); returns false if there was none.
    bool replaceInfeasible(StrideSeries& s, const std::vector<char>& passive,
                           std::vector<char>& fullyActive) const;

    // The summaries-only replay on the exo series of `scratch` or of a device (pointers to n
    // values each).
    StrideSummary summarizeSeries(const double* exoMoment, const double* exoForce,
                                  const double* exoPower, double stiffness,
                                  PassiveExcessPolicy policy, const SummaryContext& context,
                                  ReplayScratch& scratch) const;
    // solveActivations on the scratch arrays (all samples, or those marked in scratch.touched).
    void solveScratch(ReplayScratch& w, bool onlyTouched) const;
    // replaceInfeasible on the scratch arrays.
    bool replaceScratch(ReplayScratch& w) const;

    MuscleParams muscle_;
    Stride stride_;
    std::vector<double> mtuLength_, momentArm_, mtuVelocity_;
    ClutchTiming clutch_;
    DifferenceOperator difference_;
    double meanMomentArm_;
    double exoSlackLength_;
    // Per stride, for summarize(): max(0, m_PF); the passive equilibrium (L_CE, L_SEE, F) at each
    // L_MTU; half of each sample interval (index i: t_i − t_{i−1}; index 0: the closing interval
    // when periodic, else 0); the time each sample owns (half of both neighbouring intervals).
    std::vector<double> pfTotal_, equilibriumFascicle_, equilibriumTendon_, equilibriumForce_;
    std::vector<double> halfInterval_, ownedTime_;
};

}  // namespace exotendon
