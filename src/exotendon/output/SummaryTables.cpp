#include "exotendon/output/SummaryTables.h"

#include <algorithm>
#include <stdexcept>

#include "exotendon/core/Units.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/output/JsonRecords.h"

namespace exotendon {

const std::vector<std::string>& summaryKeyFields() {
    static const std::vector<std::string> labels = {"peak_total_force_N",
                                                    "peak_exo_force_N",
                                                    "peak_ce_active_force_N",
                                                    "peak_ce_passive_force_N",
                                                    "max_ce_strain",
                                                    "int_activation",
                                                    "w_pos_mtu_J",
                                                    "w_pos_ce_J",
                                                    "w_pos_see_J",
                                                    "w_pos_exo_J",
                                                    "w_met_J",
                                                    "w_comp_J",
                                                    "w_total_J",
                                                    "met_power_W"};
    return labels;
}

const SummaryField& summaryField(const std::string& label) {
    for (const SummaryField& f : strideSummaryFields(true))
        if (label == f.name) return f;
    // an internal invariant: the labels asked for are the program's own, from the field table
    throw std::logic_error("unknown summary field " + label);
}

std::vector<std::string> strideSummaryLabels(bool triceps) {
    std::vector<std::string> labels;
    for (const SummaryField& f : strideSummaryFields(triceps)) labels.push_back(f.name);
    return labels;
}

bool needsSpeed(const SummaryField& f) {
    // the fields known only with the walking speed
    static const std::vector<double StrideSummary::*> fields = {&StrideSummary::costOfTransport};
    return f.member && std::find(fields.begin(), fields.end(), f.member) != fields.end();
}

double summaryValue(const SummaryField& f, const StrideSummary& summary, bool speedKnown) {
    return needsSpeed(f) && !speedKnown ? kUnknownCell : f(summary);
}

nlohmann::json summaryValueJson(const SummaryField& f, const StrideSummary& summary,
                                bool speedKnown) {
    const double v = summaryValue(f, summary, speedKnown);
    return isUnknownCell(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

std::vector<std::string> unknownableSummaryColumns() {
    std::vector<std::string> labels;
    const std::vector<std::string>& keys = summaryKeyFields();
    for (const SummaryField& f : strideSummaryFields()) {
        if (!needsSpeed(f)) continue;
        labels.push_back(f.name);
        if (std::find(keys.begin(), keys.end(), f.name) == keys.end()) continue;
        labels.push_back(f.name + "_sd");
        labels.push_back(f.name + "_rel");
    }
    return labels;
}

std::vector<double> strideSummaryValues(const StrideSummary& summary, bool speedKnown,
                                        bool triceps) {
    std::vector<double> values;
    for (const SummaryField& f : strideSummaryFields(triceps))
        values.push_back(summaryValue(f, summary, speedKnown));
    return values;
}

std::vector<std::string> summaryTableLabels(bool triceps) {
    std::vector<std::string> labels = strideSummaryLabels(triceps);
    labels.push_back("n_strides");
    for (const std::string& k : summaryKeyFields()) labels.push_back(k + "_sd");
    for (const std::string& k : summaryKeyFields()) labels.push_back(k + "_rel");
    return labels;
}

std::vector<double> summaryTableRow(const SummaryStatistics& statistics,
                                    const StrideSummary& normalized, bool speedKnown,
                                    bool triceps) {
    std::vector<double> row = strideSummaryValues(statistics.mean, speedKnown, triceps);
    row.push_back(statistics.strideCount);
    for (const std::string& k : summaryKeyFields())
        row.push_back(summaryValue(summaryField(k), statistics.sd, speedKnown));
    for (const std::string& k : summaryKeyFields())
        row.push_back(summaryValue(summaryField(k), normalized, speedKnown));
    return row;
}

nlohmann::json sweetSpotJson(const SweetSpot& sweetSpot, double kSee, double meanMomentArm) {
    const double rr = meanMomentArm * meanMomentArm;
    auto point = [&](double kFraction, double cost, double relative) {
        return nlohmann::json{{"k_frac", kFraction},
                              {"percent_k_see", 100 * kFraction},
                              {"k_exo_N_per_mm", units::toNewtonsPerMillimetre(kFraction * kSee)},
                              {"k_rot_Nm_per_rad", kFraction * kSee * rr},
                              {"w_total_J", cost},
                              {"cost_relative_to_no_exo", relative}};
    };
    return {{"grid", point(sweetSpot.kFraction, sweetSpot.cost, sweetSpot.costRelative)},
            {"refined", point(sweetSpot.refinedKFraction, sweetSpot.refinedCost,
                              sweetSpot.refinedCostRelative)},
            {"parabolic_refinement", sweetSpot.refined},
            {"at_grid_edge", sweetSpot.atGridEdge}};
}

}  // namespace exotendon
