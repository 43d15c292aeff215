#include "exotendon/energetics/BaselineConditions.h"

#include <algorithm>

#include "exotendon/core/Format.h"

namespace exotendon {

std::size_t calcStanceEnd(const std::vector<double>& demand, double loadedFraction) {
    if (demand.empty()) return 0;
    const double peak = *std::max_element(demand.begin(), demand.end());
    std::size_t end = 0;
    for (std::size_t i = 0; i < demand.size(); ++i)
        if (peak > 0 && demand[i] >= loadedFraction * peak) end = i;
    return end;
}

BaselineConditions calcBaselineConditions(const StrideSeries& s, double optimalFascicleLength,
                                          double loadedFraction) {
    BaselineConditions c;
    const std::size_t n = s.size();
    if (n == 0) return c;
    const std::size_t stanceEnd = calcStanceEnd(s.pfMomentTotal, loadedFraction);
    c.stanceEndTime = s.time[stanceEnd];
    c.maxStanceStrainTime = s.time[0];
    for (std::size_t i = 0; i <= stanceEnd; ++i) {
        const double strain = s.fascicleLength[i] / optimalFascicleLength;
        if (strain > c.maxStanceStrain)
            c.maxStanceStrain = strain, c.maxStanceStrainTime = s.time[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (s.passiveExcess[i] > 0) {
            c.passiveExcessSamples += 1;
            c.maxPassiveExcessMoment = std::max(c.maxPassiveExcessMoment, s.passiveExcessMoment[i]);
        }
        if (s.forceDeficit[i] > 0) {
            c.forceDeficitSamples += 1;
            c.maxForceDeficit = std::max(c.maxForceDeficit, s.forceDeficit[i]);
        }
    }
    return c;
}

std::string describeBrokenConditions(const BaselineConditions& c) {
    std::string out;
    if (!c.ascendingLimbMet())
        out += "fascicles reach " + formatValue("%.3f", c.maxStanceStrain) +
               " L_CE0 in stance (t = " + formatValue("%.3f", c.maxStanceStrainTime) +
               " s; the ascending limb ends at 1)\n";
    if (!c.noPassiveExcessMet())
        out += "passive excess on " + formatValue("%.0f", c.passiveExcessSamples) +
               " samples (peak " + formatValue("%.4g", c.maxPassiveExcessMoment) +
               " N m): passive muscle force exceeds the demand\n";
    if (!c.feasibleMet())
        out += "force deficit on " + formatValue("%.0f", c.forceDeficitSamples) +
               " samples (peak " + formatValue("%.4g", c.maxForceDeficit) +
               " N): the demand exceeds what full activation gives\n";
    return out;
}

}  // namespace exotendon
