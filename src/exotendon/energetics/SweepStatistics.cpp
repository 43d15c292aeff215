#include "exotendon/energetics/SweepStatistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exotendon/core/Errors.h"

namespace exotendon {

SummaryStatistics summarizeStrides(const std::vector<StrideSummary>& perStride) {
    if (perStride.empty())
        throw SettingError("perStride", "0 strides", "summarizeStrides: expected one or more");
    SummaryStatistics stats;
    stats.strideCount = static_cast<int>(perStride.size());
    const double n = static_cast<double>(perStride.size());
    for (const SummaryField& field : strideSummaryFields(true)) {
        double sum = 0;
        for (const StrideSummary& s : perStride) sum += field(s);
        const double mean = sum / n;
        double squares = 0;
        for (const StrideSummary& s : perStride) squares += (field(s) - mean) * (field(s) - mean);
        field(stats.mean) = mean;
        field(stats.sd) = perStride.size() > 1 ? std::sqrt(squares / (n - 1)) : 0.0;
    }
    return stats;
}

StrideSummary normalizeTo(const StrideSummary& value, const StrideSummary& noExo) {
    using S = StrideSummary;
    // Quantities that are zero without an exo are normalised to their total counterpart.
    const std::vector<std::pair<double S::*, double S::*>> counterpart = {
        {&S::peakExoForce, &S::peakTotalForce},
        {&S::wPosExo, &S::wPosMtu},
        {&S::wNegExo, &S::wNegMtu},
        {&S::wComp, &S::wTotal},
        {&S::wCompConstant, &S::wTotal},
        {&S::wCompMuscle, &S::wTotal},
        {&S::wCompKnee, &S::wTotal},
        {&S::wCompKneeConstant, &S::wTotal},
        {&S::intDfMomentMtu, &S::intPfMomentMtu}};
    StrideSummary out = value;
    for (const SummaryField& field : strideSummaryFields(true)) {
        const double S::*member = field.member;
        if (member == &S::kFraction || member == &S::kExo || member == &S::kRotational ||
            member == &S::wholeBodyChange)
            continue;
        double base = field(noExo);
        for (const auto& [m, d] : counterpart)
            if (member && m == member) base = noExo.*d;
        const double v = field(value);
        field(out) = base != 0 ? v / base : (v == 0 ? 1.0 : 0.0);
    }
    return out;
}

namespace {
// cost / cost at K_EXO = 0, with normalizeTo's rule where that is 0 (0/0 → 1, x/0 → 0): a stride
// without plantarflexion moment costs nothing at any stiffness, 100 % of no exo.
double relativeCost(double cost, double costNoExo) {
    if (costNoExo != 0) return cost / costNoExo;
    return cost == 0 ? 1.0 : 0.0;
}
}  // namespace

SweetSpot findSweetSpot(const std::vector<double>& k, const std::vector<double>& c,
                        double costNoExo) {
    if (k.empty() || k.size() != c.size())
        throw SettingError("c", std::to_string(c.size()) + " costs",
                           "findSweetSpot: expected one per stiffness of a non-empty {k} (" +
                               std::to_string(k.size()) + ")");
    SweetSpot s;
    s.gridIndex = static_cast<std::size_t>(std::min_element(c.begin(), c.end()) - c.begin());
    const std::size_t i = s.gridIndex;
    s.kFraction = k[i];
    s.cost = c[i];
    s.costRelative = relativeCost(c[i], costNoExo);
    s.atGridEdge = i == 0 || i + 1 == k.size();
    s.refinedKFraction = s.kFraction;
    s.refinedCost = s.cost;
    s.refinedCostRelative = s.costRelative;
    if (s.atGridEdge) return s;
    const double a = k[i] - k[i - 1], b = k[i] - k[i + 1];
    const double fa = c[i] - c[i + 1], fb = c[i] - c[i - 1];
    const double den = a * fa - b * fb;
    if (den == 0) return s;  // three collinear points: keep the grid minimum
    const double vertex = k[i] - 0.5 * (a * a * fa - b * b * fb) / den;
    // Parabola through the three points (Lagrange form), evaluated at the vertex.
    const double x0 = k[i - 1], x1 = k[i], x2 = k[i + 1];
    const double value = c[i - 1] * (vertex - x1) * (vertex - x2) / ((x0 - x1) * (x0 - x2)) +
                         c[i] * (vertex - x0) * (vertex - x2) / ((x1 - x0) * (x1 - x2)) +
                         c[i + 1] * (vertex - x0) * (vertex - x1) / ((x2 - x0) * (x2 - x1));
    s.refined = true;
    s.refinedKFraction = vertex;
    s.refinedCost = value;
    s.refinedCostRelative = relativeCost(value, costNoExo);
    return s;
}

std::vector<double> normalizeStiffnessGrid(std::vector<double> k) {
    if (k.empty()) throw InputError("the stiffness grid is empty");
    for (double v : k)
        if (!std::isfinite(v) || v < 0)
            throw InputError("stiffness fractions must be finite and >= 0 (got " +
                             std::to_string(v) + ")");
    k.push_back(0.0);
    std::sort(k.begin(), k.end());
    k.erase(std::unique(k.begin(), k.end()), k.end());
    return k;
}

StiffnessSummary summarizeStiffnessGrid(const std::vector<double>& kFractions,
                                        const std::vector<std::vector<StrideSummary>>& perStiffness,
                                        const std::vector<double>& meanMomentArms) {
    if (kFractions.empty() || perStiffness.size() != kFractions.size())
        throw SettingError("perStiffness", std::to_string(perStiffness.size()) + " stiffnesses",
                           "summarizeStiffnessGrid: expected one per value of a non-empty "
                           "{kFractions} (" +
                               std::to_string(kFractions.size()) + ")");
    StiffnessSummary out;
    std::vector<double> meanCost;
    for (const std::vector<StrideSummary>& atK : perStiffness) {
        out.statistics.push_back(summarizeStrides(atK));
        meanCost.push_back(out.statistics.back().mean.wTotal);
    }
    for (const SummaryStatistics& st : out.statistics)
        out.normalized.push_back(normalizeTo(st.mean, out.statistics.front().mean));
    out.sweetSpot = findSweetSpot(kFractions, meanCost, meanCost.front());
    double sum = 0;
    for (double r : meanMomentArms) sum += r;
    out.meanMomentArm =
        meanMomentArms.empty() ? 0.0 : sum / static_cast<double>(meanMomentArms.size());
    return out;
}

}  // namespace exotendon
