#include "exotendon/io/ModelFile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/io/StrictJson.h"
#include "exotendon/io/Table.h"

namespace exotendon {

namespace {

using Json = nlohmann::ordered_json;

/// What a leaf key holds and which values are valid.
enum class Rule { Positive, Fraction, AboveOne, Text, OptionalText, Format };

struct Leaf {
    const char* key;  ///< dotted key
    Rule rule;
    double& (*number)(ModelParams&);
    std::string& (*text)(ModelParams&);
};

Leaf num(const char* key, Rule rule, double& (*f)(ModelParams&)) { return {key, rule, f, nullptr}; }
Leaf str(const char* key, Rule rule, std::string& (*f)(ModelParams&)) {
    return {key, rule, nullptr, f};
}

/// The keys of the optional dorsiflexor block (§12), in file order.
std::vector<Leaf> dorsiflexorLeaves() {
    using P = ModelParams;
    return {
        str("dorsiflexor.source", Rule::OptionalText,
            [](P& p) -> std::string& { return p.dorsiflexor.source; }),
        num("dorsiflexor.max_isometric_force_N", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.muscle.maxIsometricForce; }),
        num("dorsiflexor.max_shortening_velocity_m_per_s", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.muscle.maxShorteningVelocity; }),
        num("dorsiflexor.optimal_fascicle_length_m", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.muscle.optimalFascicleLength; }),
        num("dorsiflexor.tendon_slack_length_m", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.muscle.tendonSlackLength; }),
        num("dorsiflexor.tendon_stiffness_N_per_m", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.muscle.tendonStiffness; }),
        num("dorsiflexor.metabolics.specific_tension_Pa", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.muscle.metabolics.specificTension; }),
        num("dorsiflexor.metabolics.density_kg_per_m3", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.muscle.metabolics.density; }),
        num("dorsiflexor.metabolics.slow_twitch_fraction", Rule::Fraction,
            [](P& p) -> double& { return p.dorsiflexor.muscle.metabolics.slowTwitchFraction; }),
        num("dorsiflexor.mtu_rest_length_m", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.mtuRestLength; }),
        num("dorsiflexor.insertion_anterior_m", Rule::Positive,
            [](P& p) -> double& { return p.dorsiflexor.insertionAnterior; }),
    };
}

/// Every key of a model file, in file order: the plantarflexor model's, then the dorsiflexor's.
const std::vector<Leaf>& leaves() {
    using P = ModelParams;
    static const std::vector<Leaf> all = [] {
        std::vector<Leaf> keys = {
            {"format", Rule::Format, nullptr, nullptr},
            str("name", Rule::Text, [](P& p) -> std::string& { return p.name; }),
            str("description", Rule::OptionalText,
                [](P& p) -> std::string& { return p.description; }),
            num("body.mass_kg", Rule::Positive, [](P& p) -> double& { return p.body.mass; }),
            num("body.height_m", Rule::Positive, [](P& p) -> double& { return p.body.height; }),
            num("body.shank_length_m", Rule::Positive,
                [](P& p) -> double& { return p.body.shankLength; }),
            str("body.anthropometry_source", Rule::OptionalText,
                [](P& p) -> std::string& { return p.body.anthropometrySource; }),
            num("body.shank_mass_fraction", Rule::Fraction,
                [](P& p) -> double& { return p.body.shankMassFraction; }),
            num("body.shank_com_fraction_from_knee", Rule::Fraction,
                [](P& p) -> double& { return p.body.shankComFraction; }),
            num("body.shank_gyration_fraction", Rule::Fraction,
                [](P& p) -> double& { return p.body.shankGyrationFraction; }),
            num("body.foot_mass_fraction", Rule::Fraction,
                [](P& p) -> double& { return p.body.footMassFraction; }),
            num("body.foot_length_fraction_of_height", Rule::Fraction,
                [](P& p) -> double& { return p.body.footLengthFraction; }),
            num("body.foot_com_fraction_from_ankle", Rule::Fraction,
                [](P& p) -> double& { return p.body.footComFraction; }),
            num("body.foot_gyration_fraction", Rule::Fraction,
                [](P& p) -> double& { return p.body.footGyrationFraction; }),
            num("muscle.max_isometric_force_N", Rule::Positive,
                [](P& p) -> double& { return p.muscle.maxIsometricForce; }),
            num("muscle.max_shortening_velocity_m_per_s", Rule::Positive,
                [](P& p) -> double& { return p.muscle.maxShorteningVelocity; }),
            num("muscle.optimal_fascicle_length_m", Rule::Positive,
                [](P& p) -> double& { return p.muscle.optimalFascicleLength; }),
            num("muscle.tendon_slack_length_m", Rule::Positive,
                [](P& p) -> double& { return p.muscle.tendonSlackLength; }),
            num("muscle.tendon_stiffness_N_per_m", Rule::Positive,
                [](P& p) -> double& { return p.muscle.tendonStiffness; }),
            str("muscle.curves.set", Rule::Text,
                [](P& p) -> std::string& { return p.muscle.curves.curveSet; }),
            num("muscle.curves.force_length_width", Rule::Positive,
                [](P& p) -> double& { return p.muscle.curves.flWidth; }),
            num("muscle.curves.force_length_residual", Rule::Fraction,
                [](P& p) -> double& { return p.muscle.curves.flResidual; }),
            num("muscle.curves.force_velocity_K", Rule::Positive,
                [](P& p) -> double& { return p.muscle.curves.fvShapeK; }),
            num("muscle.curves.force_velocity_eccentric_N", Rule::AboveOne,
                [](P& p) -> double& { return p.muscle.curves.fvEccentricN; }),
            num("muscle.curves.force_velocity_eccentric_slope", Rule::Positive,
                [](P& p) -> double& { return p.muscle.curves.fvEccentricSlope; }),
            num("muscle.metabolics.specific_tension_Pa", Rule::Positive,
                [](P& p) -> double& { return p.muscle.metabolics.specificTension; }),
            num("muscle.metabolics.density_kg_per_m3", Rule::Positive,
                [](P& p) -> double& { return p.muscle.metabolics.density; }),
            num("muscle.metabolics.slow_twitch_fraction", Rule::Fraction,
                [](P& p) -> double& { return p.muscle.metabolics.slowTwitchFraction; }),
            num("geometry.mtu_rest_length_m", Rule::Positive,
                [](P& p) -> double& { return p.geometry.mtuRestLength; }),
            num("geometry.insertion_posterior_m", Rule::Positive,
                [](P& p) -> double& { return p.geometry.insertionPosterior; }),
        };
        for (Leaf& leaf : dorsiflexorLeaves()) keys.push_back(std::move(leaf));
        return keys;
    }();
    return all;
}

/// Blocks a file may omit as a whole (all their keys then absent): `muscle.metabolics` (the
/// defaults of MetabolicParams apply), `dorsiflexor` (no dorsiflexor; its `metabolics` block
/// may be omitted on its own too).
const std::vector<std::string> kOptionalBlocks = {"muscle.metabolics", "dorsiflexor",
                                                  "dorsiflexor.metabolics"};

/// true if `key` lies in an optional block that `root` does not have
bool inAbsentBlock(const Json& root, const std::string& key, const std::string& file);

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
    return out;
}

/// "a.b.c" -> JSON pointer "/a/b/c"
Json::json_pointer pointer(const std::string& dotted) {
    std::string p = "/" + dotted;
    std::replace(p.begin(), p.end(), '.', '/');
    return Json::json_pointer(p);
}

/// true if `dotted` is a leaf key or an object on the way to one
bool isKnown(const std::string& dotted) {
    for (const Leaf& leaf : leaves()) {
        const std::string key = leaf.key;
        if (key == dotted || key.rfind(dotted + ".", 0) == 0) return true;
    }
    return false;
}

/// Collects the dotted keys under `object` (prefix `prefix`) that no Leaf expects.
void findUnknown(const Json& object, const std::string& prefix, std::vector<std::string>& out) {
    for (const auto& item : object.items()) {
        const std::string key = prefix.empty() ? item.key() : prefix + "." + item.key();
        if (!isKnown(key)) {
            out.push_back(key);
        } else if (item.value().is_object()) {
            findUnknown(item.value(), key, out);
        }
    }
}

/// The keys a Leaf expects directly under `prefix` (for the unknown-key message).
std::vector<std::string> expectedKeys(const std::string& prefix) {
    std::vector<std::string> keys;
    for (const Leaf& leaf : leaves()) {
        std::string key = leaf.key;
        if (!prefix.empty()) {
            if (key.rfind(prefix + ".", 0) != 0) continue;
            key = key.substr(prefix.size() + 1);
        }
        key = key.substr(0, key.find('.'));
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
    return keys;
}

/// The value at `dotted`, nullptr if absent; throws if a parent is not an object.
const Json* lookup(const Json& root, const std::string& dotted, const std::string& file) {
    const Json* node = &root;
    std::size_t begin = 0;
    while (true) {
        const std::size_t dot = dotted.find('.', begin);
        const std::string name = dotted.substr(begin, dot - begin);
        if (!node->is_object()) {
            throw ParameterError(dotted.substr(0, begin - 1),
                                 std::string("expected an object, got ") + node->type_name(), file);
        }
        const auto it = node->find(name);
        if (it == node->end()) return nullptr;
        node = &*it;
        if (dot == std::string::npos) return node;
        begin = dot + 1;
    }
}

// the numeric rules are core's (checkParameter), the others this reader's
void checkNumber(const std::string& key, Rule rule, double v, const std::string& file) {
    checkParameter(key, v,
                   rule == Rule::Fraction   ? ParameterRule::Fraction
                   : rule == Rule::AboveOne ? ParameterRule::AboveOne
                                            : ParameterRule::Positive,
                   file);
    checkPlausible(key, v, file);  // a unit slip (kN for N, N/mm for N/m, cm for m)
}

std::string describe(const Json& value) {
    std::string text = value.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return std::string(value.type_name()) + " " + text;
}

bool inAbsentBlock(const Json& root, const std::string& key, const std::string& file) {
    for (const std::string& block : kOptionalBlocks)
        if (key.rfind(block + ".", 0) == 0 && !lookup(root, block, file)) return true;
    return false;
}

/// The dorsiflexor's relations (§12): its path fits on the shank and holds its unit.
void checkDorsiflexor(const ModelParams& p, const std::string& file) {
    const DorsiflexorParams& df = p.dorsiflexor;
    const double rest = df.mtuRestLength;
    const std::string vsRest = " must be < dorsiflexor.mtu_rest_length_m = " + formatNumber(rest);
    if (!(df.insertionAnterior < rest))
        throw ParameterError("dorsiflexor.insertion_anterior_m",
                             formatNumber(df.insertionAnterior) + vsRest, file);
    if (!(df.muscle.optimalFascicleLength < rest))
        throw ParameterError("dorsiflexor.optimal_fascicle_length_m",
                             formatNumber(df.muscle.optimalFascicleLength) + vsRest, file);
    if (!(df.muscle.tendonSlackLength < rest))
        throw ParameterError("dorsiflexor.tendon_slack_length_m",
                             formatNumber(df.muscle.tendonSlackLength) + vsRest, file);
    if (!(df.originHeight() <= p.body.shankLength))
        throw ParameterError("dorsiflexor.mtu_rest_length_m",
                             "puts the dorsiflexor's origin at h = sqrt(L_DF0^2 - d_DF^2) = " +
                                 formatNumber(df.originHeight()) +
                                 " m above the ankle, beyond the knee (body.shank_length_m = " +
                                 formatNumber(p.body.shankLength) + ")",
                             file);
    const double unloaded = rest - df.muscle.tendonSlackLength;
    const double lce0 = df.muscle.optimalFascicleLength;
    if (!(unloaded >= 0.5 * lce0 && unloaded <= 1.5 * lce0))
        throw ParameterError(
            "dorsiflexor.tendon_slack_length_m",
            "leaves an unloaded fascicle length at theta = 0 of L_DF0 - L_SEE0 = " +
                formatNumber(unloaded) + " m, outside [0.5, 1.5] L_CE0 = [" +
                formatNumber(0.5 * lce0) + ", " + formatNumber(1.5 * lce0) + "] m",
            file);
}

/// Relations between parameters (the key named is the one to fix).
void checkRelations(const ModelParams& p, const std::string& file) {
    if (p.hasDorsiflexor) checkDorsiflexor(p, file);
    const double mtu = p.geometry.mtuRestLength;
    const std::string vsMtu = " must be < geometry.mtu_rest_length_m = " + formatNumber(mtu);
    checkCurveSet(p.muscle.curves.curveSet, file);
    if (!(p.body.shankLength < p.body.height)) {
        throw ParameterError("body.shank_length_m",
                             formatNumber(p.body.shankLength) +
                                 " must be < body.height_m = " + formatNumber(p.body.height),
                             file);
    }
    if (!(p.geometry.insertionPosterior < mtu)) {
        throw ParameterError("geometry.insertion_posterior_m",
                             formatNumber(p.geometry.insertionPosterior) + vsMtu, file);
    }
    if (!(p.muscle.optimalFascicleLength < mtu)) {
        throw ParameterError("muscle.optimal_fascicle_length_m",
                             formatNumber(p.muscle.optimalFascicleLength) + vsMtu, file);
    }
    if (!(p.muscle.tendonSlackLength < mtu)) {
        throw ParameterError("muscle.tendon_slack_length_m",
                             formatNumber(p.muscle.tendonSlackLength) + vsMtu, file);
    }
    // §2: L_SEE0 is a parameter of its own, but the unloaded fascicle length at θ = 0 it
    // implies, L_MTU0 − L_SEE0, must lie within [0.5, 1.5]·L_CE0.
    const double unloaded = mtu - p.muscle.tendonSlackLength;
    const double lce0 = p.muscle.optimalFascicleLength;
    if (!(unloaded >= 0.5 * lce0 && unloaded <= 1.5 * lce0)) {
        throw ParameterError(
            "muscle.tendon_slack_length_m",
            "L_SEE0 = " + formatNumber(p.muscle.tendonSlackLength) +
                " m leaves an unloaded fascicle length at theta = 0 of L_MTU0 - L_SEE0 = " +
                formatNumber(unloaded) + " m = " + formatValue("%.3g", unloaded / lce0) +
                " L_CE0, outside [0.5, 1.5] L_CE0 (§2): L_SEE0 must lie within [" +
                formatNumber(mtu - 1.5 * lce0) + ", " + formatNumber(mtu - 0.5 * lce0) + "] m",
            file);
    }
}

/// Parses JSON, refusing keys given twice in one object (nlohmann keeps the last silently).
Json parseStrict(const std::string& text, const std::string& file) {
    try {
        return parseStrictJson(text, file, [&](const std::string& path) {
            throw ParameterError(path, "given twice", file);
        });
    } catch (const nlohmann::json::exception& e) {
        throw InputError(file, 0, "", std::string("invalid JSON: ") + e.what());
    }
}

}  // namespace

ModelParams parseModelJson(const std::string& text, const std::string& sourceName) {
    const Json root = parseStrict(text, sourceName);
    if (!root.is_object())
        throw InputError(sourceName, 0, "", "a model file must hold a JSON object { ... }");
    const Json* format = lookup(root, "format", sourceName);
    if (!format) throw ParameterError("format", "missing (required)", sourceName);
    if (!format->is_string() || format->get<std::string>() != kModelFormat) {
        throw ParameterError(
            "format",
            "unsupported format " + describe(*format) + "; expected \"" + kModelFormat + "\"",
            sourceName);
    }
    std::vector<std::string> unknown;
    findUnknown(root, "", unknown);
    if (!unknown.empty()) {
        const std::size_t dot = unknown.front().rfind('.');
        const std::string parent = dot == std::string::npos ? "" : unknown.front().substr(0, dot);
        throw ParameterError(unknown.front(),
                             "unknown key(s): " + join(unknown) + "; the keys of " +
                                 (parent.empty() ? "the top level" : "'" + parent + "'") +
                                 " are: " + join(expectedKeys(parent)),
                             sourceName);
    }

    ModelParams p{};
    for (const Leaf& leaf : leaves()) {
        if (leaf.rule == Rule::Format) continue;
        if (inAbsentBlock(root, leaf.key, sourceName)) continue;
        const Json* value = lookup(root, leaf.key, sourceName);
        if (!value) {
            if (leaf.rule == Rule::OptionalText) continue;
            throw ParameterError(leaf.key, "missing (required)", sourceName);
        }
        if (leaf.number) {
            if (!value->is_number()) {
                throw ParameterError(leaf.key, "expected a number, got " + describe(*value),
                                     sourceName);
            }
            const double v = value->get<double>();
            checkNumber(leaf.key, leaf.rule, v, sourceName);
            leaf.number(p) = v;
        } else {
            if (!value->is_string()) {
                throw ParameterError(leaf.key, "expected a string, got " + describe(*value),
                                     sourceName);
            }
            leaf.text(p) = value->get<std::string>();
            if (leaf.rule == Rule::Text && leaf.text(p).empty())
                throw ParameterError(leaf.key, "must not be empty", sourceName);
        }
    }
    p.hasDorsiflexor = lookup(root, "dorsiflexor", sourceName) != nullptr;
    if (p.hasDorsiflexor) p.dorsiflexor.muscle.curves = p.muscle.curves;  // §12: the PF's curves
    checkRelations(p, sourceName);
    return p;
}

ModelParams loadModelFile(const std::string& path) {
    const std::string bytes = detail::readText(path);
    detail::checkTextEncoding(bytes, path);
    const std::vector<std::string> lines = detail::splitLines(bytes);
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return parseModelJson(text, path);
}

std::string modelToJson(const ModelParams& params) {
    ModelParams p = params;  // the accessors take a non-const reference
    Json root = Json::object();
    for (const Leaf& leaf : leaves()) {
        if (!p.hasDorsiflexor && std::string(leaf.key).rfind("dorsiflexor.", 0) == 0) continue;
        if (leaf.rule == Rule::Format) {
            root[pointer(leaf.key)] = kModelFormat;
        } else if (leaf.number) {
            root[pointer(leaf.key)] = leaf.number(p);
        } else if (leaf.rule != Rule::OptionalText || !leaf.text(p).empty()) {
            root[pointer(leaf.key)] = leaf.text(p);
        }
    }
    return root.dump(2) + "\n";
}

void validateModel(const ModelParams& params, const std::string& source) {
    ModelParams p = params;
    for (const Leaf& leaf : leaves())
        if (leaf.number) checkNumber(leaf.key, leaf.rule, leaf.number(p), source);
    checkRelations(p, source);
}

double& modelNumber(ModelParams& params, const std::string& key) {
    std::string numeric;
    for (const Leaf& leaf : leaves()) {
        if (!leaf.number) continue;
        if (key == leaf.key) return leaf.number(params);
        numeric += (numeric.empty() ? "" : ", ") + std::string(leaf.key);
    }
    throw ParameterError(key, "not a numeric parameter of the model file; one of " + numeric);
}

void saveModelFile(const std::string& path, const ModelParams& params) {
    ModelParams p = params;
    for (const Leaf& leaf : leaves()) {
        if (!p.hasDorsiflexor && std::string(leaf.key).rfind("dorsiflexor.", 0) == 0) continue;
        if (leaf.number && !std::isfinite(leaf.number(p))) {
            throw ParameterError(leaf.key,
                                 "is " + formatNumber(leaf.number(p)) + "; refusing to save", path);
        }
    }
    const std::string text = modelToJson(params);
    parseModelJson(text, path);  // validate: never write a file that would not load
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        throw InputError(path, 0, "",
                         std::string("cannot open file for writing: ") + std::strerror(errno));
    }
    out << text;
    out.close();
    if (!out) throw InputError(path, 0, "", "write failed (disk full?)");
}

}  // namespace exotendon
