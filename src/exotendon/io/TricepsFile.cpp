#include "exotendon/io/TricepsFile.h"

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/io/StrictJson.h"
#include "exotendon/io/Table.h"

namespace exotendon {

namespace {

using Json = nlohmann::ordered_json;

enum class Rule { Positive, Fraction, Finite, Pennation };

/// One numeric key of the file and where its value goes; `knee` keys belong to the optional
/// `knee_flexor` and `knee_extensor` blocks (both or neither).
struct Key {
    std::string name;
    Rule rule;
    std::function<double&(TricepsParams&)> value;
    bool knee = false;
};

using MuscleOf = std::function<MuscleParams&(TricepsParams&)>;
using ValueOf = std::function<double&(TricepsParams&)>;

/// The keys of one unit's muscle (`unit` = "soleus", "gastrocnemius", "knee_flexor", ...).
void addMuscleKeys(std::vector<Key>& keys, const std::string& unit, const MuscleOf& muscle,
                   const ValueOf& pennation, bool knee) {
    using T = TricepsParams;
    auto m = [muscle](double MuscleParams::*member) {
        return [muscle, member](T& t) -> double& { return muscle(t).*member; };
    };
    auto meta = [muscle](double MetabolicParams::*member) {
        return [muscle, member](T& t) -> double& { return muscle(t).metabolics.*member; };
    };
    auto add = [&](const char* leaf, Rule rule, ValueOf value) {
        keys.push_back({unit + "." + leaf, rule, std::move(value), knee});
    };
    add("max_isometric_force_N", Rule::Positive, m(&MuscleParams::maxIsometricForce));
    add("max_shortening_velocity_m_per_s", Rule::Positive, m(&MuscleParams::maxShorteningVelocity));
    add("optimal_fascicle_length_m", Rule::Positive, m(&MuscleParams::optimalFascicleLength));
    add("tendon_slack_length_m", Rule::Positive, m(&MuscleParams::tendonSlackLength));
    add("tendon_stiffness_N_per_m", Rule::Positive, m(&MuscleParams::tendonStiffness));
    add("pennation_at_optimal_rad", Rule::Pennation, pennation);
    add("metabolics.specific_tension_Pa", Rule::Positive, meta(&MetabolicParams::specificTension));
    add("metabolics.density_kg_per_m3", Rule::Positive, meta(&MetabolicParams::density));
    add("metabolics.slow_twitch_fraction", Rule::Fraction,
        meta(&MetabolicParams::slowTwitchFraction));
}

/// The keys of a knee muscle of §13.3 (`unit` = "knee_flexor" or "knee_extensor").
void addKneeKeys(std::vector<Key>& keys, const std::string& unit,
                 KneeMuscleParams TricepsParams::*knee) {
    using T = TricepsParams;
    addMuscleKeys(
        keys, unit, [knee](T& t) -> MuscleParams& { return (t.*knee).muscle; },
        [knee](T& t) -> double& { return (t.*knee).pennation; }, true);
    keys.push_back({unit + ".knee_moment_arm_m", Rule::Positive,
                    [knee](T& t) -> double& { return (t.*knee).momentArm; }, true});
    keys.push_back({unit + ".mtu_length_at_extension_m", Rule::Positive,
                    [knee](T& t) -> double& { return (t.*knee).lengthAtExtension; }, true});
}

/// Every numeric key, in file order.
const std::vector<Key>& keys() {
    using T = TricepsParams;
    static const std::vector<Key> all = [] {
        std::vector<Key> k;
        addMuscleKeys(
            k, "soleus", [](T& t) -> MuscleParams& { return t.soleus; },
            [](T& t) -> double& { return t.soleusPennation; }, false);
        k.push_back({"soleus.mtu_rest_length_m", Rule::Positive,
                     [](T& t) -> double& { return t.soleusPath.mtuRestLength; }});
        addMuscleKeys(
            k, "gastrocnemius", [](T& t) -> MuscleParams& { return t.gastrocnemius; },
            [](T& t) -> double& { return t.gastrocnemiusPennation; }, false);
        k.push_back({"gastrocnemius.origin_anterior_of_knee_m", Rule::Finite,
                     [](T& t) -> double& { return t.gastrocnemiusPath.origin.x; }});
        k.push_back({"gastrocnemius.origin_above_knee_m", Rule::Finite,
                     [](T& t) -> double& { return t.gastrocnemiusPath.origin.y; }});
        k.push_back({"gastrocnemius.condyle_centre_anterior_of_knee_m", Rule::Finite,
                     [](T& t) -> double& { return t.gastrocnemiusPath.wrapCentre.x; }});
        k.push_back({"gastrocnemius.condyle_centre_above_knee_m", Rule::Finite,
                     [](T& t) -> double& { return t.gastrocnemiusPath.wrapCentre.y; }});
        k.push_back({"gastrocnemius.condyle_radius_m", Rule::Positive,
                     [](T& t) -> double& { return t.gastrocnemiusPath.wrapRadius; }});
        addKneeKeys(k, "knee_flexor", &T::kneeFlexor);
        addKneeKeys(k, "knee_extensor", &T::kneeExtensor);
        return k;
    }();
    return all;
}

const char* const kTextKeys[] = {"format", "name", "source"};

void checkRule(const Key& key, double v, const std::string& file) {
    const std::string text = formatNumber(v);
    if (!std::isfinite(v)) throw ParameterError(key.name, "must be finite", file);
    if (key.rule == Rule::Positive && !(v > 0))
        throw ParameterError(key.name, "is " + text + "; expected > 0", file);
    if (key.rule == Rule::Fraction && !(v > 0 && v < 1))
        throw ParameterError(key.name, "is " + text + "; expected in (0, 1)", file);
    if (key.rule == Rule::Pennation && !(v >= 0 && v < M_PI / 2))
        throw ParameterError(key.name, "is " + text + "; expected in [0, pi/2) rad", file);
}

/// Dotted names of every leaf under `node`.
void collectLeaves(const Json& node, const std::string& prefix, std::vector<std::string>& out) {
    for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
        if (it->is_object())
            collectLeaves(*it, key, out);
        else
            out.push_back(key);
    }
}

bool isKnownKey(const std::string& dotted) {
    for (const char* text : kTextKeys)
        if (dotted == text) return true;
    for (const Key& key : keys())
        if (dotted == key.name) return true;
    return false;
}

Json parseRoot(const std::string& text, const std::string& file) {
    Json root = parseStrictJson(text, file, [&](const std::string& path) {
        throw ParameterError(path, "given twice", file);
    });
    if (!root.is_object()) throw ParameterError("format", "the file is not a JSON object", file);
    std::vector<std::string> leaves;
    collectLeaves(root, "", leaves);
    for (const std::string& leaf : leaves)
        if (!isKnownKey(leaf)) throw ParameterError(leaf, "unknown key", file);
    for (const char* key : kTextKeys) {
        if (!root.contains(key) || !root[key].is_string() || root[key].get<std::string>().empty())
            throw ParameterError(key, "missing or not a non-empty string", file);
    }
    if (root["format"] != kTricepsFormat)
        throw ParameterError("format", std::string("expected \"") + kTricepsFormat + "\"", file);
    return root;
}

/// §2's rule for the lumped unit, asked of each unit at the neutral posture.
void checkUnloadedFascicle(const char* key, const MuscleParams& m, double neutralLength,
                           const std::string& file) {
    const double ratio = (neutralLength - m.tendonSlackLength) / m.optimalFascicleLength;
    if (!(ratio >= 0.5 && ratio <= 1.5))
        throw ParameterError(key,
                             "the unloaded fascicle at the neutral posture is " +
                                 formatValue("%.3g", ratio) +
                                 " L_CE0; expected in [0.5, 1.5] L_CE0",
                             file);
}

/// The relations between the values of `t` (each value's own rule checked already).
void validateTricepsRelations(const TricepsParams& t, const std::string& sourceName) {
    if (!(t.soleusPath.mtuRestLength > t.soleusPath.insertionPosterior))
        throw ParameterError("soleus.mtu_rest_length_m",
                             "must exceed the insertion's distance from the ankle, " +
                                 formatNumber(t.soleusPath.insertionPosterior) + " m",
                             sourceName);
    checkUnloadedFascicle("soleus.tendon_slack_length_m", t.soleus, t.soleusPath.mtuRestLength,
                          sourceName);
    const double gasNeutral = gastrocnemiusGeometry(t.gastrocnemiusPath, 0, 0).length;
    checkUnloadedFascicle("gastrocnemius.tendon_slack_length_m", t.gastrocnemius, gasNeutral,
                          sourceName);
    if (t.hasKneeMuscles) {
        checkUnloadedFascicle("knee_flexor.tendon_slack_length_m", t.kneeFlexor.muscle,
                              t.kneeFlexor.lengthAtExtension, sourceName);
        checkUnloadedFascicle("knee_extensor.tendon_slack_length_m", t.kneeExtensor.muscle,
                              t.kneeExtensor.lengthAtExtension, sourceName);
    }
}

/// The key named `name` (knee keys only where `t` has the knee muscles), or nullptr.
const Key* findKey(const std::string& name, const TricepsParams* t) {
    for (const Key& key : keys())
        if (key.name == name && (!t || !key.knee || t->hasKneeMuscles)) return &key;
    return nullptr;
}

}  // namespace

bool isTricepsKey(const std::string& key) { return findKey(key, nullptr) != nullptr; }

double& tricepsNumber(TricepsParams& t, const std::string& key) {
    const Key* k = findKey(key, &t);
    if (!k)
        throw ParameterError(key,
                             isTricepsKey(key) ? "the triceps file has no knee_flexor and "
                                                 "knee_extensor blocks"
                                               : "not a numeric key of a triceps file",
                             t.name);
    return k->value(t);
}

void validateTriceps(const TricepsParams& t, const std::string& sourceName) {
    TricepsParams copy = t;  // the key table reads through a non-const reference
    for (const Key& key : keys())
        if (!key.knee || t.hasKneeMuscles) checkRule(key, key.value(copy), sourceName);
    validateTricepsRelations(t, sourceName);
}

TricepsParams parseTricepsJson(const std::string& text, const std::string& sourceName,
                               const ModelParams& model) {
    const Json root = parseRoot(text, sourceName);
    TricepsParams t{};
    t.name = root["name"].get<std::string>();
    t.source = root["source"].get<std::string>();
    t.hasKneeMuscles = root.contains("knee_flexor") || root.contains("knee_extensor");
    for (const Key& key : keys()) {
        if (key.knee && !t.hasKneeMuscles) continue;
        std::string pointer = "/" + key.name;
        for (char& c : pointer)
            if (c == '.') c = '/';
        const Json::json_pointer where(pointer);
        if (!root.contains(where)) throw ParameterError(key.name, "missing (required)", sourceName);
        if (!root[where].is_number())
            throw ParameterError(key.name, "expected a number", sourceName);
        const double v = root[where].get<double>();
        checkRule(key, v, sourceName);
        key.value(t) = v;
    }
    t.soleus.curves = t.gastrocnemius.curves = model.muscle.curves;  // §4: the lumped unit's
    if (t.hasKneeMuscles)
        t.kneeFlexor.muscle.curves = t.kneeExtensor.muscle.curves = model.muscle.curves;
    t.soleusPath.insertionPosterior = model.geometry.insertionPosterior;
    t.gastrocnemiusPath.insertionPosterior = model.geometry.insertionPosterior;
    t.gastrocnemiusPath.kneeHeight = model.body.shankLength;
    validateTricepsRelations(t, sourceName);
    return t;
}

TricepsParams loadTricepsFile(const std::string& path, const ModelParams& model) {
    const std::string bytes = detail::readText(path);
    detail::checkTextEncoding(bytes, path);
    std::string text;
    for (const std::string& line : detail::splitLines(bytes)) text += line + "\n";
    return parseTricepsJson(text, path, model);
}

}  // namespace exotendon
