#include "exotendon/output/ValidationOutput.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "exotendon/core/Format.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/output/JsonRecords.h"
#include "exotendon/output/OutputFiles.h"

namespace exotendon {

namespace {
constexpr const char* kCsv = "validation.csv";

std::vector<std::string> csvLabels(const ValidationResult& r) {
    std::vector<std::string> labels = {
        "study",    "condition", "quantity",   "stiffness_Nm_per_rad",
        "measured", "spread",    "spread_kind"};
    for (const ChoiceCurve& c : r.curves) labels.push_back("predicted_" + c.choice.name());
    for (const ChoiceCurve& c : r.curves) labels.push_back("difference_" + c.choice.name());
    return labels;
}

std::vector<std::string> csvRow(const ComparisonRow& row, std::size_t choices) {
    const auto cell = [](double v, const char* column) { return numberCell(v, kCsv, column); };
    std::vector<std::string> cells = {row.study,
                                      row.condition,
                                      row.quantity,
                                      cell(row.stiffness, "stiffness_Nm_per_rad"),
                                      cell(row.measured, "measured"),
                                      row.hasSpread ? cell(row.spread, "spread") : "",
                                      row.spreadKind};
    for (std::size_t k = 0; k < choices; ++k)
        cells.push_back(row.predicted ? cell(row.prediction.at(k), "predicted") : "");
    for (std::size_t k = 0; k < choices; ++k)
        cells.push_back(row.predicted ? cell(row.prediction.at(k) - row.measured, "difference")
                                      : "");
    return cells;
}

nlohmann::json sourcedJson(const SourcedValue& v) {
    if (!v.present) return nullptr;
    nlohmann::json j = {{"value", v.value}, {"source", v.source}, {"how", v.how}};
    if (!v.note.empty()) j["note"] = v.note;
    return j;
}

nlohmann::json experimentJson(const Experiment& e) {
    nlohmann::json conditions = nlohmann::json::array();
    for (const Condition& c : e.conditions) {
        nlohmann::json trends = nlohmann::json::array();
        for (const Trend& t : c.trends)
            trends.push_back({{"quantity", t.quantity}, {"text", t.text}, {"source", t.source}});
        nlohmann::json outcomes = nlohmann::json::array();
        for (const Outcome& o : c.outcomes)
            outcomes.push_back({{"quantity", o.quantity},
                                {"stiffness_Nm_per_rad", o.stiffness.value},
                                {"value", sourcedJson(o.value)},
                                {"spread", sourcedJson(o.spread)},
                                {"spread_kind", o.spreadKind},
                                {"n", sourcedJson(o.n)}});
        conditions.push_back({{"name", c.name},
                              {"speed_m_per_s", sourcedJson(c.speed)},
                              {"stiffnesses_Nm_per_rad", c.stiffnesses.values},
                              {"best_stiffness_Nm_per_rad", sourcedJson(c.bestStiffness)},
                              {"outcomes", outcomes},
                              {"trends", trends}});
    }
    return {{"study", e.study},   {"citation", e.citation},  {"doi", e.doi},
            {"kind", e.kind},     {"file", e.file},          {"omitted", e.omitted},
            {"device", e.device}, {"conditions", conditions}};
}

nlohmann::json curvesJson(const ValidationResult& r) {
    nlohmann::json curves = nlohmann::json::array();
    for (const ChoiceCurve& c : r.curves)
        curves.push_back({{"choice", c.choice.name()},
                          {"compensation", toString(c.choice.compensation)},
                          {"metabolics", metabolicModelName(c.choice.metabolics)},
                          {"stiffness_rot_Nm_per_rad", c.stiffnessRot},
                          {"whole_body_change_percent", c.wholeBodyChange},
                          {"plantarflexor_metabolic_change_percent", c.plantarflexorChange},
                          {"best_stiffness_Nm_per_rad", c.bestStiffness},
                          {"best_at_grid_edge", c.bestAtGridEdge},
                          {"whole_body_change_at_best_percent", c.bestWholeBodyChange}});
    return curves;
}

nlohmann::json rowsJson(const ValidationResult& r) {
    nlohmann::json rows = nlohmann::json::array();
    for (const ComparisonRow& row : r.rows) {
        nlohmann::json predicted = nlohmann::json::object();
        for (std::size_t k = 0; row.predicted && k < r.curves.size(); ++k)
            predicted[r.curves[k].choice.name()] = row.prediction[k];
        rows.push_back({{"study", row.study},
                        {"condition", row.condition},
                        {"quantity", row.quantity},
                        {"stiffness_Nm_per_rad", row.stiffness},
                        {"measured", row.measured},
                        {"spread", row.hasSpread ? nlohmann::json(row.spread) : nullptr},
                        {"spread_kind", row.spreadKind},
                        {"source", row.source},
                        {"predicted", row.predicted ? predicted : nlohmann::json(nullptr)}});
    }
    return rows;
}
}  // namespace

std::string calibrationStatement(const SweepInputs& inputs, bool defaultStride) {
    std::string s =
        "No model parameter was fitted to the studies' outcomes: the comparison is a "
        "prediction. The model is " +
        std::filesystem::path(inputs.modelFile).filename().string();
    s += defaultStride ? ", calibrated on the unassisted default stride itself (no exo, §9)"
                       : ", as given (M_bio unless --model; calibrated, if at all, on unassisted "
                         "walking only, §9)";
    return s + ". The studies' speeds and masses are not simulated: the stride is the input's.";
}

nlohmann::json validationJson(const ValidationResult& r, const ModelParams& params,
                              const SweepInputs& inputs, bool defaultStride) {
    nlohmann::json j;
    j["program"] = "exotendon validate";
    j["inputs"] = {{"description", inputs.description}, {"files", inputs.files},
                   {"model_file", inputs.modelFile},    {"model_name", params.name},
                   {"command", inputs.command},         {"default_stride", defaultStride}};
    if (r.tricepsSplit) {  // §13.2, as the sweep records it (the lumped record is unchanged)
        j["inputs"]["triceps"] = "split";
        j["inputs"]["knee_compensation"] = toString(r.kneeCompensation);
        if (!inputs.tricepsFile.empty()) j["inputs"]["triceps_file"] = inputs.tricepsFile;
    }
    j["calibration"] = calibrationStatement(inputs, defaultStride);
    j["mean_moment_arm_m"] = r.meanMomentArm;
    j["tendon_stiffness_N_per_m"] = r.tendonStiffness;
    double low = 0, high = 0;
    if (measuredWholeBodyRange(r.experiments, low, high))
        j["measured_whole_body_change_percent"] = {{"low", low}, {"high", high}};
    nlohmann::json experiments = nlohmann::json::array();
    for (const Experiment& e : r.experiments) experiments.push_back(experimentJson(e));
    j["experiments"] = experiments;
    j["curves"] = curvesJson(r);
    j["rows"] = rowsJson(r);
    j["warnings"] = warningsJson(r.warnings);
    return j;
}

Warnings writeValidation(const std::string& outDir, const ValidationResult& r,
                         const ModelParams& params, const SweepInputs& inputs, bool defaultStride) {
    std::vector<std::string> files = inputs.files;
    files.push_back(inputs.modelFile);
    if (r.tricepsSplit && !inputs.tricepsFile.empty()) files.push_back(inputs.tricepsFile);
    for (const Experiment& e : r.experiments) files.push_back(e.file);
    return writeOutputFolder(
        outDir, {"validate", inputs.command, files, {"figures", "report.html"}},
        [&](AtomicDirectory& dir) {
            std::vector<std::vector<std::string>> rows;
            for (const ComparisonRow& row : r.rows) rows.push_back(csvRow(row, r.curves.size()));
            writeCellTable(dir.file(kCsv), csvLabels(r), rows);
            nlohmann::json j = validationJson(r, params, inputs, defaultStride);
            Warnings warnings = r.warnings;
            warnings.insert(warnings.end(), dir.warnings().begin(), dir.warnings().end());
            j["warnings"] = warningsJson(warnings);
            writeJsonFile(dir.file("validation.json"), j);
        });
}

nlohmann::json evidenceJson(const EvidenceComparison& e) {
    nlohmann::json points = nlohmann::json::array();
    for (const EvidencePoint& p : e.points)
        points.push_back({{"study", p.study},
                          {"condition", p.condition},
                          {"stiffness_Nm_per_rad", p.stiffness},
                          {"measured_percent", p.measured},
                          {"spread_percent", p.hasSpread ? nlohmann::json(p.spread) : nullptr},
                          {"predicted_percent", p.predicted},
                          {"outside", p.outside}});
    return {{"source", "data/experiments (docs/validation.md)"},
            {"calibration",
             "the model was calibrated on unassisted walking only (§9); nothing "
             "is fitted to these studies"},
            {"sweet_spot_k_rot_Nm_per_rad", e.sweetSpotStiffness},
            {"sweet_spot_whole_body_change_percent", e.sweetSpotWholeBody},
            {"measured_low_percent", e.measuredLow},
            {"measured_high_percent", e.measuredHigh},
            {"sweet_spot_outside_measured_range", e.sweetSpotOutside},
            {"prediction_differs_at_study_stiffness", e.anyPointOutside},
            {"points", points}};
}

std::string describeValidation(const ValidationResult& r) {
    std::ostringstream o;
    for (const ComparisonRow& row : r.rows) {
        o << row.study << ", " << row.condition << ": " << row.quantity << " at "
          << formatValue("%.0f", row.stiffness) << " N m/rad: measured "
          << formatValue("%.1f", row.measured);
        if (row.hasSpread) o << " +/- " << formatValue("%.1f", row.spread);
        if (row.predicted && !row.prediction.empty()) {
            const auto [lo, hi] = std::minmax_element(row.prediction.begin(), row.prediction.end());
            o << "; predicted " << formatValue("%.1f", *lo) << " to " << formatValue("%.1f", *hi)
              << " (" << row.prediction.size() << " model choices)";
        }
        o << "\n";
    }
    return o.str();
}

}  // namespace exotendon
