#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "Commands.h"
#include "exotendon/api/Inputs.h"
#include "exotendon/batch/Manifest.h"
#include "exotendon/core/Compensation.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/gait/HeelStrikes.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/io/MemoryBudget.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/Table.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/sweep/Sweep.h"

namespace exotendon::app {

std::string optionName(const std::string& parameter) {
    // the library's parameter names (core/Errors.h SettingError) and this program's options
    static const std::map<std::string, std::string> options = {
        {"resample", "--resample"},
        {"heelStrikes", "--heel-strikes"},
        {"periodic", "--periodic"},
        {"scaleToMass", "--scale-to-mass"},
        {"stride", "--stride"},
        {"kinematics", "--kinematics"},
        {"moments", "--moments"},
        {"grf", "--grf"},
        {"grfColumn", "--grf-column"},
        {"grfThreshold", "--grf-threshold"},
        {"side", "--side"},
        {"engage", "--engage"},
        {"disengage", "--disengage"},
        {"maxEvaluations", "--max-evaluations"},
        {"fascicleNormalized", "--fascicle-normalized"},
        {"strideCount", "--strides"},
        {"stiffnessGrid", "--stiffness"},
        {"stiffnessRotational", "--stiffness-rot"},
        {"rotationalStiffnessGrid", "--stiffness-rot"},
        {"compensation", "--compensation"},
        {"metabolics", "--metabolics"},
        {"pfShare", "--pf-share"},
        {"deviceMass", "--device-mass"},
        {"triceps", "--triceps"},
        {"kneeCompensation", "--knee-compensation"},
        {"knee-compensation", "--knee-compensation"},
        {"kneeFlexionSign", "--knee-flexion-sign"},
        {"memoryBudget", "--max-memory"},
        {"calibrate", "--calibrate (or exotendon calibrate, then --model)"},
        {"out", "--out"}};
    const auto it = options.find(parameter);
    return it == options.end() ? parameter : it->second;
}

void printWarnings(const Warnings& warnings, std::ostream& out) {
    for (const std::string& w : warnings)
        out << "warning: " << renderParameterNames(w, optionName) << "\n";
}

void printWarnings(const Warnings& warnings) { printWarnings(warnings, std::cerr); }

void addPassiveExcessOption(CLI::App& app, std::string& policy) {
    app.add_option("--passive-excess", policy,
                   "where passive muscle force exceeds the demand: deviate (reported, not costed) "
                   "or compensate (the dorsiflexors cancel it, costed in W_comp)")
        ->capture_default_str()
        ->check(CLI::IsMember({"deviate", "compensate"}));
}

void addStiffnessOption(CLI::App& app, std::string& grid) {
    app.add_option("--stiffness", grid,
                   "K_EXO as fractions of K_SEE: start:step:stop or a comma list")
        ->capture_default_str();
}

void addProminenceOption(CLI::App& app, double& prominenceDeg) {
    app.add_option("--prominence", prominenceDeg, "minimum turning-point prominence [deg]")
        ->capture_default_str()
        ->check(nonNegativeNumber());
}

void addClutchEventOptions(CLI::App& app, std::string& engage, std::string& disengage) {
    app.add_option("--engage", engage, "clutch engage: auto, PCT (stride %) or ANGLEdeg")
        ->capture_default_str();
    app.add_option("--disengage", disengage, "clutch disengage: auto, PCT or ANGLEdeg")
        ->capture_default_str();
}

void addSpeedOption(CLI::App& app, double& speed) {
    app.add_option("--speed", speed,
                   "walking speed [m/s], for the cost per distance (without it that column is left "
                   "empty: unknown)")
        ->check(positiveNumber());
}

void addDeviceMassOption(CLI::App& app, double& mass) {
    app.add_option("--device-mass", mass,
                   "the device's mass per leg [kg], priced by an added-mass coefficient in "
                   "W_total and the whole-body estimate (docs/model.md §13.4); 0 = not worn")
        ->capture_default_str()
        ->check(deviceMassValidator());
}

void addTricepsOptions(CLI::App& app, SweepModelChoices& choices) {
    app.add_option("--triceps", choices.triceps,
                   "the triceps surae: lumped (one uniarticular plantarflexor, the paper) or split "
                   "(soleus + gastrocnemius of Rajagopal et al. 2016, sharing the demand by equal "
                   "stress; needs the knee angle and moment, docs/model.md §13.2)")
        ->capture_default_str()
        ->check(CLI::IsMember({"lumped", "split"}));
    app.add_option("--knee-compensation", choices.kneeCompensation,
                   "price of the knee muscles' extra demand when the gastrocnemius's knee moment "
                   "changes, in W_total (needs --triceps split): none (the paper), constant (C of "
                   "§7) or muscle (docs/model.md §13.3)")
        ->capture_default_str()
        ->check(CLI::IsMember({"none", "constant", "muscle"}));
    app.add_option("--triceps-file", choices.tricepsFile,
                   "the soleus and gastrocnemius parameters for --triceps split (default "
                   "models/triceps_rajagopal2016.json)");
    addKneeFlexionSignOption(app, choices.kneeFlexionSign);
}

void addKneeFlexionSignOption(CLI::App& app, std::string& sign) {
    app.add_option("--knee-flexion-sign", sign,
                   "how the input's knee columns are signed, for --triceps split: positive "
                   "(flexion positive, Rajagopal et al. 2016's knee_angle_r) or negative (gait2392 "
                   "and the models derived from it, e.g. OpenSim's subject01: the knee angle and "
                   "moment are negated on reading); never guessed (docs/model.md §13.2)")
        ->capture_default_str()
        ->check(CLI::IsMember({"positive", "negative"}));
}

void addSweepModelOptions(CLI::App& app, SweepModelChoices& choices) {
    // (the choices and their help from the table of metabolic models, core/Metabolics.h)
    std::vector<std::string> models;
    for (const MetabolicModelRow& row : metabolicModelTable()) models.push_back(row.name);
    app.add_option("--metabolics", choices.metabolics,
                   "metabolic model that drives W_total (the sweet spot, the optimum): " +
                       metabolicModelNames() + " (every one is reported; docs/model.md §12)")
        ->capture_default_str()
        ->check(CLI::IsMember(models));
    app.add_option("--compensation", choices.compensation,
                   "price of the compensatory dorsiflexor moment: constant (C of §7) or muscle "
                   "(the modelled dorsiflexor's extra metabolic cost, §12)")
        ->capture_default_str()
        ->check(CLI::IsMember({"constant", "muscle"}));
    app.add_option("--pf-share", choices.pfShare,
                   "plantarflexors' share of whole-body metabolic cost, for the whole-body "
                   "estimate (§12)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    addPassiveExcessOption(app, choices.passiveExcess);
    addDeviceMassOption(app, choices.deviceMass);
    addTricepsOptions(app, choices);
}

void applySweepModelOptions(const SweepModelChoices& choices, SweepOptions& options) {
    options.metabolics = parseMetabolicModel(choices.metabolics);
    options.compensation = parseCompensation(choices.compensation);
    options.pfShare = choices.pfShare;
    options.passiveExcess = toPassiveExcessPolicy(choices.passiveExcess);
    options.deviceMass = choices.deviceMass;
    applyTricepsOptions(choices, options);
}

void applyTricepsOptions(const SweepModelChoices& choices, SweepOptions& options) {
    options.triceps.split = parseTricepsSplit(choices.triceps);
    options.triceps.knee = parseKneeCompensation(choices.kneeCompensation);
    if (!options.triceps.split && options.triceps.knee != KneeCompensation::None)
        throw SettingError("kneeCompensation", choices.kneeCompensation,
                           "prices the gastrocnemius's knee moment, which needs {triceps} split "
                           "(the lumped unit crosses the ankle only)");
    if (!options.triceps.split && !choices.tricepsFile.empty())
        throw SettingError("", "", "--triceps-file needs {triceps} split");
    if (!options.triceps.split &&
        parseKneeFlexionSign(choices.kneeFlexionSign) == KneeFlexionSign::Negative)
        throw SettingError("kneeFlexionSign", choices.kneeFlexionSign,
                           "signs the knee columns that {triceps} split reads (the lumped unit "
                           "crosses the ankle only)");
}

std::string tricepsFilePath(const SweepModelChoices& choices, const Context& context) {
    if (choices.triceps != "split") return "";
    return choices.tricepsFile.empty() ? findResource(kDefaultTricepsFile, context.argv0)
                                       : choices.tricepsFile;
}

void applyTricepsInputs(const SweepModelChoices& choices, const InputOptions::Loaded& loaded,
                        const ModelParams& params, const Context& context, SweepOptions& options) {
    if (!options.triceps.split) return;
    if (loaded.knees.size() != loaded.strides.size())
        throw SettingError(
            "triceps", "split",
            "needs the knee angle and moment of every stride: " + loaded.kneeMissing);
    options.triceps.params = loadTricepsFile(tricepsFilePath(choices, context), params);
    options.triceps.kneeAngle.clear();
    options.triceps.kneeMoment.clear();
    for (const Stride& k : loaded.knees) {
        options.triceps.kneeAngle.push_back(k.angle);
        options.triceps.kneeMoment.push_back(k.pfMoment);
    }
}

std::string sweepModelArguments(const SweepModelChoices& choices) {
    const SweepModelChoices defaults;
    std::string o;
    if (choices.metabolics != defaults.metabolics) o += " --metabolics " + choices.metabolics;
    if (choices.compensation != defaults.compensation)
        o += " --compensation " + choices.compensation;
    if (choices.pfShare != defaults.pfShare) o += " --pf-share " + formatNumber(choices.pfShare);
    if (choices.passiveExcess != defaults.passiveExcess)
        o += " --passive-excess " + choices.passiveExcess;
    if (choices.deviceMass != defaults.deviceMass)
        o += " --device-mass " + formatNumber(choices.deviceMass);
    if (choices.triceps != defaults.triceps) o += " --triceps " + choices.triceps;
    if (choices.kneeCompensation != defaults.kneeCompensation)
        o += " --knee-compensation " + choices.kneeCompensation;
    if (!choices.tricepsFile.empty()) o += " --triceps-file " + shellWord(choices.tricepsFile);
    if (choices.kneeFlexionSign != defaults.kneeFlexionSign)
        o += " --knee-flexion-sign " + choices.kneeFlexionSign;
    return o;
}

PassiveExcessPolicy toPassiveExcessPolicy(const std::string& policy) {
    if (policy == "deviate") return PassiveExcessPolicy::Deviate;
    if (policy == "compensate") return PassiveExcessPolicy::Compensate;
    throw InputError("--passive-excess must be deviate or compensate (got '" + policy + "')");
}

void InputOptions::addTo(CLI::App& app) {
    app.add_option("--model", model,
                   "model file (JSON); default: models/default_stride_calibrated.json on the "
                   "embedded default stride, models/baseline.json (M_bio) on your own data");
    app.add_option("--stride", stride,
                   "one stride as CSV: time [s], ankle_angle [rad] or ankle_angle_deg, "
                   "pf_moment [N m, plantarflexion positive]");
    app.add_option("--kinematics", kinematics, "inverse-kinematics file (.mot/.sto/.csv)");
    app.add_option("--moments", moments, "inverse-dynamics file (.sto), OpenSim sign");
    app.add_option("--side", side, "leg: r or l")->check(CLI::IsMember({"r", "l"}));
    app.add_option("--angle-column", angleColumn,
                   "ankle angle column (default ankle_angle_<side>)");
    app.add_option("--moment-column", momentColumn,
                   "ankle moment column (default ankle_angle_<side>_moment)");
    app.add_option("--grf", grf,
                   "ground reaction force file: heel strikes from its vertical force");
    app.add_option("--grf-column", grfColumn, "vertical force column of the GRF file");
    app.add_option("--grf-threshold", grfThreshold, "heel-strike force threshold [N]")
        ->check(positiveNumber());
    app.add_option("--heel-strikes", heelStrikes, "heel-strike times [s], comma-separated");
    app.add_flag("--periodic", periodic, "the whole input is one periodic stride");
    app.add_option("--resample", resample, "points per stride (cubic); 0 = use the samples")
        ->check(wholeNumber(0, kMaxResample));
    app.add_option("--scale-to-mass", scaleToMass,
                   "subject mass [kg]: moments are scaled by model mass / this")
        ->check(positiveNumber());
    app.add_option("--max-memory", maxMemory,
                   "memory budget, e.g. 8G (default: half the physical memory); a run whose "
                   "estimate exceeds it is refused before it starts")
        ->check(CLI::Validator(
            [](std::string& text) {
                try {
                    MemoryBudget::parse(text, "value");
                } catch (const InputError& e) {
                    return std::string(e.what()).substr(7);  // without "value: "
                }
                return std::string();
            },
            "SIZE"));
}

std::string InputOptions::modelPath(const Context& context, bool calibrationStart) const {
    if (!model.empty()) return model;
    if (usesDefaultStride() && !calibrationStart)
        return findResource("models/default_stride_calibrated.json", context.argv0);
    return findResource("models/baseline.json", context.argv0);
}

SweepInputs InputOptions::describeInputs(const Loaded& loaded, const std::string& modelPath,
                                         const ModelParams& params, const Context& context) const {
    SweepInputs inputs;
    inputs.description = loaded.description;
    inputs.files = loaded.files;
    inputs.heelStrikes = loaded.heelStrikes;
    inputs.modelFile = modelPath;
    inputs.command = context.command;
    inputs.momentScale = scaleToMass > 0 ? params.body.mass / scaleToMass : 1.0;
    inputs.resample = resample;
    return inputs;
}

InputOptions::Loaded InputOptions::loadStrides(const ModelParams& params, const Context& context,
                                               const std::string& kneeFlexionSign) const {
    setStage("reading the inputs");
    StrideFiles files;  // the façade reads them (api/Inputs.h)
    files.stride = stride;
    files.kinematics = kinematics;
    files.moments = moments;
    files.grf = grf;
    files.grfColumn = grfColumn;
    files.grfThreshold = grfThreshold;
    files.side = side[0];
    files.angleColumn = angleColumn;
    files.momentColumn = momentColumn;
    files.kneeFlexionSign = parseKneeFlexionSign(kneeFlexionSign);
    files.cutting.periodic = periodic;
    if (!heelStrikes.empty())
        files.cutting.heelStrikes = parseNumberList(heelStrikes, "--heel-strikes");
    files.cutting.resample = resample;
    files.cutting.scaleToMass = scaleToMass;
    files.argv0 = context.argv0;
    LoadedStrides in = exotendon::loadStrides(params, files);
    return {std::move(in.strides),    std::move(in.heelStrikes),  std::move(in.description),
            std::move(in.files),      std::move(in.warningTexts), std::move(in.knees),
            std::move(in.kneeMissing)};
}

}  // namespace exotendon::app
