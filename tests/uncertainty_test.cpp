// Uncertainty of the sweet spot (batch/Uncertainty.h): the uncertainty file's faults name the
// key; draws follow the documented stream and transforms; a run is reproducible with the same
// seed and independent of the thread count; the shared-geometry sweeps equal full sweeps; the
// program writes the same bytes with --jobs 1 and 2.
#include "exotendon/batch/Uncertainty.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exotendon/core/Errors.h"
#include "exotendon/gait/StrideKnee.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/sweep/Sweep.h"
#include "support/Paths.h"
#include "support/RunApp.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

using test::quote;
using test::runApp;
using test::TempDir;

ModelParams calibrated() {
    return loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
}

std::string spec(const std::string& parameters, const std::string& extra = "") {
    return R"({"format": "exotendon-uncertainty-1", "seed": 7, "draws": 12)" + extra +
           R"(, "parameters": {)" + parameters + "}}";
}

std::string errorOf(const std::string& text) {
    try {
        parseUncertaintySpec(text, "u.json", calibrated());
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(UncertaintySpec, FaultsNameTheKey) {
    const std::string ok =
        R"("muscle.tendon_stiffness_N_per_m": {"distribution": "uniform", "min": 2e5, "max": 4e5})";
    EXPECT_EQ(errorOf(spec(ok)), "(no error)");
    EXPECT_NE(errorOf(spec(ok, R"(, "drows": 3)")).find("u.json, column drows: unknown key"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "x", "parameters": {}})").find("column format"),
              std::string::npos);
    EXPECT_NE(errorOf(spec(R"("muscle.tendon_stiffness_N_per_m": {"distribution": "beta"})"))
                  .find("parameters.muscle.tendon_stiffness_N_per_m.distribution: 'beta'"),
              std::string::npos);
    EXPECT_NE(errorOf(spec(R"("muscle.tendon_stiffness_N_per_m":
                {"distribution": "lognormal", "median": 3e5, "gsd": 0.5})"))
                  .find("tendon_stiffness_N_per_m.gsd: the geometric SD must be > 1"),
              std::string::npos);
    EXPECT_NE(errorOf(spec(R"("muscle.tendon_stiffness_N_per_m":
                {"distribution": "uniform", "min": 4e5, "max": 2e5})"))
                  .find(".max: must be > min"),
              std::string::npos);
    // an unbounded normal reaches non-physical values of a positive parameter
    const std::string unbounded = errorOf(
        spec(R"("muscle.max_isometric_force_N": {"distribution": "normal", "mean": 10, "sd": 5})"));
    EXPECT_NE(unbounded.find("parameters.muscle.max_isometric_force_N: the range reaches"),
              std::string::npos)
        << unbounded;
    EXPECT_NE(unbounded.find("give min and max"), std::string::npos) << unbounded;
    const std::string unknown =
        errorOf(spec(R"("muscle.strength": {"distribution": "uniform", "min": 1, "max": 2})"));
    EXPECT_NE(unknown.find("model parameter 'muscle.strength': not a numeric parameter"),
              std::string::npos)
        << unknown;
    EXPECT_NE(errorOf(spec(ok, R"(, "sobol": {"base_samples": 8, "confidence": 1.5})"))
                  .find("sobol.confidence"),
              std::string::npos);
    // issue 31 (12): a parameter named twice was accepted, the last winning
    const std::string twice = errorOf(spec(ok + ", " + ok));
    EXPECT_NE(twice.find("u.json, column parameters.muscle.tendon_stiffness_N_per_m: given twice"),
              std::string::npos)
        << twice;
}

TEST(Uncertainty, DrawsFollowTheDocumentedStreamAndAreReproducible) {
    const ModelParams params = calibrated();
    const UncertaintySpec s =
        parseUncertaintySpec(spec(R"("muscle.tendon_stiffness_N_per_m":
                  {"distribution": "lognormal", "median": 270000, "gsd": 1.3, "min": 190000, "max": 800000},
                "muscle.max_shortening_velocity_m_per_s": {"distribution": "uniform", "min": 0.4, "max": 0.6})",
                                  R"(, "sobol": {"base_samples": 4, "bootstrap": 10})"),
                             "u.json", params);
    ASSERT_EQ(s.parameters.size(), 2u);
    EXPECT_EQ(s.parameters[0].first, "muscle.tendon_stiffness_N_per_m");  // file order
    const AnkleModel model(params);
    SweepOptions options;
    options.stiffnessFractions = {0, 0.2, 0.4, 0.6, 0.8, 1};
    const SweetSpotModel sweeps(model, params, {test::defaultStride()}, options,
                                {s.parameters[0].first, s.parameters[1].first});
    const UncertaintyResult one = runUncertainty(sweeps, s, 1, {});
    std::size_t calls = 0, last = 0;
    const UncertaintyResult two =
        runUncertainty(sweeps, s, 2, [&](std::size_t done, std::size_t total) {
            ++calls;
            EXPECT_GT(done, last);
            last = done;
            EXPECT_EQ(total, 12u + 4 * 4);
        });
    EXPECT_EQ(calls, 12u + 16);
    ASSERT_EQ(one.draws.size(), 12u);
    ASSERT_EQ(one.sobol.size(), 3u);
    UniformStream stream(7);
    for (std::size_t k = 0; k < 12; ++k) {
        // draw k: the next two uniforms through the two quantile functions, by hand
        const double u0 = stream.next(), u1 = stream.next();
        const double lo = normalCdf(std::log(190000.0 / 270000) / std::log(1.3)),
                     hi = normalCdf(std::log(800000.0 / 270000) / std::log(1.3));
        EXPECT_NEAR(one.drawValues[k][0],
                    270000 * std::pow(1.3, normalQuantile(lo + u0 * (hi - lo))), 1e-6);
        EXPECT_DOUBLE_EQ(one.drawValues[k][1], 0.4 + u1 * 0.2);
        EXPECT_EQ(one.draws[k].percentKSee, two.draws[k].percentKSee);
        EXPECT_EQ(one.draws[k].saving, two.draws[k].saving);
        EXPECT_EQ(one.draws[k].nmPerRad, two.draws[k].nmPerRad);
    }
    EXPECT_EQ(one.sobol[0].first, two.sobol[0].first);
    EXPECT_EQ(one.sobol[2].totalHigh, two.sobol[2].totalHigh);
    // the draws differ (the sweet spot moves with K_SEE)
    EXPECT_NE(one.draws[0].percentKSee, one.draws[1].percentKSee);
}

TEST(Uncertainty, SharedGeometryEqualsAFullSweep) {
    const ModelParams params = calibrated();
    const AnkleModel model(params);
    SweepOptions options;
    options.stiffnessFractions = {0, 0.25, 0.5, 0.75, 1};
    options.keepSeries = false;
    options.section12 = false;  // the uncertainty run's own replay: summaries only
    const Stride stride = test::defaultStride();
    ModelParams stiff = params;
    stiff.muscle.tendonStiffness = 400000;
    const SweepResult full = runSweep(model, stiff, {stride}, options);
    const SweetSpotModel muscleOnly(model, params, {stride}, options,
                                    {"muscle.tendon_stiffness_N_per_m"});
    const SweetSpotOutput a = muscleOnly({400000});
    EXPECT_EQ(a.percentKSee, 100 * full.sweetSpot.refinedKFraction);
    EXPECT_EQ(a.saving, 100 * (1 - full.sweetSpot.refinedCostRelative));
    EXPECT_DOUBLE_EQ(a.nmPerRad, full.sweetSpot.refinedKFraction * 400000 * full.meanMomentArm *
                                     full.meanMomentArm);
    // a geometry parameter rebuilds the skeleton: at its own value it gives the same
    const SweetSpotModel rebuilt(
        model, params, {stride}, options,
        {"muscle.tendon_stiffness_N_per_m", "geometry.insertion_posterior_m"});
    const SweetSpotOutput b = rebuilt({400000, params.geometry.insertionPosterior});
    EXPECT_EQ(b.percentKSee, a.percentKSee);
    EXPECT_EQ(b.saving, a.saving);
    const SweetSpotOutput c = rebuilt({400000, 1.2 * params.geometry.insertionPosterior});
    EXPECT_NE(c.nmPerRad, a.nmPerRad);  // a longer moment arm
}

TEST(AppUncertainty, SameSeedSameBytesWhateverTheThreadsAndShards) {
    TempDir tmp("exotendon-uncertainty");
    {
        std::ofstream f(tmp / "u.json");
        f << spec(R"("muscle.tendon_stiffness_N_per_m":
                  {"distribution": "lognormal", "median": 270000, "gsd": 1.3, "min": 190000, "max": 800000},
                "muscle.max_isometric_force_N": {"distribution": "normal", "mean": 6000, "sd": 600, "min": 4500, "max": 7500})",
                  R"(, "sobol": {"base_samples": 8, "bootstrap": 20})");
    }
    const std::string args =
        "uncertainty " + quote(tmp / "u.json") + " --stiffness 0:0.2:1 --no-plots --out ";
    const auto a = runApp(args + quote(tmp / "a") + " --jobs 1");
    ASSERT_EQ(a.exitCode, 0) << a.output;
    EXPECT_NE(a.output.find("12 Monte Carlo draw(s) and 32 sweeps of a Saltelli design"),
              std::string::npos)
        << a.output;
    const auto b = runApp(args + quote(tmp / "b") + " --jobs 2");
    ASSERT_EQ(b.exitCode, 0) << b.output;
    // every file alike: the recorded command leaves out --out, --jobs, --shard, --no-plots
    for (const char* f : {"draws.csv", "sobol.csv", "uncertainty.json", ".exotendon-manifest.json"})
        EXPECT_EQ(test::readText(tmp / (std::string("a/") + f)),
                  test::readText(tmp / (std::string("b/") + f)))
            << f;
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(tmp / "a"),
                            std::filesystem::directory_iterator()),
              4);
    // three parts (one of them chosen by Slurm's variables), merged: the same bytes again
    ASSERT_EQ(runApp(args + quote(tmp / "p1") + " --shard 1/3").exitCode, 0);
    ASSERT_EQ(runApp(args + quote(tmp / "p2") + " --shard 2/3 --jobs 2").exitCode, 0);
    const auto slurm =
        test::runShell("SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=3 " + quote(EXOTENDON_APP) +
                       " " + args + quote(tmp / "p3") + " 2>&1");
    ASSERT_EQ(slurm.exitCode, 0) << slurm.output;
    EXPECT_NE(slurm.output.find("shard 3/3: 14 sweeps"), std::string::npos) << slurm.output;
    const auto partial = runApp("merge " + quote(tmp / "p1") + " " + quote(tmp / "p3") +
                                " --no-plots --out " + quote(tmp / "partial"));
    EXPECT_EQ(partial.exitCode, 2) << partial.output;
    EXPECT_NE(partial.output.find("2/3 not given"), std::string::npos) << partial.output;
    const auto merged = runApp("merge " + quote(tmp / "p3") + " " + quote(tmp / "p1") + " " +
                               quote(tmp / "p2") + " --no-plots --out " + quote(tmp / "merged"));
    ASSERT_EQ(merged.exitCode, 0) << merged.output;
    for (const char* f : {"draws.csv", "sobol.csv", "uncertainty.json", ".exotendon-manifest.json"})
        EXPECT_EQ(test::readText(tmp / (std::string("a/") + f)),
                  test::readText(tmp / (std::string("merged/") + f)))
            << f;
    // a changed uncertainty file is noticed
    {
        std::ofstream f(tmp / "u.json", std::ios::app);
        f << "\n";
    }
    const auto changed = runApp("merge " + quote(tmp / "p3") + " " + quote(tmp / "p1") + " " +
                                quote(tmp / "p2") + " --no-plots --out " + quote(tmp / "merged2"));
    EXPECT_EQ(changed.exitCode, 2) << changed.output;
    EXPECT_NE(changed.output.find("changed since the shards were computed"), std::string::npos)
        << changed.output;
    const std::string draws = test::readText(tmp / "a/draws.csv");
    EXPECT_EQ(draws.rfind("draw,muscle.tendon_stiffness_N_per_m,muscle.max_isometric_force_N,"
                          "sweet_spot_percent_k_see,sweet_spot_k_rot_Nm_per_rad,saving_percent,"
                          "grid_edge\n",
                          0),
              0u)
        << draws;
    EXPECT_EQ(std::count(draws.begin(), draws.end(), '\n'), 13);
    const auto bad =
        runApp("uncertainty " + quote(tmp / "nothere.json") + " --out " + quote(tmp / "c"));
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(tmp / "c"));
}

// Issue 31 (3, 7): a grid that ends below the sweet spot (0:0.1:0.3 K_SEE; the default stride's
// lies near 0.47) put every draw at its edge without a word; the draws are now counted, flagged in
// draws.csv, warned of on screen and in uncertainty.json, and the statistics marked unreliable
// above kMaxUpperEdgeShare. The screen's 95 % range is the JSON's q2_5 … q97_5 (one quantile rule;
// with 4 draws the former floor index put the mean above the printed upper bound).
TEST(AppUncertainty, DrawsAtTheGridsEdgeAreCountedFlaggedAndWarnedOf) {
    TempDir tmp("exotendon-uncertainty");
    {
        std::ofstream f(tmp / "u.json");
        f << R"({"format": "exotendon-uncertainty-1", "seed": 7, "draws": 4,
                 "parameters": {"muscle.tendon_stiffness_N_per_m": {"distribution": "lognormal",
                     "median": 270000, "gsd": 1.3, "min": 190000, "max": 800000}}})";
    }
    const auto run = runApp("uncertainty " + quote(tmp / "u.json") +
                            " --stiffness 0:0.1:0.3 --no-plots --out " + quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto j = nlohmann::json::parse(test::readText(tmp / "out/uncertainty.json"));
    ASSERT_TRUE(j.contains("warnings")) << j.dump(2);
    const std::size_t upper = j["grid_edge"]["draws_at_largest_stiffness"].get<std::size_t>();
    EXPECT_GT(upper, 0u);
    const std::string warning = std::to_string(upper) + " of 4 Monte Carlo draws";
    ASSERT_FALSE(j["warnings"].empty());
    EXPECT_NE(j["warnings"][0].get<std::string>().find(warning), std::string::npos) << j.dump(2);
    EXPECT_NE(run.output.find("warning: " + warning), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("grid's largest stiffness: there it is a lower bound"),
              std::string::npos)
        << run.output;
    const auto& st = j["monte_carlo"]["sweet_spot_percent_k_see"];
    EXPECT_EQ(st["reliable"], false);  // 100 % > 5 %
    EXPECT_NE(run.output.find("(UNRELIABLE: " + std::to_string(upper) + " of 4 draws"),
              std::string::npos)
        << run.output;
    // draws.csv flags each: its last column, 1 at the largest stiffness
    const std::string csv = test::readText(tmp / "out/draws.csv");
    std::istringstream lines(csv);
    std::string line;
    std::size_t flagged = 0;
    std::getline(lines, line);
    EXPECT_EQ(line.substr(line.rfind(',')), ",grid_edge") << line;
    while (std::getline(lines, line)) flagged += line.substr(line.rfind(',')) == ",1";
    EXPECT_EQ(flagged, upper) << csv;
    // one quantile rule: the screen prints the JSON's 2.5 and 97.5 % quantiles (of the N·m/rad
    // output, which varies with K_SEE where the fraction sits at the edge)
    const auto& rot = j["monte_carlo"]["sweet_spot_k_rot_Nm_per_rad"];
    char range[128];
    std::snprintf(range, sizeof range, "mean %.4g, 95 %% of draws %.4g … %.4g",
                  rot["mean"].get<double>(), rot["q2_5"].get<double>(), rot["q97_5"].get<double>());
    EXPECT_NE(run.output.find(range), std::string::npos) << range << "\n" << run.output;
    // issue 31 (9): the memory estimate before the run starts
    EXPECT_NE(run.output.find("seed 7; memory about "), std::string::npos) << run.output;
}

// A parameter that cannot change the sweet spot (the dorsiflexor's strength under the default
// constant compensation, docs/model.md §12): the outputs vary at rounding level only, and their
// Sobol' indices are reported undefined (empty cells, null, a line on screen), not S = 1.
TEST(AppUncertainty, AnOutputThatDoesNotVaryHasUndefinedIndices) {
    TempDir tmp("exotendon-uncertainty");
    {
        std::ofstream f(tmp / "u.json");
        f << R"({"format": "exotendon-uncertainty-1", "seed": 7, "draws": 4,
                 "sobol": {"base_samples": 6, "bootstrap": 20},
                 "parameters": {"dorsiflexor.max_isometric_force_N":
                     {"distribution": "uniform", "min": 1000, "max": 3000}}})";
    }
    const auto run = runApp("uncertainty " + quote(tmp / "u.json") +
                            " --stiffness 0:0.2:1 --svg --out " + quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("sweet_spot_percent_k_see: does not vary over the Saltelli design"),
              std::string::npos)
        << run.output;
    EXPECT_EQ(run.output.find("S = "), std::string::npos) << run.output;
    const std::string csv = test::readText(tmp / "out/sobol.csv");
    EXPECT_NE(csv.find("sweet_spot_percent_k_see,dorsiflexor.max_isometric_force_N,,,,,,\n"),
              std::string::npos)
        << csv;
    const auto j = nlohmann::json::parse(test::readText(tmp / "out/uncertainty.json"));
    const auto& idx = j["sobol"]["indices"]["sweet_spot_percent_k_see"];
    EXPECT_EQ(idx["varies"], false);
    EXPECT_TRUE(idx["dorsiflexor.max_isometric_force_N"]["first"].is_null());
    EXPECT_TRUE(test::readText(tmp / "out/figures/sensitivity.svg").find("undefined_") !=
                std::string::npos);
}

/// draws.csv's rows as numbers (the header left out)
std::vector<std::vector<double>> drawRows(const std::filesystem::path& csv) {
    std::istringstream lines(test::readText(csv));
    std::string line;
    std::getline(lines, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(lines, line)) {
        std::istringstream cells(line);
        std::string cell;
        rows.emplace_back();
        while (std::getline(cells, cell, ',')) rows.back().push_back(std::stod(cell));
    }
    return rows;
}

// `--triceps split` on uncertainty (issue 29): each draw's sweep shares the demand between the
// soleus and the gastrocnemius and prices the knee, so each draw's sweet spot is what `exotendon
// sweep --triceps split` gives on a model file with the draw's K_SEE, and not the lumped run's;
// the run says on screen that the drawn muscle keys are the lumped unit's.
TEST(AppUncertainty, SplitDrawsSweepBothUnitsAndTheKnee) {
    TempDir tmp("exotendon-uncertainty");
    std::ofstream(tmp / "u.json") << R"({"format": "exotendon-uncertainty-1", "seed": 7,
        "draws": 3, "parameters": {"muscle.tendon_stiffness_N_per_m": {"distribution":
        "lognormal", "median": 270000, "gsd": 1.3, "min": 190000, "max": 800000}}})";
    const std::string grid = " --stiffness 0:0.1:1.5 --no-plots --out ";
    const std::string split = " --triceps split --knee-compensation constant";
    const auto lumped = runApp("uncertainty " + quote(tmp / "u.json") + grid + quote(tmp / "l"));
    ASSERT_EQ(lumped.exitCode, 0) << lumped.output;
    const auto run =
        runApp("uncertainty " + quote(tmp / "u.json") + split + grid + quote(tmp / "s"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("warning: with --triceps split the drawn muscle parameters "
                              "(muscle.tendon_stiffness_N_per_m) are the lumped unit's"),
              std::string::npos)
        << run.output;
    EXPECT_EQ(lumped.output.find("the lumped unit's"), std::string::npos) << lumped.output;
    // the estimate counts both units' series at every stiffness of a stride, per thread
    const auto memory = [](const std::string& out) {
        const std::size_t at = out.find("memory about ");
        return at == std::string::npos ? 0.0 : std::stod(out.substr(at + 13));
    };
    EXPECT_GT(memory(run.output), memory(lumped.output)) << run.output << lumped.output;
    // the record names the split, the knee's pricing and the triceps file; the lumped one not
    const auto record = [&](const std::string& dir) {
        return nlohmann::json::parse(test::readText(tmp / (dir + "/uncertainty.json")))["inputs"];
    };
    EXPECT_EQ(record("s").value("triceps", ""), "split");
    EXPECT_EQ(record("s").value("knee_compensation", ""), "constant");
    EXPECT_NE(record("s").value("triceps_file", "").find("triceps_rajagopal2016.json"),
              std::string::npos);
    for (const char* key : {"triceps", "knee_compensation", "triceps_file"})
        EXPECT_FALSE(record("l").contains(key)) << key;
    const auto l = drawRows(tmp / "l/draws.csv"), s = drawRows(tmp / "s/draws.csv");
    ASSERT_EQ(s.size(), 3u);
    ASSERT_EQ(l.size(), 3u);
    for (std::size_t k = 0; k < s.size(); ++k) {
        EXPECT_EQ(s[k][1], l[k][1]);                      // the same draws
        EXPECT_NE(s[k][2], l[k][2]) << "draw " << k + 1;  // another sweet spot [% K_SEE]
    }
    // draw 2 as a sweep of its own
    nlohmann::json model = nlohmann::json::parse(
        test::readText(test::sourceFile("models/default_stride_calibrated.json")));
    model["muscle"]["tendon_stiffness_N_per_m"] = s[1][1];
    std::ofstream(tmp / "m.json") << model.dump(2);
    const auto sweep =
        runApp("sweep --model " + quote(tmp / "m.json") + split + grid + quote(tmp / "sweep"));
    ASSERT_EQ(sweep.exitCode, 0) << sweep.output;
    const auto summary = nlohmann::json::parse(test::readText(tmp / "sweep/summary.json"));
    EXPECT_DOUBLE_EQ(summary["sweet_spot"]["refined"]["percent_k_see"].get<double>(), s[1][2]);
    EXPECT_DOUBLE_EQ(summary["sweet_spot"]["refined"]["k_rot_Nm_per_rad"].get<double>(), s[1][3]);
}

// The triceps file's own keys (io/TricepsFile.h) drawn with `--triceps split`: each draw's
// sweep is the split sweep with the units' parameters so set, exactly; draws.csv and sobol.csv
// name the key; with the lumped unit the key is refused, naming it; a range the triceps file's
// rules refuse is refused before any sweep.
TEST(Uncertainty, ATricepsKeyDrawsTheUnitsOwnParameters) {
    const ModelParams params = calibrated();
    const AnkleModel model(params);
    const Stride stride = test::defaultStride();
    const StrideKnee knee = *loadStrideKnee(test::sourceFile("data/default_stride.csv"), stride);
    SweepOptions options;
    options.stiffnessFractions = {0, 0.25, 0.5, 0.75, 1};
    options.keepSeries = false;
    options.section12 = false;
    options.triceps.split = true;
    options.triceps.params =
        loadTricepsFile(test::sourceFile("models/triceps_rajagopal2016.json"), params);
    options.triceps.kneeAngle = {knee.angle};
    options.triceps.kneeMoment = {knee.moment};
    const std::string key = "soleus.max_isometric_force_N";
    const SweetSpotModel draws(model, params, {stride}, options, {key});
    SweepOptions direct = options;
    direct.triceps.params.soleus.maxIsometricForce = 3000;
    const SweepResult r = runSweep(model, params, {stride}, direct);
    const SweetSpotOutput weak = draws({3000});
    EXPECT_EQ(weak.percentKSee, 100 * r.sweetSpot.refinedKFraction);
    EXPECT_EQ(weak.saving, 100 * (1 - r.sweetSpot.refinedCostRelative));
    const SweetSpotOutput strong = draws({9000});
    EXPECT_NE(weak.saving, strong.saving);  // the units' shares and costs changed
    EXPECT_NE(weak.percentKSee, strong.percentKSee);
    EXPECT_EQ(draws.tricepsFor({9000}).soleus.maxIsometricForce, 9000);
    EXPECT_EQ(draws.paramsFor({9000}).muscle.maxIsometricForce, params.muscle.maxIsometricForce);
    SweepOptions lumped = options;
    lumped.triceps = TricepsChoice{};
    try {
        SweetSpotModel refused(model, params, {stride}, lumped, {key});
        ADD_FAILURE() << "a triceps key with the lumped unit was taken";
    } catch (const SettingError& e) {
        EXPECT_NE(std::string(e.what()).find("draws soleus.max_isometric_force_N, a key of the "
                                             "triceps file"),
                  std::string::npos)
            << e.what();
    }
    const UncertaintySpec bad = parseUncertaintySpec(
        spec(R"("soleus.tendon_slack_length_m": {"distribution": "uniform", "min": 0.1,
            "max": 0.28})"),
        "u.json", params);
    EXPECT_THROW(checkTricepsRanges(bad, options.triceps.params), InputError);
}

TEST(AppUncertainty, ATricepsKeyIsNamedInTheDrawsAndTheIndices) {
    TempDir tmp("exotendon-uncertainty");
    std::ofstream(tmp / "u.json") << R"({"format": "exotendon-uncertainty-1", "seed": 7,
        "draws": 3, "sobol": {"base_samples": 2, "bootstrap": 10}, "parameters": {
        "gastrocnemius.optimal_fascicle_length_m": {"distribution": "uniform", "min": 0.045,
        "max": 0.06}, "muscle.tendon_stiffness_N_per_m": {"distribution": "uniform",
        "min": 250000, "max": 300000}}})";
    const std::string grid = " --stiffness 0:0.1:1 --no-plots --out ";
    const auto run = runApp("uncertainty " + quote(tmp / "u.json") + " --triceps split" + grid +
                            quote(tmp / "s"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const std::string draws = test::readText(tmp / "s/draws.csv");
    EXPECT_EQ(draws.rfind("draw,gastrocnemius.optimal_fascicle_length_m,", 0), 0u) << draws;
    EXPECT_NE(test::readText(tmp / "s/sobol.csv")
                  .find("saving_percent,gastrocnemius.optimal_fascicle_length_m,"),
              std::string::npos);
    EXPECT_NE(run.output.find("gastrocnemius.optimal_fascicle_length_m"), std::string::npos);
    const auto lumped = runApp("uncertainty " + quote(tmp / "u.json") + grid + quote(tmp / "l"));
    EXPECT_EQ(lumped.exitCode, 2) << lumped.output;
    EXPECT_NE(lumped.output.find("--triceps lumped: the uncertainty file draws "
                                 "gastrocnemius.optimal_fascicle_length_m"),
              std::string::npos)
        << lumped.output;
    EXPECT_FALSE(std::filesystem::exists(tmp / "l"));
}

}  // namespace
}  // namespace exotendon
