#pragma once
/// @file
/// Inverse replay of one stride (§6): kinematics θ(t) and the unassisted plantarflexion
/// moment are held invariant; for a given exoskeleton stiffness K_EXO every sample is solved for
/// the muscle state that supplies what the spring does not.
///
/// Per sample i (L_MTU, r from the Simbody skeleton, computed once per stride):
///   F_EXO = K_EXO·(L_MTU − L_EXO0)⁺ while the clutch is engaged, m_EXO = F_EXO·r;
///   m_PF_total = max(0, m_PF); if m_EXO < m_PF_total: m_PF_mtu = m_PF_total − m_EXO, m_DF_mtu = 0,
///   else m_PF_mtu = 0 and the dorsiflexors supply m_DF_mtu = m_EXO − m_PF_total;
///   F_MTU = m_PF_mtu / r;  L_SEE = L_SEE0 + F_MTU/K_SEE;  L_CE = L_MTU − L_SEE;
///   V_x = D·L_x with the one DifferenceOperator of the stride (so V_MTU = V_SEE + V_CE);
///   a from solveActivation (passive excess → a = 0; demand above a = 1 → a = 1, deficit reported);
///   powers P = F·(−V) and the CE metabolic power P_met = a·F_max·V_max·f_met.

#include <vector>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/Differences.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/StrideSeries.h"

namespace exotendon {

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

    /// Every §6/§7 time series at exoskeleton stiffness `exoStiffness` [N/m] ≥ 0.
    StrideSeries run(double exoStiffness) const;
    /// Same, reusing the buffers of `out`.
    void run(double exoStiffness, StrideSeries& out) const;

    /// time-mean moment arm r̄ over the stride [m] (for the rotational stiffness K_EXO·r̄²)
    double meanMomentArm() const { return meanMomentArm_; }
    /// the spring's slack length L_EXO0 = L_MTU at engagement [m] (NaN if never engaged)
    double exoSlackLength() const { return exoSlackLength_; }
    const ClutchTiming& clutch() const { return clutch_; }
    const Stride& stride() const { return stride_; }

  private:
    MuscleParams muscle_;
    Stride stride_;
    std::vector<double> mtuLength_, momentArm_, mtuVelocity_;
    ClutchTiming clutch_;
    DifferenceOperator difference_;
    double meanMomentArm_;
    double exoSlackLength_;
};

}  // namespace exotendon
