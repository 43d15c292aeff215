// exotendon validate: the published stiffness studies (data/experiments) beside the model's
// sweeps on the given strides, for every model choice (§13).
#include <iostream>
#include <memory>

#include "Commands.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/output/ValidationOutput.h"
#include "exotendon/validate/Validation.h"

namespace exotendon::app {

namespace {
struct ValidateCliOptions {
    InputOptions in;
    std::string experiment = "all";
    std::string experiments;  // folder; empty = the program's data/experiments
    std::string metabolics = "all", compensation = "all";
    double pfShare = kDefaultPfShare;
    double prominenceDeg = units::toDegrees(units::kDefaultProminence);
    std::string engage = "auto", disengage = "auto";
    std::string passiveExcess = "deviate";
    std::string deviceMass = "0";  // KG per leg, or from-study (§13.4)
    SweepModelChoices triceps;     // --triceps, --knee-compensation, --triceps-file (§13.2)
    std::string out = "results-validate";
    bool noPlots = false;
    bool svg = false;  // --svg
};

int runValidateCommand(const ValidateCliOptions& vo, const Context& context) {
    const std::string folder =
        vo.experiments.empty() ? findResource("data/experiments", context.argv0) : vo.experiments;
    const std::vector<Experiment> experiments =
        selectExperiments(readExperimentFolder(folder), vo.experiment);
    const std::string modelPath = vo.in.modelPath(context);
    const ModelParams params = loadModelFile(modelPath);
    ValidationOptions options;
    options.choices = selectModelChoices(params.hasDorsiflexor, vo.compensation, vo.metabolics);
    const InputOptions::Loaded loaded =
        vo.in.loadStrides(params, context, vo.triceps.kneeFlexionSign);
    std::vector<std::string> inputs = loaded.inputFiles(modelPath);
    for (const Experiment& e : experiments) inputs.push_back(e.file);
    SweepInputs described = vo.in.describeInputs(loaded, modelPath, params, context);
    described.tricepsFile = tricepsFilePath(vo.triceps, context);
    if (!described.tricepsFile.empty()) inputs.push_back(described.tricepsFile);
    const std::string out = checkOutputFolder(vo.out, "validate", inputs);
    options.curveGrid = defaultCurveGrid();
    options.sweep.pfShare = vo.pfShare;
    options.sweep.clutch.prominenceThreshold = units::fromDegrees(vo.prominenceDeg);
    parseClutchEvents(vo.engage, vo.disengage, options.sweep.clutch);
    options.sweep.passiveExcess = toPassiveExcessPolicy(vo.passiveExcess);
    options.sweep.deviceMass = vo.deviceMass == "from-study"
                                   ? statedDeviceMass(experiments, "--device-mass")
                                   : std::stod(vo.deviceMass);  // checked by its validator
    applyTricepsOptions(vo.triceps, options.sweep);
    applyTricepsInputs(vo.triceps, loaded, params, context, options.sweep);
    const std::size_t grid = studyStiffnesses(experiments).size() + options.curveGrid.size();
    checkSeriesMemory(vo.in, loaded.strides, grid, "the validation's sweeps",
                      seriesPerStiffness(options.sweep));
    std::cout << "validating against " << experiments.size() << " stud"
              << (experiments.size() == 1 ? "y" : "ies") << " on " << loaded.strides.size()
              << " stride(s), " << options.choices.size() << " model choices"
              << (options.sweep.deviceMass > 0
                      ? ", a device of " + formatNumber(options.sweep.deviceMass) + " kg a leg worn"
                      : "")
              << "\n"
              << std::flush;
    const AnkleModel model(params);
    ValidationResult result = runValidation(model, params, loaded.strides, experiments, options);
    result.warnings.insert(result.warnings.begin(), loaded.warnings.begin(), loaded.warnings.end());
    setStage("writing " + out);
    const Warnings written =
        writeValidation(out, result, params, described, vo.in.usesDefaultStride());
    printWarnings(result.warnings, std::cerr);
    printWarnings(written, std::cerr);
    std::cout << calibrationStatement(described, vo.in.usesDefaultStride()) << "\n"
              << describeValidation(result) << "results: " << vo.out
              << "/ (validation.csv, validation.json)\n";
    if (!vo.noPlots) reportPlots(out, context, vo.svg);
    return 0;
}
}  // namespace

Command addValidateCommand(CLI::App& app, const Context& context) {
    auto vo = std::make_shared<ValidateCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "validate",
        "the published stiffness studies (data/experiments) beside the model's predictions on the "
        "given strides, for every model choice (docs/validation.md)");
    vo->in.addTo(*cli);
    cli->add_option("--experiment", vo->experiment, "the study to run (its `study` name) or all")
        ->capture_default_str();
    cli->add_option("--experiments", vo->experiments,
                    "folder of the study files (default: the program's data/experiments)");
    cli->add_option("--metabolics", vo->metabolics,
                    "metabolic model: all, minetti-alexander, umberger2010 or bhargava2004")
        ->capture_default_str()
        ->check(CLI::IsMember({"all", "minetti-alexander", "umberger2010", "bhargava2004"}));
    cli->add_option("--compensation", vo->compensation,
                    "price of the compensation: all, constant or muscle (§12)")
        ->capture_default_str()
        ->check(CLI::IsMember({"all", "constant", "muscle"}));
    cli->add_option("--pf-share", vo->pfShare,
                    "plantarflexors' share of whole-body metabolic cost, for the estimate")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    addProminenceOption(*cli, vo->prominenceDeg);
    addClutchEventOptions(*cli, vo->engage, vo->disengage);
    addPassiveExcessOption(*cli, vo->passiveExcess);
    cli->add_option("--device-mass", vo->deviceMass,
                    "the device's mass per leg worn in the studies: KG, or from-study (each "
                    "study file's protocol.device_mass_kg_per_leg); 0 = not priced (docs/model.md "
                    "§13.4, docs/validation.md)")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& text) {
                return text == "from-study" ? std::string() : deviceMassValidator()(text);
            },
            "from-study or KG"));
    addTricepsOptions(*cli, vo->triceps);
    cli->add_option("--out", vo->out, "output folder (replaced whole when complete)")
        ->capture_default_str();
    cli->add_flag("--no-plots", vo->noPlots, "do not make the figures and report.html");
    addSvgFlag(cli, vo->svg);
    return {cli, [vo, &context] { return runValidateCommand(*vo, context); }};
}

}  // namespace exotendon::app
