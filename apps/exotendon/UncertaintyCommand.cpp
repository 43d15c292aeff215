// exotendon uncertainty: Monte Carlo and Sobol' indices of the sweet spot under uncertain model
// parameters (batch/Uncertainty.h).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "exotendon/batch/Uncertainty.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/report/Plot.h"

namespace exotendon::app {

namespace {

struct UncertaintyCliOptions {
    std::string spec;
    std::size_t jobs = 1;
    SweepCliOptions sweep;
};

int runUncertaintyCommand(const UncertaintyCliOptions& uo, const Context& context) {
    const SweepCliOptions& so = uo.sweep;
    const std::string modelPath = so.in.modelPath(context);
    const ModelParams params = loadModelFile(modelPath);
    const InputOptions::Loaded loaded = so.in.loadStrides(params, context);
    const UncertaintySpec spec = readUncertaintySpec(uo.spec, params);
    std::vector<std::string> inputs = loaded.inputFiles(modelPath);
    inputs.push_back(uo.spec);
    const std::string out = checkOutputFolder(so.out, "uncertainty", inputs);
    SweepOptions options;
    options.stiffnessFractions = parseStiffnessGrid(so.stiffness);
    options.clutch.prominenceThreshold = units::fromDegrees(so.prominenceDeg);
    options.clutch.engage = parseClutchEvent(so.engage, "--engage");
    options.clutch.disengage = parseClutchEvent(so.disengage, "--disengage");
    options.speed = so.speed;
    options.passiveExcess = toPassiveExcessPolicy(so.passiveExcess);
    options.keepSeries = false;
    printWarnings(loaded.warnings);
    const AnkleModel model(params);
    std::vector<std::string> keys;
    for (const auto& p : spec.parameters) keys.push_back(p.first);
    const SweetSpotModel sweeps(model, params, loaded.strides, options, keys);
    const std::size_t d = keys.size();
    std::cout << "uncertainty: " << spec.draws << " Monte Carlo draw(s)"
              << (spec.sobolSamples > 0 ? " and " + std::to_string(spec.sobolSamples * (d + 2)) +
                                              " sweeps of a Saltelli design (N = " +
                                              std::to_string(spec.sobolSamples) + ", " +
                                              std::to_string(d) + " parameters)"
                                        : std::string())
              << " of " << loaded.strides.size() << " stride(s) on " << uo.jobs
              << " thread(s), seed " << spec.seed << "\n"
              << std::flush;
    const auto start = std::chrono::steady_clock::now();
    std::size_t lastPercent = 0;
    const UncertaintyResult result =
        runUncertainty(sweeps, spec, uo.jobs, [&](std::size_t done, std::size_t total) {
            const std::size_t percent = done * 10 / total;
            if (percent == lastPercent && done != total) return;
            lastPercent = percent;
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::cerr << "uncertainty: " << done << "/" << total << " sweeps, "
                      << formatValue("%.1f", elapsed) << " s"
                      << (done < total
                              ? ", about " +
                                    formatValue("%.0f", elapsed / static_cast<double>(done) *
                                                            static_cast<double>(total - done)) +
                                    " s left"
                              : std::string())
                      << "\n";
        });
    UncertaintyInputs ui;
    ui.description = loaded.description;
    ui.files = loaded.files;
    ui.modelFile = modelPath;
    ui.specFile = uo.spec;
    ui.command = context.command;
    ui.kFractions = normalizeStiffnessGrid(options.stiffnessFractions);
    setStage("writing " + out);
    printWarnings(writeUncertainty(out, result, spec, ui));
    const std::vector<std::string>& names = sweetSpotOutputNames();
    for (int o = 0; o < 3 && !result.draws.empty(); ++o) {
        std::vector<double> x;
        for (const SweetSpotOutput& s : result.draws)
            x.push_back(o == 0 ? s.percentKSee : o == 1 ? s.nmPerRad : s.saving);
        double mean = 0;
        for (double v : x) mean += v / static_cast<double>(x.size());
        std::sort(x.begin(), x.end());
        std::cout << "  " << names[o] << ": mean " << formatValue("%.4g", mean)
                  << ", 95 % of draws "
                  << formatValue("%.4g", x[static_cast<std::size_t>(0.025 * (x.size() - 1))])
                  << " … "
                  << formatValue("%.4g", x[static_cast<std::size_t>(0.975 * (x.size() - 1))])
                  << "\n";
    }
    for (std::size_t o = 0; o < result.sobol.size(); ++o)
        for (std::size_t i = 0; i < d; ++i)
            std::cout << "  " << names[o] << " <- " << keys[i]
                      << ": S = " << formatValue("%.3f", result.sobol[o].first[i])
                      << ", S_T = " << formatValue("%.3f", result.sobol[o].total[i]) << "\n";
    std::cout << "results: " << so.out << "/ (draws.csv, sobol.csv, uncertainty.json)\n";
    if (!so.noPlots) {
        std::string script;
        try {
            script = findResource("scripts/plot_uncertainty.py", context.argv0);
            const PlotOutcome p = makePlots(out, script);
            if (p.ok)
                std::cout << "figures: " << so.out << "/figures/ (uncertainty_histograms, "
                          << "sensitivity)\n";
            else if (!p.message.empty())
                std::cerr << p.message << "\n";
        } catch (const InputError& e) {
            std::cerr << "warning: no figures: " << e.what() << "\n";
        }
    }
    return 0;
}

}  // namespace

Command addUncertaintyCommand(CLI::App& app, const Context& context) {
    auto uo = std::make_shared<UncertaintyCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "uncertainty",
        "Monte Carlo and Sobol' indices of the sweet spot under uncertain model parameters "
        "(README: Uncertainty)");
    cli->add_option("params", uo->spec, "the uncertainty file (JSON: distributions per parameter)")
        ->required();
    SweepCliOptions& s = uo->sweep;
    s.out = "results/uncertainty";
    s.in.addTo(*cli);
    cli->add_option("--stiffness", s.stiffness,
                    "K_EXO as fractions of K_SEE: start:step:stop or a comma list")
        ->capture_default_str();
    cli->add_option("--prominence", s.prominenceDeg, "minimum turning-point prominence [deg]")
        ->capture_default_str()
        ->check(nonNegativeNumber());
    cli->add_option("--engage", s.engage, "clutch engage: auto, PCT (stride %) or ANGLEdeg")
        ->capture_default_str();
    cli->add_option("--disengage", s.disengage, "clutch disengage: auto, PCT or ANGLEdeg")
        ->capture_default_str();
    cli->add_option("--speed", s.speed, "walking speed [m/s], for cost per distance")
        ->check(positiveNumber());
    addPassiveExcessOption(*cli, s.passiveExcess);
    cli->add_option("--jobs", uo->jobs, "sweeps run at once (threads)")
        ->capture_default_str()
        ->check(wholeNumber(1, 1024));
    cli->add_option("--out", s.out, "output folder (replaced whole when complete)")
        ->capture_default_str();
    cli->add_flag("--no-plots", s.noPlots, "do not make the figures");
    return {cli, [uo, &context] { return runUncertaintyCommand(*uo, context); }};
}

}  // namespace exotendon::app
