#pragma once
/// @file
/// How well each fitted parameter is determined, from the curvature of the objective at the
/// optimum (§9, issue 7).
///
/// Theory. The optimiser works in scaled coordinates z ∈ [0, 1]^n (x = lo + z·(hi − lo)). At the
/// optimum z* the Hessian H of the objective J is estimated by central differences with step h
/// (default 0.01 of each range; a parameter closer than h/10 to a bound is "at bound": the bound,
/// not the data, determines it, and it is held fixed in the analysis; a smaller step is used
/// between h/10 and h). Parameters whose change raises J by less than an *objective tolerance*
///     ΔJ = max(ρ·J*, ΔJ_min)      (defaults ρ = 0.1, ΔJ_min = 1e-6)
/// are not determined by the data. In the quadratic model J ≈ J* + ½·δzᵀHδz, the largest change
/// of parameter i that keeps J within ΔJ while all other free parameters re-adjust (the
/// half-width of the quadratic profile) is
///     δz_i = sqrt(2·ΔJ·S_ii),   S = H⁻¹,
/// and its correlation with parameter j is S_ij/sqrt(S_ii·S_jj). H is inverted through its
/// eigen-decomposition with the eigenvalues floored at λ_min = 2·ΔJ (a direction along which a
/// move across the whole scaled range changes J by less than ΔJ counts as flat), so δz_i ≤ 1
/// and a singular or indefinite H (a flat or non-convex direction: parameters that trade off
/// exactly) gives a finite, large uncertainty instead of a division by zero. The multiple
/// correlation R_i = sqrt(1 − 1/(H_ii·S_ii)) says how far parameter i can be compensated by a
/// combination of all the others (R_i → 1: it trades off). δx_i = δz_i·(hi − lo) in physical
/// units.
///
/// Verdict: a parameter is *not identifiable* when its uncertainty exceeds a threshold —
/// relative, δx_i/|x_i| > 5 % (default) for a parameter checked relatively (the morphological
/// ones), absolute, δx_i > 0.1 (default) otherwise (activation nodes, in units of activation).
/// With ΔJ_min = 1e-6 (the squared moment error of 0.1 % of peak) a perfect fit still gives
/// finite uncertainties. The condition number of H (free parameters, scaled coordinates, after
/// flooring) is reported too.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace exotendon {

struct IdentifiabilityOptions {
    double step = 1e-2;                        ///< h, in scaled coordinates
    double relativeObjectiveTolerance = 0.1;   ///< ρ
    double absoluteObjectiveTolerance = 1e-6;  ///< ΔJ_min
    double maxRelativeUncertainty = 0.05;      ///< verdict threshold for relative parameters
    double maxAbsoluteUncertainty = 0.1;       ///< verdict threshold for the others
    /// Threads that evaluate the Hessian's points concurrently (the objective must then be safe
    /// to call from several threads); 0 = one per core, 1 = serial. The result does not depend
    /// on it.
    unsigned threads = 0;
};

/// One parameter as the analysis sees it.
struct ParameterSpec {
    std::string name;
    double lower, upper;  ///< bounds [physical units]
    bool relative;        ///< judge δx/|x| (true) or δx (false)
};

struct ParameterIdentifiability {
    std::string name;
    double value = 0;                ///< x* [physical units]
    double uncertainty = 0;          ///< δx: profile half-width at ΔJ [physical units]
    double relativeUncertainty = 0;  ///< δx/|x*| [-]
    double curvature = 0;            ///< H_ii in scaled coordinates
    double multipleCorrelation = 0;  ///< R_i [-]
    double maxCorrelation = 0;       ///< largest |correlation| with another free parameter
    std::string mostCorrelatedWith;  ///< that parameter's name (empty if none)
    bool relative = false;           ///< judged relatively (a morphological parameter)
    bool atBound = false;            ///< held by a bound, excluded from the analysis
    bool identifiable = true;
    std::string note;  ///< why not identifiable, or "at bound"
};

struct IdentifiabilityReport {
    double objective = 0;           ///< J*
    double objectiveTolerance = 0;  ///< ΔJ
    double conditionNumber = 0;     ///< of the (floored) Hessian over the free parameters
    std::size_t evaluations = 0;    ///< objective evaluations spent on the Hessian
    std::vector<ParameterIdentifiability> parameters;
    /// true if every relative (morphological) parameter is identifiable
    bool morphologicalIdentifiable() const;
};

/// The objective of scaled coordinates z (each in [0, 1]).
using ScaledObjective = std::function<double(const std::vector<double>&)>;

/// Analyses `objective` at its optimum `z` (scaled coordinates) with objective value `value`.
/// `specs` gives one entry per coordinate. Throws std::invalid_argument on mismatched sizes.
IdentifiabilityReport analyzeIdentifiability(const ScaledObjective& objective,
                                             const std::vector<double>& z, double value,
                                             const std::vector<ParameterSpec>& specs,
                                             const IdentifiabilityOptions& options = {});

}  // namespace exotendon
