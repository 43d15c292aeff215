// exotendon calibrate: fit the morphological parameters and an activation pattern to walking data
// (§9; docs/calibration.md).
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <thread>

#include "Commands.h"
#include "exotendon/calibrate/Calibration.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/FascicleFile.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/Table.h"
#include "exotendon/output/CalibrationOutput.h"
#include "exotendon/report/Plot.h"

namespace exotendon::app {

namespace {
struct CalibrateCliOptions {
    InputOptions in;
    std::string fascicle, fascicleColumn;
    bool fascicleNormalized = false;
    // the library's defaults (CalibrationOptions), defined there once
    inline static const CalibrationOptions kDefaults{};
    std::size_t nodes = kDefaults.nodeCount;
    std::size_t maxEvaluations = kDefaults.maxEvaluations;
    double timeBudget = kDefaults.timeBudget;
    unsigned seed = kDefaults.seed;
    int restarts = kDefaults.restarts;
    bool fitRestLength = kDefaults.fitRestLength;
    bool holdTendonSlackLength = !kDefaults.fitTendonSlackLength;
    double fascicleWeight = kDefaults.weights.fascicle,
           ascendingWeight = kDefaults.weights.ascendingLimb,
           isometricWeight = kDefaults.weights.isometric,
           smoothnessWeight = kDefaults.weights.smoothness,
           baselineWeight = kDefaults.weights.baseline, priorWeight = kDefaults.weights.prior;
    double rtol = kDefaults.forward.integrator.relativeTolerance,
           atol = kDefaults.forward.integrator.absoluteTolerance;
    double prominenceDeg = units::toDegrees(units::kDefaultProminence);
    bool noPlots = false;
    bool svg = false;  // --svg
    std::string out = "results-calibration";
};

std::string paramLine(const std::vector<CalibrationParameter>& ps) {
    std::string s;
    for (const CalibrationParameter& p : ps) {
        if (!p.fitted) continue;
        s += " " + p.name + " = " +
             (p.unit == "N/m" ? formatValue("%.1f N/mm", p.value / 1000)
                              : formatValue("%.5g", p.value) + (p.unit == "m" ? " m" : ""));
    }
    return s;
}

/// A calibration holds, per stride, its data's splines, the fit's series and the K_EXO = 0
/// replay, and per thread one forward stride and one replay: a few series per stride and thread.
void checkCalibrationMemory(const CalibrateCliOptions& co, const InputOptions::Loaded& loaded) {
    const std::uint64_t samples = sampleCount(loaded.strides);
    const std::uint64_t series = 3 + 2 * std::max(1u, std::thread::hardware_concurrency());
    memoryBudgetOf(co.in).check(MemoryBudget::seriesBytes(samples, series),
                                "the calibration (" + std::to_string(loaded.strides.size()) +
                                    " stride(s), " + std::to_string(samples) + " samples)",
                                "a few time series of every stride are held",
                                "Use fewer strides or samples ({resample})");
}

/// The measured fascicle lengths of --fascicle (none without it); --fascicle and
/// --fascicle-column go together.
FascicleSeries loadFascicleOption(const CalibrateCliOptions& co) {
    if (co.fascicle.empty() && !co.fascicleColumn.empty())
        throw InputError("--fascicle-column " + co.fascicleColumn +
                         " needs --fascicle FILE (the measured fascicle lengths)");
    if (!co.fascicle.empty() && co.fascicleColumn.empty()) {
        const Table table = readTable(co.fascicle);  // its own errors name the file
        std::string columns;
        for (std::size_t c = 1; c < table.labels.size(); ++c)
            columns += (columns.empty() ? "" : ", ") + table.labels[c];
        throw InputError(co.fascicle, 0, "",
                         "give --fascicle-column, the column of the fascicle lengths; the "
                         "columns after time are: " +
                             (columns.empty() ? std::string("(none)") : columns));
    }
    FascicleSeries fascicle;
    if (!co.fascicle.empty())
        fascicle = loadFascicleSeries(co.fascicle, co.fascicleColumn, co.fascicleNormalized);
    return fascicle;
}

CalibrationOptions calibrationOptions(const CalibrateCliOptions& co) {
    CalibrationOptions o;
    o.nodeCount = co.nodes;
    o.maxEvaluations = co.maxEvaluations;
    o.timeBudget = co.timeBudget;
    o.seed = co.seed;
    o.restarts = co.restarts;
    o.fitRestLength = co.fitRestLength;
    o.fitTendonSlackLength = !co.holdTendonSlackLength;
    o.weights.fascicle = co.fascicleWeight;
    o.weights.ascendingLimb = co.ascendingWeight;
    o.weights.isometric = co.isometricWeight;
    o.weights.smoothness = co.smoothnessWeight;
    o.weights.baseline = co.baselineWeight;
    o.weights.prior = co.priorWeight;
    o.forward.integrator.relativeTolerance = co.rtol;
    o.forward.integrator.absoluteTolerance = co.atol;
    o.forward.clutch.prominenceThreshold = units::fromDegrees(co.prominenceDeg);
    return o;
}

/// What is fitted to what, on stdout before the fit starts
void printCalibrationStart(const CalibrateCliOptions& co, const InputOptions::Loaded& loaded) {
    std::cout << "calibrating on " << loaded.strides.size() << " stride(s), " << co.nodes
              << " activation nodes, K_SEE, L_CE0/L_MTU0"
              << (co.holdTendonSlackLength ? " (L_SEE0 held)" : ", L_SEE0")
              << (co.fitRestLength ? " and L_MTU0" : " (L_MTU0 held)")
              << (co.fascicle.empty() ? ", moment only" : ", moment and fascicle lengths")
              << "; budget " << co.maxEvaluations << " evaluations"
              << (co.timeBudget > 0 ? formatValue(", %g s", co.timeBudget) : std::string()) << "\n"
              << std::flush;
}

/// The progress of the fit on stderr, at most twice a second
CalibrationProgressFn calibrationProgressPrinter() {
    auto last = std::chrono::steady_clock::now() - std::chrono::seconds(10);
    return [last](const CalibrationProgress& p) mutable {
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::milliseconds(500)) return;
        last = now;
        std::cerr << "[iter " << p.iteration << ", " << p.evaluations << " evals, "
                  << formatValue("%.1f s", p.seconds)
                  << (p.start ? ", restart " + std::to_string(p.start) : std::string())
                  << "] J = " << formatValue("%.4g", p.objective)
                  << ", best J = " << formatValue("%.4g", p.best.objective) << " (moment RMS "
                  << formatValue("%.2f", 100 * p.best.momentRmsRelative)
                  << " % of peak):" << paramLine(p.bestParameters) << "\n";
    };
}

int runCalibrateCommand(const CalibrateCliOptions& co, const Context& context) {
    const std::string modelPath = co.in.modelPath(context, true);
    const ModelParams start = loadModelFile(modelPath);
    const InputOptions::Loaded loaded = co.in.loadStrides(start, context);
    printWarnings(loaded.warnings);
    std::vector<std::string> inputFiles = loaded.inputFiles(modelPath);
    inputFiles.push_back(co.fascicle);
    const std::string out = checkOutputFolder(co.out, "calibrate", inputFiles);
    checkCalibrationMemory(co, loaded);
    const FascicleSeries fascicle = loadFascicleOption(co);
    const CalibrationOptions o = calibrationOptions(co);
    printCalibrationStart(co, loaded);
    CalibrationResult result =
        calibrate(start, loaded.strides, co.fascicle.empty() ? nullptr : &fascicle, o,
                  calibrationProgressPrinter());
    result.fitted.description += "; fitted to " + loaded.description;
    printWarnings(result.warnings);

    RunInputs inputs = co.in.describeInputs(loaded, modelPath, start, context);
    if (!co.fascicle.empty()) inputs.files.push_back(co.fascicle);
    inputs.fascicleFile = co.fascicle;
    inputs.fascicleColumn = co.fascicleColumn;
    inputs.fascicleNormalized = co.fascicleNormalized;
    setStage("writing " + out);
    const Warnings writeWarnings = writeCalibration(out, result, o, inputs);
    printWarnings(writeWarnings);
    std::cout << describeCalibration(result) << "results: " << co.out
              << "/ (model.json, calibration.json, activation_pattern.csv, fit.csv)\n";
    if (!co.noPlots) reportPlots(out, context, co.svg);
    return 0;
}
}  // namespace

Command addCalibrateCommand(CLI::App& app, const Context& context) {
    auto co = std::make_shared<CalibrateCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "calibrate",
        "fit K_SEE, L_CE0/L_MTU0, L_SEE0 (and L_MTU0) and an activation pattern to a trial's "
        "plantarflexion moment under the baseline conditions (docs/model.md §9)");
    co->in.addTo(*cli);
    // the start of the fit is M_bio on every input (InputOptions::modelPath, calibrationStart)
    cli->get_option("--model")->description(
        "start model file (JSON); default: models/baseline.json (M_bio)");
    cli->add_option("--fascicle", co->fascicle,
                    "measured fascicle lengths (CSV/.sto/.mot, time in the first column, on the "
                    "trial's time base)");
    cli->add_option("--fascicle-column", co->fascicleColumn, "column of the fascicle file");
    cli->add_flag("--fascicle-normalized", co->fascicleNormalized,
                  "the fascicle values are L_CE/L_CE0 (default: metres)");
    cli->add_option("--nodes", co->nodes, "activation pattern nodes over the stride")
        ->capture_default_str()
        ->check(wholeNumber(ActivationPattern::kMinNodes, ActivationPattern::kMaxNodes));
    cli->add_option("--max-evaluations", co->maxEvaluations,
                    "forward simulations the optimiser may spend")
        ->capture_default_str()
        ->check(wholeNumber(1, 1000000000));
    cli->add_option("--time-budget", co->timeBudget,
                    "wall-clock limit of the optimisation [s] (makes the result timing-dependent)")
        ->check(positiveNumber());
    cli->add_option("--seed", co->seed, "seed of the random restarts")
        ->capture_default_str()
        ->check(wholeNumber(0, 4294967295ULL));
    cli->add_option("--restarts", co->restarts,
                    "extra starts with K_SEE and L_CE0/L_MTU0 drawn within their bounds")
        ->capture_default_str()
        ->check(wholeNumber(0, 10000));
    cli->add_flag("--fit-rest-length", co->fitRestLength,
                  "also fit L_MTU0 (the origin height); held at the model's value by default");
    cli->add_flag("--hold-tendon-slack-length", co->holdTendonSlackLength,
                  "hold L_SEE0 at the model's value (fitted by default, docs/model.md §9)");
    cli->add_option("--baseline-weight", co->baselineWeight,
                    "w_b of the baseline-condition penalty (docs/model.md §9; 0 = off)")
        ->capture_default_str()
        ->check(nonNegativeNumber());
    cli->add_option("--prior-weight", co->priorWeight,
                    "w_p of the pull towards the start model's morphology")
        ->capture_default_str()
        ->check(nonNegativeNumber());
    cli->add_option("--fascicle-weight", co->fascicleWeight, "w_L of the fascicle term")
        ->capture_default_str()
        ->check(nonNegativeNumber());
    cli->add_option("--ascending-weight", co->ascendingWeight,
                    "w_asc of the ascending-limb penalty")
        ->capture_default_str()
        ->check(nonNegativeNumber());
    cli->add_option("--isometric-weight", co->isometricWeight,
                    "w_iso of the near-isometric stance penalty")
        ->capture_default_str()
        ->check(nonNegativeNumber());
    cli->add_option("--smoothness-weight", co->smoothnessWeight,
                    "w_s of the activation-node smoothness term")
        ->capture_default_str()
        ->check(nonNegativeNumber());
    cli->add_option("--rtol", co->rtol,
                    "CVODE relative tolerance (1e-14 to 1e-4: what the round trip tolerates, "
                    "docs/forward.md)")
        ->capture_default_str()
        ->check(relativeTolerance());
    cli->add_option("--atol", co->atol,
                    "CVODE absolute tolerance (normalised states; at most 1e-6)")
        ->capture_default_str()
        ->check(absoluteTolerance());
    addProminenceOption(*cli, co->prominenceDeg);
    cli->add_option("--out", co->out, "output folder (replaced whole when complete)")
        ->capture_default_str();
    cli->add_flag("--no-plots", co->noPlots, "do not make the figures");
    addSvgFlag(cli, co->svg);
    return {cli, [co, &context] { return runCalibrateCommand(*co, context); }};
}

}  // namespace exotendon::app
