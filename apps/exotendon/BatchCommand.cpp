// exotendon batch: one sweep per row of a manifest (in parallel, by shards), then the
// population summary; exotendon merge: shard folders into the folder one unsharded run writes.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "Commands.h"
#include "exotendon/batch/BatchFolder.h"
#include "exotendon/batch/Manifest.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Parallel.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/MemoryBudget.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/Table.h"
#include "exotendon/report/Plot.h"

namespace exotendon::app {

namespace fs = std::filesystem;

namespace {

/// The exit code of a batch or merge in which some trials failed (failures.csv lists them).
constexpr int kSomeTrialsFailed = 6;

struct BatchCliOptions {
    std::string manifest;
    std::string out;
    std::size_t jobs = 1;
    std::string kind = "sweep";
    std::string shard;
    SweepCliOptions sweep;  ///< the sweep options shared by every trial
};

std::string absolute(const std::string& path) {
    return fs::absolute(fs::path(path)).lexically_normal().string();
}

/// The sweep options every trial gets, as text (part of each trial's command).
std::string trialOptions(const BatchCliOptions& bo) {
    const SweepCliOptions& s = bo.sweep;
    std::string o = "--stiffness " + shellWord(s.stiffness);
    if (s.prominenceDeg != units::toDegrees(units::kDefaultProminence))
        o += " --prominence " + formatNumber(s.prominenceDeg);
    if (s.engage != "auto") o += " --engage " + shellWord(s.engage);
    if (s.disengage != "auto") o += " --disengage " + shellWord(s.disengage);
    return o + sweepModelArguments(s.model);
}

/// The sweep of one trial: its options from the row and the batch.
SweepCliOptions sweepOptions(const TrialSpec& t, const BatchCliOptions& bo,
                             const std::string& out) {
    SweepCliOptions so = bo.sweep;
    InputOptions& in = so.in;
    in.model = t.model;
    in.stride = t.stride;
    in.kinematics = t.kinematics;
    in.moments = t.moments;
    in.grf = t.grf;
    in.grfColumn = t.grfColumn;
    for (double h : t.heelStrikes)
        in.heelStrikes += (in.heelStrikes.empty() ? "" : ",") + formatNumber(h);
    in.side = t.side;
    in.angleColumn = t.angleColumn;
    in.momentColumn = t.momentColumn;
    in.periodic = t.periodic;
    in.grfThreshold = t.grfThreshold;
    in.resample = t.resample;
    in.scaleToMass = t.mass;
    so.speed = t.speed;
    so.calibrate = t.calibrate;
    so.out = out;
    so.noPlots = true;
    return so;
}

/// "<manifest>:<line> (trial <id>): <what>" for an exception of one trial
std::string trialError(const ManifestRow& row, const std::string& manifest,
                       const std::string& what) {
    return manifest + ":" + std::to_string(row.line) + " (trial " + row.id + "): " + what;
}

/// Progress on stderr: counts and the estimated time left.
class Progress {
  public:
    Progress(std::size_t total, std::size_t skipped) : total_(total), skipped_(skipped) {}
    void done(const std::string& id, bool ok, const std::string& warnings) {
        std::lock_guard<std::mutex> lock(mutex_);
        std::istringstream lines(warnings);
        for (std::string line; std::getline(lines, line);)
            std::cerr << "trial " << id << ": " << line << "\n";
        ++done_;
        failed_ += !ok;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double left =
            elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
        std::cerr << "batch: " << done_ << "/" << total_ << " trials run (" << id
                  << (ok ? " done" : " FAILED") << "; " << failed_ << " failed"
                  << (skipped_ > 0 ? ", " + std::to_string(skipped_) + " finished before" : "")
                  << "), " << formatValue("%.1f", elapsed) << " s"
                  << (done_ < total_ ? ", about " + formatValue("%.0f", left) + " s left" : "")
                  << "\n"
                  << std::flush;
    }

  private:
    std::mutex mutex_;
    std::size_t total_, skipped_, done_ = 0, failed_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void populationPlots(const std::string& out, bool noPlots, bool svg, const Context& context) {
    if (noPlots) return;
    std::string script;
    try {
        script = findResource("scripts/plot_population.py", context.argv0);
    } catch (const InputError& e) {
        std::cerr << "warning: no population figures: " << e.what() << "\n";
        return;
    }
    const PlotOutcome outcome = makePlots(out, script, kDefaultPython, svg);
    if (outcome.ok)
        std::cout << "figures: " << out << "/figures/ (population_sweet_spot, population_curves)\n";
    else if (!outcome.message.empty())
        std::cerr << plotMessage(outcome) << "\n";
}

void report(const std::vector<Failure>& failures, std::size_t finished, const std::string& out) {
    std::cout << finished << " trial(s) finished, " << failures.size()
              << " failed; results: " << out
              << "/ (population.csv, population_curves.csv, failures.csv, trials/)\n";
    for (const Failure& f : failures) std::cout << "  failed: " << f.message << "\n";
}

/// The shard to run: --shard, else the job array's (SLURM_ARRAY_TASK_*), else the whole
Shard batchShard(const BatchCliOptions& bo) {
    const auto env = [](const char* name) {
        const char* v = std::getenv(name);
        return std::string(v ? v : "");
    };
    return !bo.shard.empty() ? parseShard(bo.shard, "--shard")
                             : slurmShard(env("SLURM_ARRAY_TASK_ID"), env("SLURM_ARRAY_TASK_COUNT"),
                                          env("SLURM_ARRAY_TASK_MIN"));
}

/// Checks the trials' shared options before anything is written.
void checkTrialOptions(const BatchCliOptions& bo) {
    parseStiffnessGrid(bo.sweep.stiffness, "--stiffness");
    ClutchOptions clutch;
    parseClutchEvents(bo.sweep.engage, bo.sweep.disengage, clutch, "--engage", "--disengage");
    if (!bo.sweep.in.maxMemory.empty()) MemoryBudget::parse(bo.sweep.in.maxMemory, "--max-memory");
}

BatchInfo batchInfo(const BatchCliOptions& bo, const std::string& manifestPath,
                    const Manifest& manifest, const Shard& shard) {
    BatchInfo info;
    info.manifest = manifestPath;
    info.rows = manifest.rows.size();
    info.kind = bo.kind;
    info.trialOptions = trialOptions(bo);
    info.command = "exotendon batch " + shellWord(manifestPath) + " --kind " + bo.kind + " " +
                   info.trialOptions;
    info.shard = shard;
    return info;
}

/// A trial to run: its row, spec, sweep command and the digests of its input files (read now).
struct BatchJob {
    const ManifestRow* row;
    TrialSpec spec;
    std::string command;
    std::map<std::string, std::string> inputs;
};

/// A row's outcome before it runs: its line, id and fault (none for a valid row)
RowOutcome rowOutcome(const ManifestRow& row) {
    RowOutcome o;
    o.line = row.line;
    o.id = row.id;
    o.error = row.error;
    return o;
}

/// The trial a valid row runs (`kind` calibrate+sweep fits every trial's model first)
TrialSpec trialSpecOf(const ManifestRow& row, const std::string& kind) {
    TrialSpec spec = row.spec;
    spec.calibrate = spec.calibrate || kind == "calibrate+sweep";
    return spec;
}

/// The shard's rows: an outcome per row (the faulty ones failed already), a job per valid row and
/// its id.
struct ShardRows {
    std::vector<BatchJob> candidates;
    std::vector<RowOutcome> outcomes;
    std::vector<std::string> ids;
};

ShardRows shardRows(const Manifest& manifest, const Shard& shard, const BatchCliOptions& bo,
                    const BatchInfo& info) {
    ShardRows out;
    for (const ManifestRow& row : manifest.rows) {
        if (!shard.owns(row.index)) continue;
        if (row.error.empty()) {
            out.ids.push_back(row.id);
            const TrialSpec spec = trialSpecOf(row, bo.kind);
            out.candidates.push_back({&row, spec, trialCommand(spec, info.trialOptions), {}});
        }
        out.outcomes.push_back(rowOutcome(row));
    }
    return out;
}

/// The jobs still to run: those that finished before (each verified against its record: read
/// and digest every input and output file) are marked finished; a record that no longer matches
/// says why the trial is redone.
std::vector<BatchJob> jobsToRun(ShardRows& rows, const BatchFolder& folder, std::size_t threads,
                                const std::string& manifestPath, std::size_t& skipped) {
    std::vector<BatchJob>& candidates = rows.candidates;
    std::vector<TrialState> states(candidates.size());
    parallelFor(candidates.size(), threads, [&](std::size_t i) {
        BatchJob& c = candidates[i];
        c.inputs = BatchFolder::digestInputs(c.spec.files());
        states[i] = folder.trialState(c.row->id, c.command, c.inputs);
    });
    for (std::size_t i = 0; i < candidates.size(); ++i)
        if (!states[i].redo.empty())
            std::cerr << "batch: trial " << candidates[i].row->id << " (" << manifestPath << ":"
                      << candidates[i].row->line << ") is run again: " << states[i].redo << "\n";
    std::vector<BatchJob> jobs;
    skipped = 0;
    for (std::size_t i = 0, k = 0; i < rows.outcomes.size(); ++i) {
        if (!rows.outcomes[i].error.empty()) continue;
        if (states[k].finished) {
            rows.outcomes[i].finished = true;
            ++skipped;
        } else {
            jobs.push_back(candidates[k]);
        }
        ++k;
    }
    return jobs;
}

/// Runs one trial and records it; returns its error ("" when it finished).
std::string runTrial(const BatchJob& job, const BatchCliOptions& bo, const BatchFolder& folder,
                     const std::string& manifestPath, const Context& context, Progress& progress) {
    std::ostringstream log, warn;
    std::string error;
    try {
        try {
            runSweepJob(sweepOptions(job.spec, bo, folder.trialDir(job.row->id)), context,
                        job.command, log, warn);
            folder.recordFinished(job.row->id, job.command, job.inputs);
        } catch (const NumericalError& e) {
            throw std::runtime_error(std::string("numerical failure: ") + e.what() + " (while " +
                                     stage() + ")");
        } catch (const std::bad_alloc&) {
            throw std::runtime_error("out of memory while " + stage());
        }
    } catch (const SettingError& e) {  // library parameters named as options
        error = trialError(*job.row, manifestPath, e.render(optionName));
    } catch (const std::exception& e) {
        error = trialError(*job.row, manifestPath, e.what());
        if (error.empty()) error = "failed";
    }
    progress.done(job.row->id, error.empty(), warn.str());
    return error;
}

int runBatch(BatchCliOptions bo, const Context& context) {
    if (bo.kind != "sweep" && bo.kind != "calibrate+sweep")
        throw InputError("--kind must be sweep or calibrate+sweep (got '" + bo.kind + "')");
    const std::string manifestPath = absolute(bo.manifest);
    const Manifest manifest = readManifest(manifestPath);
    const Shard shard = batchShard(bo);
    checkTrialOptions(bo);  // before anything is written
    std::vector<std::string> inputs = {manifestPath};
    for (const ManifestRow& r : manifest.rows)
        for (const std::string& f : r.spec.files()) inputs.push_back(f);
    const BatchInfo info = batchInfo(bo, manifestPath, manifest, shard);
    const BatchFolder folder(bo.out, info, inputs);
    setStage("running the batch " + manifestPath);

    ShardRows rows = shardRows(manifest, shard, bo, info);
    std::vector<RowOutcome>& outcomes = rows.outcomes;
    std::size_t skipped = 0;
    const std::vector<BatchJob> jobs = jobsToRun(rows, folder, bo.jobs, manifestPath, skipped);
    std::cerr << "batch: " << outcomes.size() << " trial(s)"
              << (shard.whole() ? "" : " in shard " + shard.text()) << ", " << jobs.size()
              << " to run on " << std::min(bo.jobs, std::max<std::size_t>(jobs.size(), 1))
              << " thread(s), " << skipped << " finished before (verified)\n";
    std::vector<std::string> errors(jobs.size());
    Progress progress(jobs.size(), skipped);
    parallelFor(jobs.size(), bo.jobs, [&](std::size_t i) {
        errors[i] = runTrial(jobs[i], bo, folder, manifestPath, context, progress);
    });
    for (std::size_t i = 0, k = 0; i < outcomes.size(); ++i) {
        if (outcomes[i].finished || !outcomes[i].error.empty()) continue;
        // the jobs are in the order of the rows they came from
        outcomes[i].finished = errors[k].empty();
        outcomes[i].error = errors[k];
        ++k;
    }
    folder.removeOtherTrials(rows.ids);
    const std::vector<Failure> failures = folder.finish(outcomes, bo.jobs);
    report(failures, outcomes.size() - failures.size(), folder.path().string());
    populationPlots(folder.path().string(), bo.sweep.noPlots, bo.sweep.svg, context);
    return failures.empty() ? 0 : kSomeTrialsFailed;
}

struct MergeCliOptions {
    std::vector<std::string> dirs;
    std::string out;
    bool noPlots = false;
    bool svg = false;  // --svg
};

/// Whether `dir` is a part of an uncertainty run (else a batch shard)
bool isUncertaintyShard(const std::string& dir) {
    const nlohmann::json m = nlohmann::json::parse(
        detail::readText((fs::path(dir) / AtomicDirectory::kManifest).string()), nullptr, false);
    return m.is_object() && m.value("kind", "") == "uncertainty-shard";
}

/// Checks that the folders are the parts of one split, every part once; returns shard index ->
/// position in `mo.dirs`.
std::map<std::size_t, std::size_t> mergeParts(const MergeCliOptions& mo,
                                              const std::vector<BatchInfo>& infos) {
    const BatchInfo& first = infos.front();
    std::map<std::size_t, std::size_t> byShard;
    for (std::size_t i = 0; i < infos.size(); ++i) {
        const BatchInfo& b = infos[i];
        if (b.command != first.command)
            throw InputError(mo.dirs[i], 0, "",
                             "is a batch of another manifest or other options than " +
                                 mo.dirs.front() + " ('" + b.command + "' vs '" + first.command +
                                 "')");
        if (b.rows != first.rows)  // the same command: the manifest changed between the shards
            throw InputError(mo.dirs[i], 0, "",
                             "ran on " + std::to_string(b.rows) + " rows of " + b.manifest + ", " +
                                 mo.dirs.front() + " on " + std::to_string(first.rows) +
                                 ": the manifest changed between the shards' runs; run every "
                                 "shard again on the same manifest, then merge");
        if (b.shard.count != first.shard.count)
            throw InputError(mo.dirs[i], 0, "",
                             "is shard " + b.shard.text() + ", " + mo.dirs.front() + " shard " +
                                 first.shard.text() + ": all must be parts of one split");
        if (!byShard.emplace(b.shard.index, i).second)
            throw InputError(mo.dirs[i], 0, "",
                             "is shard " + b.shard.text() + " again (also " +
                                 mo.dirs[byShard[b.shard.index]] + ")");
    }
    std::string missingShards;
    for (std::size_t s = 1; s <= first.shard.count; ++s)
        if (!byShard.count(s))
            missingShards += (missingShards.empty() ? "" : ", ") + std::to_string(s) + "/" +
                             std::to_string(first.shard.count);
    if (!missingShards.empty())
        throw InputError("merge: shard(s) " + missingShards + " not given; merge needs every part");
    return byShard;
}

/// The merged folder may be neither one of the parts nor inside or around one.
void checkMergeOut(const MergeCliOptions& mo) {
    const fs::path outPath = fs::weakly_canonical(fs::absolute(mo.out));
    auto within = [](const fs::path& inner, const fs::path& outer) {
        const fs::path rel = inner.lexically_relative(outer);
        return !rel.empty() && *rel.begin() != "..";
    };
    for (const std::string& d : mo.dirs) {
        const fs::path part = fs::weakly_canonical(fs::absolute(d));
        if (within(outPath, part) || within(part, outPath))
            throw InputError(mo.out, 0, "",
                             "is, contains or lies inside the folder to merge " + d +
                                 "; give a --out beside the parts");
    }
}

/// The merged outcome of `row`: finished here before, or copied from its shard, or the shard's
/// recorded failure; a row with neither is added to `missing`.
RowOutcome mergeRow(const ManifestRow& row, const BatchInfo& first, const BatchFolder& folder,
                    const std::string& ownerDir, const std::vector<Failure>& ownerFailures,
                    std::vector<std::string>& ids, std::vector<std::string>& missing) {
    RowOutcome o = rowOutcome(row);
    if (row.error.empty()) {
        ids.push_back(row.id);
        const TrialSpec spec = trialSpecOf(row, first.kind);
        const std::string command = trialCommand(spec, first.trialOptions);
        const auto inputs = BatchFolder::digestInputs(spec.files());
        if (folder.trialState(row.id, command, inputs).finished) {
            o.finished = true;
        } else if (BatchFolder::trialStateIn(ownerDir, row.id, command, inputs).finished) {
            folder.copyTrial(ownerDir, row.id);
            o.finished = true;
        } else {
            for (const Failure& f : ownerFailures)
                if (f.line == row.line && f.id == row.id) o.error = f.message;
            if (o.error.empty())
                missing.push_back(row.id + " (line " + std::to_string(row.line) + ", shard " +
                                  ownerDir + ")");
        }
    }
    return o;
}

int runMerge(const MergeCliOptions& mo, const Context& context) {
    if (isUncertaintyShard(mo.dirs.front()))
        return mergeUncertainty(mo.dirs, mo.out, mo.noPlots, mo.svg, context);
    std::vector<BatchInfo> infos;
    for (const std::string& d : mo.dirs) infos.push_back(BatchFolder::readInfo(d));
    const BatchInfo& first = infos.front();
    const std::map<std::size_t, std::size_t> byShard = mergeParts(mo, infos);
    checkMergeOut(mo);
    const Manifest manifest = readManifest(first.manifest);
    if (manifest.rows.size() != first.rows)
        throw InputError(first.manifest, 0, "",
                         "has " + std::to_string(manifest.rows.size()) + " rows, the batch " +
                             std::to_string(first.rows) + ": the manifest changed since");
    BatchInfo info = first;
    info.shard = Shard{};
    const BatchFolder folder(mo.out, info, {first.manifest});
    std::vector<std::vector<Failure>> shardFailures;
    for (const std::string& d : mo.dirs) shardFailures.push_back(BatchFolder::readFailures(d));
    std::vector<RowOutcome> outcomes;
    std::vector<std::string> ids, missing;
    for (const ManifestRow& row : manifest.rows) {
        const std::size_t owner = byShard.at(row.index % first.shard.count + 1);
        outcomes.push_back(
            mergeRow(row, first, folder, mo.dirs[owner], shardFailures[owner], ids, missing));
    }
    if (!missing.empty()) {
        std::string list;
        for (const std::string& m : missing) list += (list.empty() ? "" : "; ") + m;
        throw InputError("merge: no finished result and no recorded failure for " + list +
                         ": run that shard again (it resumes), then merge");
    }
    folder.removeOtherTrials(ids);
    const std::vector<Failure> failures = folder.finish(outcomes);
    report(failures, outcomes.size() - failures.size(), folder.path().string());
    populationPlots(folder.path().string(), mo.noPlots, mo.svg, context);
    return failures.empty() ? 0 : kSomeTrialsFailed;
}

}  // namespace

Command addBatchCommand(CLI::App& app, const Context& context) {
    auto bo = std::make_shared<BatchCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "batch",
        "one sweep per trial of a CSV manifest, in parallel or as a shard of a job "
        "array, and the population summary (docs/batch.md)");
    cli->add_option("manifest", bo->manifest, "the manifest (CSV: id and the inputs per trial)")
        ->required();
    cli->add_option("--out", bo->out, "output folder (resumed: finished trials are kept)")
        ->required();
    cli->add_option("--jobs", bo->jobs, "trials run at once (threads)")
        ->capture_default_str()
        ->check(wholeNumber(1, 1024));
    cli->add_option("--kind", bo->kind, "the job of every row: sweep or calibrate+sweep")
        ->capture_default_str()
        ->check(CLI::IsMember({"sweep", "calibrate+sweep"}));
    cli->add_option("--shard", bo->shard,
                    "run part I of N (rows p with p mod N = I-1); default from "
                    "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set");
    SweepCliOptions& s = bo->sweep;
    addStiffnessOption(*cli, s.stiffness);
    addProminenceOption(*cli, s.prominenceDeg);
    addClutchEventOptions(*cli, s.engage, s.disengage);
    addSweepModelOptions(*cli, s.model);
    cli->add_option("--max-memory", s.in.maxMemory, "memory budget of each trial, e.g. 8G");
    cli->add_flag("--no-plots", s.noPlots, "do not make the population figures");
    addSvgFlag(cli, s.svg);
    return {cli, [bo, &context] { return runBatch(*bo, context); }};
}

Command addMergeCommand(CLI::App& app, const Context& context) {
    auto mo = std::make_shared<MergeCliOptions>();
    CLI::App* cli = app.add_subcommand(
        "merge", "combine the shard folders of one batch into the folder an unsharded run writes");
    cli->add_option("dirs", mo->dirs, "the shard folders (exotendon batch --shard I/N)")
        ->required();
    cli->add_option("--out", mo->out, "output folder")->required();
    cli->add_flag("--no-plots", mo->noPlots, "do not make the population figures");
    addSvgFlag(cli, mo->svg);
    return {cli, [mo, &context] { return runMerge(*mo, context); }};
}

}  // namespace exotendon::app
