#include "exotendon/output/ForwardOutput.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exotendon/core/Format.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/output/JsonRecords.h"
#include "exotendon/output/OutputFiles.h"
#include "exotendon/output/RunInputs.h"
#include "exotendon/output/SummaryTables.h"

namespace exotendon {

namespace {
// the contraction witnesses of §8, in their order
const char* const kWitnessNames[3] = {"activation capacity a*f_L", "demand above f_V lower range",
                                      "demand below the eccentric plateau"};
}  // namespace

std::string describeEvent(const SystemEvent& e) {
    switch (e.kind) {
        case SystemEventKind::ClutchEngaged:
            return "clutch engaged (theta " + formatValue("%.2f", units::toDegrees(e.angle)) +
                   " deg, L_EXO0 " + formatValue("%.5f", e.exoSlackLength) + " m)";
        case SystemEventKind::ClutchReleased:
            return "clutch released (theta " + formatValue("%.2f", units::toDegrees(e.angle)) +
                   " deg, F_EXO before " + formatValue("%.1f", e.exoForce) + " N)";
        case SystemEventKind::HeelStrike:
            return e.clutch == ClutchTransition::Released
                       ? "heel strike: clutch released and re-armed"
                   : e.clutch == ClutchTransition::Engaged
                       ? "heel strike: clutch engaged (no early-stance turn)"
                       : "heel strike: clutch armed";
        case SystemEventKind::ActiveBranch:
        case SystemEventKind::PassiveBranch: {
            std::string why;
            for (int k = 0; k < 3; ++k)
                if (e.crossing[k] != 0)
                    why += std::string(why.empty() ? "" : ", ") + kWitnessNames[k] +
                           (e.crossing[k] > 0 ? " (yes)" : " (no)");
            return std::string("muscle: ") +
                   (e.kind == SystemEventKind::ActiveBranch ? "active branch" : "passive branch") +
                   " [" + why + "]";
        }
        case SystemEventKind::Other:
            break;
    }
    return "event";
}

namespace {
constexpr double kDeg = units::kRadiansPerDegree;
const char* const kWitnessKeys[3] = {"capacity", "fv_lower_range", "eccentric_plateau"};

const char* eventKindName(const SystemEvent& e) {
    switch (e.kind) {
        case SystemEventKind::ClutchEngaged:
            return "clutch_engaged";
        case SystemEventKind::ClutchReleased:
            return "clutch_released";
        case SystemEventKind::HeelStrike:
            return e.clutch == ClutchTransition::Released  ? "heel_strike_released"
                   : e.clutch == ClutchTransition::Engaged ? "heel_strike_engaged"
                                                           : "heel_strike";
        case SystemEventKind::ActiveBranch:
            return "muscle_active_branch";
        case SystemEventKind::PassiveBranch:
            return "muscle_passive_branch";
        case SystemEventKind::Other:
            break;
    }
    return "other";
}

// "capacity:yes;fv_lower_range:no" for a branch switch, else empty
std::string witnessText(const SystemEvent& e) {
    std::string text;
    for (int k = 0; k < 3; ++k)
        if (e.crossing[k] != 0)
            text += std::string(text.empty() ? "" : ";") + kWitnessKeys[k] +
                    (e.crossing[k] > 0 ? ":yes" : ":no");
    return text;
}

std::string optionalCell(double v, const std::string& path, const std::string& column) {
    return std::isnan(v) ? std::string() : numberCell(v, path, column);
}

const std::vector<std::string>& eventLabels() {
    static const std::vector<std::string> labels = {
        "stride",      "k_frac",   "time_s", "event", "angle_deg", "exo_slack_length_m",
        "exo_force_N", "witnesses"};
    return labels;
}

std::vector<std::string> eventCells(int stride, double kFraction, const IntegratorEvent& e,
                                    const std::string& path) {
    return {std::to_string(stride),
            numberCell(kFraction, path, "k_frac"),
            numberCell(e.time, path, "time_s"),
            eventKindName(e.event),
            optionalCell(units::toDegrees(e.event.angle), path, "angle_deg"),
            optionalCell(e.event.exoSlackLength, path, "exo_slack_length_m"),
            optionalCell(e.event.exoForce, path, "exo_force_N"),
            witnessText(e.event)};
}

// A summary column's cell: empty for an unknown value in a column that may hold one
// (unknownableSummaryColumns), else the number.
std::string summaryCell(double v, const std::string& path, const std::string& column) {
    // (the fields that need the speed do not change when a metabolic model is registered)
    static const std::vector<std::string> unknownable = unknownableSummaryColumns();
    const bool mayBeUnknown =
        std::find(unknownable.begin(), unknownable.end(), column) != unknownable.end();
    return mayBeUnknown && isUnknownCell(v) ? std::string() : numberCell(v, path, column);
}

nlohmann::json optionalJson(double v) {
    return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

nlohmann::json eventJson(const IntegratorEvent& e) {
    return {{"time_s", e.time},
            {"event", eventKindName(e.event)},
            {"description", describeEvent(e.event)},
            {"angle_deg", optionalJson(units::toDegrees(e.event.angle))},
            {"exo_slack_length_m", optionalJson(e.event.exoSlackLength)},
            {"exo_force_N", optionalJson(e.event.exoForce)},
            {"witnesses", witnessText(e.event)}};
}

nlohmann::json statsJson(const IntegratorStats& s) {
    return {{"steps", s.steps},
            {"rhs_evaluations", s.rhsEvaluations},
            {"jacobian_evaluations", s.jacobianEvaluations},
            {"error_test_failures", s.errorTestFailures},
            {"nonlinear_convergence_failures", s.nonlinearConvergenceFailures},
            {"root_evaluations", s.rootEvaluations},
            {"reinitializations", s.reinitializations}};
}

/// summary.csv's extra cells of grid point `j`: the largest angle deviation over the strides
/// (free mode) and the integrator's work summed over them
std::vector<std::string> integratorCells(const ForwardResult& r, std::size_t j,
                                         const std::string& path) {
    const bool free = r.mode == ForwardMode::Free;
    double dev = 0, where = 0;
    IntegratorStats sum;
    std::size_t events = 0;
    for (const ForwardStrideResult& fs : r.strides) {
        const ForwardRun& run = fs.conditions[j].run;
        for (std::size_t k = 0; k < run.maxAngleDeviation.size(); ++k)
            if (run.maxAngleDeviation[k] >= dev)
                dev = run.maxAngleDeviation[k], where = run.maxAngleDeviationTime[k];
        sum += run.stats;
        events += run.events.size();
    }
    std::vector<std::string> cells = {
        numberCell(free ? dev / kDeg : 0.0, path, "max_angle_deviation_deg"),
        numberCell(free ? where : 0.0, path, "max_angle_deviation_time_s")};
    for (long v : {sum.steps, sum.rhsEvaluations, sum.jacobianEvaluations, sum.errorTestFailures})
        cells.push_back(std::to_string(v));
    cells.push_back(std::to_string(events));
    return cells;
}

/// summary.csv: the sweep's columns, then the angle deviation and the integrator's work
void writeForwardSummaryCsv(AtomicDirectory& dir, const ForwardResult& r, bool speedKnown) {
    const std::string path = dir.file("summary.csv");
    std::vector<std::string> head = summaryTableLabels();
    for (const char* h :
         {"max_angle_deviation_deg", "max_angle_deviation_time_s", "steps", "rhs_evaluations",
          "jacobian_evaluations", "error_test_failures", "events"})
        head.push_back(h);
    std::vector<std::vector<std::string>> rows;
    for (std::size_t j = 0; j < r.kFractions.size(); ++j) {
        const std::vector<double> values =
            summaryTableRow(r.statistics[j], r.normalized[j], speedKnown);
        std::vector<std::string> row;
        for (std::size_t c = 0; c < values.size(); ++c)
            row.push_back(summaryCell(values[c], path, head[c]));
        for (std::string& cell : integratorCells(r, j, path)) row.push_back(std::move(cell));
        rows.push_back(std::move(row));
    }
    writeCellTable(path, head, rows);
}

/// The §7 quantities given per unit of the split triceps (§13.2), each column prefixed by the
/// unit ("soleus_", "gastrocnemius_") in strides.csv
const std::vector<SummaryField>& unitFields() {
    static const std::vector<SummaryField> fields = [] {
        std::vector<std::string> names = {"peak_total_force_N",
                                          "peak_ce_active_force_N",
                                          "peak_ce_passive_force_N",
                                          "max_ce_strain",
                                          "int_activation",
                                          "w_pos_mtu_J",
                                          "w_pos_ce_J",
                                          "w_neg_ce_J",
                                          "w_met_J"};
        for (MetabolicModel m : metabolicModels())  // every model of the table (§12)
            names.push_back("w_met_" + metabolicModelColumn(m) + "_J");
        names.insert(names.end(), {"n_infeasible", "n_passive_excess"});
        std::vector<SummaryField> out;
        for (const std::string& name : names)
            for (const SummaryField& f : strideSummaryFields())
                if (f.name == name) out.push_back(f);
        return out;
    }();
    return fields;
}

const char* const kUnitNames[] = {"soleus", "gastrocnemius"};

/// the angle deviations of the split triceps's own foot (free mode; 0 under prescribed
/// kinematics), after the units' columns
const char* const kTricepsDeviationNames[] = {"triceps_max_angle_deviation_deg",
                                              "triceps_rms_angle_deviation_deg",
                                              "triceps_max_angle_deviation_time_s"};

/// the split triceps's cells of repeat `s` of condition `c` (strides.csv, after the lumped ones)
void appendUnitCells(std::vector<std::string>& row, const ForwardCondition& c, std::size_t s,
                     bool free, const std::string& path) {
    for (const std::vector<StrideSummary>* unit : {&c.soleusSummaries, &c.gastrocnemiusSummaries})
        for (const SummaryField& f : unitFields())
            row.push_back(numberCell(f(unit->at(s)), path, f.name));
    const ForwardRun& foot = c.triceps.soleus;  // the units share the foot
    const double values[3] = {free ? foot.maxAngleDeviation.at(s) / kDeg : 0.0,
                              free ? foot.rmsAngleDeviation.at(s) / kDeg : 0.0,
                              free ? foot.maxAngleDeviationTime.at(s) : 0.0};
    for (int v = 0; v < 3; ++v)
        row.push_back(numberCell(values[v], path, kTricepsDeviationNames[v]));
}

/// strides.csv's row of repeat `s` of condition `c` of stride `stride`
std::vector<std::string> forwardStrideRow(int stride, const ForwardCondition& c, std::size_t s,
                                          bool free, bool speedKnown,
                                          const std::vector<std::string>& head,
                                          const std::string& path) {
    std::vector<std::string> row = {std::to_string(stride), std::to_string(s + 1)};
    const std::vector<double> values = strideSummaryValues(c.summaries[s], speedKnown);
    for (std::size_t v = 0; v < values.size(); ++v)
        row.push_back(summaryCell(values[v], path, head[v + 2]));
    const double values3[3] = {free ? c.run.maxAngleDeviation[s] / kDeg : 0.0,
                               free ? c.run.rmsAngleDeviation[s] / kDeg : 0.0,
                               free ? c.run.maxAngleDeviationTime[s] : 0.0};
    for (int v = 0; v < 3; ++v)
        row.push_back(
            numberCell(values3[v], path, head[head.size() - 3 + static_cast<std::size_t>(v)]));
    if (!c.soleusSummaries.empty()) appendUnitCells(row, c, s, free, path);
    return row;
}

/// strides.csv (one row per stride, condition and repeat) and events.csv
void writeForwardStridesAndEvents(AtomicDirectory& dir, const ForwardResult& r, bool speedKnown) {
    const bool free = r.mode == ForwardMode::Free;
    const std::string stridesPath = dir.file("strides.csv"), eventsPath = dir.file("events.csv");
    std::vector<std::string> head = {"stride", "repeat"};
    for (const std::string& label : strideSummaryLabels()) head.push_back(label);
    head.push_back("max_angle_deviation_deg");
    head.push_back("rms_angle_deviation_deg");
    head.push_back("max_angle_deviation_time_s");
    const bool split = !r.strides.empty() && !r.strides[0].conditions.empty() &&
                       !r.strides[0].conditions[0].soleusSummaries.empty();
    if (split) {  // per-unit columns only with the split triceps
        for (const char* unit : kUnitNames)
            for (const SummaryField& f : unitFields())
                head.push_back(std::string(unit) + "_" + f.name);
        for (const char* name : kTricepsDeviationNames) head.push_back(name);
    }
    std::vector<std::vector<std::string>> rows, events;
    for (const ForwardStrideResult& fs : r.strides)
        for (const ForwardCondition& c : fs.conditions) {
            for (std::size_t s = 0; s < c.summaries.size(); ++s)
                rows.push_back(
                    forwardStrideRow(fs.stride.index, c, s, free, speedKnown, head, stridesPath));
            for (const IntegratorEvent& e : c.run.events)
                events.push_back(eventCells(fs.stride.index, c.kFraction, e, eventsPath));
        }
    writeCellTable(stridesPath, head, rows);
    writeCellTable(eventsPath, eventLabels(), events);
}

/// series/: every simulated stride of every condition
void writeForwardSeries(AtomicDirectory& dir, const ForwardResult& r) {
    const bool free = r.mode == ForwardMode::Free;
    std::filesystem::create_directories(dir.path() / "series");
    const std::vector<std::string> kLabels = stiffnessLabels(r.kFractions);
    for (const ForwardStrideResult& fs : r.strides)
        for (std::size_t j = 0; j < fs.conditions.size(); ++j)
            for (std::size_t s = 0; s < fs.conditions[j].run.strides.size(); ++s) {
                const ForwardCondition& c = fs.conditions[j];
                const StrideSeries& series = c.run.strides[s];
                const std::string stem =
                    seriesStem(fs.stride.index, kLabels.at(j)) + "_n" + std::to_string(s + 1);
                const std::vector<std::pair<std::string, std::string>> header = {
                    {"k_frac", formatNumber(c.kFraction)},
                    {"k_exo_N_per_m", formatNumber(series.exoStiffness)},
                    {"stride", std::to_string(fs.stride.index)},
                    {"repeat", std::to_string(s + 1)},
                    {"mode", free ? "free" : "prescribed"}};
                writeSeriesFiles(dir, "series/" + stem, "exotendon_forward_" + stem, series,
                                 header);
                if (c.triceps.soleus.strides.empty()) continue;
                // the split triceps: each unit's series beside the lumped unit's
                const StrideSeries* units[] = {&c.triceps.soleus.strides.at(s),
                                               &c.triceps.gastrocnemius.strides.at(s)};
                for (int u = 0; u < 2; ++u) {
                    const std::string unitStem = stem + "_" + kUnitNames[u];
                    writeSeriesFiles(dir, "series/" + unitStem, "exotendon_forward_" + unitStem,
                                     *units[u], header);
                }
            }
}

/// summary.json's "options": what the simulation was run with
nlohmann::json forwardOptionsJson(const ForwardResult& r, const ModelParams& params,
                                  const ForwardInputs& inputs) {
    const ForwardOptions& o = inputs.options;
    const bool free = r.mode == ForwardMode::Free;
    const RunInputs& in = inputs.common;
    return {{"mode", free ? "free" : "prescribed"},
            {"engine", o.engine == ForwardEngine::Simbody ? "simbody" : "fast"},
            {"passive_excess_policy", toString(o.passiveExcess)},
            {"model_name", params.name},
            {"strides_in_a_row", o.strideCount},
            {"rtol", o.integrator.relativeTolerance},
            {"atol", o.integrator.absoluteTolerance},
            {"activation_time_constant_s", o.activationTimeConstants.activation},
            {"deactivation_time_constant_s", o.activationTimeConstants.deactivation},
            {"passive_time_constant_s", o.contraction.passiveTimeConstant},
            {"capacity_off_fraction", o.contraction.capacityOff},
            {"capacity_on_fraction", o.contraction.capacityOn},
            {"fv_low", o.contraction.fvLow},
            {"max_lengthening_factor", o.contraction.maxLengtheningFactor},
            {"prominence_threshold_deg", o.clutch.prominenceThreshold / kDeg},
            {"engage", in.engage},
            {"disengage", in.disengage},
            {"triceps", o.triceps.split ? "split" : "lumped"}};
}

/// summary.json's record of the runs of one condition
nlohmann::json forwardRunJson(const ForwardCondition& c, bool free) {
    nlohmann::json ev = nlohmann::json::array();
    for (const IntegratorEvent& e : c.run.events) ev.push_back(eventJson(e));
    nlohmann::json dev = nlohmann::json::array();
    for (double d : c.run.maxAngleDeviation) dev.push_back(d / kDeg);
    return {{"k_frac", c.kFraction},
            {"integrator", statsJson(c.run.stats)},
            {"events", ev},
            {"max_angle_deviation_deg", free ? dev : nlohmann::json(nullptr)},
            {"max_angle_deviation_time_s",
             free ? nlohmann::json(c.run.maxAngleDeviationTime) : nlohmann::json(nullptr)}};
}

/// summary.json's record of one stride: its data, clutch timing and runs
nlohmann::json forwardStrideJson(const ForwardStrideResult& fs, bool free) {
    nlohmann::json runs = nlohmann::json::array();
    for (const ForwardCondition& c : fs.conditions) runs.push_back(forwardRunJson(c, free));
    const Stride& st = fs.stride;
    auto sample = [&](std::size_t i) {
        return i < st.size() ? nlohmann::json({{"time_s", st.time[i]},
                                               {"percent", st.percent(i)},
                                               {"angle_deg", st.angle[i] / kDeg}})
                             : nlohmann::json(nullptr);
    };
    return {{"stride", st.index},
            {"source", st.source},
            {"periodic", st.periodic},
            {"duration_s", st.duration()},
            {"samples", st.size()},
            {"mean_moment_arm_m", fs.meanMomentArm},
            {"compensation_cost_J_per_Nms", fs.compensationCost},
            {"clutch_data",
             {{"engage", sample(fs.clutch.engageIndex)},
              {"disengage", sample(fs.clutch.disengageIndex)},
              {"engaged_at_heel_strike", fs.clutch.engagedAtHeelStrike}}},
            {"runs", runs}};
}

/// summary.json
void writeForwardSummaryJson(AtomicDirectory& dir, const ForwardResult& r,
                             const ModelParams& params, const ForwardInputs& inputs) {
    nlohmann::json j;
    j["program"] = "exotendon forward";
    j["inputs"] = runInputsJson(inputs.common, RunKind::Forward);
    j["model"] = nlohmann::json::parse(modelToJson(params));
    j["options"] = forwardOptionsJson(r, params, inputs);
    j["stiffness_fractions"] = r.kFractions;
    j["tendon_stiffness_N_per_m"] = r.tendonStiffness;
    nlohmann::json strides = nlohmann::json::array();
    for (const ForwardStrideResult& fs : r.strides)
        strides.push_back(forwardStrideJson(fs, r.mode == ForwardMode::Free));
    j["strides"] = strides;
    j["sweet_spot"] = sweetSpotJson(r.sweetSpot, r.tendonStiffness, r.meanMomentArm);
    Warnings warnings = r.warnings;
    warnings.insert(warnings.end(), dir.warnings().begin(), dir.warnings().end());
    j["warnings"] = warningsJson(warnings);
    writeJsonFile(dir.file("summary.json"), j);
}
}  // namespace

Warnings writeForward(const std::string& outDir, const ForwardResult& r, const ModelParams& params,
                      const ForwardInputs& inputs) {
    std::vector<std::string> files = inputs.common.files;
    files.push_back(inputs.common.modelFile);
    return writeOutputFolder(outDir, {"forward", inputs.common.command, files, {}},
                             [&](AtomicDirectory& dir) {
                                 writeForwardSummaryCsv(dir, r, inputs.common.speed > 0);
                                 writeForwardStridesAndEvents(dir, r, inputs.common.speed > 0);
                                 writeForwardSeries(dir, r);
                                 writeForwardSummaryJson(dir, r, params, inputs);
                             });
}

std::string describeForward(const ForwardResult& r, const ModelParams& params) {
    std::ostringstream o;
    o << "model: " << params.name << "; passive excess: " << toString(r.passiveExcess) << "\n";
    const bool free = r.mode == ForwardMode::Free;
    for (const ForwardStrideResult& fs : r.strides)
        for (const ForwardCondition& c : fs.conditions) {
            const IntegratorStats& s = c.run.stats;
            o << "stride " << fs.stride.index << ", k = " << formatValue("%.3f", c.kFraction)
              << " (" << c.run.strides.size() << " in a row): " << s.steps << " steps, "
              << s.rhsEvaluations << " RHS, " << s.jacobianEvaluations << " Jacobians, "
              << s.errorTestFailures << " error-test failures";
            if (free) {
                double dev = 0, where = 0;
                for (std::size_t k = 0; k < c.run.maxAngleDeviation.size(); ++k)
                    if (c.run.maxAngleDeviation[k] >= dev)
                        dev = c.run.maxAngleDeviation[k], where = c.run.maxAngleDeviationTime[k];
                o << "; max angle deviation from the data " << formatValue("%.3f", dev / kDeg)
                  << " deg at t = " << formatValue("%.3f", where) << " s";
            }
            o << "\n";
            for (const IntegratorEvent& e : c.run.events)
                o << "    " << formatValue("%9.5f", e.time) << " s  " << describeEvent(e.event)
                  << "\n";
        }
    const SweetSpot& sweetSpot = r.sweetSpot;
    o << "lowest total metabolic cost at k = " << formatValue("%.3f", sweetSpot.refinedKFraction)
      << " K_SEE ("
      << formatValue("%.1f", sweetSpot.refinedKFraction * params.muscle.tendonStiffness / 1000)
      << " N/mm), " << formatValue("%.1f", 100 * sweetSpot.refinedCostRelative) << " % of no exo\n";
    return o.str();
}

}  // namespace exotendon
