// exotendon sweep: inverse replay over a stiffness sweep with per-stride energetics.
#include <cmath>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "EvidenceOf.h"
#include "exotendon/calibrate/Calibration.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/output/CalibrationOutput.h"
#include "exotendon/output/SweepOutput.h"
#include "exotendon/report/Plot.h"
#include "exotendon/sweep/Sweep.h"

namespace exotendon::app {

namespace {
/// `files` and `file` (when not empty): the inputs an output folder may not hold
std::vector<std::string> withFile(std::vector<std::string> files, const std::string& file) {
    if (!file.empty()) files.push_back(file);
    return files;
}

/// sweep --calibrate: `params` fitted to the strides of `loaded` first (§9), the fitted model and
/// the calibration's record put into `inputs` (written beside the results)
void calibrateFirst(ModelParams& params, const InputOptions::Loaded& loaded, SweepInputs& inputs,
                    std::ostream& log, std::ostream& warn) {
    log << "calibrating " << params.name << " on " << loaded.strides.size()
        << " stride(s) first (docs/model.md §9; exotendon calibrate --help for the options)\n"
        << std::flush;
    const CalibrationOptions co;
    const CalibrationResult fit = calibrate(params, loaded.strides, nullptr, co);
    printWarnings(fit.warnings, warn);
    log << describeCalibration(fit);
    params = fit.fitted;
    params.description += "; fitted to " + loaded.description;
    inputs.fittedModelJson = modelToJson(params);
    // the calibration's record: the sweep's (strides, start model, command)
    inputs.calibrationJson = calibrationJson(fit, co, inputs);
}

std::string sweepJob(const SweepCliOptions& so, const Context& context, const std::string& command,
                     std::ostream& log, std::ostream& warn) {
    const std::string modelPath = so.in.modelPath(context, so.calibrate);
    ModelParams params = loadModelFile(modelPath);
    const InputOptions::Loaded loaded =
        so.in.loadStrides(params, context, so.model.kneeFlexionSign);
    // Before any work (a calibration takes seconds): may `--out` be written?
    const std::string tricepsFile = tricepsFilePath(so.model, context);
    const std::string out =
        checkOutputFolder(so.out, "sweep", withFile(loaded.inputFiles(modelPath), tricepsFile));
    // the model file: with --calibrate the start; the fitted one is written as model.json
    SweepInputs inputs = so.in.describeInputs(loaded, modelPath, params, context);
    inputs.tricepsFile = tricepsFile;
    inputs.command = command;  // a batch trial records its own sweep command
    if (so.calibrate) calibrateFirst(params, loaded, inputs, log, warn);
    const AnkleModel model(params);
    SweepOptions options;
    if (so.stiffnessRot.empty())
        options.stiffnessFractions = parseStiffnessGrid(so.stiffness, "--stiffness");
    else
        options.stiffnessRotational =
            parseRotationalStiffnessGrid(so.stiffnessRot, "--stiffness-rot");
    applySweepModelOptions(so.model, options);
    applyTricepsInputs(so.model, loaded, params, context, options);
    options.clutch.prominenceThreshold = units::fromDegrees(so.prominenceDeg);
    parseClutchEvents(so.engage, so.disengage, options.clutch, "--engage", "--disengage");
    options.speed = so.speed;
    const std::size_t stiffnesses =
        normalizeStiffnessGrid(so.stiffnessRot.empty() ? options.stiffnessFractions
                                                       : options.stiffnessRotational)
            .size();
    checkSeriesMemory(so.in, loaded.strides, stiffnesses, "the sweep", seriesPerStiffness(options));
    log << "sweeping " << loaded.strides.size() << " stride(s) over " << stiffnesses
        << " stiffnesses\n";
    SweepResult result = runSweep(model, params, loaded.strides, options);
    result.warnings.insert(result.warnings.begin(), loaded.warnings.begin(), loaded.warnings.end());
    inputs.speed = so.speed;
    inputs.prominenceThreshold = options.clutch.prominenceThreshold;
    inputs.engage = so.engage;
    inputs.disengage = so.disengage;
    inputs.evidence = evidenceOf(model, params, loaded.strides, options, result, context);
    if (!inputs.evidence.warning.empty()) result.warnings.push_back(inputs.evidence.warning);
    log << "writing " << loaded.strides.size() * result.kFractions.size() * 2 + 3 << " files\n";
    setStage("writing " + out);
    const Warnings writeWarnings = writeSweep(out, result, params, inputs);
    printWarnings(result.warnings, warn);
    printWarnings(writeWarnings, warn);
    log << describeSweep(result, params) << describeEvidence(inputs.evidence)
        << "results: " << so.out << "/ (summary.csv, strides.csv, summary.json, series/)\n";
    return out;
}

int runSweepCommand(const SweepCliOptions& so, const Context& context) {
    const std::string out = sweepJob(so, context, context.command, std::cout, std::cerr);
    if (!so.noPlots) reportPlots(out, context, so.svg);
    return 0;
}
}  // namespace

std::string runSweepJob(const SweepCliOptions& so, const Context& context,
                        const std::string& command, std::ostream& log, std::ostream& warn) {
    return sweepJob(so, context, command, log, warn);
}

Command addSweepCommand(CLI::App& app, const Context& context) {
    auto so = std::make_shared<SweepCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "sweep",
        "inverse replay over a stiffness sweep with per-stride energetics (docs/model.md §5-§7)");
    so->in.addTo(*cli);
    addStiffnessOption(*cli, so->stiffness);
    cli->add_option("--stiffness-rot", so->stiffnessRot,
                    "K_EXO in device units, K_EXO r^2 [N m/rad] (r the mean moment arm over the "
                    "strides): start:step:stop or a comma list; replaces --stiffness")
        ->excludes("--stiffness");
    addSweepModelOptions(*cli, so->model);
    addProminenceOption(*cli, so->prominenceDeg);
    addClutchEventOptions(*cli, so->engage, so->disengage);
    addSpeedOption(*cli, so->speed);
    cli->add_option("--out", so->out, "output folder (replaced whole when complete)")
        ->capture_default_str();
    cli->add_flag(
        "--calibrate", so->calibrate,
        "fit the model to the input strides first (docs/model.md §9), write it as model.json "
        "beside the results and sweep with it");
    cli->add_flag("--no-plots", so->noPlots, "do not make the figures and report.html");
    addSvgFlag(cli, so->svg);
    return {cli, [so, &context] { return runSweepCommand(*so, context); }};
}

}  // namespace exotendon::app
