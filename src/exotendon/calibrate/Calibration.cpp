#include "exotendon/calibrate/Calibration.h"

#include <simmath/Optimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "exotendon/core/Clutch.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/io/Table.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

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
    return p;
}

FascicleSeries loadFascicleSeries(const std::string& path, const std::string& column,
                                  bool normalized) {
    const Table t = readTable(path);
    FascicleSeries f;
    f.source = path;
    f.column = column;
    f.normalized = normalized;
    f.time = t.time();
    f.value = t.column(column);
    for (std::size_t i = 0; i < f.value.size(); ++i)
        if (!(f.value[i] > 0))
            throw InputError(path, 0, column,
                             "fascicle lengths must be > 0 (row " + std::to_string(i + 1) + ")");
    std::vector<double> sorted = f.value;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    if (!normalized && median > 0.3)
        throw InputError(path, 0, column,
                         "median " + std::to_string(median) +
                             " is not a fascicle length in metres (2-10 cm); if the values are "
                             "L_CE/L_CE0 give --fascicle-normalized");
    if (normalized && median < 0.3)
        throw InputError(path, 0, column,
                         "median " + std::to_string(median) +
                             " is not a normalised fascicle length L_CE/L_CE0 (about 1); if the "
                             "values are metres leave out --fascicle-normalized");
    return f;
}

namespace {

using Clock = std::chrono::steady_clock;

struct PathEntry {
    std::shared_ptr<const PathTable> path;
    double footInertia;
};

PathEntry makePath(const ModelParams& params) {
    const AnkleModel model(params);
    return {std::make_shared<const PathTable>(model), model.getFootInertiaAboutAnkle()};
}

// The inverse replay of `stride` at K_EXO = 0 with the geometry of `path` (tabulated: cheap
// enough for every objective evaluation).
StrideSeries replayNoExo(const MuscleParams& muscle, const PathEntry& path, const Stride& stride,
                         const ClutchTiming& clutch) {
    std::vector<double> length(stride.size()), arm(stride.size());
    for (std::size_t i = 0; i < stride.size(); ++i) {
        const PathTable::Value v = path.path->calcPath(stride.angle[i]);
        length[i] = v.length, arm[i] = v.momentArm;
    }
    return InverseReplay(muscle, stride, std::move(length), std::move(arm), clutch).run(0.0);
}

// Index of the last sample of stance (BaselineConditions.h).
std::size_t stanceEndIndex(const std::vector<double>& demand, double loadedFraction) {
    const double peak = *std::max_element(demand.begin(), demand.end());
    std::size_t end = 0;
    for (std::size_t i = 0; i < demand.size(); ++i)
        if (demand[i] >= loadedFraction * peak) end = i;
    return end;
}

// Σ_i (s₁ᵢ² + s₂ᵢ² + s₃ᵢ²) of P_b (Calibration.h) over one stride's K_EXO = 0 replay.
double baselinePenaltySum(const MuscleParams& m, const StrideSeries& s, std::size_t stanceEnd,
                          double margin) {
    const double l0 = m.optimalFascicleLength;
    double sum = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double strain = s.fascicleLength[i] / l0;
        const double s1 = i <= stanceEnd ? std::max(0.0, strain - (1 - margin)) : 0.0;
        const double s2 = std::max(
            0.0, strain - 1 - m.curves.flWidth * std::sqrt(s.mtuForce[i] / m.maxIsometricForce) +
                     margin);
        const double capacity =
            m.maxIsometricForce * s.forceLength[i] * std::max(s.forceVelocity[i], 0.0);
        const double s3 =
            std::max(0.0, s.mtuForce[i] - s.passiveForce[i] - (1 - margin) * capacity) /
            m.maxIsometricForce;
        sum += s1 * s1 + s2 * s2 + s3 * s3;
    }
    return sum;
}

ForwardOptions prescribed(ForwardOptions f) {
    f.mode = ForwardMode::Prescribed;
    f.strideCount = 1;
    return f;
}

// One forward stride of the calibration: activation input, K_EXO = 0, L_CE(t0) from the data's
// force at heel strike.
StrideSeries runStride(const MuscleParams& muscle, const PathEntry& path, const Stride& stride,
                       const ClutchTiming& clutch, const ActivationPattern& pattern,
                       const ForwardOptions& forward) {
    const PathTable::Value v = path.path->calcPath(stride.angle.front());
    const double force = std::max(0.0, stride.pfMoment.front()) / v.momentArm;
    const double lce =
        std::max(0.2 * muscle.optimalFascicleLength,
                 v.length - muscle.tendonSlackLength - force / muscle.tendonStiffness);
    const NeuralSignal neural = pattern.toSignal(stride);
    ForwardRun run = simulateStrides(muscle, path.path, stride, clutch, path.footInertia, neural,
                                     0.0, lce, neural.getValue(stride.time.front()), forward);
    return std::move(run.strides.at(0));
}

ClutchTiming clutchOf(const Stride& stride, const ForwardOptions& forward) {
    return calcClutchTiming(stride.time, stride.angle, stride.periodic, stride.period,
                            forward.clutch, "stride " + std::to_string(stride.index));
}

StrideFit makeFit(const Stride& stride, const StrideSeries& s, const MuscleParams& muscle) {
    StrideFit fit;
    fit.stride = stride;
    for (std::size_t i = 0; i < stride.size(); ++i) {
        fit.measuredMoment.push_back(std::max(0.0, stride.pfMoment[i]));
        fit.modelMoment.push_back(s.pfMomentMtu[i]);
        fit.activation.push_back(s.activation[i]);
        fit.fascicleLength.push_back(s.fascicleLength[i]);
        fit.fascicleStrain.push_back(s.fascicleLength[i] / muscle.optimalFascicleLength);
        fit.fascicleVelocity.push_back(s.fascicleVelocity[i]);
    }
    fit.measuredFascicle.assign(stride.size(), std::nan(""));
    return fit;
}

// Linear interpolation of the fascicle series at `t`; NaN outside its time range.
double interpolate(const FascicleSeries& f, double t) {
    if (f.time.empty() || t < f.time.front() || t > f.time.back()) return std::nan("");
    const auto it = std::lower_bound(f.time.begin(), f.time.end(), t);
    const std::size_t i = static_cast<std::size_t>(it - f.time.begin());
    if (i == 0) return f.value.front();
    const double w = (t - f.time[i - 1]) / (f.time[i] - f.time[i - 1]);
    return (1 - w) * f.value[i - 1] + w * f.value[i];
}

struct StrideData {
    Stride stride;
    ClutchTiming clutch;
    std::vector<double> demand;    // max(0, m_PF)
    std::vector<double> fascicle;  // measured, NaN where none
    std::vector<char> loaded;
    std::size_t stanceEnd = 0;  // last sample of stance (BaselineConditions.h)
};

// The calibration problem in scaled coordinates z ∈ [0, 1]^n: morphological parameters first
// (K_SEE, ρ, [L_MTU0]), then the activation nodes.
class Problem {
  public:
    Problem(const ModelParams& start, const std::vector<Stride>& strides,
            const FascicleSeries* fascicle, const CalibrationOptions& options, Warnings& warnings)
        : start_(start), options_(options), forward_(prescribed(options.forward)) {
        const CalibrationBounds& b = options.bounds;
        const double knee =
            std::sqrt(start.body.shankLength * start.body.shankLength +
                      start.geometry.insertionPosterior * start.geometry.insertionPosterior);
        const double restMax = std::min(b.restLengthMax, knee - 1e-6);
        const double rho = start.muscle.optimalFascicleLength / start.geometry.mtuRestLength;
        const double unloaded = (start.geometry.mtuRestLength - start.muscle.tendonSlackLength) /
                                start.muscle.optimalFascicleLength;
        morph_ = {
            {"K_SEE", "N/m", start.muscle.tendonStiffness, start.muscle.tendonStiffness,
             b.tendonStiffnessMin, b.tendonStiffnessMax, true},
            {"L_CE0/L_MTU0", "-", rho, rho, b.fascicleFractionMin, b.fascicleFractionMax, true},
            {"L_MTU0", "m", start.geometry.mtuRestLength, start.geometry.mtuRestLength,
             b.restLengthMin, restMax, options.fitRestLength},
            {"(L_MTU0-L_SEE0)/L_CE0", "-", unloaded, unloaded, b.unloadedFascicleMin,
             b.unloadedFascicleMax, options.fitTendonSlackLength}};
        for (CalibrationParameter& p : morph_) {
            if (!(p.lower < p.upper))
                throw InputError("calibration bounds of " + p.name + " are empty");
            if (p.fitted && (p.start < p.lower || p.start > p.upper)) {
                const double c = std::clamp(p.start, p.lower, p.upper);
                warnings.push_back("start value of " + p.name + " (" + std::to_string(p.start) +
                                   " " + p.unit + ") lies outside its bounds; starting at " +
                                   std::to_string(c));
                p.start = p.value = c;
            }
        }
        if (strides.empty()) throw InputError("no stride to calibrate on");
        std::size_t withFascicle = 0;
        for (const Stride& s : strides) {
            StrideData d;
            d.stride = s;
            d.clutch = clutchOf(s, forward_);
            for (std::size_t i = 0; i < s.size(); ++i) {
                d.demand.push_back(std::max(0.0, s.pfMoment[i]));
                peak_ = std::max(peak_, d.demand.back());
                d.fascicle.push_back(fascicle ? interpolate(*fascicle, s.time[i]) : std::nan(""));
                if (std::isfinite(d.fascicle.back())) ++withFascicle;
            }
            data_.push_back(std::move(d));
        }
        if (!(peak_ > 0)) throw InputError("the strides have no plantarflexion moment to fit");
        for (StrideData& d : data_) {
            for (double m : d.demand) d.loaded.push_back(m >= options.loadedFraction * peak_);
            d.stanceEnd = stanceEndIndex(d.demand, options.loadedFraction);
        }
        if (fascicle && withFascicle < 4)
            throw InputError(fascicle->source, 0, fascicle->column,
                             "the fascicle series (t = " + std::to_string(fascicle->time.front()) +
                                 " to " + std::to_string(fascicle->time.back()) +
                                 " s) overlaps no stride's time range");
        fascicleSamples_ = withFascicle;
        normalized_ = fascicle && fascicle->normalized;
        lengthRef_ = start.muscle.optimalFascicleLength;
        for (const CalibrationParameter& p : morph_)
            if (p.fitted) fittedIndex_.push_back(static_cast<std::size_t>(&p - morph_.data()));
        nodeCount_ = options.startNodes.empty() ? options.nodeCount : options.startNodes.size();
        (void)ActivationPattern(std::vector<double>(nodeCount_, 0.0), periodic());  // validates N
    }

    std::size_t dimension() const { return fittedIndex_.size() + nodeCount_; }
    std::size_t morphCount() const { return fittedIndex_.size(); }
    double peak() const { return peak_; }
    bool periodic() const { return data_[0].stride.periodic; }
    const std::vector<CalibrationParameter>& morph() const { return morph_; }

    std::vector<ParameterSpec> specs() const {
        std::vector<ParameterSpec> s;
        for (std::size_t i : fittedIndex_)
            s.push_back({morph_[i].name, morph_[i].lower, morph_[i].upper, true});
        for (std::size_t k = 0; k < nodeCount_; ++k)
            s.push_back({"a[" + std::to_string(k) + "]", 0.0, 1.0, false});
        return s;
    }

    /// physical morphological values at z (held ones at their start)
    std::vector<CalibrationParameter> parametersAt(const std::vector<double>& z) const {
        std::vector<CalibrationParameter> p = morph_;
        for (std::size_t j = 0; j < fittedIndex_.size(); ++j) {
            CalibrationParameter& q = p[fittedIndex_[j]];
            q.value = q.lower + std::clamp(z[j], 0.0, 1.0) * (q.upper - q.lower);
        }
        return p;
    }
    ModelParams modelAt(const std::vector<double>& z) const {
        const std::vector<CalibrationParameter> p = parametersAt(z);
        return applyMorphology(start_, p[0].value, p[1].value, p[2].value, p[3].value);
    }
    ActivationPattern patternAt(const std::vector<double>& z) const {
        std::vector<double> v(z.begin() + static_cast<std::ptrdiff_t>(morphCount()), z.end());
        for (double& a : v) a = std::clamp(a, 0.0, 1.0);
        return ActivationPattern(std::move(v), periodic());
    }
    std::vector<double> scaledStart(const ActivationPattern& pattern) const {
        std::vector<double> z;
        for (std::size_t i : fittedIndex_)
            z.push_back((morph_[i].start - morph_[i].lower) / (morph_[i].upper - morph_[i].lower));
        z.insert(z.end(), pattern.values().begin(), pattern.values().end());
        return z;
    }

    /// The start pattern: the inverse replay's activation of the first stride at the start.
    ActivationPattern startPattern() const {
        if (!options_.startNodes.empty()) return ActivationPattern(options_.startNodes, periodic());
        const ModelParams p = modelAt(
            scaledStart(ActivationPattern(std::vector<double>(nodeCount_, 0.0), periodic())));
        const AnkleModel model(p);
        Warnings ignored;  // the clutch plays no part at K_EXO = 0
        const PreparedStride prepared =
            prepareStride(model, p.muscle, data_[0].stride, forward_.clutch, ignored);
        return ActivationPattern::fromSamples(prepared.stride(),
                                              prepared.replay.run(0.0).activation, nodeCount_);
    }

    CalibrationTerms evaluate(const std::vector<double>& z,
                              std::vector<StrideFit>* fits = nullptr) {
        const ModelParams params = modelAt(z);
        const ActivationPattern pattern = patternAt(z);
        CalibrationTerms t;
        double sumM = 0, sumL = 0, sumAsc = 0, sumIso = 0, sumBase = 0;
        std::size_t n = 0, nLoaded = 0;
        try {
            const PathEntry& path = pathFor(params);
            for (const StrideData& d : data_) {
                if (options_.weights.baseline > 0)
                    sumBase += baselinePenaltySum(
                        params.muscle, replayNoExo(params.muscle, path, d.stride, d.clutch),
                        d.stanceEnd, options_.baselineMargin);
                const StrideSeries s =
                    runStride(params.muscle, path, d.stride, d.clutch, pattern, forward_);
                const MuscleParams& m = params.muscle;
                for (std::size_t i = 0; i < d.stride.size(); ++i) {
                    const double e = s.pfMomentMtu[i] - d.demand[i];
                    sumM += e * e;
                    ++n;
                    if (std::isfinite(d.fascicle[i])) {
                        const double r =
                            normalized_
                                ? s.fascicleLength[i] / m.optimalFascicleLength - d.fascicle[i]
                                : (s.fascicleLength[i] - d.fascicle[i]) / lengthRef_;
                        sumL += r * r;
                    }
                    if (d.loaded[i]) {
                        const double over =
                            std::max(0.0, s.fascicleLength[i] / m.optimalFascicleLength - 1 -
                                              options_.ascendingMargin);
                        const double v = s.fascicleVelocity[i] / m.maxShorteningVelocity;
                        sumAsc += over * over;
                        sumIso += v * v;
                        ++nLoaded;
                    }
                }
                if (fits) {
                    fits->push_back(makeFit(d.stride, s, m));
                    fits->back().measuredFascicle = d.fascicle;
                }
            }
        } catch (const NumericalError&) {
            t.failed = true;
            t.objective = kFailedObjective;
            return t;
        }
        t.momentRms = std::sqrt(sumM / static_cast<double>(n));
        t.momentRmsRelative = t.momentRms / peak_;
        t.fascicleRms =
            fascicleSamples_ ? std::sqrt(sumL / static_cast<double>(fascicleSamples_)) : 0.0;
        t.ascendingPenalty = nLoaded ? sumAsc / static_cast<double>(nLoaded) : 0.0;
        t.isometricPenalty = nLoaded ? sumIso / static_cast<double>(nLoaded) : 0.0;
        t.baselinePenalty = sumBase / static_cast<double>(n);
        double prior = 0;
        for (std::size_t j = 0; j < fittedIndex_.size(); ++j) {
            const CalibrationParameter& q = morph_[fittedIndex_[j]];
            const double d = z[j] - (q.start - q.lower) / (q.upper - q.lower);
            prior += d * d;
        }
        t.priorPenalty =
            fittedIndex_.empty() ? 0.0 : prior / static_cast<double>(fittedIndex_.size());
        const std::vector<double>& a = pattern.values();
        const std::size_t N = a.size();
        double rs = 0;
        std::size_t terms = 0;
        for (std::size_t k = 0; k < N; ++k) {
            if (!pattern.periodic() && (k == 0 || k + 1 == N)) continue;
            const double d2 = a[(k + N - 1) % N] - 2 * a[k] + a[(k + 1) % N];
            rs += d2 * d2;
            ++terms;
        }
        t.smoothness = terms ? rs / static_cast<double>(terms) : 0.0;
        const CalibrationWeights& w = options_.weights;
        t.objective =
            t.momentRmsRelative * t.momentRmsRelative + w.fascicle * t.fascicleRms * t.fascicleRms +
            w.ascendingLimb * t.ascendingPenalty + w.isometric * t.isometricPenalty +
            w.smoothness * t.smoothness + w.baseline * t.baselinePenalty + w.prior * t.priorPenalty;
        if (!std::isfinite(t.objective)) {
            t.failed = true;
            t.objective = kFailedObjective;
        }
        return t;
    }

  private:
    const PathEntry& pathFor(const ModelParams& params) {
        const double key = params.geometry.mtuRestLength;
        auto it = paths_.find(key);
        if (it != paths_.end()) return it->second;
        if (paths_.size() > 64) paths_.clear();
        return paths_.emplace(key, makePath(params)).first->second;
    }

    ModelParams start_;
    CalibrationOptions options_;
    ForwardOptions forward_;
    std::vector<CalibrationParameter> morph_;
    std::vector<std::size_t> fittedIndex_;
    std::size_t nodeCount_ = 0;
    std::vector<StrideData> data_;
    double peak_ = 0;
    std::size_t fascicleSamples_ = 0;
    bool normalized_ = false;
    double lengthRef_ = 0;
    std::map<double, PathEntry> paths_;
};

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
        ++evaluations_;
        if (t.failed) ++failed_;
        if (t.objective < best_.objective || bestZ_.empty()) {
            best_ = t;
            bestZ_ = z;
        }
        lastZ_ = z;
        lastJ_ = t.objective;
        return t.objective;
    }

    std::vector<double> gradient(const std::vector<double>& z) {
        const double h = options_.gradientStep;
        const double f0 = objective(z);
        std::vector<double> g(z.size());
        for (std::size_t i = 0; i < z.size(); ++i) {
            std::vector<double> zp = z, zm = z;
            if (z[i] + h > 1) {
                zm[i] -= h;
                g[i] = (f0 - objective(zm)) / h;
            } else if (z[i] - h < 0) {
                zp[i] += h;
                g[i] = (objective(zp) - f0) / h;
            } else {
                zp[i] += h;
                zm[i] -= h;
                g[i] = (objective(zp) - objective(zm)) / (2 * h);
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
    const ForwardOptions f = prescribed(forward);
    const PathEntry path = makePath(params);
    const StrideSeries s = runStride(params.muscle, path, stride, clutchOf(stride, f), pattern, f);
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
    if (options.maxEvaluations < 1) throw InputError("--max-evaluations must be at least 1");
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
