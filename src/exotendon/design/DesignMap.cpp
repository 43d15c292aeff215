#include "exotendon/design/DesignMap.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <nlopt.hpp>
#include <thread>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/design/DesignForward.h"

namespace exotendon {

std::vector<DesignRow> evaluateDesigns(const DesignEvaluator& evaluator,
                                       const std::vector<Design>& designs,
                                       const DesignMapOptions& options) {
    const std::size_t n = designs.size();
    std::vector<DesignRow> rows(n);
    unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
    threads = std::max(
        1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(n, 1))));
    std::atomic<std::size_t> next{0}, done{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    std::atomic<bool> stop{false};
    const auto work = [&] {
        DesignEvaluator::Scratch scratch;
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= n || stop) return;
            try {
                rows[i].design = designs[i];
                rows[i].evaluation = evaluator.evaluate(designs[i], scratch);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::current_exception();
                stop = true;
                return;
            }
            ++done;
        }
    };
    if (threads == 1) {
        // (the same work function; progress between designs)
        DesignEvaluator::Scratch scratch;
        for (std::size_t i = 0; i < n; ++i) {
            rows[i].design = designs[i];
            rows[i].evaluation = evaluator.evaluate(designs[i], scratch);
            if (options.progress && (i + 1) % 256 == 0) options.progress(i + 1, n);
        }
        if (options.progress) options.progress(n, n);
        return rows;
    }
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    if (options.progress) {
        while (done < n && !stop) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            options.progress(done, n);
        }
    }
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    if (options.progress) options.progress(n, n);
    return rows;
}

std::size_t bestFeasible(const std::vector<DesignRow>& rows) {
    std::size_t best = rows.size();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const DesignEvaluation& e = rows[i].evaluation;
        if (!e.valid || !e.feasible) continue;
        if (best == rows.size() ||
            e.statistics.mean.wTotal < rows[best].evaluation.statistics.mean.wTotal)
            best = i;
    }
    return best;
}

namespace {
const char* resultName(nlopt::result r) {
    switch (r) {
        case nlopt::SUCCESS:
            return "success";
        case nlopt::STOPVAL_REACHED:
            return "stopval reached";
        case nlopt::FTOL_REACHED:
            return "ftol reached";
        case nlopt::XTOL_REACHED:
            return "xtol reached";
        case nlopt::MAXEVAL_REACHED:
            return "maxeval reached";
        case nlopt::MAXTIME_REACHED:
            return "maxtime reached";
        case nlopt::ROUNDOFF_LIMITED:
            return "roundoff limited";
        case nlopt::FORCED_STOP:
            return "forced stop";
        default:
            return "failure";
    }
}

struct OptimiserContext {
    const DesignEvaluator* evaluator;
    Design base;
    std::vector<MapDimension> dimensions;
    std::vector<double> scales;  // per constraint
    double costScale = 1;
    DesignEvaluator::Scratch scratch;
    std::vector<double> lastX;
    DesignRow last;
    DesignRow best;
    bool haveBest = false;
    int evaluations = 0;

    const DesignRow& at(const double* x, unsigned n) {
        if (lastX.size() == n && std::equal(lastX.begin(), lastX.end(), x)) return last;
        lastX.assign(x, x + n);
        last.design = base;
        for (unsigned k = 0; k < n; ++k) last.design[dimensions[k].param] = x[k];
        last.evaluation = evaluator->evaluate(last.design, scratch);
        ++evaluations;
        const DesignEvaluation& e = last.evaluation;
        if (e.valid && e.feasible &&
            (!haveBest || e.statistics.mean.wTotal < best.evaluation.statistics.mean.wTotal))
            best = last, haveBest = true;
        return last;
    }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
    if (grad) std::fill(grad, grad + n, 0.0);  // derivative-free: never asked
    auto& c = *static_cast<OptimiserContext*>(data);
    const DesignRow& r = c.at(x, n);
    if (!r.evaluation.valid) return 10.0;  // far above any admissible design's relative cost
    return r.evaluation.statistics.mean.wTotal / c.costScale;
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                 void* data) {
    if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
    auto& c = *static_cast<OptimiserContext*>(data);
    const DesignRow& r = c.at(x, n);
    for (unsigned k = 0; k + 1 < m; ++k)
        result[k] = r.evaluation.valid ? -r.evaluation.margins[k] / c.scales[k] : 1.0;
    result[m - 1] = r.evaluation.valid ? 0.0 : 1.0;  // admissible values
}
}  // namespace

OptimiserResult optimiseDesign(const DesignEvaluator& evaluator, const DesignRow& start) {
    const DesignSpec& spec = evaluator.spec();
    OptimiserResult out;
    out.algorithm = "NLopt LN_COBYLA";
    out.start = start;
    out.result = start;
    out.last = start;
    const unsigned n = static_cast<unsigned>(spec.dimensions.size());
    if (n == 0 || !start.evaluation.feasible) {
        out.status = n == 0 ? "nothing mapped" : "no feasible start";
        return out;
    }
    OptimiserContext c;
    c.evaluator = &evaluator;
    c.base = start.design;
    c.dimensions = spec.dimensions;
    c.costScale =
        evaluator.noExoStatistics().mean.wTotal > 0 ? evaluator.noExoStatistics().mean.wTotal : 1.0;
    const DesignConstraints& k = spec.constraints;
    if (!std::isnan(k.maxExoTorque)) c.scales.push_back(std::max(k.maxExoTorque, 1.0));
    if (!std::isnan(k.maxFascicleStrain)) c.scales.push_back(k.maxFascicleStrain);
    if (!std::isnan(k.maxPassiveExcessMoment))
        c.scales.push_back(std::max(k.maxPassiveExcessMoment, 1.0));
    if (k.noForceDeficit) c.scales.push_back(1.0);
    std::vector<double> lower(n), upper(n), step(n), x(n);
    for (unsigned d = 0; d < n; ++d) {
        const std::vector<double>& v = spec.dimensions[d].values;
        lower[d] = v.front();
        upper[d] = v.back();
        const double range = upper[d] - lower[d];
        step[d] = v.size() > 1 ? range / static_cast<double>(v.size() - 1) : 0.0;
        x[d] = start.design[spec.dimensions[d].param];
    }
    // a dimension with one value stays fixed (equal bounds)
    nlopt::opt opt(nlopt::LN_COBYLA, n);
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    std::vector<double> initialStep(n);
    for (unsigned d = 0; d < n; ++d) initialStep[d] = step[d] > 0 ? step[d] : 1.0;
    opt.set_initial_step(initialStep);
    opt.set_min_objective(objective, &c);
    const unsigned m = static_cast<unsigned>(c.scales.size()) + 1;
    opt.add_inequality_mconstraint(constraints, &c, std::vector<double>(m, 0.0));
    opt.set_xtol_rel(1e-4);
    opt.set_maxeval(spec.maxEvaluations);
    c.best = start;
    c.haveBest = true;
    double value = 0;
    try {
        out.status = resultName(opt.optimize(x, value));
    } catch (const nlopt::roundoff_limited&) {
        out.status = "roundoff limited";
    } catch (const std::runtime_error& e) {
        out.status = std::string("failure: ") + e.what();
    }
    out.ran = true;
    out.evaluations = c.evaluations;
    out.result = c.best;
    if (!c.lastX.empty()) {
        DesignRow final;
        final.design = c.base;
        for (unsigned d = 0; d < n; ++d) final.design[spec.dimensions[d].param] = x[d];
        final.evaluation = evaluator.evaluate(final.design);
        out.last = final;
    }
    return out;
}

namespace {
/// The index of the row of least W_total (mean over strides)
std::size_t cheapestRow(const std::vector<DesignRow>& rows) {
    std::size_t cheapest = 0;
    for (std::size_t i = 1; i < rows.size(); ++i)
        if (rows[i].evaluation.statistics.mean.wTotal <
            rows[cheapest].evaluation.statistics.mean.wTotal)
            cheapest = i;
    return cheapest;
}

/// The map's designs that checkDesign admits; the others are counted in `r.skipped`.
std::vector<Design> admissibleDesigns(const DesignSpec& spec, DesignResult& r) {
    std::vector<Design> designs;
    for (const Design& d : mapDesigns(spec)) {
        const std::string problem = checkDesign(spec, d);
        if (problem.empty()) {
            designs.push_back(d);
        } else if (r.skipped++ == 0) {
            r.firstSkipReason = problem;
        }
    }
    if (designs.empty())
        throw InputError("design: no admissible design in the map (" + r.firstSkipReason + ")");
    return designs;
}

/// The optimum of the grid: the best feasible design, else the cheapest (warned of)
void pickGridOptimum(DesignResult& r) {
    if (r.best == r.rows.size()) {
        r.warnings.push_back(
            "no design of the map meets the constraints; the optimum reported "
            "is the cheapest design, infeasible");
        r.optimum = r.rows[cheapestRow(r.rows)];
    } else {
        r.optimum = r.rows[r.best];
    }
}

/// Warns of an optimum at the edge of a mapped dimension.
void warnAtMapEdge(DesignResult& r, const DesignSpec& spec) {
    for (const MapDimension& d : spec.dimensions) {
        const double v = r.optimum.design[d.param];
        const double margin = 1e-3 * (d.values.back() - d.values.front());
        if (d.values.size() > 1 &&
            (v <= d.values.front() + margin || v >= d.values.back() - margin))
            r.warnings.push_back(std::string("the optimum lies at the edge of the map in ") +
                                 paramName(d.param) + " (" + formatValue("%g", v) +
                                 "); widen the map to bracket it");
    }
}

/// The comparison: the linear spring of §5 behind the automatic clutch, lever 1, over its
/// stiffness grid. Priced as the map is (constraints, policy, §12's model and compensation,
/// speed).
DesignSpec linearComparison(const DesignSpec& spec) {
    DesignSpec linear = spec;
    linear.family = DeviceFamily{};  // the linear law behind the ratchet
    linear.tableStretch.clear(), linear.tableForce.clear();
    linear.base = defaultDesign();
    linear.optimise = false;
    linear.heatmaps.clear();
    MapDimension k;
    k.param = DesignParam::K;
    k.values = spec.linearGrid;
    if (k.values.empty())
        for (int i = 0; i <= 100; ++i) k.values.push_back(0.01 * i);
    linear.dimensions = {k};
    return linear;
}

/// The best linear spring of linearComparison (the cheapest, warned of, if none is feasible)
void compareBestLinear(DesignResult& r, const AnkleModel& model, const ModelParams& params,
                       const std::vector<Stride>& strides, const DesignSpec& spec,
                       const DesignMapOptions& options) {
    const DesignSpec linear = linearComparison(spec);
    Warnings ignored;  // the same strides: their warnings are already in r.warnings
    const DesignEvaluator linearEvaluator(model, params, strides, linear, ignored);
    const std::vector<DesignRow> linearRows =
        evaluateDesigns(linearEvaluator, mapDesigns(linear), DesignMapOptions{options.threads, {}});
    std::size_t bestLinear = bestFeasible(linearRows);
    r.bestLinearFeasible = bestLinear < linearRows.size();
    if (!r.bestLinearFeasible) {
        bestLinear = cheapestRow(linearRows);
        r.warnings.push_back(
            "no linear auto-clutch spring meets the constraints; the comparison "
            "is the cheapest one, infeasible");
    }
    r.bestLinear = linearRows[bestLinear];
    r.bestLinearSeries = linearEvaluator.series(r.bestLinear.design);
    r.bestLinearClutch = linearEvaluator.clutchTimings(r.bestLinear.design);
    r.bestLinearTriceps = linearEvaluator.tricepsSeries(r.bestLinear.design);
}
}  // namespace

DesignResult runDesign(const AnkleModel& model, const ModelParams& params,
                       const std::vector<Stride>& strides, const DesignSpec& spec,
                       const DesignMapOptions& options) {
    DesignResult r;
    r.spec = spec;
    r.tendonStiffness = params.muscle.tendonStiffness;
    const DesignEvaluator evaluator(model, params, strides, spec, r.warnings);
    r.noExo = evaluator.noExo();
    r.noExoStatistics = evaluator.noExoStatistics();
    r.noExoEvaluation = evaluator.noExoEvaluation();
    const std::vector<Design> designs = admissibleDesigns(spec, r);
    if (designs.empty())
        throw InputError("design: no admissible design in the map (" + r.firstSkipReason + ")");
    r.rows = evaluateDesigns(evaluator, designs, options);
    r.best = bestFeasible(r.rows);
    if (r.skipped > 0)
        r.warnings.push_back(std::to_string(r.skipped) +
                             " design(s) of the map are not admissible and were skipped (first: " +
                             r.firstSkipReason + ")");
    pickGridOptimum(r);
    if (spec.optimise) {
        r.optimiser = optimiseDesign(evaluator, r.optimum);
        if (r.optimiser.ran)
            r.optimum = r.optimiser.result;
        else
            r.warnings.push_back("the optimiser did not run: " + r.optimiser.status);
    }
    warnAtMapEdge(r, spec);
    r.optimumSeries = evaluator.series(r.optimum.design);
    r.optimumClutch = evaluator.clutchTimings(r.optimum.design);
    r.optimumTriceps = evaluator.tricepsSeries(r.optimum.design);
    compareBestLinear(r, model, params, strides, spec, options);
    return r;
}

void checkOptimumForward(DesignResult& r, const AnkleModel& model, const ModelParams& params,
                         const std::vector<Stride>& strides, ForwardMode mode) {
    Warnings ignored;  // the strides' warnings are already in r.warnings
    const DesignEvaluator evaluator(model, params, strides, r.spec, ignored);
    r.forwardMode = mode;
    if (r.spec.triceps.split && mode == ForwardMode::Free)
        r.warnings.push_back(
            "the free-ankle forward check simulates the lumped unit with the optimum's device; "
            "the soleus and the gastrocnemius of {triceps} split are simulated under prescribed "
            "kinematics only (--forward-check prescribed)");
    try {
        ForwardOptions options;
        options.mode = mode;
        const DesignForwardResult f =
            simulateDesign(evaluator, model, params, r.optimum.design, options);
        r.forwardInverse = f.inverse;
        r.forwardSummaries = f.forward;
        r.forwardSoleus = f.soleus;
        r.forwardGastrocnemius = f.gastrocnemius;
        for (const PreparedStride& p : evaluator.strides())
            r.forwardMeanMomentArm.push_back(p.replay.meanMomentArm());
        for (const ForwardRun& run : f.runs) {
            r.forwardMaxAngleDeviation.push_back(run.maxAngleDeviation.at(0));
            r.forwardMaxAngleDeviationTime.push_back(run.maxAngleDeviationTime.at(0));
        }
    } catch (const std::runtime_error& e) {  // InputError; NumericalError (the free ankle)
        r.forwardError = e.what();
        r.warnings.push_back("the optimum was not simulated forward: " + r.forwardError);
    }
}

double maxRelativeDeviation(const StrideSummary& inverse, const StrideSummary& forward,
                            const StrideSummary& noExo, std::size_t samples, double meanMomentArm) {
    const double n = static_cast<double>(samples);
    const std::vector<std::pair<std::string, double>> deviationScale = {
        {"max_force_deficit_N", noExo.peakTotalForce},
        {"max_passive_excess_N", noExo.peakTotalForce},
        {"max_passive_excess_moment_Nm", noExo.peakTotalForce * meanMomentArm},
        {"int_passive_excess_moment_Nms", noExo.intPfMomentMtu},
        {"w_comp_J", noExo.wMet},
        {"int_df_moment_mtu_Nms", noExo.intPfMomentMtu},
        {"peak_exo_force_N", noExo.peakTotalForce},
        {"w_pos_exo_J", noExo.wPosMtu},
        {"w_neg_exo_J", noExo.wPosMtu},
        {"n_infeasible", n},
        {"n_passive_excess", n},
        {"infeasible_duration_s", noExo.strideDuration},
        {"passive_excess_duration_s", noExo.strideDuration}};
    double worst = 0;
    for (const SummaryField& field : strideSummaryFields()) {
        double scale = std::max(std::abs(field(inverse)), std::abs(field(noExo)));
        for (const auto& [deviation, s] : deviationScale)
            if (field.name == deviation) scale = std::max(scale, s);
        if (scale > 0) worst = std::max(worst, std::abs(field(forward) - field(inverse)) / scale);
    }
    return worst;
}

}  // namespace exotendon
