// exotendon design: map and optimise exoskeleton designs (docs/model.md §11, docs/design.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "Commands.h"
#include "EvidenceOf.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/design/DesignMap.h"
#include "exotendon/io/DesignFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/output/DesignOutput.h"
#include "exotendon/report/Plot.h"

namespace exotendon::app {

namespace {
struct DesignCliOptions {
    InputOptions in;
    std::string designFile;
    std::string family;
    std::string law;
    std::string table;
    std::vector<std::string> maps;
    std::vector<std::string> sets;
    std::string engage, disengage;
    double maxExoTorque = NAN, maxStrain = NAN, maxPassiveExcess = NAN;
    bool noForceDeficit = false;
    bool optimise = false;
    int maxEvaluations = 0;
    unsigned threads = 0;
    double prominenceDeg = 1.0;
    double speed = 0;
    std::string out = "results-design";
    bool noPlots = false;
    bool svg = false;  // --svg
    bool forward = false;
    std::string forwardCheck;           // "", prescribed or free
    std::vector<std::string> heatmaps;  // as given: names, each possibly "a,b,c"
    SweepModelChoices model;
};

/// --family, --law and --table
void readFamilyOptions(const DesignCliOptions& o, DesignSpec& spec) {
    if (!o.family.empty()) spec.family = parseDeviceFamily(o.family, "--family");
    if (!o.law.empty()) {
        if (spec.family.engagement != Engagement::Angle)
            throw InputError("--law: only --family angle takes a spring law of its choice");
        spec.family.law = parseSpringLawKind(o.law, "--law");
    }
    const bool tableLaw = spec.family.usesTableLaw();
    if (!o.table.empty()) {
        if (!tableLaw) throw InputError("--table: only the table spring law takes knots");
        parseTableKnots(o.table, "--table", spec.tableStretch, spec.tableForce);
    } else if (tableLaw) {
        throw InputError(
            "--table: the table spring law needs its knots, e.g. --table "
            "0:0,5:100,10:600 (stretch mm:force N)");
    }
}

/// The base of every design from --set, --engage and --disengage: a parameter of the family,
/// given once, and not mapped (the map `maps`, given or the family's default, would override it)
class GivenParams {
  public:
    GivenParams(const DesignCliOptions& o, const DesignSpec& spec, std::vector<std::string> maps)
        : o_(o), spec_(spec), used_(paramsOf(spec.family)), maps_(std::move(maps)) {}

    /// Checks that `p` (given by `option`) may be given; throws InputError if not.
    void check(DesignParam p, const std::string& option) {
        if (std::find(used_.begin(), used_.end(), p) == used_.end()) {
            std::string list;
            for (DesignParam q : used_)
                list += std::string(list.empty() ? "" : ", ") + paramName(q);
            throw InputError(option + ": the " + std::string(toString(spec_.family)) +
                             " family has no parameter " + paramName(p) + "; it has " + list);
        }
        if (std::find(given_.begin(), given_.end(), p) != given_.end())
            throw InputError(option + ": " + paramName(p) + " is given twice");
        given_.push_back(p);
        for (const std::string& m : maps_)
            if (parseMapDimension(m, "--map").param == p)
                throw InputError(option + ": " + paramName(p) + " is also mapped (" +
                                 (o_.maps.empty() ? "the " + std::string(toString(spec_.family)) +
                                                        " family's default map " + m +
                                                        "; give --map without it to set it"
                                                  : "--map " + m + "; give one or the other") +
                                 ")");
    }

  private:
    const DesignCliOptions& o_;
    const DesignSpec& spec_;
    std::vector<DesignParam> used_;
    std::vector<std::string> maps_;
    std::vector<DesignParam> given_;
};

/// The design from the options (no design file): family, base, map and constraints
void readDesignOptions(const DesignCliOptions& o, DesignSpec& spec) {
    readFamilyOptions(o, spec);
    const std::vector<std::string> maps = o.maps.empty() ? defaultMapOf(spec.family) : o.maps;
    GivenParams given(o, spec, maps);
    for (const std::string& s : o.sets) {
        const auto eq = s.find('=');
        if (eq == std::string::npos)
            throw InputError("--set: '" + s + "': expected name=value, e.g. knee=8");
        const DesignParam p = parseDesignParam(s.substr(0, eq), "--set");
        given.check(p, "--set " + s.substr(0, eq));
        if (p == DesignParam::Engage || p == DesignParam::Disengage)
            setEventValue(spec.base, p, s.substr(eq + 1), "--set " + s.substr(0, eq));
        else
            spec.base[p] = parseNumberList(s.substr(eq + 1), "--set " + s.substr(0, eq)).at(0);
    }
    if (!o.engage.empty()) {
        given.check(DesignParam::Engage, "--engage");
        setEventValue(spec.base, DesignParam::Engage, o.engage, "--engage");
    }
    if (!o.disengage.empty()) {
        given.check(DesignParam::Disengage, "--disengage");
        setEventValue(spec.base, DesignParam::Disengage, o.disengage, "--disengage");
    }
    for (const std::string& m : maps) spec.dimensions.push_back(parseMapDimension(m, "--map"));
    spec.constraints.maxExoTorque = o.maxExoTorque;
    spec.constraints.maxFascicleStrain = o.maxStrain;
    spec.constraints.maxPassiveExcessMoment = o.maxPassiveExcess;
    spec.constraints.noForceDeficit = o.noForceDeficit;
}

/// --heatmap adds to the design file's heat maps (a name given again is drawn once)
void addHeatmapOptions(const DesignCliOptions& o, DesignSpec& spec) {
    std::vector<std::string> heatmaps;
    for (const std::string& item : o.heatmaps) {
        std::stringstream list(item);
        std::string name;
        while (std::getline(list, name, ',')) {
            if (name.empty())
                throw InputError("--heatmap: '" + item +
                                 "': an empty name; expected QUANTITY[,QUANTITY...]");
            heatmaps.push_back(name);
        }
    }
    const std::string problem = checkHeatmapQuantities(heatmaps, spec);
    if (!problem.empty()) throw InputError("--heatmap: " + problem);
    for (const std::string& name : heatmaps)
        if (std::find(spec.heatmaps.begin(), spec.heatmaps.end(), name) == spec.heatmaps.end())
            spec.heatmaps.push_back(name);
}

DesignSpec buildSpec(const DesignCliOptions& o) {
    DesignSpec spec;
    spec.base = defaultDesign();
    const bool fromOptions = !o.family.empty() || !o.law.empty() || !o.table.empty() ||
                             !o.maps.empty() || !o.sets.empty() || !o.engage.empty() ||
                             !o.disengage.empty() || !std::isnan(o.maxExoTorque) ||
                             !std::isnan(o.maxStrain) || !std::isnan(o.maxPassiveExcess) ||
                             o.noForceDeficit;
    if (!o.designFile.empty()) {
        if (fromOptions)
            throw InputError(
                "--design: give the design either as a file or as options (--family, --law, "
                "--table, --map, --set, --engage, --disengage and the constraints), not both");
        spec = loadDesignFile(o.designFile, spec);
    } else {
        readDesignOptions(o, spec);
    }
    spec.speed = o.speed;  // before the heat maps' check: the cost per distance needs it
    spec.triceps.split = parseTricepsSplit(o.model.triceps);  // and the units' columns this
    if (!o.designFile.empty()) {
        const std::string problem = checkHeatmapQuantities(spec.heatmaps, spec);
        if (!problem.empty()) throw InputError(o.designFile, 0, "", "field 'heatmaps': " + problem);
    }
    addHeatmapOptions(o, spec);
    if (o.optimise) spec.optimise = true;
    if (o.maxEvaluations > 0) spec.maxEvaluations = o.maxEvaluations;
    spec.prominenceThreshold = units::fromDegrees(o.prominenceDeg);
    spec.speed = o.speed;
    SweepOptions choices;  // the model choices as a sweep takes them
    applySweepModelOptions(o.model, choices);
    spec.passiveExcess = choices.passiveExcess;
    spec.metabolics = choices.metabolics;
    spec.compensation = choices.compensation;
    spec.pfShare = choices.pfShare;
    spec.deviceMass = choices.deviceMass;
    spec.triceps = choices.triceps;  // the knee series come with the strides (designTriceps)
    validate(spec, o.designFile.empty() ? "options" : o.designFile);
    return spec;
}

/// Refuses a map that would not fit the memory budget (--max-memory): every design's row
/// (DesignRow, its margins, its Design) and its line of designs.csv are held until written —
/// the text counted three times over at 16 bytes a cell (the stream's growth and the copy that
/// is written), measured ≈ 2.6 kB a design on the default map, estimated ≈ 3.9 kB — besides the
/// series of the optimum and the best linear spring on every stride (checkSeriesMemory's).
void checkDesignMemory(const InputOptions& in, const DesignSpec& spec, std::uint64_t designs,
                       const std::vector<Stride>& strides) {
    const std::uint64_t cells = designQuantityColumns(spec).size() + kDesignParamCount + 2;
    const std::uint64_t perDesign = sizeof(DesignRow) + sizeof(Design) +
                                    8 * constraintNames(spec.constraints).size() + 3 * 16 * cells;
    const std::uint64_t samples = sampleCount(strides);
    // the map's series of four conditions; with the split each also both units' (three series)
    const std::uint64_t series = MemoryBudget::seriesBytes(samples, spec.triceps.split ? 12 : 4);
    const std::uint64_t rows =
        designs > (UINT64_MAX - series) / perDesign ? UINT64_MAX - series : designs * perDesign;
    memoryBudgetOf(in).check(rows + series,
                             "the design map (" + std::to_string(designs) + " designs on " +
                                 std::to_string(strides.size()) + " stride(s))",
                             "every design's row and its line of designs.csv are held until "
                             "written, ≈ " +
                                 MemoryBudget::format(perDesign) + " a design",
                             "Map fewer designs (coarser --map grids, fewer dimensions)");
}

// The linear spring beside the studies: a sweep of the design's model choices on the sweep's
// default grid (0:0.1:1 K_SEE) for its sweet spot, then the studies' stiffnesses (evidenceOf).
EvidenceComparison designEvidence(const AnkleModel& model, const ModelParams& params,
                                  const std::vector<Stride>& strides, const DesignSpec& spec,
                                  const Context& context) {
    SweepOptions options;
    options.stiffnessFractions = parseStiffnessGrid(kDefaults.stiffnessGrid, "--stiffness");
    options.metabolics = spec.metabolics;
    options.compensation = spec.compensation;
    options.pfShare = spec.pfShare;
    options.passiveExcess = spec.passiveExcess;
    options.deviceMass = spec.deviceMass;
    options.triceps = spec.triceps;
    options.clutch.prominenceThreshold = spec.prominenceThreshold;
    const SweepResult linear = runSweep(model, params, strides, options);
    return evidenceOf(model, params, strides, options, linear, context);
}

// `--triceps split` (§13.2): the triceps file and every stride's knee into spec.triceps, as a
// sweep takes them (applyTricepsInputs)
void designTriceps(const DesignCliOptions& o, const InputOptions::Loaded& loaded,
                   const ModelParams& params, const Context& context, DesignSpec& spec) {
    SweepOptions options;
    options.triceps = spec.triceps;
    applyTricepsInputs(o.model, loaded, params, context, options);
    spec.triceps = std::move(options.triceps);
}

int runDesignCommand(const DesignCliOptions& o, const Context& context) {
    DesignSpec spec = buildSpec(o);
    const std::string modelPath = o.in.modelPath(context);
    const ModelParams params = loadModelFile(modelPath);
    const InputOptions::Loaded loaded = o.in.loadStrides(params, context, o.model.kneeFlexionSign);
    designTriceps(o, loaded, params, context, spec);
    std::vector<std::string> inputs = loaded.inputFiles(modelPath);
    if (!o.designFile.empty()) inputs.push_back(o.designFile);
    const std::string out = checkOutputFolder(o.out, "design", inputs);
    const std::uint64_t designCount = countDesigns(spec);
    checkDesignMemory(o.in, spec, designCount, loaded.strides);
    const AnkleModel model(params);
    std::cout << "mapping " << designCount << " " << toString(spec.family) << " design(s) on "
              << loaded.strides.size() << " stride(s)" << (spec.optimise ? ", then optimising" : "")
              << "\n"
              << std::flush;
    setStage("mapping the designs");
    DesignMapOptions mapOptions;
    mapOptions.threads = o.threads;
    const auto started = std::chrono::steady_clock::now();
    bool shown = false;
    mapOptions.progress = [&](std::size_t done, std::size_t total) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (elapsed < 1.0 && !shown) return;
        shown = true;
        std::cerr << "\rmapping: " << done << " / " << total << " designs ("
                  << formatValue("%.0f", total ? 100.0 * static_cast<double>(done) /
                                                     static_cast<double>(total)
                                               : 100.0)
                  << " %)" << (done == total ? "\n" : "") << std::flush;
    };
    DesignResult result = runDesign(model, params, loaded.strides, spec, mapOptions);
    if (o.forward || !o.forwardCheck.empty()) {
        setStage("simulating the optimum forward");
        checkOptimumForward(result, model, params, loaded.strides,
                            o.forwardCheck == "free" ? ForwardMode::Free : ForwardMode::Prescribed);
    }
    result.warnings.insert(result.warnings.begin(), loaded.warnings.begin(), loaded.warnings.end());
    SweepInputs record;
    record.description = loaded.description;
    record.files = loaded.files;
    if (!o.designFile.empty()) record.files.push_back(o.designFile);
    record.heelStrikes = loaded.heelStrikes;
    record.modelFile = modelPath;
    record.command = context.command;
    record.momentScale = o.in.scaleToMass > 0 ? params.body.mass / o.in.scaleToMass : 1.0;
    record.speed = o.speed;
    record.prominenceThreshold = spec.prominenceThreshold;
    record.resample = o.in.resample;
    record.evidence = designEvidence(model, params, loaded.strides, spec, context);
    if (!record.evidence.warning.empty()) result.warnings.push_back(record.evidence.warning);
    setStage("writing " + out);
    const Warnings written = writeDesign(out, result, params, record);
    printWarnings(result.warnings);
    printWarnings(written);
    std::cout << describeDesign(result)
              << (record.evidence.available ? "linear clutched springs (a sweep on 0:0.1:1 K_SEE) "
                                            : "")
              << describeEvidence(record.evidence) << "results: " << o.out
              << "/ (designs.csv, comparison.csv, optimum.json, series/)\n";
    if (!o.noPlots) reportPlots(out, context, o.svg);
    return 0;
}
}  // namespace

Command addDesignCommand(CLI::App& app, const Context& context) {
    auto o = std::make_shared<DesignCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "design",
        "map and optimise exoskeleton designs: spring laws, lever, clutch timing, angle "
        "engagement, powered profiles (docs/model.md §11, docs/design.md)");
    o->in.addTo(*cli);
    cli->add_option("--design", o->designFile, "design file (JSON, docs/design.md)");
    cli->add_option("--family", o->family,
                    "device family: " + deviceFamilyNames() + " (default linear)");
    cli->add_option("--law", o->law,
                    "spring law of the angle family: " + springLawNames() + " (default linear)");
    cli->add_option("--table", o->table,
                    "table spring knots: stretch_mm:force_N,... starting at 0:0");
    cli->add_option("--map", o->maps,
                    "mapped dimensions, e.g. k=0:0.05:1 engage=0:2:30% (1 to 3; default per "
                    "family, docs/design.md)")
        ->expected(1, 3);
    cli->add_option("--set", o->sets, "values of parameters not mapped, e.g. knee=8 lever=1.2")
        ->expected(1, 20);
    cli->add_option("--engage", o->engage, "ratchet engage: auto, PCT (stride %) or ANGLEdeg");
    cli->add_option("--disengage", o->disengage, "ratchet disengage: auto, PCT or ANGLEdeg");
    cli->add_option("--max-exo-torque", o->maxExoTorque, "constraint: peak exo moment [N m]")
        ->check(nonNegativeNumber());
    cli->add_option("--max-strain", o->maxStrain, "constraint: max fascicle strain L_CE/L_CE0")
        ->check(positiveNumber());
    cli->add_option("--max-passive-excess", o->maxPassiveExcess,
                    "constraint: peak passive-excess moment [N m]")
        ->check(nonNegativeNumber());
    cli->add_flag("--no-force-deficit", o->noForceDeficit,
                  "constraint: no sample with a force deficit");
    cli->add_flag("--optimise,--optimize", o->optimise,
                  "refine the best grid design with NLopt's COBYLA within the map's bounds");
    cli->add_option("--max-evaluations", o->maxEvaluations, "optimiser budget (default 200)")
        ->check(wholeNumber(1, 100000));
    cli->add_option("--threads", o->threads, "threads for the map (default: all cores)")
        ->check(wholeNumber(1, 256));
    addProminenceOption(*cli, o->prominenceDeg);
    addSpeedOption(*cli, o->speed);
    cli->add_option("--out", o->out, "output folder (replaced whole when complete)")
        ->capture_default_str();
    addSweepModelOptions(*cli, o->model);
    cli->add_flag("--forward", o->forward,
                  "simulate the optimum forward (prescribed kinematics, its inverse activation) "
                  "and report how closely it reproduces the inverse energetics (= --forward-check "
                  "prescribed; with --triceps split also the soleus and the gastrocnemius)");
    cli->add_option("--forward-check", o->forwardCheck,
                    "simulate the optimum forward with its inverse activation: prescribed "
                    "(kinematics of the data; reproduces the inverse energetics; with --triceps "
                    "split both units too) or free (the ankle answers to the muscle and the "
                    "device; reports its departure; the lumped unit only)")
        ->check(CLI::IsMember({"prescribed", "free"}));
    cli->add_option("--heatmap", o->heatmaps,
                    "also draw a heat map of each QUANTITY (designs.csv column names, e.g. "
                    "w_met_J,max_ce_strain) over the first two mapped dimensions")
        ->expected(1, 20);
    cli->add_flag("--no-plots", o->noPlots, "do not make the figures and report.html");
    addSvgFlag(cli, o->svg);
    return {cli, [o, &context] { return runDesignCommand(*o, context); }};
}

}  // namespace exotendon::app
