// exotendon: the command-line program. It parses options and wires the library's layers
// together; it holds no physics.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/gait/HeelStrikes.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/Table.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "exotendon/sweep/Sweep.h"
#include "exotendon/sweep/SweepOutput.h"

namespace {

using namespace exotendon;
constexpr double kDeg = M_PI / 180;

std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// Options that choose the model and the strides, shared by the subcommands.
struct InputOptions {
    std::string argv0;
    std::string model;
    std::string stride;
    std::string kinematics, moments, grf, grfColumn, heelStrikes;
    std::string side = "r", angleColumn, momentColumn;
    bool periodic = false;
    double grfThreshold = 20.0;
    std::size_t resample = 0;
    double scaleToMass = 0;

    void addTo(CLI::App& app) {
        app.add_option("--model", model, "model file (JSON); default: models/baseline.json");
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
            ->check(CLI::PositiveNumber);
        app.add_option("--heel-strikes", heelStrikes, "heel-strike times [s], comma-separated");
        app.add_flag("--periodic", periodic, "the whole input is one periodic stride");
        app.add_option("--resample", resample, "points per stride (cubic); 0 = use the samples");
        app.add_option("--scale-to-mass", scaleToMass,
                       "subject mass [kg]: moments are scaled by model mass / this")
            ->check(CLI::PositiveNumber);
    }

    std::string modelPath() const {
        return model.empty() ? findResource("models/baseline.json", argv0) : model;
    }

    // The strides to analyse, with the moment scale applied; `heelStrikeTimes` receives the
    // heel strikes used, `description` what the input was.
    std::vector<Stride> loadStrides(const ModelParams& params, Warnings& warnings,
                                    std::vector<double>& heelStrikeTimes, std::string& description,
                                    std::vector<std::string>& files) const {
        std::vector<Stride> strides;
        const bool trialInput = !kinematics.empty() || !moments.empty();
        if (trialInput && !stride.empty())
            throw InputError("give either --stride or --kinematics/--moments, not both");
        if (!trialInput && (!grf.empty() || !heelStrikes.empty()))
            throw InputError("--grf and --heel-strikes need --kinematics and --moments");
        if (trialInput) {
            if (kinematics.empty() || moments.empty())
                throw InputError("--kinematics and --moments go together");
            const int eventSources = !grf.empty() + !heelStrikes.empty() + periodic;
            if (eventSources != 1)
                throw InputError(
                    "with --kinematics/--moments give exactly one of --grf, "
                    "--heel-strikes or --periodic");
            TrialColumns columns;
            columns.side = side[0];
            columns.angleColumn = angleColumn;
            columns.momentColumn = momentColumn;
            const Trial trial = loadTrial(kinematics, moments, columns);
            warnings.insert(warnings.end(), trial.warnings.begin(), trial.warnings.end());
            files = {kinematics, moments};
            description = trial.source;
            if (periodic) {
                strides.push_back(periodicStride(trial.time, trial.angle, trial.pfMoment,
                                                 trial.source, warnings));
            } else {
                if (!grf.empty()) {
                    const Table g = readTable(grf);
                    warnings.insert(warnings.end(), g.warnings.begin(), g.warnings.end());
                    const std::string column =
                        grfColumn.empty() ? defaultGrfColumn(g, side[0]) : grfColumn;
                    HeelStrikeOptions hs;
                    hs.threshold = grfThreshold;
                    heelStrikeTimes = detectHeelStrikes(g.time(), g.column(column), hs);
                    files.push_back(grf);
                    description += ", heel strikes from " + grf + " [" + column + "]";
                    if (heelStrikeTimes.size() < 2)
                        throw InputError(grf, 0, column,
                                         "found " + std::to_string(heelStrikeTimes.size()) +
                                             " heel strike(s) (vertical force rising through " +
                                             fmt("%g", grfThreshold) +
                                             " N); a stride needs two. Check --side, --grf-column "
                                             "or --grf-threshold, or use --heel-strikes");
                } else {
                    heelStrikeTimes = parseNumberList(heelStrikes, "--heel-strikes");
                }
                strides = cutStrides(trial, heelStrikeTimes, resample, warnings);
            }
        } else {
            const bool useDefault = stride.empty();
            const std::string path =
                useDefault ? findResource("data/default_stride.csv", argv0) : stride;
            strides.push_back(loadStrideCsv(path, useDefault || periodic, warnings));
            files = {path};
            description = useDefault ? "default stride (data/default_stride.csv: Rajagopal et al. "
                                       "2016 trial, 1.25 m/s, scaled to 70 kg)"
                                     : path;
        }
        if (resample > 0 && (!trialInput || periodic))
            for (Stride& s : strides) s = resampleStride(s, resample);
        if (scaleToMass > 0)
            for (Stride& s : strides)
                for (double& m : s.pfMoment) m *= params.body.mass / scaleToMass;
        return strides;
    }
};

void printWarnings(const Warnings& warnings) {
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
}

int runInfo(const InputOptions& in) {
    const std::string modelPath = in.modelPath();
    const ModelParams params = loadModelFile(modelPath);
    const AnkleModel model(params);
    Warnings warnings;
    std::vector<double> hs;
    std::string description;
    std::vector<std::string> files;
    const std::vector<Stride> strides = in.loadStrides(params, warnings, hs, description, files);
    printWarnings(warnings);
    std::cout << "model: " << params.name << " (" << modelPath << ")\n"
              << "input: " << description << "\n";
    for (const Stride& s : strides) {
        const Geometry g = calcGeometry(model, s.angle);
        auto range = [](const std::vector<double>& v, double scale, const char* f) {
            const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
            return fmt(f, *lo * scale) + " .. " + fmt(f, *hi * scale);
        };
        std::cout << "stride " << s.index << ": " << fmt("%.4f", s.duration()) << " s, " << s.size()
                  << " samples" << (s.periodic ? " (periodic)" : "") << "\n"
                  << "  ankle angle      " << range(s.angle, 1 / kDeg, "%.2f") << " deg\n"
                  << "  PF moment        " << range(s.pfMoment, 1, "%.1f") << " N m\n"
                  << "  MTU length       " << range(g.length, 1000, "%.2f") << " mm\n"
                  << "  moment arm       " << range(g.momentArm, 1000, "%.2f") << " mm\n";
    }
    return 0;
}

struct SweepCliOptions {
    std::string stiffness = "0:0.1:1";
    double prominenceDeg = 1.0;
    std::string engage = "auto", disengage = "auto";
    double speed = 0;
    std::string out = "results";
};

int runSweepCommand(const InputOptions& in, const SweepCliOptions& so, const std::string& command) {
    const std::string modelPath = in.modelPath();
    const ModelParams params = loadModelFile(modelPath);
    const AnkleModel model(params);
    SweepOptions options;
    options.stiffnessFractions = parseStiffnessGrid(so.stiffness);
    options.clutch.prominenceThreshold = so.prominenceDeg * kDeg;
    options.clutch.engage = parseClutchEvent(so.engage, "--engage");
    options.clutch.disengage = parseClutchEvent(so.disengage, "--disengage");
    options.speed = so.speed;
    Warnings warnings;
    SweepInputs inputs;
    const std::vector<Stride> strides =
        in.loadStrides(params, warnings, inputs.heelStrikes, inputs.description, inputs.files);
    std::cout << "sweeping " << strides.size() << " stride(s) over "
              << normalizeStiffnessGrid(options.stiffnessFractions).size() << " stiffnesses\n";
    SweepResult result = runSweep(model, params, strides, options);
    result.warnings.insert(result.warnings.begin(), warnings.begin(), warnings.end());
    inputs.modelFile = modelPath;
    inputs.command = command;
    inputs.momentScale = in.scaleToMass > 0 ? params.body.mass / in.scaleToMass : 1.0;
    inputs.speed = so.speed;
    inputs.prominenceThreshold = options.clutch.prominenceThreshold;
    inputs.engage = so.engage;
    inputs.disengage = so.disengage;
    inputs.resample = in.resample;
    std::cout << "writing " << strides.size() * result.kFractions.size() * 2 + 3 << " files\n";
    const Warnings writeWarnings = writeSweep(so.out, result, params, inputs);
    printWarnings(result.warnings);
    printWarnings(writeWarnings);
    std::cout << describeSweep(result, params) << "results: " << so.out << "/ (summary.csv, "
              << "strides.csv, summary.json, series/)\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "exotendon: ankle plantarflexors with an elastic ankle exoskeleton (Sawicki & "
        "Khan 2016 model)"};
    app.require_subcommand(1);
    InputOptions in;
    in.argv0 = argc > 0 ? argv[0] : "";

    CLI::App* info = app.add_subcommand("info", "load the model and the strides and describe them");
    in.addTo(*info);

    SweepCliOptions so;
    CLI::App* sweep = app.add_subcommand(
        "sweep", "inverse replay over a stiffness sweep with per-stride energetics (SPEC 5-7)");
    in.addTo(*sweep);
    sweep
        ->add_option("--stiffness", so.stiffness,
                     "K_EXO as fractions of K_SEE: start:step:stop or a comma list")
        ->capture_default_str();
    sweep->add_option("--prominence", so.prominenceDeg, "minimum turning-point prominence [deg]")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    sweep->add_option("--engage", so.engage, "clutch engage: auto, PCT (stride %) or ANGLEdeg")
        ->capture_default_str();
    sweep->add_option("--disengage", so.disengage, "clutch disengage: auto, PCT or ANGLEdeg")
        ->capture_default_str();
    sweep->add_option("--speed", so.speed, "walking speed [m/s], for cost per distance")
        ->check(CLI::PositiveNumber);
    sweep->add_option("--out", so.out, "output folder (replaced whole when complete)")
        ->capture_default_str();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    std::string command = "exotendon";
    for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
    try {
        if (info->parsed()) return runInfo(in);
        if (sweep->parsed()) return runSweepCommand(in, so, command);
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const ModelParameterError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 3;
    } catch (const NumericalError& e) {
        std::cerr << "error: numerical failure: " << e.what() << "\n";
        return 4;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
