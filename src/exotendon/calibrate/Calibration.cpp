#include "exotendon/calibrate/Calibration.h"

#include <simmath/Optimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "exotendon/calibrate/CalibrationProblem.h"
#include "exotendon/core/Clutch.h"
#include "exotendon/core/Parallel.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/model/AnkleModel.h"

namespace exotendon {

ModelParams applyMorphology(const ModelParams& start, double tendonStiffness,
                            double fascicleFraction, double restLength,
                            double unloadedFascicleFraction) {
    ModelParams p = start;
    const double vmaxRatio =
        start.muscle.maxShorteningVelocity / start.muscle.optimalFascicleLength;
    p.geometry.mtuRestLength = restLength;
    p.muscle.tendonStiffness = tendonStiffness;
    p.muscle.optimalFascicleLength = fascicleFraction * restLength;
    p.muscle.tendonSlackLength =
        restLength - unloadedFascicleFraction * p.muscle.optimalFascicleLength;
    p.muscle.maxShorteningVelocity = vmaxRatio * p.muscle.optimalFascicleLength;
    validate(p.muscle);  // what a calibration makes is checked like a model file
    return p;
}

namespace {

using Clock = std::chrono::steady_clock;
using calibration::Problem;
struct BudgetStop {};

// Counts evaluations, keeps the best point, enforces the budget, reports progress.
class Tracker {
  public:
    Tracker(Problem& problem, const CalibrationOptions& options,
            const CalibrationProgressFn& progress)
        : problem_(problem), options_(options), progress_(progress), begin_(Clock::now()) {}

    double objective(const std::vector<double>& z) {
        if (z == lastZ_) return lastJ_;
        if (exhausted()) {
            stopped_ = true;
            throw BudgetStop{};
        }
        const CalibrationTerms t = problem_.evaluate(z);
        book(z, t);
        return t.objective;
    }

    // Counts an evaluation and keeps the best point.
    void book(const std::vector<double>& z, const CalibrationTerms& t) {
        ++evaluations_;
        if (t.failed) ++failed_;
        if (t.objective < best_.objective || bestZ_.empty()) {
            best_ = t;
            bestZ_ = z;
        }
        lastZ_ = z;
        lastJ_ = t.objective;
    }

    std::vector<double> gradient(const std::vector<double>& z) {
        const double h = options_.gradientStep;
        const double f0 = objective(z);
        // The finite-difference points in the order a serial loop evaluates them: per component
        // z + h e_i then z − h e_i (central), or the one side inside [0, 1].
        std::vector<std::vector<double>> points;
        std::vector<int> kind(z.size());  // −1 backward, +1 forward, 0 central
        for (std::size_t i = 0; i < z.size(); ++i) {
            std::vector<double> zp = z, zm = z;
            if (z[i] + h > 1) {
                zm[i] -= h, kind[i] = -1;
                points.push_back(zm);
            } else if (z[i] - h < 0) {
                zp[i] += h, kind[i] = 1;
                points.push_back(zp);
            } else {
                zp[i] += h, zm[i] -= h, kind[i] = 0;
                points.push_back(zp);
                points.push_back(zm);
            }
        }
        const std::vector<double> values = objectives(points);
        std::vector<double> g(z.size());
        std::size_t k = 0;
        for (std::size_t i = 0; i < z.size(); ++i) {
            if (kind[i] < 0) {
                g[i] = (f0 - values[k++]) / h;
            } else if (kind[i] > 0) {
                g[i] = (values[k++] - f0) / h;
            } else {
                g[i] = (values[k] - values[k + 1]) / (2 * h);
                k += 2;
            }
        }
        lastZ_ = z;
        lastJ_ = f0;
        ++iterations_;
        if (progress_) {
            CalibrationProgress p;
            p.start = start_;
            p.iteration = iterations_;
            p.evaluations = evaluations_;
            p.seconds = seconds();
            p.objective = f0;
            p.best = best_;
            p.bestParameters = problem_.parametersAt(bestZ_);
            progress_(p);
        }
        return g;
    }

    // objective() at every point, the evaluations running on up to options_.threads threads
    // (0: one per core), booked afterwards in the order of `points` exactly as serial calls
    // would be (counts, best point, budget: stops where a serial loop would have stopped).
    std::vector<double> objectives(const std::vector<std::vector<double>>& points) {
        const std::size_t n = points.size();
        std::vector<CalibrationTerms> terms(n);
        // Evaluate only as many points as the evaluation budget still allows.
        const std::size_t left =
            options_.maxEvaluations > evaluations_ ? options_.maxEvaluations - evaluations_ : 0;
        const std::size_t todo = std::min(n, left);
        parallelFor(todo, threadCount(options_.threads, todo),
                    [&](std::size_t j) { terms[j] = problem_.evaluate(points[j]); });
        std::vector<double> values(n);
        for (std::size_t j = 0; j < n; ++j) {
            if (exhausted()) {
                stopped_ = true;
                throw BudgetStop{};
            }
            book(points[j], terms[j]);
            values[j] = terms[j].objective;
        }
        return values;
    }

    bool exhausted() const {
        return evaluations_ >= options_.maxEvaluations ||
               (options_.timeBudget > 0 && seconds() >= options_.timeBudget);
    }
    double seconds() const { return std::chrono::duration<double>(Clock::now() - begin_).count(); }
    void setStart(int s) {
        start_ = s;
        lastZ_.clear();
    }

    const std::vector<double>& bestZ() const { return bestZ_; }
    const CalibrationTerms& best() const { return best_; }
    std::size_t evaluations() const { return evaluations_; }
    std::size_t iterations() const { return iterations_; }
    std::size_t failed() const { return failed_; }
    bool stopped() const { return stopped_; }

  private:
    Problem& problem_;
    const CalibrationOptions& options_;
    const CalibrationProgressFn& progress_;
    Clock::time_point begin_;
    std::vector<double> bestZ_, lastZ_;
    CalibrationTerms best_;
    double lastJ_ = 0;
    std::size_t evaluations_ = 0, iterations_ = 0, failed_ = 0;
    int start_ = 0;
    bool stopped_ = false;
};

std::vector<double> toStd(const SimTK::Vector& x) {
    std::vector<double> z(static_cast<std::size_t>(x.size()));
    for (int i = 0; i < x.size(); ++i) z[static_cast<std::size_t>(i)] = x[i];
    return z;
}

class System : public SimTK::OptimizerSystem {
  public:
    System(Tracker& tracker, int n) : SimTK::OptimizerSystem(n), tracker_(&tracker) {
        SimTK::Vector lo(n, 0.0), hi(n, 1.0);
        setParameterLimits(lo, hi);
    }
    int objectiveFunc(const SimTK::Vector& x, bool, SimTK::Real& f) const override {
        f = tracker_->objective(toStd(x));
        return 0;
    }
    int gradientFunc(const SimTK::Vector& x, bool, SimTK::Vector& g) const override {
        const std::vector<double> d = tracker_->gradient(toStd(x));
        for (int i = 0; i < g.size(); ++i) g[i] = d[static_cast<std::size_t>(i)];
        return 0;
    }

  private:
    Tracker* tracker_;
};

// One LBFGSB run from z0; returns how it ended.
std::string optimizeFrom(Tracker& tracker, std::vector<double> z0) {
    const int n = static_cast<int>(z0.size());
    System system(tracker, n);
    SimTK::Optimizer optimizer(system, SimTK::LBFGSB);
    optimizer.setConvergenceTolerance(1e-10);
    optimizer.setMaxIterations(100000);
    optimizer.setLimitedMemoryHistory(10);
    optimizer.setDiagnosticsLevel(0);
    SimTK::Vector x(n);
    for (int i = 0; i < n; ++i) x[i] = std::clamp(z0[static_cast<std::size_t>(i)], 0.0, 1.0);
    try {
        optimizer.optimize(x);
        return "converged";
    } catch (const BudgetStop&) {
        return "evaluation or time budget exhausted";
    } catch (const std::exception& e) {
        if (tracker.stopped()) return "evaluation or time budget exhausted";
        std::string what = e.what();
        std::replace(what.begin(), what.end(), '\n', ' ');
        return "optimiser stopped: " + what;
    }
}

}  // namespace

StrideFit simulateCalibrationStride(const ModelParams& params, const Stride& stride,
                                    const ActivationPattern& pattern,
                                    const ForwardOptions& forward) {
    using namespace calibration;
    const ForwardOptions f = prescribed(forward);
    const PathEntry path = makePath(params);
    const MuscleTrack s = runStride(params.muscle, path, stride, clutchOf(stride, f), pattern, f);
    return makeFit(stride, s, params.muscle);
}

std::vector<BaselineConditions> checkBaselineConditions(const ModelParams& params,
                                                        const std::vector<Stride>& strides,
                                                        double loadedFraction) {
    const AnkleModel model(params);
    std::vector<BaselineConditions> out;
    for (const Stride& stride : strides) {
        Warnings ignored;  // the clutch plays no part at K_EXO = 0
        const PreparedStride prepared =
            prepareStride(model, params.muscle, stride, ClutchOptions{}, ignored);
        out.push_back(calcBaselineConditions(prepared.replay.run(0.0),
                                             params.muscle.optimalFascicleLength, loadedFraction));
    }
    return out;
}

CalibrationResult calibrate(const ModelParams& start, const std::vector<Stride>& strides,
                            const FascicleSeries* fascicle, const CalibrationOptions& options,
                            const CalibrationProgressFn& progress) {
    if (options.maxEvaluations < 1)
        throw SettingError("maxEvaluations", std::to_string(options.maxEvaluations),
                           "must be at least 1");
    CalibrationResult result;
    result.start = start;
    Problem problem(start, strides, fascicle, options, result.warnings);
    result.peakMoment = problem.peak();
    result.startPattern = problem.startPattern();
    const std::vector<double> z0 = problem.scaledStart(result.startPattern);

    Tracker tracker(problem, options, progress);
    result.startTerms = problem.evaluate(z0);
    result.status = optimizeFrom(tracker, z0);
    std::mt19937 rng(options.seed);
    std::uniform_real_distribution<double> uniform(0.05, 0.95);
    for (int r = 1; r <= options.restarts && !tracker.exhausted(); ++r) {
        std::vector<double> z = z0;
        for (std::size_t j = 0; j < problem.morphCount(); ++j) z[j] = uniform(rng);
        tracker.setStart(r);
        const std::string s = optimizeFrom(tracker, z);
        result.status += "; restart " + std::to_string(r) + ": " + s;
    }
    result.budgetExhausted = tracker.stopped();
    result.seconds = tracker.seconds();
    result.evaluations = tracker.evaluations();
    result.iterations = tracker.iterations();
    result.failedEvaluations = tracker.failed();

    const std::vector<double> best = tracker.bestZ().empty() ? z0 : tracker.bestZ();
    result.parameters = problem.parametersAt(best);
    result.fitted = problem.modelAt(best);
    result.fitted.name = start.name + " calibrated";
    result.fitted.description =
        "calibrated by exotendon calibrate from " + start.name + " (docs/calibration.md)";
    result.pattern = problem.patternAt(best);
    result.terms = problem.evaluate(best, &result.fits);
    if (result.terms.failed)
        throw NumericalError("the forward simulation fails at the calibrated parameters");
    result.startConditions = checkBaselineConditions(start, strides, options.loadedFraction);
    result.conditions = checkBaselineConditions(result.fitted, strides, options.loadedFraction);
    if (options.analyzeIdentifiability) {
        const auto t0 = Clock::now();
        result.identifiability = analyzeIdentifiability(
            [&](const std::vector<double>& z) { return problem.evaluate(z).objective; }, best,
            result.terms.objective, problem.specs(), options.identifiability);
        result.identifiabilitySeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    return result;
}

}  // namespace exotendon
