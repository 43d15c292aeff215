#pragma once
/// @file
/// Summaries over strides and the "sweet spot" of a stiffness sweep (§7).

#include <vector>

#include "exotendon/energetics/StrideSummary.h"

namespace exotendon {

/// Mean and sample standard deviation (n − 1; 0 for one stride) of every StrideSummary field over
/// strides, for one stiffness.
struct SummaryStatistics {
    StrideSummary mean;
    StrideSummary sd;
    int strideCount = 0;
};

/// Statistics of `perStride` (one StrideSummary per stride, all at the same stiffness).
SummaryStatistics summarizeStrides(const std::vector<StrideSummary>& perStride);

/// Every StrideSummary field divided by its value at K_EXO = 0 (0/0 → 1, x/0 → 0); the stiffness
/// columns are kept as they are. Quantities that vanish without an exo are divided by their
/// total counterpart at K_EXO = 0 instead: peak exo force by the peak total force, exo work by
/// the MTU's, W_comp by W_total, ∫m_DF_mtu by ∫m_PF_mtu.
StrideSummary normalizeTo(const StrideSummary& value, const StrideSummary& noExo);

/// The stiffness of minimum mean total metabolic cost.
struct SweetSpot {
    std::size_t gridIndex = 0;    ///< index of the grid minimum
    double kFraction = 0;         ///< grid minimum, K_EXO / K_SEE [-]
    double cost = 0;              ///< mean W_total there [J]
    double costRelative = 0;      ///< cost / cost at K_EXO = 0 [-]
    bool refined = false;         ///< an interior minimum refined by a parabola
    double refinedKFraction = 0;  ///< vertex of the parabola through the minimum's neighbours [-]
    double refinedCost = 0;       ///< parabola value at the vertex [J]
    double refinedCostRelative = 0;  ///< refinedCost / cost at K_EXO = 0 [-]
    bool atGridEdge = false;         ///< the minimum is the first or last grid point
};

/// Sweet spot of mean costs `cost[i]` at stiffness fractions `kFraction[i]` (increasing);
/// `costNoExo` is the K_EXO = 0 cost used for the relative values. Parabolic refinement through
/// (k_{i−1}, k_i, k_{i+1}) when the minimum is interior: vertex
///   k* = k_i − ½·[(k_i−k_{i−1})²(c_i−c_{i+1}) − (k_i−k_{i+1})²(c_i−c_{i−1})] /
///              [(k_i−k_{i−1})(c_i−c_{i+1}) − (k_i−k_{i+1})(c_i−c_{i−1})].
SweetSpot findSweetSpot(const std::vector<double>& kFraction, const std::vector<double>& cost,
                        double costNoExo);

/// The stiffness grid as every pipeline uses it: sorted, duplicates removed, 0 added if absent
/// (K_EXO = 0 gives the compensation cost C and the normalisation, §7). Throws InputError for an
/// empty grid or a negative or non-finite value.
std::vector<double> normalizeStiffnessGrid(std::vector<double> fractions);

/// Everything a stiffness grid yields over strides: per stiffness the statistics over strides and
/// the means normalised to K_EXO = 0 (the first grid point), and the sweet spot of the mean total
/// cost.
struct StiffnessSummary {
    std::vector<SummaryStatistics> statistics;  ///< per stiffness
    std::vector<StrideSummary> normalized;      ///< per stiffness, mean / mean at K_EXO = 0
    SweetSpot sweetSpot;
    double meanMomentArm = 0;  ///< mean over strides of r̄ [m] (for the N·m/rad stiffness)
};

/// Summary of `perStiffness[j]` (every stride's summary at stiffness `kFractions[j]`; the grid
/// increasing and starting at 0); `meanMomentArms` [m] holds r̄ of each stride (their mean is the
/// summary's meanMomentArm).
StiffnessSummary summarizeStiffnessGrid(const std::vector<double>& kFractions,
                                        const std::vector<std::vector<StrideSummary>>& perStiffness,
                                        const std::vector<double>& meanMomentArms);

}  // namespace exotendon
