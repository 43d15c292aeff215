#include "exotendon/api/Runs.h"

#include <cmath>

#include "exotendon/core/Format.h"
#include "exotendon/io/OptionParsing.h"

namespace exotendon {

ClutchOptions SweepSettings::defaultClutch() {
    ClutchOptions clutch;
    clutch.prominenceThreshold = units::fromDegrees(kDefaults.prominenceDeg);
    parseClutchEvents(kDefaults.engage, kDefaults.disengage, clutch);
    return clutch;
}

std::vector<double> defaultStiffnessGrid() {
    return parseStiffnessGrid(kDefaults.stiffnessGrid, "stiffnessGrid");
}

namespace {

/// The index of `kFraction` in `grid` (to 1e-12), or a SettingError naming the grid.
std::size_t gridIndex(const std::vector<double>& grid, double kFraction) {
    for (std::size_t j = 0; j < grid.size(); ++j)
        if (std::abs(grid[j] - kFraction) <= 1e-12) return j;
    std::string values;
    for (double k : grid) values += (values.empty() ? "" : ", ") + formatNumber(k);
    throw SettingError("stiffness", formatNumber(kFraction),
                       "not a stiffness of this result; its grid is " + values);
}

}  // namespace

SweepPoint SweepRun::at(double kFraction) const {
    const std::size_t j = gridIndex(result_.kFractions, kFraction);
    SweepPoint point{result_.kFractions[j], &result_.statistics[j], &result_.normalized[j], {}};
    for (const StrideSweep& s : result_.strides) point.strides.push_back(&s.summaries[j]);
    return point;
}

SweepRun sweep(const Model& model, const std::vector<Stride>& strides,
               const std::vector<double>& grid, const SweepSettings& settings) {
    SweepOptions options;
    options.stiffnessFractions = grid;
    options.stiffnessRotational = settings.stiffnessRotational;
    options.metabolics = settings.metabolics;
    options.compensation = settings.compensation;
    options.pfShare = settings.pfShare;
    options.clutch = settings.clutch;
    options.speed = settings.speed;
    options.keepSeries = settings.keepSeries;
    options.passiveExcess = settings.passiveExcess;
    return SweepRun(runSweep(model.ankle(), model.parameters(), strides, options));
}

ForwardOutcome forward(const Model& model, const Stride& stride, double kFraction,
                       const ActivationSource& activation, const ForwardOptions& options,
                       double speed) {
    ForwardResult r = runForward(model.ankle(), model.parameters(), {stride}, {kFraction},
                                 activation, options, speed);
    ForwardStrideResult& s = r.strides.front();
    const std::size_t j = gridIndex(r.kFractions, kFraction);
    ForwardCondition& c = s.conditions[j];
    return {r.kFractions[j], std::move(c.run),       std::move(c.summaries), std::move(s.clutch),
            s.meanMomentArm, toWarnings(r.warnings), r.simulations};
}

ForwardSeries forwardSeries(const Model& model, const Stride& stride, double kFraction,
                            const ActivationSource& activation, const ForwardOptions& options) {
    ForwardConditionRun r = runForwardCondition(model.ankle(), model.parameters(), stride,
                                                kFraction, activation, options);
    return {r.kFraction, std::move(r.run), std::move(r.clutch), r.meanMomentArm,
            toWarnings(r.warnings)};
}

DesignSpec defaultDesignSpec() {
    DesignSpec spec;
    spec.prominenceThreshold = units::fromDegrees(kDefaults.prominenceDeg);
    return spec;
}

DesignResult design(const Model& model, const std::vector<Stride>& strides, const DesignSpec& spec,
                    unsigned threads) {
    DesignMapOptions options;
    options.threads = threads;
    return runDesign(model.ankle(), model.parameters(), strides, spec, options);
}

CalibrationOptions defaultCalibrationOptions() {
    CalibrationOptions options;
    options.threads = kDefaults.threads;
    return options;
}

CalibrationRun calibrate(const Model& start, const std::vector<Stride>& strides,
                         const CalibrationOptions& options) {
    CalibrationResult fit = calibrate(start.parameters(), strides, nullptr, options);
    Model fitted = Model::fromParameters(fit.fitted);
    std::vector<Warning> warnings = toWarnings(fit.warnings);
    return {std::move(fitted), std::move(fit), std::move(warnings)};
}

}  // namespace exotendon
