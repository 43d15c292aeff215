// exotendon forward: forward simulation (Simbody elements, CVODE) with per-stride energetics.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/forward/ForwardSimulation.h"
#include "exotendon/io/CsvFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/NeuralSignalFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/StorageFile.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/output/ForwardOutput.h"
#include "exotendon/sweep/Sweep.h"

namespace exotendon::app {

namespace {
struct ForwardCliOptions {
    InputOptions in;
    std::string mode = "prescribed";
    std::string stiffness = "0:0.1:1";
    std::string activationFromK = "0";
    std::string activationFile;
    int strides = 1;
    // the library's defaults (ForwardOptions), defined there once
    inline static const ForwardOptions kDefaults{};
    double rtol = kDefaults.integrator.relativeTolerance,
           atol = kDefaults.integrator.absoluteTolerance;
    double tauAct = kDefaults.activationTimeConstants.activation,
           tauDeact = kDefaults.activationTimeConstants.deactivation;
    double prominenceDeg = units::toDegrees(units::kDefaultProminence);
    double speed = 0;
    std::string out = "results-forward";
    std::string passiveExcess = "deviate";
    std::string engine = "fast";
    std::string engage = "auto", disengage = "auto";
    std::string triceps = "lumped";            ///< --triceps: forward's own (§13.2)
    std::string kneeFlexionSign = "positive";  ///< --knee-flexion-sign (§13.2)
};

ForwardOptions forwardOptions(const ForwardCliOptions& fo) {
    ForwardOptions options;
    if (fo.mode != "prescribed" && fo.mode != "free")
        throw InputError("--mode must be prescribed or free (got '" + fo.mode + "')");
    options.mode = fo.mode == "free" ? ForwardMode::Free : ForwardMode::Prescribed;
    if (options.mode == ForwardMode::Free && fo.rtol > kMaxRelativeToleranceFree)
        throw InputError("--rtol: '" + formatValue("%g", fo.rtol) + "' is above " +
                         formatValue("%g", kMaxRelativeToleranceFree) +
                         " for --mode free (the free ankle's round trip tolerates rtol up to " +
                         formatValue("%g", kMaxRelativeToleranceFree) +
                         "; looser lets the contraction witnesses switch branches spuriously: "
                         "docs/forward.md, Choosing the tolerances)");
    options.integrator.relativeTolerance = fo.rtol;
    options.integrator.absoluteTolerance = fo.atol;
    options.activationTimeConstants = {fo.tauAct, fo.tauDeact};
    options.clutch.prominenceThreshold = units::fromDegrees(fo.prominenceDeg);
    parseClutchEvents(fo.engage, fo.disengage, options.clutch, "--engage", "--disengage");
    options.strideCount = fo.strides;
    options.passiveExcess = toPassiveExcessPolicy(fo.passiveExcess);
    options.engine = fo.engine == "simbody" ? ForwardEngine::Simbody : ForwardEngine::Fast;
    return options;
}

/// The neural input (--activation FILE or --activation-from-k) and its description
ActivationSource activationSource(const ForwardCliOptions& fo, const InputOptions::Loaded& loaded,
                                  std::string& activationText) {
    ActivationSource source;
    if (!fo.activationFile.empty()) {
        if (loaded.strides.size() != 1)
            throw InputError("--activation FILE needs a single stride input");
        source.kind = ActivationSource::Kind::Signal;
        source.signal = loadNeuralSignal(fo.activationFile, loaded.strides[0]);
        activationText = std::string(source.signal.isExcitation() ? "excitation" : "activation") +
                         " from " + fo.activationFile;
    } else if (fo.activationFromK == "same") {
        source.kind = ActivationSource::Kind::InverseSameK;
        activationText = "inverse replay at the simulated stiffness";
    } else {
        source.kind = ActivationSource::Kind::Inverse;
        source.inverseKFraction = parseNumberList(fo.activationFromK, "--activation-from-k").at(0);
        if (source.inverseKFraction < 0) throw InputError("--activation-from-k must be >= 0");
        activationText =
            "inverse replay at k = " + formatValue("%g", source.inverseKFraction) + " K_SEE";
    }
    return source;
}

/// A warning when --tau-act or --tau-deact were given for an activation input
void warnUnusedTimeConstants(const ForwardCliOptions& fo, const ActivationSource& source,
                             const std::string& activationText, ForwardResult& result) {
    const bool excitation =
        source.kind == ActivationSource::Kind::Signal && source.signal.isExcitation();
    const ForwardOptions defaults;
    if (!excitation && (fo.tauAct != defaults.activationTimeConstants.activation ||
                        fo.tauDeact != defaults.activationTimeConstants.deactivation))
        result.warnings.push_back(
            "--tau-act and --tau-deact have no effect: the neural input is an activation (" +
            activationText +
            "), used as given; they are the time constants of the activation dynamics that an "
            "excitation (--activation FILE with an 'excitation' column) goes through");
}

/// --triceps split: both units' parameters and each stride's knee angle (the input's knee,
/// cut, resampled and scaled as its strides: InputOptions::Loaded::knees)
void applyForwardTriceps(const ForwardCliOptions& fo, const InputOptions::Loaded& loaded,
                         const ModelParams& params, const Context& context,
                         ForwardOptions& options) {
    options.triceps.split = fo.triceps == "split";
    if (!options.triceps.split && fo.kneeFlexionSign != "positive")
        throw SettingError("kneeFlexionSign", fo.kneeFlexionSign,
                           "signs the knee columns that {triceps} split reads");
    if (!options.triceps.split) return;
    if (loaded.knees.size() != loaded.strides.size())
        throw SettingError("triceps", "split",
                           "needs the knee angle of every stride: " + loaded.kneeMissing);
    options.triceps.kneeAngle.clear();
    for (const Stride& knee : loaded.knees) options.triceps.kneeAngle.push_back(knee.angle);
    options.triceps.params =
        loadTricepsFile(findResource(kDefaultTricepsFile, context.argv0), params);
}

/// The progress of the simulation on stderr, for runs that take more than a second
ForwardProgress forwardProgressPrinter() {
    const auto start = std::chrono::steady_clock::now();
    return [start](std::size_t done, std::size_t total, const std::string& line) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsed > 1.0)  // progress only for runs that take more than a second
            std::cerr << "[" << done << "/" << total << ", " << formatValue("%.1f", elapsed)
                      << " s] " << line << "\n";
    };
}

ForwardInputs forwardRecord(const ForwardCliOptions& fo, const InputOptions::Loaded& loaded,
                            const std::string& modelPath, const ModelParams& params,
                            const Context& context, const ForwardOptions& options,
                            const std::string& activationText) {
    ForwardInputs inputs;
    inputs.common = fo.in.describeInputs(loaded, modelPath, params, context);
    if (!fo.activationFile.empty()) inputs.common.files.push_back(fo.activationFile);
    inputs.common.speed = fo.speed;
    inputs.common.prominenceThreshold = options.clutch.prominenceThreshold;
    inputs.common.engage = fo.engage;
    inputs.common.disengage = fo.disengage;
    inputs.common.activation = activationText;
    inputs.options = options;
    return inputs;
}

int runForwardCommand(const ForwardCliOptions& fo, const Context& context) {
    const std::string modelPath = fo.in.modelPath(context);
    const ModelParams params = loadModelFile(modelPath);
    const AnkleModel model(params);
    ForwardOptions options = forwardOptions(fo);
    const InputOptions::Loaded loaded = fo.in.loadStrides(params, context, fo.kneeFlexionSign);
    applyForwardTriceps(fo, loaded, params, context, options);
    std::vector<std::string> inputFiles = loaded.inputFiles(modelPath);
    inputFiles.push_back(fo.activationFile);
    const std::string out = checkOutputFolder(fo.out, "forward", inputFiles);
    std::string activationText;
    const ActivationSource source = activationSource(fo, loaded, activationText);
    const std::vector<double> grid =
        normalizeStiffnessGrid(parseStiffnessGrid(fo.stiffness, "--stiffness"));
    checkSeriesMemory(fo.in, loaded.strides, grid.size() * static_cast<std::size_t>(fo.strides),
                      "the forward simulation");
    std::cout << "forward (" << fo.mode << ", engine " << fo.engine
              << "): " << loaded.strides.size() << " stride(s) x " << fo.strides << " in a row, "
              << grid.size() << " stiffnesses, activation: " << activationText << "\n";
    ForwardResult result = runForward(model, params, loaded.strides, grid, source, options,
                                      fo.speed, forwardProgressPrinter());
    result.warnings.insert(result.warnings.begin(), loaded.warnings.begin(), loaded.warnings.end());
    warnUnusedTimeConstants(fo, source, activationText, result);
    const ForwardInputs inputs =
        forwardRecord(fo, loaded, modelPath, params, context, options, activationText);
    setStage("writing " + out);
    const Warnings writeWarnings = writeForward(out, result, params, inputs);
    printWarnings(result.warnings);
    printWarnings(writeWarnings);
    std::cout << describeForward(result, params) << "results: " << fo.out
              << "/ (summary.csv, strides.csv, events.csv, summary.json, series/); figures and "
                 "report.html: exotendon plot "
              << fo.out << "\n";
    return 0;
}
}  // namespace

Command addForwardCommand(CLI::App& app, const Context& context) {
    auto fo = std::make_shared<ForwardCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "forward",
        "forward simulation (SUNDIALS CVODE; the fast tabulated model or, with --engine simbody, "
        "the Simbody force elements) with per-stride energetics (docs/model.md §8)");
    fo->in.addTo(*cli);
    cli->add_option("--engine", fo->engine,
                    "fast: the core muscle and clutch functions on the MTU path tabulated from "
                    "the Simbody model, integrated by CVODE; simbody: the Simbody system with its "
                    "MuscleForce and ClutchSpringForce elements, realized in every CVODE "
                    "right-hand side (same equations, ~10x slower)")
        ->capture_default_str()
        ->check(CLI::IsMember({"fast", "simbody"}));
    cli->add_option("--mode", fo->mode, "prescribed (theta from the data) or free (foot rotates)")
        ->capture_default_str()
        ->check(CLI::IsMember({"prescribed", "free"}));
    addStiffnessOption(*cli, fo->stiffness);
    auto* fromK = cli->add_option("--activation-from-k", fo->activationFromK,
                                  "activation of the inverse replay at this K/K_SEE, or 'same' "
                                  "(the simulated stiffness; reproduces the inverse)")
                      ->capture_default_str();
    cli->add_option("--activation", fo->activationFile,
                    "CSV/.sto with time and 'activation' (used as given) or 'excitation' "
                    "(through the activation dynamics)")
        ->excludes(fromK);
    cli->add_option("--strides", fo->strides, "strides in a row (periodic input)")
        ->capture_default_str()
        ->check(wholeNumber(1, 1000000));
    cli->add_option("--rtol", fo->rtol,
                    "CVODE relative tolerance (1e-14 to 1e-4; free mode at most 1e-5: what the "
                    "round trip tolerates, docs/forward.md)")
        ->capture_default_str()
        ->check(relativeTolerance());
    cli->add_option("--atol", fo->atol,
                    "CVODE absolute tolerance (normalised states; at most 1e-6)")
        ->capture_default_str()
        ->check(absoluteTolerance());
    cli->add_option("--tau-act", fo->tauAct, "activation time constant [s]")
        ->capture_default_str()
        ->check(positiveNumber());
    cli->add_option("--tau-deact", fo->tauDeact, "deactivation time constant [s]")
        ->capture_default_str()
        ->check(positiveNumber());
    addProminenceOption(*cli, fo->prominenceDeg);
    addSpeedOption(*cli, fo->speed);
    addClutchEventOptions(*cli, fo->engage, fo->disengage);
    addPassiveExcessOption(*cli, fo->passiveExcess);
    cli->add_option("--triceps", fo->triceps,
                    "lumped: the one plantarflexor (the paper); split: also the soleus and the "
                    "gastrocnemius of Rajagopal et al. 2016 (models/triceps_rajagopal2016.json), "
                    "each driven by the split inverse replay's activation, the knee angle "
                    "prescribed from the input; prescribed mode on either engine, free mode (a "
                    "foot of their own under both units and the exo) on the fast engine; "
                    "per-unit columns in strides.csv and series, the figure triceps "
                    "(docs/model.md §13.2)")
        ->capture_default_str()
        ->check(CLI::IsMember({"lumped", "split"}));
    addKneeFlexionSignOption(*cli, fo->kneeFlexionSign);
    cli->add_option("--out", fo->out, "output folder (replaced whole when complete)")
        ->capture_default_str();
    return {cli, [fo, &context] { return runForwardCommand(*fo, context); }};
}

}  // namespace exotendon::app
