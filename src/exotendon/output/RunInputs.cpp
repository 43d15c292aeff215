#include "exotendon/output/RunInputs.h"

#include <functional>

#include "exotendon/core/Units.h"
#include "exotendon/output/JsonRecords.h"

namespace exotendon {

namespace {
using Json = nlohmann::ordered_json;

/// One key of the record: its name, its value and the commands that write it.
struct InputKey {
    const char* name;
    std::function<Json(const RunInputs&)> value;
    std::vector<RunKind> kinds;
    bool optional = false;  ///< left out of the record where its value is null
};

constexpr RunKind S = RunKind::Sweep, D = RunKind::Design, F = RunKind::Forward,
                  C = RunKind::Calibrate, U = RunKind::Uncertainty;

/// `text`, or null (a key left out of the record) when empty
Json textOrNull(const std::string& text) { return text.empty() ? Json(nullptr) : Json(text); }

/// The record's keys in the order they are written (uncertainty.json keeps this order; the
/// other records sort their keys).
const std::vector<InputKey>& inputKeys() {
    static const std::vector<InputKey> keys = {
        {"description", [](const RunInputs& in) { return Json(in.description); }, {S, D, F, C, U}},
        {"files", [](const RunInputs& in) { return Json(in.files); }, {S, D, F, C, U}},
        {"model_file", [](const RunInputs& in) { return Json(in.modelFile); }, {S, D, F, C, U}},
        {"uncertainty_file", [](const RunInputs& in) { return Json(in.specFile); }, {U}},
        {"command", [](const RunInputs& in) { return Json(in.command); }, {S, D, F, C, U}},
        {"stiffness_fractions", [](const RunInputs& in) { return Json(in.kFractions); }, {U}},
        {"heel_strikes_s", [](const RunInputs& in) { return Json(in.heelStrikes); }, {S, D, F, C}},
        {"moment_scale", [](const RunInputs& in) { return Json(in.momentScale); }, {S, D, F}},
        {"speed_m_per_s",
         [](const RunInputs& in) { return in.speed > 0 ? Json(in.speed) : Json(nullptr); },
         {S, D}},
        {"prominence_threshold_deg",
         [](const RunInputs& in) { return Json(units::toDegrees(in.prominenceThreshold)); },
         {S, D}},
        {"engage", [](const RunInputs& in) { return Json(in.engage); }, {S}},
        {"disengage", [](const RunInputs& in) { return Json(in.disengage); }, {S}},
        {"resample", [](const RunInputs& in) { return Json(in.resample); }, {S, D, F, C}},
        {"activation", [](const RunInputs& in) { return Json(in.activation); }, {F}},
        {"fascicle_file", [](const RunInputs& in) { return Json(in.fascicleFile); }, {C}},
        {"fascicle_column", [](const RunInputs& in) { return Json(in.fascicleColumn); }, {C}},
        {"fascicle_normalized",
         [](const RunInputs& in) { return Json(in.fascicleNormalized); },
         {C}},
        // the split triceps (§13.2): written only with it
        {"triceps", [](const RunInputs& in) { return textOrNull(in.triceps); }, {U}, true},
        {"knee_compensation",
         [](const RunInputs& in) { return textOrNull(in.kneeCompensation); },
         {U},
         true},
        {"triceps_file", [](const RunInputs& in) { return textOrNull(in.tricepsFile); }, {U}, true},
    };
    return keys;
}

bool writtenBy(const InputKey& key, RunKind kind) {
    for (RunKind k : key.kinds)
        if (k == kind) return true;
    return false;
}
}  // namespace

nlohmann::ordered_json runInputsJson(const RunInputs& inputs, RunKind kind,
                                     const nlohmann::ordered_json& modelKeys) {
    Json j = Json::object();
    for (const InputKey& key : inputKeys()) {
        if (!writtenBy(key, kind)) continue;
        Json value = key.value(inputs);
        if (key.optional && value.is_null()) continue;
        j[key.name] = std::move(value);
        if (std::string(key.name) == "model_file")
            for (const auto& item : modelKeys.items()) j[item.key()] = item.value();
    }
    return j;
}

RunInputs readUncertaintyRunInputs(const nlohmann::json& in) {
    RunInputs r;
    r.description = in.value("description", "");
    r.files = in.value("files", std::vector<std::string>());
    r.modelFile = in.value("model_file", "");
    r.specFile = in.value("uncertainty_file", "");
    r.command = in.value("command", "");
    r.kFractions = in.value("stiffness_fractions", std::vector<double>());
    r.triceps = in.value("triceps", "");
    r.kneeCompensation = in.value("knee_compensation", "");
    r.tricepsFile = in.value("triceps_file", "");
    return r;
}

}  // namespace exotendon
