#pragma once
/// @file
/// The population summary of a batch run: each finished trial's sweet spot, saving and baseline
/// cost read back from its sweep folder (so a resumed, parallel or merged run summarises exactly
/// the files a serial run wrote), and their statistics across trials:
///   population.csv         one row per trial (manifest order), then the rows `(n)`, `(mean)`,
///                          `(sd)`, `(median)`, `(q1)`, `(q3)`, `(iqr)` over the trials;
///   population_curves.csv  k_frac, the mean and SD over trials of the total metabolic cost
///                          relative to no exo, then one column per trial (its id).

#include <string>
#include <vector>

namespace exotendon {

/// What population.csv says of one trial (from its summary.json and summary.csv).
struct TrialResult {
    std::string id;
    std::size_t line = 0;                 ///< manifest line
    double strides = 0;                   ///< strides analysed
    double sweetSpotPercent = 0;          ///< refined sweet spot [% K_SEE]
    double sweetSpotNPerMm = 0;           ///< K_EXO there [N/mm]
    double sweetSpotNmPerRad = 0;         ///< rotational stiffness there [N·m/rad]
    double costRelative = 1;              ///< total metabolic cost there / at K_EXO = 0 [-]
    double savingPercent = 0;             ///< 100 (1 − costRelative) [%]
    double baselineCost = 0;              ///< W_total at K_EXO = 0, mean over strides [J]
    double baselineCostPerDistance = -1;  ///< [J/(kg·m)]; < 0 = no speed given
    bool refined = false;                 ///< parabolic refinement of the grid minimum
    bool atGridEdge = false;              ///< the minimum is at an end of the grid
    bool baselineMet = false;             ///< §9's baseline conditions hold on every stride
    double infeasibleStiffnesses = 0;     ///< grid points with infeasible samples
    double passiveExcessStiffnesses = 0;  ///< grid points with passive excess
    std::vector<double> kFractions;       ///< the grid [-]
    std::vector<double> costCurve;        ///< W_total / W_total(K_EXO = 0) per grid point [-]
};

/// Reads a trial's sweep folder `dir` (summary.json, summary.csv). Throws InputError naming
/// the file when it is not a sweep result.
TrialResult readTrialResult(const std::string& dir, const std::string& id, std::size_t line);

/// Statistics of a sample (quartiles by linear interpolation between order statistics: the
/// p-quantile of sorted x_0 … x_{n−1} is x_l + (h − l)(x_{l+1} − x_l), h = (n − 1) p, l = ⌊h⌋).
struct SampleStatistics {
    std::size_t n = 0;
    double mean = 0;  ///< Σx / n
    double sd = 0;    ///< √(Σ(x − mean)² / (n − 1)); 0 when n < 2
    double median = 0;
    double q1 = 0, q3 = 0, iqr = 0;  ///< quartiles and q3 − q1
};
/// The statistics of `x` (all zero for an empty sample).
SampleStatistics describeSample(std::vector<double> x);
/// The p-quantile (0 ≤ p ≤ 1) of `sorted` (ascending, not empty), as above.
double quantileSorted(const std::vector<double>& sorted, double p);

/// Writes population.csv and population_curves.csv into `dir` for `trials` (in the order
/// given). Throws InputError if a file cannot be written, or if the trials' grids differ.
void writePopulation(const std::string& dir, const std::vector<TrialResult>& trials);

}  // namespace exotendon
