#include "exotendon/output/SweepOutput.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/output/JsonRecords.h"
#include "exotendon/output/OutputFiles.h"
#include "exotendon/output/RunInputs.h"
#include "exotendon/output/SummaryTables.h"
#include "exotendon/output/ValidationOutput.h"

namespace exotendon {

void writeTricepsSeriesFiles(AtomicDirectory& dir, const std::string& stem,
                             const TricepsSeries& units,
                             std::vector<std::pair<std::string, std::string>> header) {
    const KneeDemandSeries knee = kneeDemands(units.netKneeMoment, units);
    const std::vector<SeriesColumn> kneeColumns = {
        {"knee_flexion_rad", &units.kneeFlexion},
        {"knee_moment_Nm", &units.netKneeMoment},
        {"gas_knee_moment_Nm", &units.gastrocnemiusKneeMoment},
        {"knee_flexor_demand_Nm", &knee.flexors},
        {"knee_extensor_demand_Nm", &knee.extensors}};
    const std::pair<const char*, const StrideSeries*> files[] = {
        {"_soleus", &units.soleus}, {"_gastrocnemius", &units.gastrocnemius}};
    header.emplace_back("unit", "");
    for (const auto& [suffix, series] : files) {
        header.back().second = suffix + 1;
        writeSeriesFiles(
            dir, "series/" + stem + suffix, "exotendon_" + stem + suffix, *series, header,
            series == &units.gastrocnemius ? kneeColumns : std::vector<SeriesColumn>{});
    }
}

namespace {
constexpr double kDeg = units::kRadiansPerDegree;

nlohmann::json clutchJson(const StrideSweep& s) {
    const Stride& st = s.stride;
    const std::size_t n = st.size();
    auto event = [&](std::size_t i) {
        nlohmann::json e;
        if (i >= n) return nlohmann::json(nullptr);
        e["sample"] = i;
        e["time_s"] = st.time[i];
        e["percent"] = st.percent(i);
        e["angle_deg"] = st.angle[i] / kDeg;
        return e;
    };
    nlohmann::json j;
    j["engage"] = event(s.clutch.engageIndex);
    j["disengage"] = event(s.clutch.disengageIndex);
    j["engaged_at_heel_strike"] = s.clutch.engagedAtHeelStrike;
    j["exo_slack_length_m"] = std::isfinite(s.exoSlackLength) ? nlohmann::json(s.exoSlackLength)
                                                              : nlohmann::json(nullptr);
    for (const auto* list : {&s.clutch.accepted, &s.clutch.rejected}) {
        nlohmann::json arr = nlohmann::json::array();
        for (const AngleMinimum& m : *list)
            arr.push_back({{"time_s", st.time[m.index]},
                           {"percent", st.percent(m.index)},
                           {"angle_deg", st.angle[m.index] / kDeg},
                           {"prominence_deg", m.prominence / kDeg}});
        j[list == &s.clutch.accepted ? "minima_accepted" : "minima_rejected"] = arr;
    }
    return j;
}

// Where along the stride (first-last % of samples with v > 0) and how much (max).
nlohmann::json flagJson(const StrideSeries& s, const std::vector<double>& v, const Stride& st) {
    nlohmann::json j = nlohmann::json::array();
    std::size_t i = 0;
    while (i < v.size()) {
        if (!(v[i] > 0)) {
            ++i;
            continue;
        }
        std::size_t k = i;
        double peak = 0;
        while (k < v.size() && v[k] > 0) peak = std::max(peak, v[k]), ++k;
        j.push_back({{"from_percent", st.percent(i)},
                     {"to_percent", st.percent(k - 1)},
                     {"from_time_s", s.time[i]},
                     {"to_time_s", s.time[k - 1]},
                     {"samples", k - i},
                     {"max_N", peak}});
        i = k;
    }
    return j;
}
}  // namespace

std::vector<std::string> stiffnessLabels(const std::vector<double>& k) {
    const std::size_t width =
        std::max<std::size_t>(2, std::to_string(k.empty() ? 0 : k.size() - 1).size());
    // the fewest decimals (3 ... 17) with which no two values read alike
    std::vector<std::string> values(k.size());
    for (int decimals = 3; decimals <= 17; ++decimals) {
        std::set<std::string> seen;
        for (std::size_t j = 0; j < k.size(); ++j) {
            values[j] = formatValue(("%." + std::to_string(decimals) + "f").c_str(), k[j]);
            seen.insert(values[j]);
        }
        if (seen.size() == k.size()) break;
    }
    std::vector<std::string> labels;
    std::set<std::string> unique;
    for (std::size_t j = 0; j < k.size(); ++j) {
        std::string index = std::to_string(j);
        index.insert(0, width > index.size() ? width - index.size() : 0, '0');
        labels.push_back("k" + index + "_" + values[j]);
        if (!unique.insert(labels.back()).second)  // the index makes every label unique:
            // an internal invariant (not a failure of input, parameters or numerics)
            throw std::logic_error("two stiffnesses named " + labels.back());
    }
    return labels;
}

std::string seriesStem(int strideIndex, const std::string& stiffnessLabel) {
    return "stride" + std::to_string(strideIndex) + "_" + stiffnessLabel;
}

namespace {
/// summary.csv: one row per stiffness (the cost per distance unknown without `speedKnown`)
void writeSummaryCsv(AtomicDirectory& dir, const SweepResult& r, bool speedKnown) {
    std::vector<std::vector<double>> rows;
    for (std::size_t j = 0; j < r.kFractions.size(); ++j)
        rows.push_back(
            summaryTableRow(r.statistics[j], r.normalized[j], speedKnown, r.tricepsSplit));
    writeNumberTable(dir.file("summary.csv"), summaryTableLabels(r.tricepsSplit), rows,
                     unknownableSummaryColumns());
}

/// strides.csv: one row per stride and stiffness
void writeStridesCsv(AtomicDirectory& dir, const SweepResult& r, bool speedKnown) {
    std::vector<std::string> strideLabels = {"stride"};
    for (const std::string& label : strideSummaryLabels(r.tricepsSplit))
        strideLabels.push_back(label);
    std::vector<std::vector<double>> rows;
    for (const StrideSweep& s : r.strides)
        for (const StrideSummary& sum : s.summaries) {
            std::vector<double> row = {static_cast<double>(s.stride.index)};
            for (double v : strideSummaryValues(sum, speedKnown, r.tricepsSplit)) row.push_back(v);
            rows.push_back(std::move(row));
        }
    writeNumberTable(dir.file("strides.csv"), strideLabels, rows, unknownableSummaryColumns());
}

void writeTricepsSeries(AtomicDirectory& dir, const std::string& stem, const StrideSweep& s,
                        const TricepsSeries& units, double kFraction) {
    writeTricepsSeriesFiles(dir, stem, units,
                            {{"k_frac", formatNumber(kFraction)},
                             {"stride", std::to_string(s.stride.index)},
                             {"periodic", s.stride.periodic ? "yes" : "no"}});
}

/// series/: the time series of every stride and stiffness
void writeSweepSeries(AtomicDirectory& dir, const SweepResult& r) {
    std::filesystem::create_directories(dir.path() / "series");
    const std::vector<std::string> kLabels = stiffnessLabels(r.kFractions);
    std::set<int> strideIndices;
    for (const StrideSweep& s : r.strides)
        if (!strideIndices.insert(s.stride.index).second)
            // an internal invariant: the sweep numbers the strides it cut, each once
            throw std::logic_error("two strides numbered " + std::to_string(s.stride.index));
    for (const StrideSweep& s : r.strides)
        for (std::size_t j = 0; j < s.series.size(); ++j) {
            const std::string stem = seriesStem(s.stride.index, kLabels.at(j));
            writeSeriesFiles(dir, "series/" + stem, "exotendon_" + stem, s.series[j],
                             {{"k_frac", formatNumber(r.kFractions[j])},
                              {"k_exo_N_per_m", formatNumber(s.series[j].exoStiffness)},
                              {"stride", std::to_string(s.stride.index)},
                              {"periodic", s.stride.periodic ? "yes" : "no"}});
            if (j < s.triceps.size())
                writeTricepsSeries(dir, stem, s, s.triceps[j], r.kFractions[j]);
        }
}

/// summary.json's "inputs": the run record and the model options of the sweep
nlohmann::json sweepInputsJson(const SweepResult& r, const ModelParams& params,
                               const SweepInputs& inputs) {
    nlohmann::ordered_json model = {{"model_name", params.name},
                                    {"model_calibrated_here", !inputs.fittedModelJson.empty()},
                                    {"passive_excess_policy", toString(r.passiveExcess)},
                                    {"metabolics", metabolicModelName(r.metabolics)},
                                    {"compensation", toString(r.compensation)},
                                    {"pf_share", r.pfShare},
                                    {"device_mass_kg_per_leg", r.deviceMass}};
    if (r.tricepsSplit) {  // §13.2 (the lumped default's record is the paper's, unchanged)
        model["triceps"] = "split";
        model["knee_compensation"] = toString(r.kneeCompensation);
        if (!inputs.tricepsFile.empty()) model["triceps_file"] = inputs.tricepsFile;
    }
    return runInputsJson(inputs, RunKind::Sweep, model);
}

/// summary.json's record of one stride
nlohmann::json strideJson(const StrideSweep& s) {
    return {{"stride", s.stride.index},
            {"source", s.stride.source},
            {"periodic", s.stride.periodic},
            {"start_time_s", s.stride.time.front()},
            {"duration_s", s.stride.duration()},
            {"samples", s.stride.size()},
            {"mean_moment_arm_m", s.meanMomentArm},
            {"compensation_cost_J_per_Nms", s.compensationCost},
            {"df_w_met_no_exo_J", s.dfWMetNoExo},
            {"baseline_conditions",
             {{"met", s.baseline.met()},
              {"max_stance_strain", s.baseline.maxStanceStrain},
              {"max_stance_strain_time_s", s.baseline.maxStanceStrainTime},
              {"passive_excess_samples", s.baseline.passiveExcessSamples},
              {"max_passive_excess_moment_Nm", s.baseline.maxPassiveExcessMoment},
              {"force_deficit_samples", s.baseline.forceDeficitSamples},
              {"max_force_deficit_N", s.baseline.maxForceDeficit}}},
            {"clutch", clutchJson(s)}};
}

/// summary.json's "flags": the infeasible and passive-excess stretches of each condition
nlohmann::json sweepFlagsJson(const SweepResult& r) {
    nlohmann::json flags = nlohmann::json::array();
    for (const StrideSweep& s : r.strides)
        for (std::size_t k = 0; k < s.series.size(); ++k) {
            const StrideSeries& series = s.series[k];
            const nlohmann::json infeasible = flagJson(series, series.forceDeficit, s.stride);
            const nlohmann::json passive = flagJson(series, series.passiveExcess, s.stride);
            if (infeasible.empty() && passive.empty()) continue;
            flags.push_back({{"stride", s.stride.index},
                             {"k_frac", r.kFractions[k]},
                             {"infeasible", infeasible},
                             {"passive_excess", passive}});
        }
    return flags;
}

/// summary.json
void writeSummaryJson(AtomicDirectory& dir, const SweepResult& r, const ModelParams& params,
                      const SweepInputs& inputs) {
    nlohmann::json j;
    j["program"] = "exotendon sweep";
    j["inputs"] = sweepInputsJson(r, params, inputs);
    j["model"] = nlohmann::json::parse(modelToJson(params));
    j["stiffness_fractions"] = r.kFractions;
    j["tendon_stiffness_N_per_m"] = r.tendonStiffness;
    j["mean_moment_arm_m"] = r.meanMomentArm;
    {
        std::vector<double> rot;  // the grid in device units, K_EXO·r̄² (§5)
        for (double k : r.kFractions)
            rot.push_back(k * r.tendonStiffness * r.meanMomentArm * r.meanMomentArm);
        j["stiffness_rot_Nm_per_rad"] = rot;
    }
    j["dorsiflexor_modelled"] = r.hasDorsiflexor;
    nlohmann::json strides = nlohmann::json::array();
    for (const StrideSweep& s : r.strides) strides.push_back(strideJson(s));
    j["strides"] = strides;
    j["flags"] = sweepFlagsJson(r);
    j["sweet_spot"] = sweetSpotJson(r.sweetSpot, r.tendonStiffness, r.meanMomentArm);
    if (inputs.evidence.available) j["evidence"] = evidenceJson(inputs.evidence);
    Warnings warnings = r.warnings;
    warnings.insert(warnings.end(), dir.warnings().begin(), dir.warnings().end());
    j["warnings"] = warningsJson(warnings);
    writeJsonFile(dir.file("summary.json"), j);
}

/// model.json and calibration.json of a sweep that fitted its model first (sweep --calibrate)
void writeFittedModel(AtomicDirectory& dir, const SweepInputs& inputs) {
    if (inputs.fittedModelJson.empty()) return;
    writeTextFile(dir.file("model.json"), inputs.fittedModelJson);
    writeTextFile(dir.file("calibration.json"), inputs.calibrationJson);
}

void writeFiles(AtomicDirectory& dir, const SweepResult& r, const ModelParams& params,
                const SweepInputs& inputs) {
    writeSummaryCsv(dir, r, inputs.speed > 0);
    writeStridesCsv(dir, r, inputs.speed > 0);
    writeSweepSeries(dir, r);
    writeFittedModel(dir, inputs);
    writeSummaryJson(dir, r, params, inputs);
}
}  // namespace

Warnings writeSweep(const std::string& outDir, const SweepResult& r, const ModelParams& params,
                    const SweepInputs& inputs) {
    std::vector<std::string> files = inputs.files;
    files.push_back(inputs.modelFile);
    if (r.tricepsSplit && !inputs.tricepsFile.empty()) files.push_back(inputs.tricepsFile);
    return writeOutputFolder(outDir, {"sweep", inputs.command, files, {"figures", "report.html"}},
                             [&](AtomicDirectory& dir) { writeFiles(dir, r, params, inputs); });
}

std::string describeSweep(const SweepResult& r, const ModelParams& params) {
    std::ostringstream o;
    o << "model: " << params.name << "; passive excess: " << toString(r.passiveExcess)
      << "; metabolics: " << metabolicModelName(r.metabolics)
      << "; compensation: " << toString(r.compensation) << "\n";
    for (const StrideSweep& s : r.strides) {
        const Stride& st = s.stride;
        o << "stride " << st.index << " (" << formatValue("%.3f", st.duration()) << " s, "
          << st.size() << " samples): clutch ";
        if (s.clutch.engageIndex < st.size())
            o << "engages at " << formatValue("%.1f", st.percent(s.clutch.engageIndex)) << " % ("
              << formatValue("%.3f", st.time[s.clutch.engageIndex]) << " s, "
              << formatValue("%.1f", st.angle[s.clutch.engageIndex] / kDeg) << " deg)";
        else
            o << "never engages";
        if (s.clutch.disengageIndex < st.size())
            o << ", disengages at " << formatValue("%.1f", st.percent(s.clutch.disengageIndex))
              << " % (" << formatValue("%.3f", st.time[s.clutch.disengageIndex]) << " s, "
              << formatValue("%.1f", st.angle[s.clutch.disengageIndex] / kDeg) << " deg)";
        o << "; " << s.clutch.rejected.size() << " minima below the prominence threshold ignored\n";
    }
    const SweetSpot& sweetSpot = r.sweetSpot;
    const double kSee = params.muscle.tendonStiffness, rr = r.meanMomentArm * r.meanMomentArm;
    // No cost without exo: nothing to reduce, and summary.csv's *_rel columns read 1 (0/0).
    const auto noExo = std::find(r.kFractions.begin(), r.kFractions.end(), 0.0);
    if (noExo != r.kFractions.end() &&
        r.statistics[static_cast<std::size_t>(noExo - r.kFractions.begin())].mean.wTotal == 0) {
        o << "sweet spot: none: the stride" << (r.strides.size() > 1 ? "s have" : " has")
          << " no plantarflexion moment, so the total metabolic cost without exo is 0 J and "
             "there is nothing to reduce (summary.csv gives 1 relative to no exo)\n";
    } else {
        o << "sweet spot: k = " << formatValue("%.3f", sweetSpot.refinedKFraction) << " K_SEE ("
          << formatValue("%.1f", sweetSpot.refinedKFraction * kSee / 1000) << " N/mm, "
          << formatValue("%.0f", sweetSpot.refinedKFraction * kSee * rr)
          << " N m/rad), total metabolic cost "
          << formatValue("%.1f", 100 * sweetSpot.refinedCostRelative) << " % of no exo"
          << (sweetSpot.refined ? " (parabolic refinement; grid minimum " +
                                      formatValue("%.3f", sweetSpot.kFraction) + ")"
              : sweetSpot.atGridEdge ? " (at the grid edge)"
                                     : "")
          << "\n";
    }
    bool any = false;
    const std::vector<std::string> kLabels = stiffnessLabels(r.kFractions);
    for (std::size_t j = 0; j < r.kFractions.size(); ++j) {
        const StrideSummary& m = r.statistics[j].mean;
        if (m.nInfeasible > 0 || m.nPassiveExcess > 0 || m.dfNInfeasible > 0) {
            if (!any) o << "deviations from moment invariance:\n";
            any = true;
            // as many decimals as the grid needs (the series names' value)
            const std::string& label = kLabels.at(j);
            o << "  k = " << label.substr(label.find('_') + 1) << ": ";
            if (m.nInfeasible > 0)
                o << "infeasible " << formatValue("%.0f", m.nInfeasible) << " samples ("
                  << formatValue("%.3f", m.infeasibleDuration) << " s, max deficit "
                  << formatValue("%.0f", m.maxForceDeficit) << " N) ";
            if (m.nPassiveExcess > 0)
                o << "passive excess " << formatValue("%.0f", m.nPassiveExcess) << " samples ("
                  << formatValue("%.3f", m.passiveExcessDuration) << " s, max "
                  << formatValue("%.0f", m.maxPassiveExcess) << " N, "
                  << formatValue("%.1f", m.maxPassiveExcessMoment) << " N m, "
                  << formatValue("%.3f", m.intPassiveExcessMoment) << " N m s)";
            if (m.dfNInfeasible > 0)
                o << (m.nPassiveExcess > 0 ? " " : "") << "dorsiflexor infeasible "
                  << formatValue("%.0f", m.dfNInfeasible) << " samples (max deficit "
                  << formatValue("%.0f", m.dfMaxForceDeficit) << " N)";
            o << "\n";
        }
    }
    if (!any) o << "no infeasible or passive-excess samples at any stiffness\n";
    return o.str();
}

}  // namespace exotendon
