#pragma once
/// @file
/// The triceps surae as soleus + gastrocnemius in the inverse replay (§13.2): the plantarflexion
/// demand of the lumped replay at a stiffness (its m_PF_total − m_EXO where positive, the exo on
/// the lumped unit's line of action, §3) is shared by equal stress (core/Triceps.h,
/// shareByEqualStress), and each unit is replayed by the one §6 kernel (InverseReplay, at
/// K_EXO = 0, on its own path and muscle), so each has its own passive branch and
/// infeasibility; its energetics are those of §7 and §12 (summarizeStride).

#include <array>
#include <vector>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/StrideSeries.h"
#include "exotendon/core/Triceps.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

/// Both units' paths over one stride.
struct TricepsPaths {
    Geometry soleus;         ///< L_SOL, r_SOL per sample (calcSoleusGeometry)
    Geometry gastrocnemius;  ///< L_GAS and its ankle moment arm r_A per sample
    std::vector<double> gastrocnemiusKneeMomentArm;  ///< r_K per sample [m]
    std::vector<double> kneeFlexion;                 ///< θ_K per sample [rad], flexion positive
};

/// The soleus's and the gastrocnemius's paths over `stride` (ankle angles) and `kneeFlexion`
/// [rad] (one per sample), for the lumped `model` (its Simbody skeleton for the soleus).
TricepsPaths calcTricepsPaths(const ModelParams& model, const TricepsParams& triceps,
                              const Stride& stride, const std::vector<double>& kneeFlexion);

/// Both units' replays at one stiffness.
struct TricepsSeries {
    StrideSeries soleus;
    StrideSeries gastrocnemius;
    /// the gastrocnemius's knee-flexion moment F_GAS·r_K, what it delivers [N·m]
    std::vector<double> gastrocnemiusKneeMoment;
    std::vector<double> kneeFlexion;  ///< θ_K per sample [rad] (the paths'), for the knee muscles
    /// the net knee moment m_K [N·m, flexion positive] per sample, where a sweep keeps the series
    /// for its outputs (sweepTriceps; empty otherwise): the knee muscles' demands (kneeDemands)
    std::vector<double> netKneeMoment;
};

/// The equal-stress shares of the demand of the lumped replay `pf` of `stride`
/// (pf.pfMomentDemand), each replayed on its path with `policy`. Throws InputError if the sizes
/// differ.
TricepsSeries replayTriceps(const TricepsParams& triceps, const Stride& stride,
                            const StrideSeries& pf, const TricepsPaths& paths,
                            const ClutchTiming& clutch,
                            PassiveExcessPolicy policy = PassiveExcessPolicy::Deviate);

/// Both units' energetics and the knee's compensation at one stiffness (§13.2, §13.3).
struct TricepsSummary {
    StrideSummary soleus;         ///< summarizeStride of the soleus's replay (its W_comp 0)
    StrideSummary gastrocnemius;  ///< the same for the gastrocnemius
    /// W_met,SOL + W_met,GAS by each metabolic model, at its MetabolicModel::index() [J]
    std::array<double, kMaxMetabolicModels> wMetModel{};
    double wMet = 0;                        ///< the chosen model's W_met,SOL + W_met,GAS [J]
    double intGastrocnemiusKneeMoment = 0;  ///< ∫m_K,GAS dt [N·m·s]
    double wCompKnee = 0;          ///< W_comp,knee of the chosen pricing [J] (0 under `none`)
    double wCompKneeConstant = 0;  ///< the constant price, whatever the choice [J]
    /// Under `muscle` only (else default): the lumped knee flexor's and extensor's replays on
    /// their demands at this stiffness, summarised (their W_met by every model, ∫a, deficits)
    StrideSummary kneeFlexor, kneeExtensor;
    double wMetKneeNoExo = 0;    ///< `muscle`: W_met,knee(0), flexor + extensor, chosen model [J]
    double wCompKneeMuscle = 0;  ///< `muscle`: W_met,knee(K) − W_met,knee(0) [J]
};

/// The knee muscles' demands of §13.3 at one stiffness: decomposeKneeMoment of the net knee
/// moment and the gastrocnemius's knee moment `series.gastrocnemiusKneeMoment`, per sample.
struct KneeDemandSeries {
    std::vector<double> flexors;    ///< max(0, m_K − m_K,GAS) [N·m]
    std::vector<double> extensors;  ///< max(0, m_K,GAS − m_K) [N·m]
};
KneeDemandSeries kneeDemands(const std::vector<double>& netKneeMoment, const TricepsSeries& series);

/// The knee flexor's (`flexor` true) or extensor's replay on `demand` (one value per sample of
/// `like`, the stride's time base): its path of constant moment arm at `kneeFlexion`
/// (kneeMuscleLength), the one §6 kernel (InverseReplay, no exo, `deviate`). Throws
/// SettingError (`knee_flexor`/`knee_extensor`) if `triceps` has no knee muscles.
StrideSeries replayKneeMuscle(const TricepsParams& triceps, bool flexor,
                              const std::vector<double>& demand, const StrideSeries& like,
                              const std::vector<double>& kneeFlexion);

/// Prices the replays `withExo` and `noExo` (K_EXO = 0) of one stride: each unit by
/// summarizeStride (`metabolics` picks W_met), the knee by `pricing` with the net knee moment
/// `netKneeMoment` [N·m, flexion positive, one per sample] and C = `compensationCost`
/// [J/(N·m·s)] (kneeCompensationConstant). Under `pricing` = muscle the lumped knee flexor and
/// extensor (`triceps.kneeFlexor`, `kneeExtensor`) are replayed on their demands at K and at
/// K_EXO = 0 (kneeDemands, replayKneeMuscle) and W_comp,knee = W_met,knee(K) − W_met,knee(0) by
/// `metabolics` (0 at K_EXO = 0, same bits). Throws SettingError for a knee moment of another
/// size, and under `muscle` for a triceps file without knee muscles or series without the knee
/// angle.
TricepsSummary summarizeTriceps(const TricepsParams& triceps, const TricepsSeries& withExo,
                                const TricepsSeries& noExo,
                                const std::vector<double>& netKneeMoment, KneeCompensation pricing,
                                double compensationCost, double bodyMass,
                                MetabolicModel metabolics);

}  // namespace exotendon
