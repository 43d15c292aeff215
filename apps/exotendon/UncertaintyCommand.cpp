// exotendon uncertainty: Monte Carlo and Sobol' indices of the sweet spot under uncertain model
// parameters (batch/Uncertainty.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "exotendon/batch/BatchFolder.h"
#include "exotendon/batch/Uncertainty.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/Table.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/report/Plot.h"

namespace exotendon::app {

namespace {

struct UncertaintyCliOptions {
    std::string spec;
    std::size_t jobs = 1;
    std::string shard;
    SweepCliOptions sweep;
};

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

std::string hex64(std::uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

/// Progress on stderr every 10 % and at least every kProgressSeconds, with the estimated time
/// left (issue 31: a run of 10⁶ draws printed nothing for minutes).
constexpr double kProgressSeconds = 2.0;
std::function<void(std::size_t, std::size_t)> progressPrinter() {
    auto start = std::chrono::steady_clock::now();
    auto last = std::make_shared<std::size_t>(0);
    auto lastTime = std::make_shared<double>(0.0);
    return [start, last, lastTime](std::size_t done, std::size_t total) {
        const std::size_t tenth = done * 10 / total;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (tenth == *last && done != total && elapsed - *lastTime < kProgressSeconds) return;
        *last = tenth;
        *lastTime = elapsed;
        std::cerr << "uncertainty: " << done << "/" << total << " sweeps, "
                  << formatValue("%.1f", elapsed) << " s"
                  << (done < total
                          ? ", about " +
                                formatValue("%.0f", elapsed / static_cast<double>(done) *
                                                        static_cast<double>(total - done)) +
                                " s left"
                          : std::string())
                  << "\n";
    };
}

void uncertaintyPlots(const std::string& out, const std::string& shown, bool svg,
                      const Context& context) {
    try {
        const std::string script = findResource("scripts/plot_uncertainty.py", context.argv0);
        const PlotOutcome p = makePlots(out, script, kDefaultPython, svg);
        if (p.ok)
            std::cout << "figures: " << shown << "/figures/ (uncertainty_histograms, "
                      << "sensitivity)\n";
        else if (!p.message.empty())
            std::cerr << plotMessage(p) << "\n";
    } catch (const InputError& e) {
        std::cerr << "warning: no figures: " << e.what() << "\n";
    }
}

void printSummary(const UncertaintyResult& result, const std::vector<std::string>& keys,
                  const std::string& shown) {
    const std::vector<std::string>& names = sweetSpotOutputNames();
    printWarnings(result.warnings);
    for (int o = 0; o < 3 && !result.draws.empty(); ++o) {
        const OutputStatistics st = describeOutput(result.draws, o);
        std::cout << "  " << names[o] << ": mean " << formatValue("%.4g", st.mean)
                  << ", 95 % of draws " << formatValue("%.4g", st.q2_5) << " … "
                  << formatValue("%.4g", st.q97_5)
                  << (result.edges.reliable()
                          ? std::string()
                          : " (UNRELIABLE: " + std::to_string(result.edges.upper) + " of " +
                                std::to_string(result.edges.draws) +
                                " draws at the grid's largest stiffness)")
                  << "\n";
    }
    for (std::size_t o = 0; o < result.sobol.size(); ++o) {
        if (!result.sobol[o].varies) {
            std::cout << "  " << names[o] << ": does not vary over the Saltelli design (sd "
                      << formatValue("%.3g", std::sqrt(result.sobol[o].variance))
                      << ", rounding level): its Sobol' indices are undefined; no parameter of the "
                         "uncertainty file changes it under these options\n";
            continue;
        }
        for (std::size_t i = 0; i < keys.size(); ++i)
            std::cout << "  " << names[o] << " <- " << keys[i]
                      << ": S = " << formatValue("%.3f", result.sobol[o].first[i])
                      << ", S_T = " << formatValue("%.3f", result.sobol[o].total[i]) << "\n";
    }
    std::cout << "results: " << shown << "/ (draws.csv, sobol.csv, uncertainty.json)\n";
}

/// The sweeps' options; with `--triceps split` the triceps file and every stride's knee too.
SweepOptions uncertaintySweepOptions(const SweepCliOptions& so, const InputOptions::Loaded& loaded,
                                     const ModelParams& params, const Context& context) {
    SweepOptions options;
    options.stiffnessFractions = parseStiffnessGrid(so.stiffness, "--stiffness");
    options.clutch.prominenceThreshold = units::fromDegrees(so.prominenceDeg);
    parseClutchEvents(so.engage, so.disengage, options.clutch, "--engage", "--disengage");
    options.speed = so.speed;
    applySweepModelOptions(so.model, options);
    applyTricepsInputs(so.model, loaded, params, context, options);
    options.keepSeries = false;
    return options;
}

/// Refuses a run that would not fit the memory budget; returns its estimate. Held until written:
/// each sweep's parameter row and outputs, and its line of draws.csv (three times over at 16
/// bytes a cell); each thread replays one sweep's summaries, and with `--triceps split` holds both
/// units' series at every stiffness of a stride (sweepTriceps).
std::uint64_t checkUncertaintyMemory(const UncertaintyCliOptions& uo, const UncertaintySpec& spec,
                                     const InputOptions::Loaded& loaded,
                                     const SweepOptions& options) {
    const std::size_t d = spec.parameters.size();
    const std::uint64_t samples = sampleCount(loaded.strides);
    const std::uint64_t count = spec.draws + spec.sobolSamples * (d + 2);
    const std::uint64_t perSweep = 64 + 8 * (d + 4) + 3 * 16 * (d + 5);
    const std::uint64_t threads = std::max<std::size_t>(uo.jobs, 1);
    const std::uint64_t units =
        options.triceps.split ? 2 * (options.stiffnessFractions.size() + 1) * threads : 0;
    const std::uint64_t memory =
        count * perSweep + MemoryBudget::seriesBytes(samples, 2 * threads + units);
    memoryBudgetOf(uo.sweep.in)
        .check(memory,
               "the uncertainty run (" + std::to_string(count) + " sweeps of " +
                   std::to_string(loaded.strides.size()) + " stride(s))",
               "every sweep's parameters and outputs are held until written, ≈ " +
                   MemoryBudget::format(perSweep) + " a sweep, besides a sweep's series per thread",
               "Use fewer draws or base samples");
    return memory;
}

void printUncertaintyStart(const UncertaintyCliOptions& uo, const UncertaintySpec& spec,
                           const InputOptions::Loaded& loaded, const Shard& shard,
                           std::size_t sweeps, std::uint64_t memory) {
    const std::size_t d = spec.parameters.size();
    std::cout << "uncertainty: " << spec.draws << " Monte Carlo draw(s)"
              << (spec.sobolSamples > 0 ? " and " + std::to_string(spec.sobolSamples * (d + 2)) +
                                              " sweeps of a Saltelli design (N = " +
                                              std::to_string(spec.sobolSamples) + ", " +
                                              std::to_string(d) + " parameters)"
                                        : std::string())
              << " of " << loaded.strides.size() << " stride(s)"
              << (shard.whole()
                      ? std::string()
                      : ", shard " + shard.text() + ": " + std::to_string(sweeps) + " sweeps")
              << " on " << uo.jobs << " thread(s), seed " << spec.seed << "; memory about "
              << MemoryBudget::format(memory) << " (--max-memory bounds it)\n"
              << std::flush;
}

/// The run record: what the parts and the whole record alike
RunInputs uncertaintyRecord(const UncertaintyCliOptions& uo, const InputOptions::Loaded& loaded,
                            const std::string& modelPath, const SweepOptions& options,
                            const Context& context) {
    RunInputs ui;
    ui.description = loaded.description;
    ui.files = loaded.files;
    ui.modelFile = modelPath;
    ui.specFile = uo.spec;
    ui.command = canonicalCommand(context, {"--out", "--jobs", "--shard"}, {"--no-plots", "--svg"});
    ui.kFractions = normalizeStiffnessGrid(options.stiffnessFractions);
    if (options.triceps.split) {  // §13.2 (the lumped record is unchanged)
        ui.triceps = "split";
        ui.kneeCompensation = toString(options.triceps.knee);
        ui.tricepsFile = tricepsFilePath(uo.sweep.model, context);
    }
    return ui;
}

/// Writes the part of the run `shard` computed (its sweeps `which` and their outputs).
void writeShard(const UncertaintyCliOptions& uo, const std::string& out, const Shard& shard,
                std::size_t totalSweeps, const RunInputs& ui, const std::vector<std::size_t>& which,
                const std::vector<SweetSpotOutput>& outputs) {
    UncertaintyShard part;
    part.index = shard.index;
    part.count = shard.count;
    part.totalSweeps = totalSweeps;
    part.specDigest = hex64(fnv1a64(detail::readText(uo.spec)));
    part.inputs = ui;
    part.sweeps = which;
    part.outputs = outputs;
    printWarnings(writeUncertaintyShard(out, part));
    std::cout << "shard " << shard.text() << " of the uncertainty run: " << uo.sweep.out
              << "/shard.json; combine the parts with exotendon merge\n";
}

int runUncertaintyCommand(const UncertaintyCliOptions& uo, const Context& context) {
    const SweepCliOptions& so = uo.sweep;
    const std::string modelPath = so.in.modelPath(context);
    const ModelParams params = loadModelFile(modelPath);
    const InputOptions::Loaded loaded =
        so.in.loadStrides(params, context, so.model.kneeFlexionSign);
    const UncertaintySpec spec = readUncertaintySpec(uo.spec, params);
    std::vector<std::string> inputs = loaded.inputFiles(modelPath);
    inputs.push_back(uo.spec);
    const std::string out = checkOutputFolder(so.out, "uncertainty", inputs);
    const SweepOptions options = uncertaintySweepOptions(so, loaded, params, context);
    printWarnings(loaded.warnings);
    const AnkleModel model(params);
    std::vector<std::string> keys;
    for (const auto& p : spec.parameters) keys.push_back(p.first);
    const SweetSpotModel sweeps(model, params, loaded.strides, options, keys);
    if (options.triceps.split) checkTricepsRanges(spec, options.triceps.params);
    printWarnings(sweeps.drawNotes());
    const Shard shard = !uo.shard.empty()
                            ? parseShard(uo.shard, "--shard")
                            : slurmShard(env("SLURM_ARRAY_TASK_ID"), env("SLURM_ARRAY_TASK_COUNT"),
                                         env("SLURM_ARRAY_TASK_MIN"));
    const std::uint64_t memory = checkUncertaintyMemory(uo, spec, loaded, options);
    const std::vector<std::vector<double>> rows = uncertaintySweeps(spec);
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (shard.owns(i)) which.push_back(i);
    printUncertaintyStart(uo, spec, loaded, shard, which.size(), memory);
    const std::vector<SweetSpotOutput> outputs =
        evaluateSweeps(sweeps, spec, rows, which, uo.jobs, progressPrinter());
    const RunInputs ui = uncertaintyRecord(uo, loaded, modelPath, options, context);
    setStage("writing " + out);
    if (!shard.whole()) {
        writeShard(uo, out, shard, rows.size(), ui, which, outputs);
        return 0;
    }
    const UncertaintyResult result = assembleUncertainty(spec, rows, outputs);
    printWarnings(writeUncertainty(out, result, spec, ui));
    printSummary(result, keys, so.out);
    if (!so.noPlots) uncertaintyPlots(out, so.out, so.svg, context);
    return 0;
}

}  // namespace

Command addUncertaintyCommand(CLI::App& app, const Context& context) {
    auto uo = std::make_shared<UncertaintyCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "uncertainty",
        "Monte Carlo and Sobol' indices of the sweet spot under uncertain model parameters "
        "(docs/batch.md)");
    cli->add_option("params", uo->spec, "the uncertainty file (JSON: distributions per parameter)")
        ->required();
    SweepCliOptions& s = uo->sweep;
    s.out = "results-uncertainty";
    s.in.addTo(*cli);
    addStiffnessOption(*cli, s.stiffness);
    addProminenceOption(*cli, s.prominenceDeg);
    addClutchEventOptions(*cli, s.engage, s.disengage);
    addSpeedOption(*cli, s.speed);
    addSweepModelOptions(*cli, s.model);
    cli->add_option("--jobs", uo->jobs, "sweeps run at once (threads)")
        ->capture_default_str()
        ->check(wholeNumber(1, 1024));
    cli->add_option("--shard", uo->shard,
                    "compute part I of N (sweeps i with i mod N = I-1; default from "
                    "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set); exotendon merge "
                    "combines the parts");
    cli->add_option("--out", s.out, "output folder (replaced whole when complete)")
        ->capture_default_str();
    cli->add_flag("--no-plots", s.noPlots, "do not make the figures");
    addSvgFlag(cli, s.svg);
    return {cli, [uo, &context] { return runUncertaintyCommand(*uo, context); }};
}

int mergeUncertainty(const std::vector<std::string>& dirs, const std::string& outDir, bool noPlots,
                     bool svg, const Context& context) {
    std::vector<UncertaintyShard> parts;
    for (const std::string& d : dirs) parts.push_back(readUncertaintyShard(d));
    const UncertaintyShard& first = parts.front();
    std::vector<int> seen(first.count + 1, 0);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const UncertaintyShard& p = parts[i];
        if (p.inputs.command != first.inputs.command || p.specDigest != first.specDigest ||
            p.totalSweeps != first.totalSweeps || p.count != first.count)
            throw InputError(dirs[i], 0, "",
                             "is a part of another uncertainty run than " + dirs.front() + " ('" +
                                 p.inputs.command + "' vs '" + first.inputs.command +
                                 "', or another uncertainty file or split)");
        if (p.index < 1 || p.index > p.count || seen[p.index]++)
            throw InputError(dirs[i], 0, "",
                             "is shard " + std::to_string(p.index) + "/" + std::to_string(p.count) +
                                 " again or out of range");
    }
    std::string missing;
    for (std::size_t s = 1; s <= first.count; ++s)
        if (!seen[s])
            missing += (missing.empty() ? "" : ", ") + std::to_string(s) + "/" +
                       std::to_string(first.count);
    if (!missing.empty())
        throw InputError("merge: shard(s) " + missing + " not given; merge needs every part");
    // the run's own files, read again (paths as the run recorded them) and checked
    const ModelParams params = loadModelFile(first.inputs.modelFile);
    const std::string text = detail::readText(first.inputs.specFile);
    if (hex64(fnv1a64(text)) != first.specDigest)
        throw InputError(first.inputs.specFile, 0, "",
                         "changed since the shards were computed (its digest differs); run them "
                         "again");
    const UncertaintySpec spec = parseUncertaintySpec(text, first.inputs.specFile, params);
    const std::vector<std::vector<double>> rows = uncertaintySweeps(spec);
    if (rows.size() != first.totalSweeps)
        throw InputError(first.inputs.specFile, 0, "", "gives another number of sweeps");
    std::vector<SweetSpotOutput> outputs(rows.size());
    std::vector<char> filled(rows.size(), 0);
    for (std::size_t i = 0; i < parts.size(); ++i)
        for (std::size_t k = 0; k < parts[i].sweeps.size(); ++k) {
            const std::size_t s = parts[i].sweeps[k];
            if (s >= rows.size() || s % first.count != parts[i].index - 1 || filled[s])
                throw InputError(dirs[i], 0, "",
                                 "holds sweep " + std::to_string(s + 1) + ", which is not its own");
            outputs[s] = parts[i].outputs[k];
            filled[s] = 1;
        }
    for (std::size_t s = 0; s < rows.size(); ++s)
        if (!filled[s])
            throw InputError("merge: sweep " + std::to_string(s + 1) + " is in no part");
    std::vector<std::string> inputs = first.inputs.files;
    inputs.push_back(first.inputs.modelFile);
    inputs.push_back(first.inputs.specFile);
    const std::string out = checkOutputFolder(outDir, "uncertainty", inputs);
    const UncertaintyResult result = assembleUncertainty(spec, rows, outputs);
    setStage("writing " + out);
    printWarnings(writeUncertainty(out, result, spec, first.inputs));
    std::vector<std::string> keys;
    for (const auto& p : spec.parameters) keys.push_back(p.first);
    printSummary(result, keys, outDir);
    if (!noPlots) uncertaintyPlots(out, outDir, svg, context);
    return 0;
}

}  // namespace exotendon::app
