#include "exotendon/validate/Validation.h"

#include <algorithm>
#include <stdexcept>

#include "exotendon/core/Errors.h"

namespace exotendon {

std::string ModelChoice::name() const {
    return std::string(toString(compensation)) + "/" + metabolicModelName(metabolics);
}

std::vector<ModelChoice> modelChoices(bool hasDorsiflexor) {
    std::vector<ModelChoice> choices;
    for (Compensation c : {Compensation::Constant, Compensation::Muscle}) {
        if (c == Compensation::Muscle && !hasDorsiflexor) continue;
        for (MetabolicModel m : metabolicModels()) choices.push_back({c, m});
    }
    return choices;
}

std::vector<ModelChoice> selectModelChoices(bool hasDorsiflexor, const std::string& compensation,
                                            const std::string& metabolics) {
    if (compensation != "all") parseCompensation(compensation);  // throws for an unknown name
    if (metabolics != "all") parseMetabolicModel(metabolics);
    if (compensation == "muscle" && !hasDorsiflexor)
        throw SettingError("compensation", compensation,
                           "the model has no dorsiflexor (its `dorsiflexor` block)");
    std::vector<ModelChoice> chosen;
    for (const ModelChoice& c : modelChoices(hasDorsiflexor))
        if ((compensation == "all" || toString(c.compensation) == compensation) &&
            (metabolics == "all" || metabolicModelName(c.metabolics) == metabolics))
            chosen.push_back(c);
    return chosen;
}

std::vector<double> defaultCurveGrid() {
    std::vector<double> grid;
    for (int k = 0; k <= 600; k += 10) grid.push_back(k);
    return grid;
}

std::size_t gridIndexOf(const std::vector<double>& grid, double stiffness) {
    const auto it = std::find(grid.begin(), grid.end(), stiffness);
    // an internal invariant: the stiffnesses asked for are those of the validation grid itself
    if (it == grid.end()) throw std::logic_error("stiffness not in the validation grid");
    return static_cast<std::size_t>(it - grid.begin());
}

double predictionAt(const ChoiceCurve& curve, const std::string& quantity, std::size_t index) {
    if (quantity == kWholeBodyChange) return curve.wholeBodyChange.at(index);
    if (quantity == kPlantarflexorChange) return curve.plantarflexorChange.at(index);
    // an internal invariant: callers ask only for quantities isPredicted() accepts
    throw std::logic_error("the model does not predict " + quantity);
}

namespace {
bool predicts(const std::string& quantity) {
    return quantity == kWholeBodyChange || quantity == kPlantarflexorChange;
}

ChoiceCurve curveOf(const SweepResult& r, const ModelChoice& choice,
                    const std::vector<double>& grid) {
    if (r.kFractions.size() != grid.size())  // an internal invariant: the sweep ran on `grid`
        throw std::logic_error("the sweep's grid does not match the validation grid");
    ChoiceCurve c;
    c.choice = choice;
    c.stiffnessRot = grid;
    for (std::size_t j = 0; j < grid.size(); ++j) {
        c.wholeBodyChange.push_back(100 * r.statistics[j].mean.wholeBodyChange);
        c.plantarflexorChange.push_back(100 * (r.normalized[j].wMet - 1));
    }
    const double rr = r.meanMomentArm * r.meanMomentArm;
    c.bestStiffness = r.sweetSpot.refinedKFraction * r.tendonStiffness * rr;
    c.bestWholeBodyChange = c.wholeBodyChange.at(r.sweetSpot.gridIndex);
    c.bestAtGridEdge = r.sweetSpot.atGridEdge;
    return c;
}

ComparisonRow rowOf(const Experiment& e, const Condition& c, const std::string& quantity,
                    double stiffness, const SourcedValue& measured) {
    ComparisonRow row;
    row.study = e.study;
    row.condition = c.name;
    row.quantity = quantity;
    row.stiffness = stiffness;
    row.measured = measured.value;
    row.source = measured.source;
    return row;
}

void addRows(ValidationResult& v, const std::vector<double>& grid) {
    for (const Experiment& e : v.experiments)
        for (const Condition& c : e.conditions) {
            for (const Outcome& o : c.outcomes) {
                ComparisonRow row = rowOf(e, c, o.quantity, o.stiffness.value, o.value);
                row.hasSpread = o.spread.present;
                row.spread = o.spread.value;
                row.spreadKind = o.spreadKind;
                row.predicted = predicts(o.quantity);
                if (row.predicted)
                    for (const ChoiceCurve& curve : v.curves)
                        row.prediction.push_back(
                            predictionAt(curve, o.quantity, gridIndexOf(grid, row.stiffness)));
                v.rows.push_back(std::move(row));
            }
            if (!c.bestStiffness.present) continue;
            ComparisonRow row =
                rowOf(e, c, "best_stiffness_Nm_per_rad", c.bestStiffness.value, c.bestStiffness);
            row.predicted = true;
            for (const ChoiceCurve& curve : v.curves) row.prediction.push_back(curve.bestStiffness);
            v.rows.push_back(std::move(row));
        }
}
}  // namespace

ValidationResult runValidation(const AnkleModel& model, const ModelParams& params,
                               const std::vector<Stride>& strides,
                               const std::vector<Experiment>& experiments,
                               const ValidationOptions& options) {
    std::vector<double> grid = studyStiffnesses(experiments);
    grid.insert(grid.end(), options.curveGrid.begin(), options.curveGrid.end());
    grid.push_back(0);
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());

    ValidationResult v;
    v.experiments = experiments;
    v.tricepsSplit = options.sweep.triceps.split;
    v.kneeCompensation = options.sweep.triceps.knee;
    const std::vector<ModelChoice> choices =
        options.choices.empty() ? modelChoices(params.hasDorsiflexor) : options.choices;
    for (const ModelChoice& choice : choices) {
        SweepOptions so = options.sweep;
        so.stiffnessFractions.clear();
        so.stiffnessRotational = grid;
        so.compensation = choice.compensation;
        so.metabolics = choice.metabolics;
        const SweepResult r = runSweep(model, params, strides, so);
        v.curves.push_back(curveOf(r, choice, grid));
        v.meanMomentArm = r.meanMomentArm;
        v.tendonStiffness = r.tendonStiffness;
        for (const std::string& w : r.warnings)
            if (std::find(v.warnings.begin(), v.warnings.end(), w) == v.warnings.end())
                v.warnings.push_back(w);
    }
    addRows(v, grid);
    return v;
}

bool measuredWholeBodyRange(const std::vector<Experiment>& experiments, double& low, double& high) {
    bool any = false;
    for (const Experiment& e : experiments)
        for (const Condition& c : e.conditions)
            for (const Outcome& o : c.outcomes) {
                if (o.quantity != kWholeBodyChange) continue;
                const double s = o.spread.present ? o.spread.value : 0;
                low = any ? std::min(low, o.value.value - s) : o.value.value - s;
                high = any ? std::max(high, o.value.value + s) : o.value.value + s;
                any = true;
            }
    return any;
}

}  // namespace exotendon
