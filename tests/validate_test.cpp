// exotendon validate (§13): the study files of data/experiments read strictly, every
// prediction the sweep's own number, the output following the files, the figures, and the
// OpenSim files of the shared data.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exotendon/core/Errors.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/report/Plot.h"
#include "exotendon/sweep/Sweep.h"
#include "exotendon/validate/Experiment.h"
#include "exotendon/validate/Validation.h"
#include "support/Paths.h"
#include "support/RunApp.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

using test::AppRun;
using test::quote;
using test::readText;
using test::runApp;
using test::sourceFile;
using test::TempDir;

void writeText(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

const std::string kExperiments = "data/experiments";

// Every object holding a "value" that is not itself an object (an outcome's) also holds a non-empty
// "source" and a "how", in the raw JSON (independently of the reader).
void expectEveryValueSourced(const nlohmann::json& j, const std::string& where) {
    if (j.is_object()) {
        if (j.contains("value") && !j["value"].is_object()) {  // a number, a flag or a list
            EXPECT_TRUE(j.contains("source") && j["source"].is_string() &&
                        !j["source"].get<std::string>().empty())
                << where << " has a value without a source";
            EXPECT_TRUE(j.contains("how")) << where;
        }
        for (const auto& item : j.items())
            expectEveryValueSourced(item.value(), where + "." + item.key());
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            expectEveryValueSourced(j[i], where + "[" + std::to_string(i) + "]");
    }
}

TEST(ValidateExperiments, EveryShippedFileParsesAndEveryValueHasASource) {
    const std::vector<Experiment> all = readExperimentFolder(sourceFile(kExperiments));
    std::vector<std::string> studies;
    for (const Experiment& e : all) studies.push_back(e.study);
    for (const char* s :
         {"collins2015", "nuckols2020-jner", "nuckols2020-scirep", "opensim-ankle-spring-tutorial"})
        EXPECT_NE(std::find(studies.begin(), studies.end(), s), studies.end()) << s;
    for (const Experiment& e : all) {
        expectEveryValueSourced(nlohmann::json::parse(readText(e.file)), e.file);
        if (e.kind == "experiment") {
            EXPECT_FALSE(e.doi.empty()) << e.file;
        }
        for (const Condition& c : e.conditions) {
            EXPECT_FALSE(c.stiffnesses.source.empty()) << e.file;
            for (const Outcome& o : c.outcomes)
                for (const SourcedValue* v : {&o.stiffness, &o.value, &o.spread, &o.n})
                    if (v->present) {
                        EXPECT_FALSE(v->source.empty()) << e.file << " " << c.name;
                    }
        }
    }
    // the three speeds of Nuckols & Sawicki 2020
    const Experiment jner = selectExperiments(all, "nuckols2020-jner").front();
    ASSERT_EQ(jner.conditions.size(), 3u);
    EXPECT_EQ(jner.conditions[2].speed.value, 1.75);
}

// A copy of a shipped file with `edit` applied to its JSON, in `dir`.
std::string editedCopy(const std::filesystem::path& dir, const std::string& name,
                       const std::function<void(nlohmann::ordered_json&)>& edit) {
    nlohmann::ordered_json j =
        nlohmann::ordered_json::parse(readText(sourceFile(kExperiments + "/" + name)));
    edit(j);
    const std::string path = (dir / name).string();
    writeText(path, j.dump(2));
    return path;
}

std::string refusal(const std::string& path) {
    try {
        readExperimentFile(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(ValidateExperiments, AValueWithoutASourceIsRefusedNamingFileAndField) {
    TempDir tmp("exotendon-validate");
    const std::string path = editedCopy(tmp.path(), "collins2015.json", [](auto& j) {
        j["conditions"][0]["outcomes"][0]["value"].erase("source");
    });
    const std::string message = refusal(path);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("conditions[0].outcomes[0].value"), std::string::npos) << message;
    EXPECT_NE(message.find("source"), std::string::npos) << message;
    // the protocol's values too
    const std::string p2 = editedCopy(tmp.path(), "nuckols2020_jner.json", [](auto& j) {
        j["protocol"]["participants"].erase("source");
    });
    EXPECT_NE(refusal(p2).find("protocol.participants"), std::string::npos) << refusal(p2);
}

TEST(ValidateExperiments, AnUnknownFieldIsRefusedNamingFileAndField) {
    TempDir tmp("exotendon-validate");
    const std::string path = editedCopy(tmp.path(), "nuckols2020_jner.json",
                                        [](auto& j) { j["conditions"][1]["colour"] = "red"; });
    const std::string message = refusal(path);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("conditions[1].colour"), std::string::npos) << message;
    EXPECT_NE(message.find("unknown field"), std::string::npos) << message;
    const std::string p2 = editedCopy(tmp.path(), "collins2015.json", [](auto& j) {
        j["conditions"][0]["outcomes"][0]["value"]["how"] = "guessed";
    });
    EXPECT_NE(refusal(p2).find("conditions[0].outcomes[0].value.how"), std::string::npos)
        << refusal(p2);
}

// The default stride with the model calibrated on it, as `exotendon sweep` uses them.
struct DefaultInputs {
    ModelParams params = loadModelFile(sourceFile("models/default_stride_calibrated.json"));
    AnkleModel model{params};
    std::vector<Stride> strides = {test::defaultStride()};
};

TEST(Validation, EveryPredictionIsTheSweepsOwnNumberOnTheDefaultStride) {
    const DefaultInputs in;
    const std::vector<Experiment> all = readExperimentFolder(sourceFile(kExperiments));
    ValidationOptions options;
    options.curveGrid = {0, 100, 200, 300, 400};
    const ValidationResult v = runValidation(in.model, in.params, in.strides, all, options);
    ASSERT_EQ(v.curves.size(), 6u);  // 2 compensations × 3 metabolic models
    std::size_t compared = 0;
    for (const ComparisonRow& row : v.rows) {
        if (!row.predicted || row.quantity == "best_stiffness_Nm_per_rad") continue;
        for (std::size_t k = 0; k < v.curves.size(); ++k) {
            // as `exotendon sweep --stiffness-rot 0,K --compensation C --metabolics M`
            SweepOptions so;
            so.stiffnessRotational = {0, row.stiffness};
            so.compensation = v.curves[k].choice.compensation;
            so.metabolics = v.curves[k].choice.metabolics;
            const SweepResult r = runSweep(in.model, in.params, in.strides, so);
            const double own = row.quantity == kWholeBodyChange
                                   ? 100 * r.statistics.at(1).mean.wholeBodyChange
                                   : 100 * (r.normalized.at(1).wMet - 1);
            EXPECT_EQ(row.prediction[k], own) << row.study << " " << row.quantity << " at "
                                              << row.stiffness << " " << v.curves[k].choice.name();
            ++compared;
        }
    }
    EXPECT_GE(compared, 6u * 5u);
    // the best stiffness: the sweep's sweet spot on the validation's own grid
    SweepOptions so;
    so.stiffnessRotational = v.curves[0].stiffnessRot;
    const SweepResult r = runSweep(in.model, in.params, in.strides, so);
    EXPECT_EQ(v.curves[0].bestStiffness,
              r.sweetSpot.refinedKFraction * r.tendonStiffness * r.meanMomentArm * r.meanMomentArm);
    EXPECT_GT(v.curves[0].bestStiffness, 0);
}

std::vector<std::string> csvLines(const std::filesystem::path& p) {
    std::vector<std::string> out;
    std::stringstream s(readText(p));
    for (std::string line; std::getline(s, line);) out.push_back(line);
    return out;
}

TEST(AppValidate, ChangingAnExperimentFileChangesTheOutput) {
    TempDir tmp("exotendon-validate");
    std::filesystem::create_directories(tmp / "studies");
    editedCopy(tmp / "studies", "nuckols2020_jner.json", [](auto&) {});
    const std::string args = "validate --experiments " + quote(tmp / "studies") +
                             " --compensation constant --metabolics minetti-alexander --no-plots";
    const AppRun first = runApp(args + " --out " + quote(tmp / "a"));
    ASSERT_EQ(first.exitCode, 0) << first.output;
    EXPECT_NE(first.output.find("No model parameter was fitted"), std::string::npos);
    editedCopy(tmp / "studies", "nuckols2020_jner.json", [](auto& j) {
        j["conditions"][0]["outcomes"][0]["value"]["value"] = -5.5;
        j["conditions"][0]["outcomes"][0]["stiffness_Nm_per_rad"]["value"] = 75;
    });
    const AppRun second = runApp(args + " --out " + quote(tmp / "b"));
    ASSERT_EQ(second.exitCode, 0) << second.output;
    const std::vector<std::string> a = csvLines(tmp / "a/validation.csv");
    const std::vector<std::string> b = csvLines(tmp / "b/validation.csv");
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a[0], b[0]);  // the same columns
    EXPECT_NE(a[1], b[1]);
    EXPECT_EQ(
        a[1].rfind("nuckols2020-jner,1.25 m/s,whole_body_metabolic_change_percent,50,-4.2,", 0), 0u)
        << a[1];
    EXPECT_EQ(
        b[1].rfind("nuckols2020-jner,1.25 m/s,whole_body_metabolic_change_percent,75,-5.5,", 0), 0u)
        << b[1];
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "b/validation.json"));
    EXPECT_EQ(j["rows"][0]["measured"], -5.5);
    EXPECT_EQ(j["measured_whole_body_change_percent"]["low"], -5.5);
}

TEST(AppValidate, FigureScriptWritesEveryFigureAndTheReport) {
    TempDir tmp("exotendon-validate");
    const AppRun run = runApp("validate --no-plots --out " + quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const PlotOutcome plot =
        makePlots(tmp / "out", sourceFile("scripts/plot_validation.py"), kDefaultPython, true);
    ASSERT_TRUE(plot.ok) << plot.message;
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/validation.json"));
    std::vector<std::string> figures = {"best_stiffness"};
    for (const auto& e : j["experiments"])
        figures.push_back("study_" + e["study"].get<std::string>());
    for (const std::string& f : figures)
        for (const char* ext : {".png", ".svg"})
            EXPECT_TRUE(std::filesystem::is_regular_file(
                std::filesystem::path(tmp / "out/figures") / (f + ext)))
                << f << ext;
    EXPECT_TRUE(std::filesystem::is_regular_file(tmp / "out/report.html"));
    EXPECT_NE(readText(tmp / "out/report.html").find("calibrated"), std::string::npos);
}

TEST(AppValidate, ASweepPutsItsPredictionBesideTheEvidence) {
    TempDir tmp("exotendon-validate");
    const AppRun run = runApp("sweep --no-plots --out " + quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("beside experiment (data/experiments"), std::string::npos)
        << run.output;
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/summary.json"));
    ASSERT_TRUE(j.contains("evidence"));
    const nlohmann::json& e = j["evidence"];
    const std::vector<Experiment> all = readExperimentFolder(sourceFile(kExperiments));
    double low = 0, high = 0;
    ASSERT_TRUE(measuredWholeBodyRange(all, low, high));
    EXPECT_EQ(e["measured_low_percent"].get<double>(), low);
    EXPECT_EQ(e["measured_high_percent"].get<double>(), high);
    const double atSweetSpot = e["sweet_spot_whole_body_change_percent"].get<double>();
    EXPECT_EQ(e["sweet_spot_outside_measured_range"].get<bool>(),
              atSweetSpot < low || atSweetSpot > high);
    if (e["sweet_spot_outside_measured_range"].get<bool>()) {
        EXPECT_NE(run.output.find("lies OUTSIDE the measured range"), std::string::npos);
    }
    // each point: the sweep's own number at that stiffness (the default choice)
    const DefaultInputs in;
    ASSERT_EQ(e["points"].size(), 4u);
    for (const auto& p : e["points"]) {
        SweepOptions so;
        so.stiffnessRotational = {0, p["stiffness_Nm_per_rad"].get<double>()};
        const SweepResult r = runSweep(in.model, in.params, in.strides, so);
        EXPECT_EQ(p["predicted_percent"].get<double>(),
                  100 * r.statistics.at(1).mean.wholeBodyChange)
            << p["study"];
    }
}

TEST(AppValidate, ADesignPutsTheLinearSpringBesideTheEvidence) {
    TempDir tmp("exotendon-validate");
    const AppRun sweep = runApp("sweep --no-plots --out " + quote(tmp / "sweep"));
    ASSERT_EQ(sweep.exitCode, 0) << sweep.output;
    const AppRun design =
        runApp("design --family bilinear --map k=0:0.5:1 knee=4:4:8 --set k2=1.5 --out " +
               quote(tmp / "design"));
    ASSERT_EQ(design.exitCode, 0) << design.output;
    EXPECT_NE(design.output.find("beside experiment"), std::string::npos) << design.output;
    const nlohmann::json d = nlohmann::json::parse(readText(tmp / "design/optimum.json"));
    const nlohmann::json s = nlohmann::json::parse(readText(tmp / "sweep/summary.json"));
    ASSERT_TRUE(d.contains("evidence"));
    // the same linear springs on the same stride and choices as the default sweep
    EXPECT_EQ(d["evidence"], s["evidence"]);
    EXPECT_NE(readText(tmp / "design/report.html").find("Beside experiment"), std::string::npos);
}

TEST(AppValidate, Subject01FromOpenSimFiles) {
    TempDir tmp("exotendon-validate");
    const std::string d = test::sharedRaw(test::kSubject01);
    EXOTENDON_REQUIRE_UNLICENSED(d + "subject01_walk_IK.mot", d + "subject01_walk_ID.sto",
                                 d + "subject01_walk_grf.mot");
    const AppRun run = runApp(
        "validate --kinematics " + quote(d + "subject01_walk_IK.mot") + " --moments " +
        quote(d + "subject01_walk_ID.sto") + " --grf " + quote(d + "subject01_walk_grf.mot") +
        " --resample 1000 --scale-to-mass 72.6 --no-plots --out " + quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/validation.json"));
    EXPECT_FALSE(j["inputs"]["default_stride"].get<bool>());
    EXPECT_EQ(j["curves"].size(), 6u);
    EXPECT_GE(j["rows"].size(), 8u);
    EXPECT_GE(csvLines(tmp / "out/validation.csv").size(), 9u);
}

TEST(ValidateData, OpenSimTutorialFileIsWhatItsScriptWrites) {
    TempDir tmp("exotendon-validate");
    const std::string d = test::sharedRaw("osim-models-tutorial-ankle-spring/");
    EXOTENDON_REQUIRE_UNLICENSED(
        d + "ResultsCMC/walk_subject_MetabolicsReporter_probes.sto",
        d + "ResultsCMC_AnkleSpring/walk_subject_MetabolicsReporter_probes.sto",
        d + "subject01_metabolics_spring.osim");
    const AppRun run =
        test::runShell("python3 " + quote(sourceFile("scripts/opensim_tutorial_cmc.py")) +
                       " --data " + quote(d) + " --out " + quote(tmp / "tutorial.json") + " 2>&1");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(readText(tmp / "tutorial.json"),
              readText(sourceFile(kExperiments + "/opensim_ankle_spring_tutorial.json")));
}

}  // namespace
}  // namespace exotendon
