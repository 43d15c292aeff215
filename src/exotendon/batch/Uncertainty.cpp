#include "exotendon/batch/Uncertainty.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>

#include "exotendon/batch/Population.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Parallel.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/StrictJson.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/output/JsonRecords.h"
#include "exotendon/output/OutputFiles.h"
#include "exotendon/output/RunInputs.h"

namespace exotendon {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "exotendon-uncertainty-1";
constexpr std::size_t kMaxSweeps = 100000000;

[[noreturn]] void bad(const std::string& source, const std::string& key, const std::string& why) {
    throw InputError(source, 0, key, why);
}

void onlyKeys(const Json& j, const std::set<std::string>& allowed, const std::string& source,
              const std::string& where) {
    for (const auto& item : j.items())
        if (!allowed.count(item.key())) {
            std::string list;
            for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
            bad(source, where + item.key(), "unknown key; expected " + list);
        }
}

double numberAt(const Json& j, const std::string& key, const std::string& source,
                const std::string& where) {
    if (!j.contains(key)) bad(source, where + key, "missing");
    if (!j[key].is_number() || !std::isfinite(j[key].get<double>()))
        bad(source, where + key, "expected a finite number, got " + j[key].dump());
    return j[key].get<double>();
}

std::size_t countAt(const Json& j, const std::string& key, std::size_t fallback,
                    const std::string& source, const std::string& where, std::size_t max) {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_number_unsigned() || j[key].get<std::uint64_t>() > max)
        bad(source, where + key,
            "expected a whole number 0 … " + std::to_string(max) + ", got " + j[key].dump());
    return j[key].get<std::size_t>();
}

Distribution distribution(const Json& j, const std::string& source, const std::string& where) {
    if (!j.is_object()) bad(source, where, "expected an object with a distribution");
    if (!j.contains("distribution") || !j["distribution"].is_string())
        bad(source, where + ".distribution", "missing: uniform, normal or lognormal");
    const std::string kind = j["distribution"].get<std::string>();
    const std::string w = where + ".";
    Distribution d;
    if (kind == "uniform") {
        onlyKeys(j, {"distribution", "min", "max"}, source, w);
        d.a = d.min = numberAt(j, "min", source, w);
        d.b = d.max = numberAt(j, "max", source, w);
    } else if (kind == "normal") {
        onlyKeys(j, {"distribution", "mean", "sd", "min", "max"}, source, w);
        d.kind = Distribution::Kind::Normal;
        d.a = numberAt(j, "mean", source, w);
        d.b = numberAt(j, "sd", source, w);
        if (!(d.b > 0)) bad(source, w + "sd", "must be > 0");
    } else if (kind == "lognormal") {
        onlyKeys(j, {"distribution", "median", "gsd", "min", "max"}, source, w);
        d.kind = Distribution::Kind::LogNormal;
        d.a = numberAt(j, "median", source, w);
        d.b = numberAt(j, "gsd", source, w);
        d.min = 0;
        if (!(d.a > 0)) bad(source, w + "median", "must be > 0");
        if (!(d.b > 1)) bad(source, w + "gsd", "the geometric SD must be > 1");
    } else {
        bad(source, w + "distribution", "'" + kind + "' is not uniform, normal or lognormal");
    }
    if (kind != "uniform") {
        if (j.contains("min")) d.min = numberAt(j, "min", source, w);
        if (j.contains("max")) d.max = numberAt(j, "max", source, w);
        if (kind == "lognormal" && d.min < 0) bad(source, w + "min", "must be >= 0 (log-normal)");
    }
    if (!(d.min < d.max)) bad(source, w + "max", "must be > min");
    // the truncated range must hold probability
    if (d.kind != Distribution::Kind::Uniform && !(d.quantile(0.75) > d.quantile(0.25)))
        bad(source, w + "min", "[min, max] lies too far in the tails of the distribution");
    return d;
}

}  // namespace

UncertaintySpec parseUncertaintySpec(const std::string& text, const std::string& source,
                                     const ModelParams& base) {
    // a key given twice is refused, as in the model and design files (nlohmann keeps the last)
    const Json j = parseStrictJson(text, source, [&](const std::string& path) {
        bad(source, path, "given twice; each key once");
    });
    if (!j.is_object()) bad(source, "", "not a JSON object");
    onlyKeys(j, {"format", "seed", "draws", "sobol", "parameters", "description"}, source, "");
    if (!j.contains("format") || j["format"] != kFormat)
        bad(source, "format", std::string("missing or not \"") + kFormat + "\"");
    UncertaintySpec s;
    s.source = source;
    s.seed = countAt(j, "seed", 0, source, "", 9007199254740992ull);
    s.draws = countAt(j, "draws", 0, source, "", 10000000);
    if (j.contains("sobol")) {
        const Json& so = j["sobol"];
        if (!so.is_object()) bad(source, "sobol", "expected an object");
        onlyKeys(so, {"base_samples", "bootstrap", "confidence"}, source, "sobol.");
        s.sobolSamples = countAt(so, "base_samples", 0, source, "sobol.", 1000000);
        s.bootstrap = countAt(so, "bootstrap", 200, source, "sobol.", 100000);
        if (so.contains("confidence")) {
            s.confidence = numberAt(so, "confidence", source, "sobol.");
            if (!(s.confidence > 0 && s.confidence < 1))
                bad(source, "sobol.confidence", "must be in (0, 1), e.g. 0.95");
        }
        if (s.sobolSamples == 1) bad(source, "sobol.base_samples", "must be 0 or at least 2");
    }
    if (!j.contains("parameters") || !j["parameters"].is_object() || j["parameters"].empty())
        bad(source, "parameters", "missing: at least one model parameter with a distribution");
    for (const auto& item : j["parameters"].items()) {
        const Distribution d = distribution(item.value(), source, "parameters." + item.key());
        if (isTricepsKey(item.key())) {  // its range: checkTricepsRanges, with the triceps file
            s.parameters.emplace_back(item.key(), d);
            continue;
        }
        ModelParams p = base;
        modelNumber(p, item.key());  // a numeric key of the model file
        for (double end : {d.quantile(1e-12), d.quantile(1 - 1e-12)}) {
            modelNumber(p, item.key()) = end;
            try {
                validateModel(p, source);
            } catch (const ParameterError& e) {
                bad(source, "parameters." + item.key(),
                    "the range reaches " + formatNumber(end) + ", which the model refuses (" +
                        e.what() + "); give min and max within the parameter's valid range");
            }
        }
        s.parameters.emplace_back(item.key(), d);
    }
    const std::size_t d = s.parameters.size();
    if (s.draws + s.sobolSamples * (d + 2) > kMaxSweeps)
        bad(source, "draws", "more than " + std::to_string(kMaxSweeps) + " sweeps in all");
    if (s.draws == 0 && s.sobolSamples == 0)
        bad(source, "draws", "0 draws and no Sobol' design: nothing to do");
    return s;
}

UncertaintySpec readUncertaintySpec(const std::string& path, const ModelParams& base) {
    return parseUncertaintySpec(detail::readText(path), path, base);
}

void checkTricepsRanges(const UncertaintySpec& spec, const TricepsParams& triceps) {
    for (const auto& [key, d] : spec.parameters) {
        if (!isTricepsKey(key)) continue;
        TricepsParams t = triceps;
        tricepsNumber(t, key);  // the file has the key (a knee muscle's only with those blocks)
        for (double end : {d.quantile(1e-12), d.quantile(1 - 1e-12)}) {
            tricepsNumber(t, key) = end;
            try {
                validateTriceps(t, triceps.name);
            } catch (const ParameterError& e) {
                bad(spec.source, "parameters." + key,
                    "the range reaches " + formatNumber(end) +
                        ", which the triceps file's rules "
                        "refuse (" +
                        e.what() + "); give min and max within the parameter's valid range");
            }
        }
    }
}

const std::vector<std::string>& sweetSpotOutputNames() {
    static const std::vector<std::string> names = {"sweet_spot_percent_k_see",
                                                   "sweet_spot_k_rot_Nm_per_rad", "saving_percent"};
    return names;
}

namespace {
/// What the soleus and the gastrocnemius take from the model when the triceps file is read
/// (io/TricepsFile.h): the curves, the insertion, the knee height. A drawn value would not reach
/// them, so under `--triceps split` drawing one is refused.
bool inheritedBySplitUnits(const std::string& key) {
    return key.rfind("muscle.curves.", 0) == 0 || key == "geometry.insertion_posterior_m" ||
           key == "body.shank_length_m";
}
/// A triceps-file key (soleus.…, gastrocnemius.…) drawn with the lumped unit: nothing to act on.
void refuseTricepsKeysWhenLumped(const std::vector<std::string>& keys) {
    for (const std::string& k : keys)
        if (isTricepsKey(k))
            throw SettingError("triceps", "lumped",
                               "the uncertainty file draws " + k +
                                   ", a key of the triceps file, which only {triceps} split reads "
                                   "(docs/batch.md)");
}
void refuseInheritedKeys(const std::vector<std::string>& keys) {
    for (const std::string& k : keys)
        if (inheritedBySplitUnits(k))
            throw SettingError("triceps", "split",
                               "the uncertainty file draws " + k +
                                   ", which the soleus and the gastrocnemius take from the model "
                                   "once, when the triceps file is read; drawing it with split is "
                                   "not built (docs/batch.md)");
}
}  // namespace

SweetSpotModel::SweetSpotModel(const AnkleModel& model, const ModelParams& base,
                               const std::vector<Stride>& strides, const SweepOptions& options,
                               const std::vector<std::string>& keys)
    : model_(model), base_(base), strides_(strides), options_(options), keys_(keys) {
    options_.keepSeries = false;
    // The sweet spot and its saving need neither the other metabolic models nor the dorsiflexor
    // unless one of them prices the cost: then the summaries-only replay serves.
    options_.section12 = !(options_.metabolics == MetabolicModel::MinettiAlexander &&
                           options_.compensation == Compensation::Constant);
    for (const std::string& k : keys_)  // the triceps file's keys leave the skeleton as it is
        muscleOnly_ = muscleOnly_ && (k.rfind("muscle.", 0) == 0 || isTricepsKey(k));
    if (options_.triceps.split)
        refuseInheritedKeys(keys_);
    else
        refuseTricepsKeysWhenLumped(keys_);
    if (muscleOnly_)
        geometry_ = prepareStrideGeometry(model_, strides_, options_.clutch, warnings_);
}

Warnings SweetSpotModel::drawNotes() const {
    std::string lumped;
    for (const std::string& k : keys_)
        if (k.rfind("muscle.", 0) == 0) lumped += (lumped.empty() ? "" : ", ") + k;
    if (!options_.triceps.split || lumped.empty()) return {};
    return {
        "with {triceps} split the drawn muscle parameters (" + lumped +
        ") are the lumped unit's and leave the soleus's and the gastrocnemius's (the triceps "
        "file's) as they are; they act through the lumped replay the split starts from: K_SEE "
        "scales the grid (K_EXO = k_frac K_SEE) and the N m/rad, and C of section 7 (the "
        "lumped W_met(0) per integral of m_PF,MTU) prices W_comp and the constant W_comp,knee; "
        "the units' own are the triceps file's keys (soleus.*, gastrocnemius.*: docs/batch.md)"};
}

ModelParams SweetSpotModel::paramsFor(const std::vector<double>& values) const {
    ModelParams p = base_;
    for (std::size_t i = 0; i < keys_.size(); ++i)
        if (!isTricepsKey(keys_[i])) modelNumber(p, keys_[i]) = values.at(i);
    validateModel(p, "the drawn model");
    return p;
}

TricepsParams SweetSpotModel::tricepsFor(const std::vector<double>& values) const {
    TricepsParams t = options_.triceps.params;
    bool drawn = false;
    for (std::size_t i = 0; i < keys_.size(); ++i)
        if (isTricepsKey(keys_[i])) {
            tricepsNumber(t, keys_[i]) = values.at(i);
            drawn = true;
        }
    if (drawn) validateTriceps(t, "the drawn triceps");
    return t;
}

SweetSpotOutput SweetSpotModel::operator()(const std::vector<double>& values) const {
    const ModelParams p = paramsFor(values);
    SweepOptions options = options_;
    if (options.triceps.split) options.triceps.params = tricepsFor(values);
    SweepResult r;
    if (muscleOnly_) {
        r = runSweep(geometry_, p, options);
    } else {
        const AnkleModel model(p);
        r = runSweep(model, p, strides_, options);
    }
    const double rr = r.meanMomentArm * r.meanMomentArm;
    SweetSpotOutput o;
    o.percentKSee = 100 * r.sweetSpot.refinedKFraction;
    o.nmPerRad = r.sweetSpot.refinedKFraction * r.tendonStiffness * rr;
    o.saving = 100 * (1 - r.sweetSpot.refinedCostRelative);
    o.gridEdge = !r.sweetSpot.atGridEdge ? 0 : r.sweetSpot.gridIndex == 0 ? -1 : 1;
    return o;
}

std::vector<std::vector<double>> uncertaintySweeps(const UncertaintySpec& spec) {
    const std::size_t d = spec.parameters.size();
    auto values = [&](const std::vector<double>& u) {
        std::vector<double> v(d);
        for (std::size_t i = 0; i < d; ++i) v[i] = spec.parameters[i].second.quantile(u[i]);
        return v;
    };
    std::vector<std::vector<double>> rows;
    UniformStream stream(spec.seed);
    for (std::size_t k = 0; k < spec.draws; ++k) {
        std::vector<double> u(d);
        for (double& x : u) x = stream.next();
        rows.push_back(values(u));
    }
    if (spec.sobolSamples > 0)
        for (const auto& u : saltelliDesign(spec.sobolSamples, d, spec.seed + 2).rows())
            rows.push_back(values(u));
    return rows;
}

std::vector<SweetSpotOutput> evaluateSweeps(
    const SweetSpotModel& model, const UncertaintySpec& spec,
    const std::vector<std::vector<double>>& rows, const std::vector<std::size_t>& which,
    std::size_t jobs, const std::function<void(std::size_t, std::size_t)>& progress) {
    const std::size_t d = spec.parameters.size();
    std::vector<SweetSpotOutput> out(which.size());
    std::vector<std::string> errors(which.size());
    std::mutex mutex;
    std::size_t done = 0;
    parallelFor(which.size(), jobs, [&](std::size_t k) {
        const std::size_t i = which[k];
        const std::vector<double>& v = rows.at(i);
        try {
            out[k] = model(v);
        } catch (const std::exception& e) {
            std::string at;
            for (std::size_t p = 0; p < d; ++p)
                at += (p ? ", " : "") + spec.parameters[p].first + " = " + formatNumber(v[p]);
            errors[k] = (i < spec.draws ? "Monte Carlo draw " + std::to_string(i + 1)
                                        : "Sobol' sample " + std::to_string(i - spec.draws + 1)) +
                        " (" + at + "): " + e.what();
        }
        if (progress) {
            std::lock_guard<std::mutex> lock(mutex);
            progress(++done, which.size());
        }
    });
    for (const std::string& e : errors)
        if (!e.empty()) throw NumericalError(e);
    return out;
}

namespace {
GridEdgeCounts countGridEdges(const std::vector<SweetSpotOutput>& outputs, std::size_t draws) {
    GridEdgeCounts c;
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const int edge = outputs[i].gridEdge;
        if (i < draws) {
            ++c.draws;
            c.upper += edge > 0;
            c.lower += edge < 0;
        } else {
            ++c.designSweeps;
            c.designUpper += edge > 0;
        }
    }
    return c;
}

std::string percentText(std::size_t part, std::size_t whole) {
    return formatValue("%.1f", 100.0 * static_cast<double>(part) / static_cast<double>(whole)) +
           " %";
}

Warnings gridEdgeWarnings(const GridEdgeCounts& c) {
    Warnings w;
    if (c.upper > 0)
        w.push_back(
            std::to_string(c.upper) + " of " + std::to_string(c.draws) + " Monte Carlo draws (" +
            percentText(c.upper, c.draws) +
            ") have their sweet spot at the grid's largest stiffness: there it is a lower bound "
            "(flagged grid_edge = 1 in draws.csv); " +
            (c.reliable() ? "within the " + formatValue("%g", 100 * kMaxUpperEdgeShare) +
                                " % the statistics allow"
                          : "above the " + formatValue("%g", 100 * kMaxUpperEdgeShare) +
                                " % the statistics allow: the sweet spot's statistics are "
                                "marked unreliable (biased low)") +
            "; extend --stiffness beyond its largest value");
    if (c.designUpper > 0)
        w.push_back(std::to_string(c.designUpper) + " of " + std::to_string(c.designSweeps) +
                    " sweeps of the Saltelli design (" +
                    percentText(c.designUpper, c.designSweeps) +
                    ") have their sweet spot at the grid's largest stiffness: the Sobol' indices "
                    "then describe the grid's truncation as well as the model");
    if (c.lower > 0)
        w.push_back(std::to_string(c.lower) + " of " + std::to_string(c.draws) +
                    " Monte Carlo draws have their lowest cost at K_EXO = 0 (no stiffness of the "
                    "grid helps; flagged grid_edge = -1 in draws.csv)");
    return w;
}
}  // namespace

UncertaintyResult assembleUncertainty(const UncertaintySpec& spec,
                                      const std::vector<std::vector<double>>& rows,
                                      const std::vector<SweetSpotOutput>& outputs) {
    const std::size_t d = spec.parameters.size();
    const std::size_t total = spec.draws + spec.sobolSamples * (d + 2);
    // an internal invariant: the caller ran one sweep per row it drew from `spec`
    if (rows.size() != total || outputs.size() != total)
        throw std::logic_error("assembleUncertainty: " + std::to_string(outputs.size()) +
                               " outputs for " + std::to_string(total) + " sweeps");
    UncertaintyResult result;
    result.drawValues.assign(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(spec.draws));
    result.draws.assign(outputs.begin(), outputs.begin() + static_cast<std::ptrdiff_t>(spec.draws));
    result.edges = countGridEdges(outputs, spec.draws);
    result.warnings = gridEdgeWarnings(result.edges);
    if (spec.sobolSamples > 0) {
        for (int o = 0; o < 3; ++o) {
            std::vector<double> f;
            for (std::size_t i = spec.draws; i < total; ++i)
                f.push_back(o == 0   ? outputs[i].percentKSee
                            : o == 1 ? outputs[i].nmPerRad
                                     : outputs[i].saving);
            result.sobol.push_back(sobolJansen(f, spec.sobolSamples, d, spec.bootstrap,
                                               spec.confidence, spec.seed + 2));
        }
    }
    return result;
}

UncertaintyResult runUncertainty(const SweetSpotModel& model, const UncertaintySpec& spec,
                                 std::size_t jobs,
                                 const std::function<void(std::size_t, std::size_t)>& progress) {
    const std::vector<std::vector<double>> rows = uncertaintySweeps(spec);
    std::vector<std::size_t> all(rows.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return assembleUncertainty(spec, rows, evaluateSweeps(model, spec, rows, all, jobs, progress));
}

namespace {
double outputOf(const SweetSpotOutput& o, int which) {
    return which == 0 ? o.percentKSee : which == 1 ? o.nmPerRad : o.saving;
}
}  // namespace

OutputStatistics describeOutput(const std::vector<SweetSpotOutput>& draws, int which) {
    std::vector<double> x;
    for (const SweetSpotOutput& s : draws) x.push_back(outputOf(s, which));
    const SampleStatistics st = describeSample(x);
    std::sort(x.begin(), x.end());
    OutputStatistics o;
    if (x.empty()) return o;
    o.mean = st.mean, o.sd = st.sd, o.q25 = st.q1, o.median = st.median, o.q75 = st.q3;
    o.q2_5 = quantileSorted(x, 0.025);
    o.q97_5 = quantileSorted(x, 0.975);
    return o;
}

namespace {
using OJson = nlohmann::ordered_json;
constexpr const char* kShardFormat = "exotendon-uncertainty-shard-1";

/// the files an uncertainty folder is made from: the strides, the model, the uncertainty file
std::vector<std::string> uncertaintyFiles(const RunInputs& inputs) {
    std::vector<std::string> f = inputs.files;
    f.push_back(inputs.modelFile);
    f.push_back(inputs.specFile);
    return f;
}

/// draws.csv: the draw, the parameters, the three outputs, the grid edge (none without draws)
void writeDraws(AtomicDirectory& dir, const UncertaintyResult& r, const UncertaintySpec& spec) {
    const std::size_t d = spec.parameters.size();
    const std::vector<std::string>& names = sweetSpotOutputNames();
    std::vector<std::string> labels = {"draw"};
    std::vector<std::vector<double>> columns(1 + d + 3 + 1);
    for (const auto& p : spec.parameters) labels.push_back(p.first);
    labels.insert(labels.end(), names.begin(), names.end());
    labels.push_back("grid_edge");
    for (std::size_t k = 0; k < r.draws.size(); ++k) {
        columns[0].push_back(static_cast<double>(k + 1));
        for (std::size_t i = 0; i < d; ++i) columns[1 + i].push_back(r.drawValues[k][i]);
        for (int o = 0; o < 3; ++o) columns[1 + d + o].push_back(outputOf(r.draws[k], o));
        columns[1 + d + 3].push_back(r.draws[k].gridEdge);
    }
    std::vector<const std::vector<double>*> pointers;
    for (const auto& c : columns) pointers.push_back(&c);
    if (!r.draws.empty()) writeCsv(dir.file("draws.csv"), labels, pointers);
}

/// uncertainty.json's "parameters": each parameter's distribution
OJson parameterDistributionsJson(const UncertaintySpec& spec) {
    OJson params = OJson::object();
    for (const auto& [key, dist] : spec.parameters) {
        OJson p;
        p["distribution"] = dist.kindName();
        if (dist.kind == Distribution::Kind::Normal) p["mean"] = dist.a, p["sd"] = dist.b;
        if (dist.kind == Distribution::Kind::LogNormal) p["median"] = dist.a, p["gsd"] = dist.b;
        p["min"] = dist.min;
        p["max"] = dist.max;
        params[key] = p;
    }
    return params;
}

/// uncertainty.json's "monte_carlo": the statistics of each output over the draws
OJson monteCarloJson(const UncertaintyResult& r) {
    const std::vector<std::string>& names = sweetSpotOutputNames();
    OJson stats = OJson::object();
    for (int o = 0; o < 3 && !r.draws.empty(); ++o) {
        const OutputStatistics st = describeOutput(r.draws, o);
        stats[names[o]] = {{"mean", st.mean},     {"sd", st.sd},
                           {"q2_5", st.q2_5},     {"q25", st.q25},
                           {"median", st.median}, {"q75", st.q75},
                           {"q97_5", st.q97_5},   {"reliable", r.edges.reliable()}};
    }
    return stats;
}

/// The indices of one output: its record in uncertainty.json; its rows appended to `csv`
OJson sobolOutputJson(const SobolIndices& s, const std::string& name, const UncertaintySpec& spec,
                      std::string& csv) {
    OJson per = OJson::object();
    per["variance"] = s.variance;
    per["varies"] = s.varies;
    if (!s.varies)
        per["note"] =
            "the output does not vary over the design (its standard deviation is at "
            "rounding level): its Sobol' indices are undefined (null; empty in sobol.csv)";
    // undefined indices: null in the JSON, an empty cell in the CSV
    const auto value = [](double v) { return std::isfinite(v) ? OJson(v) : OJson(); };
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
        per[spec.parameters[i].first] = {
            {"first", value(s.first[i])},
            {"first_ci", {value(s.firstLow[i]), value(s.firstHigh[i])}},
            {"total", value(s.total[i])},
            {"total_ci", {value(s.totalLow[i]), value(s.totalHigh[i])}}};
        csv += name + "," + spec.parameters[i].first;
        for (double v :
             {s.first[i], s.firstLow[i], s.firstHigh[i], s.total[i], s.totalLow[i], s.totalHigh[i]})
            csv += "," + (std::isfinite(v) ? formatNumber(v) : std::string());
        csv += "\n";
    }
    return per;
}

/// sobol.csv and uncertainty.json's "sobol" (neither without Sobol' indices)
void writeSobol(AtomicDirectory& dir, OJson& j, const UncertaintyResult& r,
                const UncertaintySpec& spec) {
    if (r.sobol.empty()) return;
    const std::vector<std::string>& names = sweetSpotOutputNames();
    std::string csv = "output,parameter,first,first_low,first_high,total,total_low,total_high\n";
    OJson so;
    so["base_samples"] = spec.sobolSamples;
    so["sweeps"] = spec.sobolSamples * (spec.parameters.size() + 2);
    so["bootstrap"] = spec.bootstrap;
    so["confidence"] = spec.confidence;
    so["estimators"] = "Saltelli sampling, Jansen (1999) first-order and total";
    OJson idx = OJson::object();
    for (int o = 0; o < 3; ++o) idx[names[o]] = sobolOutputJson(r.sobol[o], names[o], spec, csv);
    so["indices"] = idx;
    j["sobol"] = so;
    writeTextFile(dir.file("sobol.csv"), csv);
}

/// uncertainty.json and sobol.csv
void writeUncertaintyJson(AtomicDirectory& dir, const UncertaintyResult& r,
                          const UncertaintySpec& spec, const RunInputs& inputs) {
    OJson j;
    j["program"] = "exotendon uncertainty";
    j["inputs"] = runInputsJson(inputs, RunKind::Uncertainty);
    j["seed"] = spec.seed;
    j["draws"] = spec.draws;
    j["parameters"] = parameterDistributionsJson(spec);
    j["monte_carlo"] = monteCarloJson(r);
    j["grid_edge"] = {{"draws_at_largest_stiffness", r.edges.upper},
                      {"draws_at_zero_stiffness", r.edges.lower},
                      {"share_at_largest_stiffness", r.edges.upperShare()},
                      {"largest_share_for_reliable_statistics", kMaxUpperEdgeShare},
                      {"design_sweeps_at_largest_stiffness", r.edges.designUpper}};
    j["warnings"] = r.warnings;
    writeSobol(dir, j, r, spec);
    writeTextFile(dir.file("uncertainty.json"), j.dump(2) + "\n");
}

/// shard.json
void writeShardJson(AtomicDirectory& dir, const UncertaintyShard& shard) {
    OJson j;
    j["format"] = kShardFormat;
    j["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
    j["total_sweeps"] = shard.totalSweeps;
    j["spec_digest"] = shard.specDigest;
    j["inputs"] = runInputsJson(shard.inputs, RunKind::Uncertainty);
    j["sweeps"] = shard.sweeps;  // 0-based
    OJson outputs = OJson::array();
    for (const SweetSpotOutput& o : shard.outputs)
        outputs.push_back({o.percentKSee, o.nmPerRad, o.saving, o.gridEdge});
    j["outputs"] = outputs;
    writeTextFile(dir.file("shard.json"), j.dump(2) + "\n");
}
}  // namespace

Warnings writeUncertainty(const std::string& outDir, const UncertaintyResult& r,
                          const UncertaintySpec& spec, const RunInputs& inputs) {
    return writeOutputFolder(
        outDir,
        {"uncertainty", inputs.command, uncertaintyFiles(inputs), {"figures", "report.html"}},
        [&](AtomicDirectory& dir) {
            writeDraws(dir, r, spec);
            writeUncertaintyJson(dir, r, spec, inputs);
        });
}

Warnings writeUncertaintyShard(const std::string& outDir, const UncertaintyShard& shard) {
    return writeOutputFolder(
        outDir, {"uncertainty-shard", shard.inputs.command, uncertaintyFiles(shard.inputs), {}},
        [&](AtomicDirectory& dir) { writeShardJson(dir, shard); });
}

UncertaintyShard readUncertaintyShard(const std::string& dir) {
    const std::string path = dir + "/shard.json";
    const nlohmann::json j = nlohmann::json::parse(detail::readText(path), nullptr, false);
    if (!j.is_object() || j.value("format", "") != kShardFormat || !j.contains("inputs"))
        throw InputError(path, 0, "format", "not a shard of exotendon uncertainty");
    UncertaintyShard s;
    const std::string text = j.value("shard", "");
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos) throw InputError(path, 0, "shard", "not I/N");
    s.index = std::stoul(text.substr(0, slash));
    s.count = std::stoul(text.substr(slash + 1));
    s.totalSweeps = j.value("total_sweeps", std::size_t(0));
    s.specDigest = j.value("spec_digest", "");
    s.inputs = readUncertaintyRunInputs(j["inputs"]);
    if (!j.contains("sweeps") || !j["sweeps"].is_array() || !j.contains("outputs") ||
        !j["outputs"].is_array() || j["sweeps"].size() != j["outputs"].size())
        throw InputError(path, 0, "sweeps", "missing or not matching the outputs");
    for (std::size_t k = 0; k < j["sweeps"].size(); ++k) {
        const nlohmann::json& o = j["outputs"][k];
        if (!j["sweeps"][k].is_number_unsigned() || !o.is_array() || o.size() != 4 ||
            !o[0].is_number() || !o[1].is_number() || !o[2].is_number() ||
            !o[3].is_number_integer() || std::abs(o[3].get<int>()) > 1)
            throw InputError(path, 0, "outputs",
                             "entry " + std::to_string(k + 1) +
                                 " is malformed (expected [% K_SEE, N m/rad, saving %, grid edge "
                                 "-1, 0 or 1]; a shard of an earlier exotendon: compute it again)");
        s.sweeps.push_back(j["sweeps"][k].get<std::size_t>());
        s.outputs.push_back(
            {o[0].get<double>(), o[1].get<double>(), o[2].get<double>(), o[3].get<int>()});
    }
    return s;
}

}  // namespace exotendon
