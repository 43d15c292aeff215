#pragma once
/// @file
/// The baseline conditions of §9 (docs/model.md): what the paper's M_bio meets on its own
/// subject's unassisted walking, and a calibrated model must meet on its own stride at
/// K_EXO = 0, judged on the inverse replay of that condition (§6):
///   1. fascicles on the ascending limb through stance: max L_CE/L_CE0 ≤ 1 over stance;
///   2. no passive excess anywhere in the stride (§6.4);
///   3. feasible activation: no force deficit anywhere in the stride (§6.4).
/// Stance is taken as the samples from heel strike to the last sample whose plantarflexion
/// demand m_PF_total is at least `loadedFraction` of its peak (the end of push-off, just before
/// toe-off); the data carry no toe-off event.

#include <cstddef>
#include <string>
#include <vector>

#include "exotendon/core/StrideSeries.h"

namespace exotendon {

struct BaselineConditions {
    double stanceEndTime = 0;           ///< end of stance as defined above [s]
    double maxStanceStrain = 0;         ///< max L_CE/L_CE0 over stance [-] (condition 1: ≤ 1)
    double maxStanceStrainTime = 0;     ///< where [s]
    double passiveExcessSamples = 0;    ///< samples with passive excess (condition 2: 0)
    double maxPassiveExcessMoment = 0;  ///< its peak [N·m]
    double forceDeficitSamples = 0;     ///< samples with a force deficit (condition 3: 0)
    double maxForceDeficit = 0;         ///< its peak [N]

    bool ascendingLimbMet() const { return maxStanceStrain <= 1.0; }
    bool noPassiveExcessMet() const { return passiveExcessSamples == 0; }
    bool feasibleMet() const { return forceDeficitSamples == 0; }
    bool met() const { return ascendingLimbMet() && noPassiveExcessMet() && feasibleMet(); }
};

/// The index of the last sample of stance (see above) in the demand series `pfMomentTotal`
/// [N·m] (0 if the demand is zero throughout).
std::size_t calcStanceEnd(const std::vector<double>& pfMomentTotal, double loadedFraction);

/// The conditions of the K_EXO = 0 series `noExo` of one stride; `optimalFascicleLength` L_CE0
/// [m]; `loadedFraction` [-] defines the end of stance (above).
BaselineConditions calcBaselineConditions(const StrideSeries& noExo, double optimalFascicleLength,
                                          double loadedFraction = 0.05);

/// One line per broken condition, saying by how much ("" when all are met), e.g.
/// "fascicles reach 1.097 L_CE0 in stance (t = 0.412 s; the ascending limb ends at 1)".
std::string describeBrokenConditions(const BaselineConditions& c);

}  // namespace exotendon
