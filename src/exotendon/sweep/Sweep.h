#pragma once
/// @file
/// A stiffness sweep (§5-§7): every stride replayed on its own at every K_EXO of a grid,
/// K_EXO = 0 always included (it gives the compensation cost C and the normalisation), summaries
/// per stride and their mean ± SD over strides, and the sweet spot.

#include <vector>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/StrideSeries.h"
#include "exotendon/energetics/BaselineConditions.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/energetics/SweepStatistics.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/sweep/TricepsSweep.h"

namespace exotendon {

class AnkleModel;

struct SweepOptions {
    std::vector<double> stiffnessFractions;  ///< K_EXO / K_SEE grid [-], each ≥ 0
    /// Alternative grid in device units, K_EXO·r̄² [N·m/rad], each ≥ 0; when not empty it replaces
    /// stiffnessFractions: K_EXO = k_rot/r̄², r̄ the mean over strides of each stride's time-mean
    /// moment arm (the r̄ of SweepResult::meanMomentArm and of the sweet spot's N·m/rad).
    std::vector<double> stiffnessRotational;
    MetabolicModel metabolics = MetabolicModel::MinettiAlexander;  ///< drives W_total (§12)
    Compensation compensation = Compensation::Constant;            ///< prices W_comp (§12)
    double pfShare =
        kDefaultPfShare;     ///< plantarflexors' share of whole-body cost, for the estimate [-]
    ClutchOptions clutch;    ///< clutch rule (§5)
    double speed = 0;        ///< walking speed [m/s]; ≤ 0 = unknown
    bool keepSeries = true;  ///< keep every time series (for output files)
    /// compute the §12 columns (every metabolic model, the dorsiflexor's replay); false: those
    /// columns 0 (SummaryField::section12), which needs the minetti-alexander model and the
    /// constant compensation (SummarizerOptions::section12)
    bool section12 = true;
    PassiveExcessPolicy passiveExcess = PassiveExcessPolicy::Deviate;  ///< §6.4
    /// §13.4: the device's mass per leg [kg] (0 ≤ it ≤ kMaxDeviceMassPerLeg), its cost W_dev in
    /// W_total and the whole-body estimate; 0 = not worn (the paper)
    double deviceMass = 0;
    /// §13.2, §13.3: the lumped unit (the paper) or soleus + gastrocnemius with the knee's
    /// compensation (TricepsChoice, checkTricepsChoice)
    TricepsChoice triceps;
};

/// One stride's results at every stiffness of the (sorted, K_EXO = 0-first) grid.
struct StrideSweep {
    Stride stride;
    ClutchTiming clutch;
    double exoSlackLength = 0;             ///< L_EXO0 [m]
    double meanMomentArm = 0;              ///< r̄ [m]
    double compensationCost = 0;           ///< C [J/(N·m·s)]
    double dfWMetNoExo = 0;                ///< W_met,DF(0) [J] (0 without a dorsiflexor)
    std::vector<StrideSeries> series;      ///< per stiffness (empty if !keepSeries)
    std::vector<StrideSummary> summaries;  ///< per stiffness
    BaselineConditions baseline;           ///< §9's conditions at K_EXO = 0 on this stride
    /// `--triceps split`: both units' replays per stiffness (empty if !keepSeries or lumped)
    std::vector<TricepsSeries> triceps;
};

struct SweepResult {
    std::vector<double> kFractions;  ///< sorted, unique, starts with 0
    PassiveExcessPolicy passiveExcess = PassiveExcessPolicy::Deviate;
    MetabolicModel metabolics = MetabolicModel::MinettiAlexander;
    Compensation compensation = Compensation::Constant;
    bool hasDorsiflexor = false;       ///< the dorsiflexor was replayed (the model has one)
    double pfShare = kDefaultPfShare;  ///< [-]
    double deviceMass = 0;             ///< per leg [kg] (§13.4)
    bool tricepsSplit = false;         ///< soleus + gastrocnemius (§13.2)
    KneeCompensation kneeCompensation = KneeCompensation::None;  ///< §13.3
    double tendonStiffness = 0;                                  ///< K_SEE [N/m]
    std::vector<StrideSweep> strides;
    std::vector<SummaryStatistics> statistics;  ///< per stiffness, over strides
    std::vector<StrideSummary> normalized;      ///< mean values / mean at K_EXO = 0, per stiffness
    SweetSpot sweetSpot;                        ///< on the mean total cost
    double meanMomentArm = 0;                   ///< mean over strides of r̄ [m] (for N·m/rad)
    Warnings warnings;
};

/// The sweep of the muscle and body of `params` on strides prepared by prepareStrideGeometry
/// (with options.clutch); `warnings` (the preparation's) start the result's warnings. Gives
/// exactly what runSweep gives. Safe to call from several threads at once.
SweepResult runSweep(const std::vector<StrideGeometry>& strides, const ModelParams& params,
                     const SweepOptions& options, const Warnings& warnings = {});

/// Runs the sweep on `strides` with the skeleton of `model`. With a dorsiflexor in the model
/// (§12), at every stiffness each stride's dorsiflexor demand m_DF_total = max(0, −m_PF) +
/// m_DF_mtu is replayed too (an InverseReplay of the dorsiflexor unit on its own path, at
/// K_EXO = 0), giving its activation and W_met,DF. Throws a SettingError for
/// `compensation = muscle` without a dorsiflexor.
///
/// Example:
/// @code
/// SweepOptions options;
/// options.stiffnessFractions = {0, 0.25, 0.5, 0.75, 1};  // K_EXO / K_SEE
/// options.keepSeries = false;                             // summaries only
/// const SweepResult r = runSweep(model, params, strides, options);
/// for (std::size_t j = 0; j < r.kFractions.size(); ++j)
///     std::cout << r.kFractions[j] << ": " << r.statistics[j].mean.wTotal << " J\n";
/// std::cout << "sweet spot: " << r.sweetSpot.refinedKFraction << " K_SEE\n";
/// @endcode
SweepResult runSweep(const AnkleModel& model, const ModelParams& params,
                     const std::vector<Stride>& strides, const SweepOptions& options);

}  // namespace exotendon
