#include "exotendon/output/DesignOutput.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/output/JsonRecords.h"
#include "exotendon/output/OutputFiles.h"
#include "exotendon/output/RunInputs.h"
#include "exotendon/output/SummaryTables.h"
#include "exotendon/output/ValidationOutput.h"

namespace exotendon {

namespace {
using Json = nlohmann::ordered_json;
using P = DesignParam;

// The parameters written for a design (engage/disengage only when placed, not automatic).
std::vector<DesignParam> writtenParams(const DesignSpec& spec, const Design& d) {
    std::vector<DesignParam> out;
    for (DesignParam p : paramsOf(spec.family)) {
        if (p == P::Engage && d.engageKind == ClutchEventSpec::Kind::Automatic) continue;
        if (p == P::Disengage && d.disengageKind == ClutchEventSpec::Kind::Automatic) continue;
        out.push_back(p);
    }
    return out;
}

std::string columnName(DesignParam p, const Design& d) {
    std::string name = paramName(p);
    if (p == P::Engage || p == P::Disengage) {
        const auto kind = p == P::Engage ? d.engageKind : d.disengageKind;
        return name + (kind == ClutchEventSpec::Kind::Angle ? "_deg" : "_pct");
    }
    const std::string unit = paramUnit(p);
    if (unit == "%") return name + "_pct";
    return unit.empty() ? name : name + "_" + unit;
}

std::string eventText(ClutchEventSpec::Kind kind, double value) {
    if (kind == ClutchEventSpec::Kind::Automatic) return "auto";
    return formatNumber(value) + (kind == ClutchEventSpec::Kind::Angle ? "deg" : "%");
}

Json designJson(const DesignSpec& spec, const Design& d) {
    Json j;
    for (DesignParam p : paramsOf(spec.family)) {
        if (p == P::Engage)
            j["engage"] = eventText(d.engageKind, d[p]);
        else if (p == P::Disengage)
            j["disengage"] = eventText(d.disengageKind, d[p]);
        else
            j[paramName(p)] = d[p];
    }
    return j;
}

// every field of `s`, null where unknown (the cost per distance without a speed)
Json summaryJson(const StrideSummary& s, bool speedKnown, bool triceps) {
    Json j;
    for (const SummaryField& f : strideSummaryFields(triceps))
        j[f.name] = summaryValueJson(f, s, speedKnown);
    return j;
}

Json rowJson(const DesignSpec& spec, const DesignRow& row, double noExoCost) {
    const DesignEvaluation& e = row.evaluation;
    Json j;
    j["design"] = designJson(spec, row.design);
    j["valid"] = e.valid;
    if (!e.valid) {
        j["invalid"] = e.invalid;
        return j;
    }
    j["w_total_J"] = e.statistics.mean.wTotal;
    j["w_total_J_sd"] = e.statistics.sd.wTotal;
    j["cost_relative_to_no_exo"] = noExoCost > 0 ? e.statistics.mean.wTotal / noExoCost : 1.0;
    j["peak_exo_moment_Nm"] = e.peakExoMoment;
    j["motor_or_spring_positive_work_J"] = e.statistics.mean.wPosExo;
    j["motor_or_spring_negative_work_J"] = e.statistics.mean.wNegExo;
    Json margins = Json::object();
    const std::vector<std::string> names = constraintNames(spec.constraints);
    for (std::size_t k = 0; k < names.size(); ++k) margins[names[k]] = e.margins.at(k);
    j["constraint_margins"] = margins;
    j["feasible"] = e.feasible;
    j["summary_mean"] = summaryJson(e.statistics.mean, spec.speed > 0, spec.triceps.split);
    return j;
}

Json clutchJson(const std::vector<ClutchTiming>& timings, const DesignResult& r) {
    Json arr = Json::array();
    for (std::size_t j = 0; j < timings.size() && j < r.optimumSeries.size(); ++j) {
        const StrideSeries& s = r.optimumSeries[j];
        const ClutchTiming& t = timings[j];
        const auto event = [&](std::size_t i) -> Json {
            if (i >= s.size()) return nullptr;
            return {{"sample", i},
                    {"time_s", s.time[i]},
                    {"percent", 100 * (s.time[i] - s.time.front()) / s.period},
                    {"angle_deg", units::toDegrees(s.angle[i])}};
        };
        arr.push_back({{"stride", j + 1},
                       {"engage", event(t.engageIndex)},
                       {"disengage", event(t.disengageIndex)}});
    }
    return arr;
}

// One CSV row of a design: parameters, summary means, n, sd, rel, peak moment, margins, feasible.
std::string csvRow(const DesignSpec& spec, const std::vector<DesignParam>& params,
                   const DesignRow& row, double noExoCost) {
    const DesignEvaluation& e = row.evaluation;
    std::ostringstream o;
    const auto num = [&](double v) {
        if (!std::isfinite(v))
            throw NumericalError("refusing to write designs.csv: a non-finite value (" +
                                 formatNumber(v) + ")");
        o << ',' << formatNumber(v);
    };
    for (DesignParam p : params) num(row.design[p]);
    for (const SummaryField& f : strideSummaryFields(spec.triceps.split)) {
        const double v = summaryValue(f, e.statistics.mean, spec.speed > 0);
        if (isUnknownCell(v))
            o << ',';  // unknown: an empty cell (unknownableSummaryColumns)
        else
            num(v);
    }
    num(e.statistics.strideCount);
    num(e.statistics.sd.wTotal);
    num(noExoCost > 0 ? e.statistics.mean.wTotal / noExoCost : 1.0);
    num(e.peakExoMoment);
    for (double m : e.margins) num(m);
    o << ',' << (e.feasible ? "yes" : "no");
    return o.str();
}

std::string csvHeader(const DesignSpec& spec, const std::vector<DesignParam>& params,
                      const Design& sample, const std::string& first) {
    std::string h = first;
    for (DesignParam p : params) h += "," + columnName(p, sample);
    for (const std::string& n : designQuantityColumns(spec)) h += "," + n;
    return h + ",feasible";
}

void writeSeries(AtomicDirectory& dir, const std::string& stem, const StrideSeries& s,
                 int strideIndex, const std::string& label) {
    writeSeriesFiles(dir, stem, "exotendon_" + label, s,
                     {{"design", label},
                      {"stride", std::to_string(strideIndex)},
                      {"periodic", s.periodic ? "yes" : "no"}});
}

/// designs.csv: every design of the map
void writeDesignsCsv(AtomicDirectory& dir, const DesignResult& r) {
    const DesignSpec& spec = r.spec;
    const double noExoCost = r.noExoStatistics.mean.wTotal;
    const Design& sample = r.rows.front().design;
    const std::vector<DesignParam> written = writtenParams(spec, sample);
    std::ostringstream csv;
    csv << csvHeader(spec, written, sample, "design") << '\n';
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        csv << i << csvRow(spec, written, r.rows[i], noExoCost) << '\n';
    writeTextFile(dir.file("designs.csv"), csv.str());
}

/// The no-exo condition as a row: the evaluator's (the margins of the muscle alone; torque
/// margin = the limit)
DesignRow noExoRow(const DesignResult& r) {
    DesignRow noExo;
    noExo.evaluation = r.noExoEvaluation;
    return noExo;
}

/// comparison.csv: no exo, best linear spring, optimum. The parameter columns are the summary's
/// (the two devices differ in family).
void writeComparisonCsv(AtomicDirectory& dir, const DesignResult& r) {
    const DesignSpec& spec = r.spec;
    const double noExoCost = r.noExoStatistics.mean.wTotal;
    std::ostringstream csv;
    csv << csvHeader(spec, {}, r.rows.front().design, "condition") << '\n';
    csv << "no_exo" << csvRow(spec, {}, noExoRow(r), noExoCost) << '\n';
    csv << "best_linear" << csvRow(spec, {}, r.bestLinear, noExoCost) << '\n';
    csv << "optimum" << csvRow(spec, {}, r.optimum, noExoCost) << '\n';
    writeTextFile(dir.file("comparison.csv"), csv.str());
}

/// series/: the optimum's and the best linear spring's series per stride (with the split, each
/// unit's beside them)
void writeDesignSeries(AtomicDirectory& dir, const DesignResult& r) {
    std::filesystem::create_directories(dir.path() / "series");
    for (std::size_t j = 0; j < r.optimumSeries.size(); ++j) {
        const int index = static_cast<int>(j + 1);
        writeSeries(dir, "series/optimum_stride" + std::to_string(index), r.optimumSeries[j], index,
                    "optimum");
        writeSeries(dir, "series/best_linear_stride" + std::to_string(index), r.bestLinearSeries[j],
                    index, "best_linear");
        const auto units = [&](const std::vector<TricepsSeries>& t, const std::string& label) {
            if (j < t.size())
                writeTricepsSeriesFiles(dir, label + "_stride" + std::to_string(index), t[j],
                                        {{"design", label}, {"stride", std::to_string(index)}});
        };
        units(r.optimumTriceps, "optimum");
        units(r.bestLinearTriceps, "best_linear");
    }
}

/// optimum.json's "inputs": the run record and the model options of the map
Json designInputsJson(const DesignResult& r, const ModelParams& params, const RunInputs& inputs) {
    const DesignSpec& spec = r.spec;
    Json model = {{"model_name", params.name},
                  {"passive_excess_policy", toString(spec.passiveExcess)},
                  {"metabolics", metabolicModelName(spec.metabolics)},
                  {"compensation", toString(spec.compensation)},
                  {"pf_share", spec.pfShare},
                  {"device_mass_kg_per_leg", spec.deviceMass}};
    if (spec.triceps.split) {  // §13.2, as a sweep records it (the lumped record is unchanged)
        model["triceps"] = "split";
        model["knee_compensation"] = toString(spec.triceps.knee);
    }
    return runInputsJson(inputs, RunKind::Design, model);
}

/// optimum.json's device family, law and table
void addDeviceJson(Json& j, const DesignSpec& spec) {
    j["family"] = toString(spec.family);
    if (spec.family.engagement == Engagement::Angle) j["law"] = toString(spec.family.law);
    if (!spec.tableStretch.empty()) {
        std::vector<double> mm;
        for (double x : spec.tableStretch) mm.push_back(x * 1e3);
        j["table"] = {{"stretch_mm", mm}, {"force_N", spec.tableForce}};
    }
}

/// optimum.json's "map": the dimensions and the counts of designs
Json mapJson(const DesignResult& r) {
    const Design& sample = r.rows.front().design;
    Json dims = Json::array();
    for (const MapDimension& d : r.spec.dimensions) {
        dims.push_back({{"name", paramName(d.param)},
                        {"column", columnName(d.param, sample)},
                        {"values", d.values}});
    }
    return {{"dimensions", dims},
            {"designs", r.rows.size()},
            {"skipped", r.skipped},
            {"feasible", std::count_if(r.rows.begin(), r.rows.end(),
                                       [](const DesignRow& x) { return x.evaluation.feasible; })}};
}

/// optimum.json's "constraints": those set
Json constraintsJson(const DesignConstraints& c) {
    Json constraints = Json::object();
    if (!std::isnan(c.maxExoTorque)) constraints["max_exo_torque_Nm"] = c.maxExoTorque;
    if (!std::isnan(c.maxFascicleStrain)) constraints["max_fascicle_strain"] = c.maxFascicleStrain;
    if (!std::isnan(c.maxPassiveExcessMoment))
        constraints["max_passive_excess_moment_Nm"] = c.maxPassiveExcessMoment;
    constraints["no_force_deficit"] = c.noForceDeficit;
    return constraints;
}

/// optimum.json's "optimiser": what it ran and found
Json optimiserJson(const DesignResult& r) {
    const DesignSpec& spec = r.spec;
    const double noExoCost = r.noExoStatistics.mean.wTotal;
    const OptimiserResult& o = r.optimiser;
    return {{"requested", spec.optimise},
            {"ran", o.ran},
            {"algorithm", o.algorithm.empty() ? "NLopt LN_COBYLA" : o.algorithm},
            {"status", o.status},
            {"evaluations", o.evaluations},
            {"max_evaluations", spec.maxEvaluations},
            {"start", o.ran ? rowJson(spec, o.start, noExoCost) : Json(nullptr)},
            {"result", o.ran ? rowJson(spec, o.result, noExoCost) : Json(nullptr)},
            {"final_point", o.ran ? rowJson(spec, o.last, noExoCost) : Json(nullptr)}};
}

/// optimum.json's optimum, best linear spring and the gain of the one over the other
void addOptimumJson(Json& j, const DesignResult& r) {
    const double noExoCost = r.noExoStatistics.mean.wTotal;
    DesignSpec linearSpec;
    linearSpec.family = DeviceFamily{};  // the linear spring behind the ratchet
    linearSpec.constraints = r.spec.constraints;
    linearSpec.speed = r.spec.speed;  // its cost per distance known as the optimum's
    j["optimum"] = rowJson(r.spec, r.optimum, noExoCost);
    j["optimum"]["clutch"] = clutchJson(r.optimumClutch, r);
    j["best_linear"] = rowJson(linearSpec, r.bestLinear, noExoCost);
    j["best_linear"]["feasible_found"] = r.bestLinearFeasible;
    j["best_linear"]["clutch"] = clutchJson(r.bestLinearClutch, r);
    const double a = r.optimum.evaluation.statistics.mean.wTotal,
                 b = r.bestLinear.evaluation.statistics.mean.wTotal;
    // an infeasible optimum gains nothing over a spring that meets the constraints (issue 31)
    j["gain_over_best_linear"] =
        !r.optimum.evaluation.feasible
            ? Json(nullptr)
            : Json{{"w_total_J", b - a},
                   {"relative_to_best_linear", b > 0 ? (b - a) / b : 0.0},
                   {"relative_to_no_exo", noExoCost > 0 ? (b - a) / noExoCost : 0.0}};
}

/// optimum.json's "forward_check": the optimum simulated forward against its inverse replay
// `--triceps split`: one unit's forward check on stride `s` (nothing when it was not simulated)
void addUnitForwardJson(Json& stride, const char* unit, const UnitForwardCheck& c, std::size_t s) {
    if (s >= c.deviation.size()) return;
    stride[unit] = {{"w_met_J_inverse", c.inverse[s].wMet},
                    {"w_met_J_forward", c.forward[s].wMet},
                    {"max_relative_deviation", c.deviation[s]}};
}

Json forwardCheckJson(const DesignResult& r) {
    Json f;
    const bool free = r.forwardMode == ForwardMode::Free;
    f["mode"] = free ? "free ankle, the optimum's inverse activation"
                     : "prescribed kinematics, the optimum's inverse activation";
    f["kinematics"] = free ? "free" : "prescribed";
    if (!r.forwardError.empty()) f["error"] = r.forwardError;
    Json strides = Json::array();
    for (std::size_t s = 0; s < r.forwardSummaries.size(); ++s) {
        const StrideSummary &a = r.forwardInverse[s], &b = r.forwardSummaries[s];
        strides.push_back(
            {{"stride", s + 1},
             {"w_total_J_inverse", a.wTotal},
             {"w_total_J_forward", b.wTotal},
             {"w_met_J_inverse", a.wMet},
             {"w_met_J_forward", b.wMet},
             {"w_pos_exo_J_inverse", a.wPosExo},
             {"w_pos_exo_J_forward", b.wPosExo},
             {"max_relative_deviation",
              maxRelativeDeviation(a, b, r.noExo.at(s), r.optimumSeries.at(s).size(),
                                   r.forwardMeanMomentArm.at(s))},
             {"max_angle_deviation_deg", units::toDegrees(r.forwardMaxAngleDeviation.at(s))},
             {"max_angle_deviation_time_s", r.forwardMaxAngleDeviationTime.at(s)}});
        addUnitForwardJson(strides.back(), "soleus", r.forwardSoleus, s);
        addUnitForwardJson(strides.back(), "gastrocnemius", r.forwardGastrocnemius, s);
    }
    f["strides"] = strides;
    return f;
}

/// optimum.json
void writeOptimumJson(AtomicDirectory& dir, const DesignResult& r, const ModelParams& params,
                      const SweepInputs& inputs) {
    const DesignSpec& spec = r.spec;
    const double noExoCost = r.noExoStatistics.mean.wTotal;
    Json j;
    j["program"] = "exotendon design";
    j["inputs"] = designInputsJson(r, params, inputs);
    j["model"] = Json::parse(modelToJson(params));
    addDeviceJson(j, spec);
    j["map"] = mapJson(r);
    j["constraints"] = constraintsJson(spec.constraints);
    j["no_exo"] = {
        {"w_total_J", noExoCost},
        {"summary_mean", summaryJson(r.noExoStatistics.mean, spec.speed > 0, spec.triceps.split)}};
    const bool haveBest = r.best < r.rows.size();
    j["grid_best"] = haveBest ? rowJson(spec, r.rows[r.best], noExoCost) : Json(nullptr);
    if (haveBest) j["grid_best"]["index"] = r.best;
    j["optimiser"] = optimiserJson(r);
    addOptimumJson(j, r);
    if (!r.forwardSummaries.empty() || !r.forwardError.empty())
        j["forward_check"] = forwardCheckJson(r);
    j["heatmaps"] = spec.heatmaps;  // the extra heat maps scripts/plot_design.py draws
    Warnings warnings = r.warnings;
    warnings.insert(warnings.end(), dir.warnings().begin(), dir.warnings().end());
    j["warnings"] = warningsJson(warnings);
    // the linear spring's prediction beside the studies (docs/model.md §13)
    if (inputs.evidence.available) j["evidence"] = evidenceJson(inputs.evidence);
    writeJsonFile(dir.file("optimum.json"), j);
}

void writeFiles(AtomicDirectory& dir, const DesignResult& r, const ModelParams& params,
                const SweepInputs& inputs) {
    writeDesignsCsv(dir, r);
    writeComparisonCsv(dir, r);
    writeDesignSeries(dir, r);
    writeOptimumJson(dir, r, params, inputs);
}
}  // namespace

std::vector<std::string> designColumnNames(const DesignSpec& spec, const Design& sample) {
    std::vector<std::string> out;
    for (DesignParam p : writtenParams(spec, sample)) out.push_back(columnName(p, sample));
    return out;
}

std::vector<std::string> designQuantityColumns(const DesignSpec& spec) {
    std::vector<std::string> out;
    for (const SummaryField& f : strideSummaryFields(spec.triceps.split)) out.push_back(f.name);
    for (const char* n : {"n_strides", "w_total_J_sd", "w_total_rel", "peak_exo_moment_Nm"})
        out.push_back(n);
    for (const std::string& n : constraintNames(spec.constraints)) out.push_back(n);
    return out;
}

std::string checkHeatmapQuantities(const std::vector<std::string>& quantities,
                                   const DesignSpec& spec) {
    const std::vector<std::string> valid = designQuantityColumns(spec);
    for (const std::string& q : quantities) {
        for (const SummaryField& f : strideSummaryFields())
            if (f.name == q && needsSpeed(f) && !(spec.speed > 0))
                return "quantity '" + q +
                       "' needs the walking speed (--speed); without it designs.csv leaves it "
                       "empty (unknown)";
        if (std::find(valid.begin(), valid.end(), q) != valid.end()) continue;
        std::string list;
        for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
        return "unknown quantity '" + q +
               "' (not a quantity column of designs.csv); valid: " + list;
    }
    return "";
}

Warnings writeDesign(const std::string& outDir, const DesignResult& r, const ModelParams& params,
                     const SweepInputs& inputs) {
    std::vector<std::string> files = inputs.files;
    files.push_back(inputs.modelFile);
    return writeOutputFolder(outDir, {"design", inputs.command, files, {"figures", "report.html"}},
                             [&](AtomicDirectory& dir) { writeFiles(dir, r, params, inputs); });
}

std::string describeDesign(const DesignResult& r) {
    std::ostringstream o;
    const double noExo = r.noExoStatistics.mean.wTotal;
    const auto line = [&](const char* what, const DesignSpec& spec, const DesignRow& row) {
        o << what << ": ";
        bool first = true;
        for (DesignParam p : paramsOf(spec.family)) {
            o << (first ? "" : ", ") << paramName(p) << " ";
            const auto kind = p == P::Engage      ? row.design.engageKind
                              : p == P::Disengage ? row.design.disengageKind
                                                  : ClutchEventSpec::Kind::Percent;
            if (kind == ClutchEventSpec::Kind::Automatic)
                o << "auto";
            else
                o << formatValue("%.4g", row.design[p])
                  << (kind == ClutchEventSpec::Kind::Angle ? "deg" : paramUnit(p));
            first = false;
        }
        const double c = row.evaluation.statistics.mean.wTotal;
        o << "; total metabolic cost " << formatValue("%.3f", c) << " J ("
          << formatValue("%.1f", noExo > 0 ? 100 * c / noExo : 100.0) << " % of no exo)"
          << (row.evaluation.feasible ? "" : ", INFEASIBLE") << "\n";
    };
    o << "family " << toString(r.spec.family) << ": " << r.rows.size() << " designs mapped";
    if (r.skipped) o << " (" << r.skipped << " not admissible, skipped)";
    o << ", " << std::count_if(r.rows.begin(), r.rows.end(), [](const DesignRow& x) {
        return x.evaluation.feasible;
    }) << " feasible\n";
    if (r.best < r.rows.size()) line("best grid design", r.spec, r.rows[r.best]);
    if (r.optimiser.ran)
        o << "optimiser " << r.optimiser.algorithm << ": " << r.optimiser.evaluations
          << " evaluations, " << r.optimiser.status << "\n";
    line("optimum", r.spec, r.optimum);
    DesignSpec linear;
    linear.family = DeviceFamily{};  // the linear spring behind the ratchet
    line("best linear auto-clutch spring", linear, r.bestLinear);
    const double a = r.optimum.evaluation.statistics.mean.wTotal,
                 b = r.bestLinear.evaluation.statistics.mean.wTotal;
    if (r.optimum.evaluation.feasible)
        o << "gain over the best linear spring: " << formatValue("%.3f", b - a) << " J ("
          << formatValue("%.1f", noExo > 0 ? 100 * (b - a) / noExo : 0.0)
          << " % of the no-exo cost)\n";
    else
        o << "gain over the best linear spring: none (the optimum is INFEASIBLE: it breaks a "
             "constraint)\n";
    for (std::size_t k = 0; k < r.forwardSummaries.size(); ++k)
        o << "forward simulation of the optimum ("
          << (r.forwardMode == ForwardMode::Free ? "free ankle" : "prescribed kinematics")
          << "), stride " << k + 1 << ": total metabolic cost "
          << formatValue("%.3f", r.forwardSummaries[k].wTotal) << " J (inverse "
          << formatValue("%.3f", r.forwardInverse[k].wTotal)
          << " J); largest deviation of a summary quantity "
          << formatValue("%.3f",
                         100 * maxRelativeDeviation(r.forwardInverse[k], r.forwardSummaries[k],
                                                    r.noExo.at(k), r.optimumSeries.at(k).size(),
                                                    r.forwardMeanMomentArm.at(k)))
          << " %"
          << (r.forwardMode == ForwardMode::Free
                  ? "; the ankle departs from the data by up to " +
                        formatValue("%.3f", units::toDegrees(r.forwardMaxAngleDeviation.at(k))) +
                        " deg"
                  : std::string())
          << "\n";
    return o.str();
}

}  // namespace exotendon
