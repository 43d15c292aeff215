// The pipelines for Python (Bindings.h): sweep, forward, design and calibrate of the façade
// (<exotendon/api.h>), the GIL released while they run. Tables come out as the program writes
// them (summary.csv's and strides.csv's labels and rows, output/SummaryTables.h).
#include "exotendon/api/Runs.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "Bindings.h"
#include "Convert.h"
#include "exotendon/io/DesignFile.h"
#include "exotendon/output/CalibrationOutput.h"
#include "exotendon/output/DesignOutput.h"
#include "exotendon/output/SummaryTables.h"

namespace exotendon::python {
namespace {

/// A sweep's result and whether the walking speed was given (else the cost per distance is
/// unknown: NaN, as summary.csv leaves its cell empty).
struct PySweep {
    SweepRun run;
    bool speedKnown;
};

/// The library's settings from the program's option words (None: the program's default).
struct RunChoices {
    std::optional<std::string> metabolics, compensation, passiveExcess;
    double speed = 0;
};

PassiveExcessPolicy passiveExcessOf(const std::string& name) {
    if (name == "deviate") return PassiveExcessPolicy::Deviate;
    if (name == "compensate") return PassiveExcessPolicy::Compensate;
    throw SettingError("passiveExcess", name, "expected 'deviate' or 'compensate'");
}

PySweep runSweep(const Model& model, const std::vector<Stride>& strides,
                 const std::vector<double>& grid, const std::vector<double>& rotational,
                 const RunChoices& c, bool keepSeries) {
    SweepSettings settings;
    settings.stiffnessRotational = rotational;
    if (c.metabolics) settings.metabolics = parseMetabolicModel(*c.metabolics);
    if (c.compensation) settings.compensation = parseCompensation(*c.compensation);
    if (c.passiveExcess) settings.passiveExcess = passiveExcessOf(*c.passiveExcess);
    settings.speed = c.speed;
    settings.keepSeries = keepSeries;
    py::gil_scoped_release release;
    return PySweep{sweep(model, strides, grid, settings), c.speed > 0};
}

/// The time series of one StrideSeries as {label: array} (the series/ files' columns).
py::dict seriesDict(const StrideSeries& series) {
    py::dict out;
    for (const SeriesColumn& c : seriesColumns(series)) out[c.label] = toArray(*c.values);
    return out;
}

py::dict sweetSpotDict(const SweepResult& r) {
    const SweetSpot& s = r.sweetSpot;
    py::dict d;
    d["grid_k_frac"] = s.kFraction;
    d["grid_cost_J"] = s.cost;
    d["grid_cost_rel"] = s.costRelative;
    d["refined"] = s.refined;
    d["k_frac"] = s.refined ? s.refinedKFraction : s.kFraction;
    d["cost_J"] = s.refined ? s.refinedCost : s.cost;
    d["cost_rel"] = s.refined ? s.refinedCostRelative : s.costRelative;
    d["at_grid_edge"] = s.atGridEdge;
    d["tendon_stiffness_N_per_m"] = r.tendonStiffness;
    d["mean_moment_arm_m"] = r.meanMomentArm;
    return d;
}

py::array_t<double> summaryRows(const PySweep& p) {
    std::vector<std::vector<double>> rows;
    for (double k : p.run.stiffnesses()) {
        const SweepPoint point = p.run.at(k);
        rows.push_back(summaryTableRow(*point.statistics, *point.normalized, p.speedKnown));
    }
    return toMatrix(rows, summaryTableLabels().size());
}

py::dict sweepSeries(const PySweep& p, double kFraction, std::size_t stride) {
    const SweepResult& r = p.run.detail();
    if (stride >= r.strides.size())
        throw SettingError("stride", std::to_string(stride),
                           "no such stride (the sweep has " + std::to_string(r.strides.size()) +
                               ", numbered from 0)");
    const StrideSweep& s = r.strides[stride];
    if (s.series.empty())
        throw SettingError("keepSeries", "false", "the sweep kept no time series");
    const std::vector<double>& grid = p.run.stiffnesses();
    p.run.at(kFraction);  // a ParameterError naming the grid for another value
    std::size_t j = 0;
    while (std::abs(grid[j] - kFraction) > 1e-12) ++j;
    return seriesDict(s.series[j]);
}

void bindSweep(py::module_& m) {
    py::class_<RunChoices>(m, "RunChoices")
        .def(py::init<>())
        .def_readwrite("metabolics", &RunChoices::metabolics)
        .def_readwrite("compensation", &RunChoices::compensation)
        .def_readwrite("passive_excess", &RunChoices::passiveExcess)
        .def_readwrite("speed", &RunChoices::speed);
    py::class_<PySweep>(m, "SweepResult")
        .def_property_readonly("k_fractions",
                               [](const PySweep& p) { return toArray(p.run.stiffnesses()); })
        .def_property_readonly("summary_labels",
                               [](const PySweep&) { return summaryTableLabels(); })
        .def_property_readonly("summary_rows", &summaryRows)
        .def_property_readonly("sweet_spot",
                               [](const PySweep& p) { return sweetSpotDict(p.run.detail()); })
        .def_property_readonly("n_strides",
                               [](const PySweep& p) { return p.run.detail().strides.size(); })
        .def_property_readonly("warnings",
                               [](const PySweep& p) { return warningList(p.run.warnings()); })
        .def("series", &sweepSeries, py::arg("k_frac"), py::arg("stride"));
    m.def("sweep", &runSweep, py::arg("model"), py::arg("strides"), py::arg("grid"),
          py::arg("rotational"), py::arg("choices"), py::arg("keep_series"));
    m.def("default_stiffness_grid", &defaultStiffnessGrid);
}

/// The forward run's settings from the Python keywords (ForwardOptions' defaults otherwise).
struct ForwardChoices {
    std::string activation = "inverse";  ///< "inverse" (at activationK) or "same-k"
    double activationK = 0;              ///< K / K_SEE of the inverse replay that drives it
    std::string mode = "prescribed";     ///< "prescribed" or "free"
    int strideCount = 1;
    std::optional<std::string> passiveExcess;
    double speed = 0;
};

ActivationSource activationOf(const ForwardChoices& c) {
    ActivationSource source;
    if (c.activation == "same-k") {
        source.kind = ActivationSource::Kind::InverseSameK;
    } else if (c.activation == "inverse") {
        source.kind = ActivationSource::Kind::Inverse;
        source.inverseKFraction = c.activationK;
    } else {
        throw SettingError("activation", c.activation,
                           "expected 'inverse' (the inverse replay's activation at "
                           "{activationK}) or 'same-k' (at the simulated stiffness)");
    }
    return source;
}

ForwardOutcome runForward(const Model& model, const Stride& stride, double kFraction,
                          const ForwardChoices& c) {
    ForwardOptions options;
    if (c.mode != "prescribed" && c.mode != "free")
        throw SettingError("mode", c.mode, "expected 'prescribed' or 'free'");
    options.mode = c.mode == "free" ? ForwardMode::Free : ForwardMode::Prescribed;
    options.strideCount = c.strideCount;
    if (c.passiveExcess) options.passiveExcess = passiveExcessOf(*c.passiveExcess);
    const ActivationSource source = activationOf(c);
    py::gil_scoped_release release;
    return forward(model, stride, kFraction, source, options, c.speed);
}

py::array_t<double> summaryMatrix(const std::vector<StrideSummary>& summaries, bool speedKnown) {
    std::vector<std::vector<double>> rows;
    for (const StrideSummary& s : summaries) rows.push_back(strideSummaryValues(s, speedKnown));
    return toMatrix(rows, strideSummaryLabels().size());
}

py::dict integratorStats(const IntegratorStats& s) {
    py::dict d;
    d["steps"] = s.steps;
    d["rhs_evaluations"] = s.rhsEvaluations;
    d["jacobian_evaluations"] = s.jacobianEvaluations;
    d["error_test_failures"] = s.errorTestFailures;
    d["nonlinear_convergence_failures"] = s.nonlinearConvergenceFailures;
    d["root_evaluations"] = s.rootEvaluations;
    d["reinitializations"] = s.reinitializations;
    return d;
}

/// A forward outcome and whether the speed was given.
struct PyForward {
    ForwardOutcome outcome;
    bool speedKnown;
};

void bindForward(py::module_& m) {
    py::class_<ForwardChoices>(m, "ForwardChoices")
        .def(py::init<>())
        .def_readwrite("activation", &ForwardChoices::activation)
        .def_readwrite("activation_k", &ForwardChoices::activationK)
        .def_readwrite("mode", &ForwardChoices::mode)
        .def_readwrite("stride_count", &ForwardChoices::strideCount)
        .def_readwrite("passive_excess", &ForwardChoices::passiveExcess)
        .def_readwrite("speed", &ForwardChoices::speed);
    py::class_<PyForward>(m, "ForwardResult")
        .def_property_readonly("k_frac", [](const PyForward& f) { return f.outcome.kFraction; })
        .def_property_readonly("summary_labels",
                               [](const PyForward&) { return strideSummaryLabels(); })
        .def_property_readonly(
            "summary_rows",
            [](const PyForward& f) { return summaryMatrix(f.outcome.summaries, f.speedKnown); })
        .def_property_readonly("n_strides",
                               [](const PyForward& f) { return f.outcome.run.strides.size(); })
        .def(
            "series",
            [](const PyForward& f, std::size_t stride) {
                if (stride >= f.outcome.run.strides.size())
                    throw SettingError("stride", std::to_string(stride),
                                       "no such simulated stride (numbered from 0)");
                return seriesDict(f.outcome.run.strides[stride]);
            },
            py::arg("stride"))
        .def_property_readonly(
            "integrator", [](const PyForward& f) { return integratorStats(f.outcome.run.stats); })
        .def_property_readonly(
            "max_angle_deviation_rad",
            [](const PyForward& f) { return toArray(f.outcome.run.maxAngleDeviation); })
        .def_property_readonly("mean_moment_arm_m",
                               [](const PyForward& f) { return f.outcome.meanMomentArm; })
        .def_property_readonly("warnings",
                               [](const PyForward& f) { return warningList(f.outcome.warnings); });
    m.def(
        "forward",
        [](const Model& model, const Stride& stride, double k, const ForwardChoices& c) {
            return PyForward{runForward(model, stride, k, c), c.speed > 0};
        },
        py::arg("model"), py::arg("stride"), py::arg("k_frac"), py::arg("choices"));
}

/// A design map's result and the speed's presence.
struct PyDesign {
    DesignResult result;
};

/// One row of the map: its mapped parameters' values, feasibility, the mean summary.
py::dict designRowDict(const DesignSpec& spec, const DesignRow& row, bool speedKnown) {
    py::dict d;
    for (DesignParam p : paramsOf(spec.family)) d[paramName(p)] = row.design[p];
    d["feasible"] = row.evaluation.feasible;
    d["peak_exo_moment_Nm"] = row.evaluation.peakExoMoment;
    const std::vector<std::string> labels = strideSummaryLabels();
    const std::vector<double> values =
        strideSummaryValues(row.evaluation.statistics.mean, speedKnown);
    for (std::size_t j = 0; j < labels.size(); ++j) d[labels[j].c_str()] = values[j];
    return d;
}

PyDesign runDesign(const Model& model, const std::vector<Stride>& strides,
                   const std::string& specJson, const std::string& source, double speed,
                   unsigned threads) {
    // a design file (specJson empty: `source` is its path) or the text of one
    DesignSpec spec = specJson.empty() ? loadDesignFile(source, defaultDesignSpec())
                                       : parseDesignJson(specJson, source, defaultDesignSpec());
    if (speed > 0) spec.speed = speed;
    py::gil_scoped_release release;
    return PyDesign{design(model, strides, spec, threads)};
}

void bindDesign(py::module_& m) {
    py::class_<PyDesign>(m, "DesignResult")
        .def_property_readonly(
            "rows",
            [](const PyDesign& d) {
                py::list rows;
                for (const DesignRow& r : d.result.rows)
                    rows.append(designRowDict(d.result.spec, r, d.result.spec.speed > 0));
                return rows;
            })
        .def_property_readonly("optimum",
                               [](const PyDesign& d) {
                                   return designRowDict(d.result.spec, d.result.optimum,
                                                        d.result.spec.speed > 0);
                               })
        .def_property_readonly("best_linear",
                               [](const PyDesign& d) {
                                   return designRowDict(d.result.spec, d.result.bestLinear,
                                                        d.result.spec.speed > 0);
                               })
        .def_property_readonly(
            "no_exo_w_total_J",
            [](const PyDesign& d) { return d.result.noExoStatistics.mean.wTotal; })
        .def_property_readonly("skipped", [](const PyDesign& d) { return d.result.skipped; })
        .def("describe", [](const PyDesign& d) { return describeDesign(d.result); })
        .def_property_readonly("warnings", [](const PyDesign& d) {
            return warningList(toWarnings(d.result.warnings));
        });
    m.def("design", &runDesign, py::arg("model"), py::arg("strides"), py::arg("spec_json"),
          py::arg("source"), py::arg("speed"), py::arg("threads"));
}

CalibrationRun runCalibrate(const Model& start, const std::vector<Stride>& strides,
                            std::size_t maxEvaluations, bool fitRestLength,
                            bool analyzeIdentifiability, unsigned threads) {
    CalibrationOptions options = defaultCalibrationOptions();
    options.maxEvaluations = maxEvaluations;
    options.fitRestLength = fitRestLength;
    options.analyzeIdentifiability = analyzeIdentifiability;
    options.threads = threads;
    py::gil_scoped_release release;
    return calibrate(start, strides, options);
}

py::list calibrationParameters(const CalibrationResult& r) {
    py::list out;
    for (const CalibrationParameter& p : r.parameters) {
        py::dict d;
        d["name"] = p.name;
        d["unit"] = p.unit;
        d["start"] = p.start;
        d["value"] = p.value;
        d["lower"] = p.lower;
        d["upper"] = p.upper;
        d["fitted"] = p.fitted;
        out.append(d);
    }
    return out;
}

void bindCalibrate(py::module_& m) {
    py::class_<CalibrationRun>(m, "CalibrationResult")
        .def_readonly("model", &CalibrationRun::model)
        .def_property_readonly(
            "parameters", [](const CalibrationRun& c) { return calibrationParameters(c.detail); })
        .def_property_readonly("status", [](const CalibrationRun& c) { return c.detail.status; })
        .def_property_readonly("evaluations",
                               [](const CalibrationRun& c) { return c.detail.evaluations; })
        .def_property_readonly("moment_rms_Nm",
                               [](const CalibrationRun& c) { return c.detail.terms.momentRms; })
        .def("describe", [](const CalibrationRun& c) { return describeCalibration(c.detail); })
        .def_property_readonly("warnings",
                               [](const CalibrationRun& c) { return warningList(c.warnings); });
    m.def("calibrate", &runCalibrate, py::arg("model"), py::arg("strides"),
          py::arg("max_evaluations"), py::arg("fit_rest_length"),
          py::arg("analyze_identifiability"), py::arg("threads"));
}

}  // namespace

void bindRuns(py::module_& m) {
    bindSweep(m);
    bindForward(m);
    bindDesign(m);
    bindCalibrate(m);
}

py::list warningList(const std::vector<Warning>& warnings) {
    py::list out;
    for (const Warning& w : warnings) out.append(py::make_tuple(w.code, w.parameter, w.text));
    return out;
}

}  // namespace exotendon::python
