#include "exotendon/calibrate/Identifiability.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Parallel.h"

namespace exotendon {

bool IdentifiabilityReport::morphologicalIdentifiable() const {
    return std::all_of(parameters.begin(), parameters.end(), [](const ParameterIdentifiability& p) {
        return !p.relative || p.identifiable;
    });
}

namespace {
/// Fills the parameters' names and values; returns the free coordinates (not at a bound) and
/// sets their steps.
std::vector<std::size_t> freeCoordinates(const std::vector<double>& z,
                                         const std::vector<ParameterSpec>& specs,
                                         const IdentifiabilityOptions& options,
                                         IdentifiabilityReport& report, std::vector<double>& step) {
    const std::size_t n = z.size();
    std::vector<std::size_t> free;
    report.parameters.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        ParameterIdentifiability& p = report.parameters[i];
        p.name = specs[i].name;
        p.relative = specs[i].relative;
        p.value = specs[i].lower + z[i] * (specs[i].upper - specs[i].lower);
        const double room = std::min(z[i], 1.0 - z[i]);
        if (room < options.step / 10) {
            p.atBound = true;
            p.note = "at bound";
            continue;
        }
        step[i] = std::min(options.step, room);
        free.push_back(i);
    }
    return free;
}

/// The points of the central differences, in the order hessianOf combines them.
std::vector<std::vector<double>> differencePoints(const std::vector<double>& z,
                                                  const std::vector<std::size_t>& free,
                                                  const std::vector<double>& step) {
    const std::size_t m = free.size();
    std::vector<std::vector<double>> points;
    for (std::size_t a = 0; a < m; ++a) {
        const std::size_t i = free[a];
        std::vector<double> zp = z, zm = z;
        zp[i] += step[i];
        zm[i] -= step[i];
        points.push_back(zp), points.push_back(zm);
        for (std::size_t b = 0; b < a; ++b) {
            const std::size_t j = free[b];
            std::vector<double> pp = z, pm = z, mp = z, mm = z;
            pp[i] += step[i], pp[j] += step[j];
            pm[i] += step[i], pm[j] -= step[j];
            mp[i] -= step[i], mp[j] += step[j];
            mm[i] -= step[i], mm[j] -= step[j];
            points.push_back(pp), points.push_back(pm), points.push_back(mp), points.push_back(mm);
        }
    }
    return points;
}

/// The Hessian of the free coordinates from the objective at differencePoints (`values`) and at
/// the optimum (`value`).
Eigen::MatrixXd hessianOf(const std::vector<double>& values, double value,
                          const std::vector<std::size_t>& free, const std::vector<double>& step) {
    const std::size_t m = free.size();
    Eigen::MatrixXd H =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    std::size_t k = 0;
    for (std::size_t a = 0; a < m; ++a) {
        const std::size_t i = free[a];
        H(a, a) = (values[k] - 2 * value + values[k + 1]) / (step[i] * step[i]);
        k += 2;
        for (std::size_t b = 0; b < a; ++b) {
            const std::size_t j = free[b];
            H(a, b) = H(b, a) = (values[k] - values[k + 1] - values[k + 2] + values[k + 3]) /
                                (4 * step[i] * step[j]);
            k += 4;
        }
    }
    return H;
}

/// The verdict on free coordinate `a`: uncertainty, correlations, identifiable or not.
void judgeParameter(std::size_t a, const std::vector<std::size_t>& free,
                    const std::vector<ParameterSpec>& specs, const Eigen::MatrixXd& H,
                    const Eigen::MatrixXd& S, double dJ, const IdentifiabilityOptions& options,
                    IdentifiabilityReport& report) {
    const std::size_t m = free.size();
    const std::size_t i = free[a];
    ParameterIdentifiability& p = report.parameters[i];
    const double range = specs[i].upper - specs[i].lower;
    const double dz = std::min(1.0, std::sqrt(2 * dJ * S(a, a)));
    p.uncertainty = dz * range;
    p.relativeUncertainty = p.value != 0 ? p.uncertainty / std::abs(p.value) : INFINITY;
    p.curvature = H(a, a);
    const double vif = H(a, a) * S(a, a);
    p.multipleCorrelation = vif > 1 ? std::sqrt(1 - 1 / vif) : 0.0;
    for (std::size_t b = 0; b < m; ++b) {
        if (b == a) continue;
        const double c = S(a, b) / std::sqrt(S(a, a) * S(b, b));
        if (std::abs(c) > std::abs(p.maxCorrelation)) {
            p.maxCorrelation = c;
            p.mostCorrelatedWith = specs[free[b]].name;
        }
    }
    if (specs[i].relative ? p.relativeUncertainty > options.maxRelativeUncertainty
                          : p.uncertainty > options.maxAbsoluteUncertainty) {
        p.identifiable = false;
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "not identifiable: J rises by less than %.3g over +/-%.3g (%.3g %%)", dJ,
                      p.uncertainty, 100 * p.relativeUncertainty);
        p.note = buf + (p.mostCorrelatedWith.empty() ? std::string()
                                                     : "; trades off with " + p.mostCorrelatedWith);
    }
}
}  // namespace

IdentifiabilityReport analyzeIdentifiability(const ScaledObjective& objective,
                                             const std::vector<double>& z, double value,
                                             const std::vector<ParameterSpec>& specs,
                                             const IdentifiabilityOptions& options) {
    const std::size_t n = z.size();
    if (specs.size() != n)
        throw SettingError("specs", std::to_string(specs.size()) + " parameters",
                           "analyzeIdentifiability: expected one per coordinate of {z} (" +
                               std::to_string(n) + ")");
    IdentifiabilityReport report;
    report.objective = value;
    report.objectiveTolerance = std::max(options.relativeObjectiveTolerance * std::abs(value),
                                         options.absoluteObjectiveTolerance);
    const double dJ = report.objectiveTolerance;

    // Free coordinates and their steps.
    std::vector<double> step(n, 0.0);
    const std::vector<std::size_t> free = freeCoordinates(z, specs, options, report, step);
    const std::size_t m = free.size();
    // The points of the central differences, evaluated first (concurrently), then combined in
    // the same order and by the same formulas as a serial loop would.
    const std::vector<std::vector<double>> points = differencePoints(z, free, step);
    std::vector<double> values(points.size());
    parallelFor(points.size(), threadCount(options.threads, points.size()),
                [&](std::size_t k) { values[k] = objective(points[k]); });
    report.evaluations += points.size();
    const Eigen::MatrixXd H = hessianOf(values, value, free, step);
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(H.rows(), H.cols());
    if (m > 0) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
        const double floor = 2 * dJ;
        Eigen::VectorXd lambda = eig.eigenvalues().cwiseMax(floor);
        report.conditionNumber = lambda.maxCoeff() / lambda.minCoeff();
        S = eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() *
            eig.eigenvectors().transpose();
    }
    for (std::size_t a = 0; a < m; ++a) judgeParameter(a, free, specs, H, S, dJ, options, report);
    // At-bound parameters are held by their constraint; their verdict stays "identifiable".
    return report;
}

}  // namespace exotendon
