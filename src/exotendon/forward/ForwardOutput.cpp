#include "exotendon/forward/ForwardOutput.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/StorageFile.h"
#include "exotendon/io/Table.h"

namespace exotendon {

namespace {
constexpr double kDeg = units::kRadiansPerDegree;

const std::vector<std::string>& keyFields() {
    static const std::vector<std::string> names = {
        "peak_total_force_N", "peak_exo_force_N", "peak_ce_active_force_N",
        "max_ce_strain",      "int_activation",   "w_pos_ce_J",
        "w_pos_see_J",        "w_pos_exo_J",      "w_met_J",
        "w_comp_J",           "w_total_J",        "met_power_W"};
    return names;
}

std::string csvLine(const std::vector<std::string>& cells) {
    std::string line;
    for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
    return line + "\n";
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    if (!out.flush()) throw InputError(path, 0, "", "write failed");
}

std::string num(double v) {
    if (!std::isfinite(v)) throw NumericalError("non-finite value in a forward summary");
    return detail::formatNumber(v);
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
}  // namespace

Warnings writeForward(const std::string& outDir, const ForwardResult& r, const ModelParams& params,
                      const ForwardInputs& inputs) {
    std::vector<std::string> files = inputs.common.files;
    files.push_back(inputs.common.modelFile);
    AtomicDirectory dir(outDir, {"forward", inputs.common.command, files, {}});
    const auto& fields = strideSummaryFields();
    auto member = [&](const std::string& name) {
        for (const auto& f : fields)
            if (name == f.first) return f.second;
        throw std::logic_error("unknown summary field " + name);
    };
    const bool free = r.mode == ForwardMode::Free;

    // summary.csv
    {
        std::vector<std::string> head;
        for (const auto& f : fields) head.push_back(f.first);
        head.push_back("n_strides");
        for (const std::string& k : keyFields()) head.push_back(k + "_sd");
        for (const std::string& k : keyFields()) head.push_back(k + "_rel");
        for (const char* h :
             {"max_angle_deviation_deg", "max_angle_deviation_time_s", "steps", "rhs_evaluations",
              "jacobian_evaluations", "error_test_failures", "events"})
            head.push_back(h);
        std::string text = csvLine(head);
        for (std::size_t j = 0; j < r.kFractions.size(); ++j) {
            const SummaryStatistics& st = r.statistics[j];
            std::vector<std::string> row;
            for (const auto& f : fields) row.push_back(num(st.mean.*(f.second)));
            row.push_back(std::to_string(st.strideCount));
            for (const std::string& k : keyFields()) row.push_back(num(st.sd.*member(k)));
            for (const std::string& k : keyFields()) row.push_back(num(r.normalized[j].*member(k)));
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
            row.push_back(num(free ? dev / kDeg : 0.0));
            row.push_back(num(free ? where : 0.0));
            for (long v :
                 {sum.steps, sum.rhsEvaluations, sum.jacobianEvaluations, sum.errorTestFailures})
                row.push_back(std::to_string(v));
            row.push_back(std::to_string(events));
            text += csvLine(row);
        }
        writeText(dir.file("summary.csv"), text);
    }
    // strides.csv and events.csv
    {
        std::vector<std::string> head = {"stride", "repeat"};
        for (const auto& f : fields) head.push_back(f.first);
        head.push_back("max_angle_deviation_deg");
        head.push_back("rms_angle_deviation_deg");
        head.push_back("max_angle_deviation_time_s");
        std::string text = csvLine(head);
        std::string events = csvLine({"stride", "k_frac", "time_s", "event"});
        for (const ForwardStrideResult& fs : r.strides)
            for (const ForwardCondition& c : fs.conditions) {
                for (std::size_t s = 0; s < c.summaries.size(); ++s) {
                    std::vector<std::string> row = {std::to_string(fs.stride.index),
                                                    std::to_string(s + 1)};
                    for (const auto& f : fields) row.push_back(num(c.summaries[s].*(f.second)));
                    row.push_back(num(free ? c.run.maxAngleDeviation[s] / kDeg : 0.0));
                    row.push_back(num(free ? c.run.rmsAngleDeviation[s] / kDeg : 0.0));
                    row.push_back(num(free ? c.run.maxAngleDeviationTime[s] : 0.0));
                    text += csvLine(row);
                }
                for (const IntegratorEvent& e : c.run.events)
                    events += csvLine({std::to_string(fs.stride.index), num(c.kFraction),
                                       num(e.time), "\"" + e.what + "\""});
            }
        writeText(dir.file("strides.csv"), text);
        writeText(dir.file("events.csv"), events);
    }
    // series/
    std::filesystem::create_directories(dir.path() / "series");
    const std::vector<std::string> kLabels = stiffnessLabels(r.kFractions);
    for (const ForwardStrideResult& fs : r.strides)
        for (std::size_t j = 0; j < fs.conditions.size(); ++j)
            for (std::size_t s = 0; s < fs.conditions[j].run.strides.size(); ++s) {
                const ForwardCondition& c = fs.conditions[j];
                const StrideSeries& series = c.run.strides[s];
                std::vector<std::string> cl;
                std::vector<const std::vector<double>*> cv;
                for (const SeriesColumn& col : seriesColumns(series))
                    cl.push_back(col.label), cv.push_back(col.values);
                const std::string stem =
                    seriesStem(fs.stride.index, kLabels.at(j)) + "_n" + std::to_string(s + 1);
                writeStorage(dir.file("series/" + stem + ".sto"), "exotendon_forward_" + stem, cl,
                             cv, false,
                             {{"k_frac", num(c.kFraction)},
                              {"k_exo_N_per_m", num(series.exoStiffness)},
                              {"stride", std::to_string(fs.stride.index)},
                              {"repeat", std::to_string(s + 1)},
                              {"mode", free ? "free" : "prescribed"}});
                writeCsv(dir.file("series/" + stem + ".csv"), cl, cv);
            }
    // summary.json
    nlohmann::json j;
    const SweepInputs& in = inputs.common;
    const ForwardOptions& o = inputs.options;
    j["program"] = "exotendon forward";
    j["inputs"] = {{"description", in.description},    {"files", in.files},
                   {"model_file", in.modelFile},       {"command", in.command},
                   {"heel_strikes_s", in.heelStrikes}, {"moment_scale", in.momentScale},
                   {"resample", in.resample},          {"activation", inputs.activation}};
    j["model"] = nlohmann::json::parse(modelToJson(params));
    j["options"] = {{"mode", free ? "free" : "prescribed"},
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
                    {"prominence_threshold_deg", o.clutch.prominenceThreshold / kDeg}};
    j["stiffness_fractions"] = r.kFractions;
    j["tendon_stiffness_N_per_m"] = r.tendonStiffness;
    nlohmann::json strides = nlohmann::json::array();
    for (const ForwardStrideResult& fs : r.strides) {
        nlohmann::json runs = nlohmann::json::array();
        for (const ForwardCondition& c : fs.conditions) {
            nlohmann::json ev = nlohmann::json::array();
            for (const IntegratorEvent& e : c.run.events)
                ev.push_back({{"time_s", e.time}, {"event", e.what}});
            nlohmann::json dev = nlohmann::json::array();
            for (double d : c.run.maxAngleDeviation) dev.push_back(d / kDeg);
            runs.push_back(
                {{"k_frac", c.kFraction},
                 {"integrator", statsJson(c.run.stats)},
                 {"events", ev},
                 {"max_angle_deviation_deg", free ? dev : nlohmann::json(nullptr)},
                 {"max_angle_deviation_time_s",
                  free ? nlohmann::json(c.run.maxAngleDeviationTime) : nlohmann::json(nullptr)}});
        }
        const Stride& st = fs.stride;
        auto sample = [&](std::size_t i) {
            return i < st.size() ? nlohmann::json({{"time_s", st.time[i]},
                                                   {"percent", st.percent(i)},
                                                   {"angle_deg", st.angle[i] / kDeg}})
                                 : nlohmann::json(nullptr);
        };
        strides.push_back({{"stride", st.index},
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
                           {"runs", runs}});
    }
    j["strides"] = strides;
    const SweetSpot& ss = r.sweetSpot;
    j["sweet_spot"] = {{"k_frac", ss.kFraction},
                       {"refined_k_frac", ss.refinedKFraction},
                       {"cost_relative_to_no_exo", ss.refinedCostRelative},
                       {"parabolic_refinement", ss.refined},
                       {"at_grid_edge", ss.atGridEdge}};
    Warnings warnings = r.warnings;
    warnings.insert(warnings.end(), dir.warnings().begin(), dir.warnings().end());
    j["warnings"] = warnings;
    writeText(dir.file("summary.json"), j.dump(2) + "\n");
    dir.commit();
    return dir.warnings();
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
                o << "    " << formatValue("%9.5f", e.time) << " s  " << e.what << "\n";
        }
    const SweetSpot& ss = r.sweetSpot;
    o << "lowest total metabolic cost at k = " << formatValue("%.3f", ss.refinedKFraction)
      << " K_SEE ("
      << formatValue("%.1f", ss.refinedKFraction * params.muscle.tendonStiffness / 1000)
      << " N/mm), " << formatValue("%.1f", 100 * ss.refinedCostRelative) << " % of no exo\n";
    return o.str();
}

}  // namespace exotendon
