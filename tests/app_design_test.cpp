// End-to-end tests of `exotendon design`: the output folder, serial and parallel maps giving the
// same designs.csv, several strides from OpenSim files, and design files with each kind of
// error refused naming the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exotendon/core/Errors.h"
#include "exotendon/io/AtomicDirectory.h"
#include "exotendon/io/DesignFile.h"
#include "support/CsvCells.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

using test::AppRun;
using test::quote;
using test::runApp;
using test::runShell;
using test::TempDir;

std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream s(text);
    std::string line;
    while (std::getline(s, line)) out.push_back(line);
    return out;
}

TEST(AppDesign, MapsAndOptimisesOnTheDefaultStride) {
    TempDir tmp("exotendon-design");
    const AppRun run = runApp(
        "design --family bilinear --map k=0:0.25:1 knee=4:4:12 --set k2=1.5 --max-exo-torque 60 "
        "--optimise --max-evaluations 40 --no-plots --out " +
        quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const std::vector<std::string> csv = lines(readText(tmp / "out/designs.csv"));
    ASSERT_EQ(csv.size(), 1u + 5u * 3u);
    const std::string& header = csv[0];
    for (const char* column :
         {"design,k,k2,knee_mm,lever,k_frac", ",w_total_J,", ",exo_torque_margin_Nm,feasible"})
        EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
    EXPECT_EQ(header.find("engage"), std::string::npos) << "automatic clutch: no engage column";
    for (std::size_t i = 1; i < csv.size(); ++i) {
        const std::string tail = csv[i].substr(csv[i].rfind(',') + 1);
        EXPECT_TRUE(tail == "yes" || tail == "no") << csv[i];
    }
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/optimum.json"));
    EXPECT_EQ(j["family"], "bilinear");
    EXPECT_EQ(j["optimiser"]["algorithm"], "NLopt LN_COBYLA");
    EXPECT_TRUE(j["optimiser"]["ran"].get<bool>());
    EXPECT_LE(j["optimum"]["w_total_J"].get<double>(), j["grid_best"]["w_total_J"].get<double>());
    EXPECT_TRUE(j["optimum"]["feasible"].get<bool>());
    EXPECT_GE(j["optimum"]["constraint_margins"]["exo_torque_margin_Nm"].get<double>(), 0.0);
    EXPECT_EQ(j["best_linear"]["design"]["engage"], "auto");
    EXPECT_EQ(j["map"]["designs"].get<int>(), 15);
    for (const char* f : {"series/optimum_stride1.sto", "series/optimum_stride1.csv",
                          "series/best_linear_stride1.sto", "series/best_linear_stride1.csv",
                          "comparison.csv", AtomicDirectory::kManifest})
        EXPECT_TRUE(std::filesystem::exists(tmp / ("out/" + std::string(f)))) << f;
    const std::vector<std::string> comparison = lines(readText(tmp / "out/comparison.csv"));
    ASSERT_EQ(comparison.size(), 4u);
    EXPECT_EQ(comparison[1].substr(0, 7), "no_exo,");
    EXPECT_EQ(comparison[3].substr(0, 8), "optimum,");
}

// Issue 31 (5): an optimum the run itself reports INFEASIBLE has no gain over the best linear
// spring (null in optimum.json, "none" on screen), not the cost difference as if it counted.
TEST(AppDesign, AnInfeasibleOptimumHasNoGainOverTheBestLinearSpring) {
    TempDir tmp("exotendon-design");
    const AppRun run = runApp(  // no fascicle stays below half its optimal length
        "design --family bilinear --map k=0.5:0.5:1 knee=8:4:12 --max-strain 0.5 --no-plots "
        "--out " +
        quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/optimum.json"));
    ASSERT_FALSE(j["optimum"]["feasible"].get<bool>()) << run.output;
    EXPECT_TRUE(j["gain_over_best_linear"].is_null()) << j["gain_over_best_linear"].dump();
    EXPECT_NE(run.output.find("gain over the best linear spring: none (the optimum is INFEASIBLE"),
              std::string::npos)
        << run.output;
}

// Issue 31 (11): the cost per distance is unknown without --speed: an empty cell of designs.csv
// and comparison.csv, null in optimum.json; with --speed it is the number.
TEST(AppDesign, TheCostPerDistanceIsUnknownWithoutASpeed) {
    TempDir tmp("exotendon-design");
    for (const std::string speed : {"", " --speed 1.25"}) {
        const std::string out = tmp / (speed.empty() ? "none" : "given");
        const AppRun run =
            runApp("design --map k=0:0.5:1 --no-plots" + speed + " --out " + quote(out));
        ASSERT_EQ(run.exitCode, 0) << run.output;
        const nlohmann::json j = nlohmann::json::parse(readText(out + "/optimum.json"));
        for (const nlohmann::json* row : {&j["optimum"], &j["best_linear"], &j["no_exo"]}) {
            const nlohmann::json& cost = (*row)["summary_mean"]["met_cost_J_per_kg_m"];
            if (speed.empty())
                EXPECT_TRUE(cost.is_null()) << cost.dump();
            else
                EXPECT_GT(cost.get<double>(), 0.0);
        }
        for (const char* file : {"/designs.csv", "/comparison.csv"}) {
            const std::vector<std::string> cells =
                test::csvColumnCells(readText(out + file), "met_cost_J_per_kg_m");
            EXPECT_FALSE(cells.empty()) << file;
            for (const std::string& cell : cells) {
                if (speed.empty())
                    EXPECT_EQ(cell, "") << file;
                else
                    EXPECT_GT(std::stod(cell), 0.0) << file;
            }
        }
    }
}

TEST(AppDesign, SerialAndParallelMapsWriteTheSameDesignsCsv) {
    TempDir tmp("exotendon-design");
    const std::string common =
        "design --map k=0:0.1:1 engage=0:5:25% disengage=50:5:65% --max-strain 1.2 --no-plots";
    const AppRun one = runApp(common + " --threads 1 --out " + quote(tmp / "one"));
    ASSERT_EQ(one.exitCode, 0) << one.output;
    const AppRun two = runApp(common + " --threads 2 --out " + quote(tmp / "two"));
    ASSERT_EQ(two.exitCode, 0) << two.output;
    const std::string a = readText(tmp / "one/designs.csv"), b = readText(tmp / "two/designs.csv");
    EXPECT_EQ(lines(a).size(), 1u + 11u * 6u * 4u);
    EXPECT_EQ(a, b);
    EXPECT_EQ(readText(tmp / "one/comparison.csv"), readText(tmp / "two/comparison.csv"));
}

TEST(AppDesign, SeveralStridesFromOpenSimFiles) {
    TempDir tmp("exotendon-design");
    const std::string ik = test::rajagopal("coordinates.sto"), id = test::rajagopal("id_walk.sto");
    const AppRun run = runApp("design --kinematics " + quote(ik) + " --moments " + quote(id) +
                              " --heel-strikes 0.46,1.1,1.75 --resample 500 --family powered "
                              "--map peak=40:5:55 torque=0:10:40 --no-plots --out " +
                              quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/optimum.json"));
    EXPECT_EQ(j["optimum"]["summary_mean"].size(), j["no_exo"]["summary_mean"].size());
    EXPECT_TRUE(std::filesystem::exists(tmp / "out/series/optimum_stride2.sto"));
    const std::vector<std::string> csv = lines(readText(tmp / "out/designs.csv"));
    ASSERT_EQ(csv.size(), 1u + 4u * 5u);
    EXPECT_NE(csv[0].find(",n_strides,w_total_J_sd,"), std::string::npos);
    // torque 0 costs what no exo costs: relative cost exactly 1
    const nlohmann::json& best = j["grid_best"];
    EXPECT_LE(best["cost_relative_to_no_exo"].get<double>(), 1.0);

    // §12's choices on the same files: the dorsiflexor prices the compensation, bhargava2004
    // drives W_total, both recorded; every row carries all three models' W_met
    const AppRun priced = runApp(
        "design --kinematics " + quote(ik) + " --moments " + quote(id) +
        " --heel-strikes 0.46,1.1,1.75 --resample 500 --map k=0:0.25:1 --compensation muscle "
        "--metabolics bhargava2004 --no-plots --out " +
        quote(tmp / "priced"));
    ASSERT_EQ(priced.exitCode, 0) << priced.output;
    const nlohmann::json p = nlohmann::json::parse(readText(tmp / "priced/optimum.json"));
    EXPECT_EQ(p["inputs"]["metabolics"], "bhargava2004");
    EXPECT_EQ(p["inputs"]["compensation"], "muscle");
    const std::vector<std::string> rows = lines(readText(tmp / "priced/designs.csv"));
    ASSERT_EQ(rows.size(), 1u + 5u);
    const auto column = [&](const std::string& name) {
        std::stringstream header(rows[0]);
        std::string cell;
        for (std::size_t c = 0; std::getline(header, cell, ','); ++c)
            if (cell == name) return c;
        ADD_FAILURE() << "no column " << name;
        return std::size_t{0};
    };
    const auto value = [&](std::size_t row, std::size_t c) {
        std::stringstream line(rows[row]);
        std::string cell;
        for (std::size_t i = 0; i <= c; ++i) std::getline(line, cell, ',');
        return std::stod(cell);
    };
    const std::size_t total = column("w_total_J"), met = column("w_met_bhargava2004_J");
    const std::size_t comp = column("w_comp_muscle_J"), umberger = column("w_met_umberger2010_J");
    double maxComp = 0;
    for (std::size_t row = 1; row < rows.size(); ++row) {
        EXPECT_NEAR(value(row, total), value(row, met) + value(row, comp),
                    1e-9 * value(row, total));
        EXPECT_GT(value(row, umberger), 0.0);
        maxComp = std::max(maxComp, value(row, comp));
    }
    EXPECT_GT(maxComp, 0.0);  // at K = K_SEE the spring exceeds the demand somewhere
}

TEST(AppDesign, RefusesAFolderItDidNotWrite) {
    TempDir tmp("exotendon-design");
    std::filesystem::create_directories(tmp / "mine");
    std::ofstream(tmp / "mine/notes.txt") << "keep me";
    const AppRun run = runApp("design --no-plots --out " + quote(tmp / "mine"));
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_EQ(readText(tmp / "mine/notes.txt"), "keep me");
}

// Each kind of error in a design file, refused with the field named.
TEST(DesignFile, EachKindOfErrorIsRefusedNamingTheField) {
    struct Case {
        std::string json, expected;
    };
    const std::vector<Case> cases = {
        {R"({"family": "springy"})", "family"},
        {R"({"family": "linear", "colour": 1})", "'colour': unknown field"},
        {R"({"family": "linear", "design": {"knee": 5}})", "'design.knee': unknown field"},
        {R"({"design": {"k": "half"}})", "'design.k': must be a number"},
        {R"({"design": {"k": -1}})", "design.k"},
        {R"({"design": {"lever": 0}})", "design.lever"},
        {R"({"design": {"engage": "soon"}})", "design.engage"},
        {R"({"map": {"k": "0:-1:1"}})", "map.k"},
        {R"({"map": {"k": [0, "a"]}})", "map.k[1]"},
        {R"({"map": {"theta_on": "0:1:5"}})", "map.theta_on"},
        {R"({"family": "bilinear", "map": {"knee": "0:2:10"}})", "map.knee"},
        {R"({"family": "table"})", "table"},
        {R"({"family": "table", "table": {"stretch_mm": [0, 5], "force_N": [0, -1]}})",
         "forces must not decrease"},
        {R"({"family": "table", "table": {"stretch_mm": [0, 5]}})", "table.force_N"},
        {R"({"constraints": {"max_exo_torque_Nm": -5}})", "constraints.max_exo_torque_Nm"},
        {R"({"constraints": {"no_force_deficit": "yes"}})", "constraints.no_force_deficit"},
        {R"({"constraints": {"max_strain": 1.2}})", "'constraints.max_strain': unknown field"},
        {R"({"optimiser": {"max_evaluations": 2.5}})", "optimiser.max_evaluations"},
        {R"({"optimise": 1})", "'optimise': must be true or false"},
        {R"({"law": "linear"})", "'law'"},
        {R"({"family": "angle", "law": "powered"})", "'law'"},
        {R"({"family": "powered", "design": {"release": 120}})", "design.release"},
        {R"({"design": {"k": 0.5, "k": 0.6}})", "'design.k' is given twice"},
        {R"({"heatmaps": "w_met_J"})", "'heatmaps': must be an array"},
        {R"({"linear_grid": []})", "'linear_grid': is empty; expected at least one stiffness"},
        {R"({"heatmaps": ["w_met_J", 3]})", "'heatmaps[1]': must be a string"},
        {R"({"heatmaps": ["w_met_J", "w_met_J"]})", "'heatmaps[1]': 'w_met_J' is listed twice"},
        {"{\"family\": \"linear\",\n  \"map\": {\"k\" \"0:0.1:1\"}}",
         "d.json:2, column 23: JSON syntax error"},
    };
    for (const Case& c : cases) {
        std::string message;
        try {
            parseDesignJson(c.json, "d.json", DesignSpec{});
        } catch (const InputError& e) {
            message = e.what();
        }
        EXPECT_NE(message.find(c.expected), std::string::npos)
            << c.json << "\n  gave: " << (message.empty() ? "(accepted)" : message);
        EXPECT_NE(message.find("d.json"), std::string::npos) << message;
    }
}

TEST(DesignFile, AValidFileGivesItsSpec) {
    const DesignSpec spec = parseDesignJson(R"({
        "family": "angle", "law": "progressive",
        "design": {"k": 0.3, "xref": 6, "lever": 1.2, "theta_on": 4},
        "map": {"k": "0:0.1:0.5", "theta_on": [0, 5, 2.5]},
        "constraints": {"max_exo_torque_Nm": 70, "no_force_deficit": true},
        "optimise": true, "optimiser": {"max_evaluations": 50}})",
                                            "d.json", DesignSpec{});
    EXPECT_EQ(spec.family.engagement, Engagement::Angle);
    EXPECT_EQ(spec.family.law, SpringLaw::Kind::Progressive);
    EXPECT_EQ(spec.base[DesignParam::Xref], 6.0);
    EXPECT_EQ(spec.base[DesignParam::Lever], 1.2);
    ASSERT_EQ(spec.dimensions.size(), 2u);
    EXPECT_EQ(spec.dimensions[0].values.size(), 6u);
    EXPECT_EQ(spec.dimensions[1].values, (std::vector<double>{0, 2.5, 5}));
    EXPECT_EQ(spec.constraints.maxExoTorque, 70.0);
    EXPECT_TRUE(spec.constraints.noForceDeficit);
    EXPECT_TRUE(spec.optimise);
    EXPECT_EQ(spec.maxEvaluations, 50);
}

TEST(AppDesign, DesignFileAndOptionsTogetherAreRefused) {
    TempDir tmp("exotendon-design");
    std::ofstream(tmp / "d.json") << R"({"family": "linear", "map": {"k": "0:0.5:1"}})";
    const AppRun both = runApp("design --design " + quote(tmp / "d.json") +
                               " --family bilinear --no-plots --out " + quote(tmp / "out"));
    EXPECT_EQ(both.exitCode, 2) << both.output;
    EXPECT_NE(both.output.find("either as a file or as options"), std::string::npos);
    const AppRun file = runApp("design --design " + quote(tmp / "d.json") + " --no-plots --out " +
                               quote(tmp / "out"));
    ASSERT_EQ(file.exitCode, 0) << file.output;
    EXPECT_EQ(lines(readText(tmp / "out/designs.csv")).size(), 4u);
}

}  // namespace
}  // namespace exotendon

namespace exotendon {
namespace {

// The figures (scripts/plot_design.py, run by the program): all six, each as SVG and PNG, the
// heat map with hatched infeasible cells and both markers, reruns byte-identical.
TEST(AppDesign, FiguresOfTheMapAndTheOptimum) {
    TempDir tmp("exotendon-design");
    const AppRun run = runApp(
        "design --map k=0:0.2:1 engage=10:2:16% --max-exo-torque 45 --optimise "
        "--max-evaluations 20 --svg --out " +
        quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    ASSERT_EQ(run.output.find("matplotlib is not available"), std::string::npos)
        << "the figures need Debian's python3-matplotlib (scripts/quickstart.sh installs it)";
    for (const char* stem : {"design_map", "design_map_torque", "design_map_strain",
                             "design_map_exo_work", "optimum_moments", "cost_breakdown"})
        for (const char* ext : {".svg", ".png"})
            EXPECT_TRUE(std::filesystem::exists(tmp / ("out/figures/" + std::string(stem) + ext)))
                << stem << ext;
    const std::string map = readText(tmp / "out/figures/design_map.svg");
    EXPECT_NE(map.find("id=\"optimum\""), std::string::npos);
    EXPECT_NE(map.find("id=\"grid_best\""), std::string::npos);
    EXPECT_NE(map.find("id=\"hatch_"), std::string::npos) << "the torque limit binds at high k";
    const std::string moments = readText(tmp / "out/figures/optimum_moments.svg");
    for (const char* gid : {"line_optimum_exo", "line_optimum_comp", "line_best_linear_demand",
                            "line_best_linear_mtu"})
        EXPECT_NE(moments.find(std::string("id=\"") + gid + "\""), std::string::npos) << gid;
    EXPECT_TRUE(std::filesystem::exists(tmp / "out/report.html"));
    const std::string before = readText(tmp / "out/figures/cost_breakdown.svg");
    // `exotendon plot DIR` redraws a design folder with the design figures, the same bytes
    const AppRun again = runApp("plot --svg " + quote(tmp / "out"));
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_EQ(readText(tmp / "out/figures/cost_breakdown.svg"), before);
    EXPECT_EQ(readText(tmp / "out/figures/design_map.svg"), map);
}

}  // namespace
}  // namespace exotendon

namespace exotendon {
namespace {

// --forward: the optimum simulated forward (prescribed kinematics, its inverse activation)
// reproduces its inverse energetics within 1 % (§8's consistency), as optimum.json reports.
TEST(AppDesign, ForwardCheckOfTheOptimum) {
    TempDir tmp("exotendon-design");
    const AppRun run = runApp(
        "design --family powered --map peak=40:5:55 torque=10:10:50 --optimise "
        "--max-evaluations 30 --forward --no-plots --out " +
        quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("forward simulation of the optimum"), std::string::npos);
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/optimum.json"));
    ASSERT_TRUE(j.contains("forward_check")) << j.dump(1);
    const nlohmann::json& s = j["forward_check"]["strides"].at(0);
    EXPECT_LE(s["max_relative_deviation"].get<double>(), 0.01);
    EXPECT_NEAR(s["w_total_J_forward"].get<double>(), s["w_total_J_inverse"].get<double>(),
                0.01 * s["w_total_J_inverse"].get<double>());
    EXPECT_NEAR(s["w_total_J_inverse"].get<double>(), j["optimum"]["w_total_J"].get<double>(),
                1e-9 * j["optimum"]["w_total_J"].get<double>());
}

}  // namespace
}  // namespace exotendon

namespace exotendon {
namespace {

TEST(AppDesign, BadOptionsAreRefusedNamingTheOption) {
    TempDir tmp("exotendon-design");
    struct Case {
        std::string args, expected;
    };
    const std::vector<Case> cases = {
        {"--family springy", "--family: unknown device family 'springy'"},
        {"--map colour=0:1:2", "--map: unknown design parameter 'colour'"},
        {"--map k=1:0.1:0", "stop (0) is below start (1)"},
        {"--map knee=2:2:10", "map.knee: the linear family has no such parameter"},
        {"--map k=0:0.5:1 k=0:0.2:1", "map.k: mapped twice"},
        {"--family table", "--table: the table spring law needs its knots"},
        {"--table 0:0,5:100", "--table: only the table spring law takes knots"},
        {"--family table --table 0:0,5:100,3:200", "stretches must increase"},
        {"--set lever", "--set: 'lever': expected name=value"},
        {"--set lever=0", "design.lever: lever must be in (0, 10]"},
        {"--law bilinear", "--law: only --family angle"},
        {"--family powered --map torque=0:10:20 --set onset=-5", "design.onset"},
        {"--map engage=0:5:120%", "map.engage: engage must be in [0, 100) %"},
        {"--heatmap w_met_J,colour", "--heatmap: unknown quantity 'colour'"},
        {"--heatmap w_met_J,,w_pos_exo_J", "--heatmap: 'w_met_J,,w_pos_exo_J': an empty name"},
        // a margin column exists only with its constraint
        {"--heatmap exo_torque_margin_Nm", "--heatmap: unknown quantity 'exo_torque_margin_Nm'"},
        // the cost per distance is unknown without a walking speed (issue 31)
        {"--heatmap met_cost_J_per_kg_m",
         "--heatmap: quantity 'met_cost_J_per_kg_m' needs the walking speed (--speed)"},
        {"--forward-check sideways", "--forward-check"},
        {"--metabolics lactate", "--metabolics"},
        {"--compensation free", "--compensation"},
        {"--pf-share 1.5", "--pf-share"},
    };
    for (const Case& c : cases) {
        const AppRun run = runApp("design --no-plots " + c.args + " --out " + quote(tmp / "out"));
        EXPECT_EQ(run.exitCode, 2) << c.args << "\n" << run.output;
        EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.args << "\n" << run.output;
        EXPECT_FALSE(std::filesystem::exists(tmp / "out")) << c.args;
    }
}

}  // namespace
}  // namespace exotendon

namespace exotendon {
namespace {

// --heatmap and the design file's "heatmaps": one more heat map per chosen designs.csv column
// (scripts/plot_design.py, from optimum.json's "heatmaps"), hatched infeasible cells and both
// markers as the cost map, in report.html, reruns byte-identical; an unknown name in a design file
// is refused naming the file, the field and the name, and listing the valid names.
TEST(AppDesign, HeatMapsOfChosenQuantities) {
    TempDir tmp("exotendon-design");
    const AppRun run = runApp(
        "design --map k=0:0.2:1 engage=10:2:16% disengage=55:5:65% --max-exo-torque 45 "
        "--heatmap w_met_J,exo_torque_margin_Nm --heatmap max_ce_strain --svg --out " +
        quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    ASSERT_EQ(run.output.find("matplotlib is not available"), std::string::npos)
        << "the figures need Debian's python3-matplotlib (scripts/quickstart.sh installs it)";
    const nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/optimum.json"));
    EXPECT_EQ(j["heatmaps"], nlohmann::json({"w_met_J", "exo_torque_margin_Nm", "max_ce_strain"}));
    const std::string header = lines(readText(tmp / "out/designs.csv")).at(0);
    for (const char* q : {"w_met_J", "exo_torque_margin_Nm", "max_ce_strain"}) {
        EXPECT_NE(("," + header + ",").find("," + std::string(q) + ","), std::string::npos) << q;
        for (const char* ext : {".svg", ".png"})
            EXPECT_TRUE(
                std::filesystem::exists(tmp / ("out/figures/heatmap_" + std::string(q) + ext)))
                << q << ext;
    }
    const std::string map = readText(tmp / "out/figures/heatmap_w_met_J.svg");
    EXPECT_NE(map.find("id=\"cell_map\""), std::string::npos);
    EXPECT_NE(map.find("id=\"optimum\""), std::string::npos);
    EXPECT_NE(map.find("id=\"grid_best\""), std::string::npos);
    EXPECT_NE(map.find("id=\"hatch_"), std::string::npos) << "the torque limit binds at high k";
    EXPECT_NE(map.find("w_met_J"), std::string::npos) << "the colour bar names the column";
    EXPECT_NE(readText(tmp / "out/report.html").find("figures/heatmap_max_ce_strain.svg"),
              std::string::npos);
    // `exotendon plot DIR` redraws a design folder with the design figures, the same bytes
    const AppRun again = runApp("plot --svg " + quote(tmp / "out"));
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_EQ(readText(tmp / "out/figures/heatmap_w_met_J.svg"), map);

    // the design file's field
    std::ofstream(tmp / "d.json")
        << R"({"family": "powered", "map": {"peak": "40:5:50", "torque": "10:10:30"},
               "heatmaps": ["w_pos_exo_J"]})";
    const AppRun file = runApp("design --design " + quote(tmp / "d.json") +
                               " --heatmap w_neg_exo_J --out " + quote(tmp / "out2"));
    ASSERT_EQ(file.exitCode, 0) << file.output;
    for (const char* q : {"w_pos_exo_J", "w_neg_exo_J"})
        EXPECT_TRUE(
            std::filesystem::exists(tmp / ("out2/figures/heatmap_" + std::string(q) + ".png")))
            << q;
    std::ofstream(tmp / "bad.json") << R"({"heatmaps": ["w_met_J", "colour"]})";
    const AppRun bad = runApp("design --design " + quote(tmp / "bad.json") + " --no-plots --out " +
                              quote(tmp / "out3"));
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("bad.json"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("field 'heatmaps': unknown quantity 'colour'"), std::string::npos)
        << bad.output;
    EXPECT_NE(bad.output.find("valid: k_frac, "), std::string::npos) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(tmp / "out3"));
}

// The forward check of a ratchet placed by stride percentage reproduces its inverse energetics
// within 1 % (§8), and --forward-check free runs the free ankle and reports how far the foot
// departs from the data.
TEST(AppDesign, ForwardChecksOfAPercentPlacedRatchet) {
    TempDir tmp("exotendon-design");
    const std::string map = "design --map k=0.2:0.2:0.8 engage=8:4:16% --disengage 60% --no-plots ";
    const AppRun run = runApp(map + "--forward --out " + quote(tmp / "out"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output.find("not simulated forward"), std::string::npos) << run.output;
    nlohmann::json j = nlohmann::json::parse(readText(tmp / "out/optimum.json"));
    ASSERT_TRUE(j.contains("forward_check")) << j.dump(1);
    EXPECT_EQ(j["forward_check"]["kinematics"], "prescribed");
    EXPECT_FALSE(j["forward_check"].contains("error"));
    EXPECT_EQ(j["optimum"]["design"]["disengage"], "60%");
    const nlohmann::json s = j["forward_check"]["strides"].at(0);
    EXPECT_LE(s["max_relative_deviation"].get<double>(), 0.01);
    EXPECT_NEAR(s["w_total_J_forward"].get<double>(), s["w_total_J_inverse"].get<double>(),
                0.01 * s["w_total_J_inverse"].get<double>());

    const AppRun free = runApp(map + "--forward-check free --out " + quote(tmp / "free"));
    ASSERT_EQ(free.exitCode, 0) << free.output;
    EXPECT_NE(free.output.find("forward simulation of the optimum (free ankle)"), std::string::npos)
        << free.output;
    EXPECT_NE(free.output.find("the ankle departs from the data by up to"), std::string::npos);
    j = nlohmann::json::parse(readText(tmp / "free/optimum.json"));
    EXPECT_EQ(j["forward_check"]["kinematics"], "free");
    const nlohmann::json& f = j["forward_check"]["strides"].at(0);
    EXPECT_GE(f["max_angle_deviation_deg"].get<double>(), 0.0);
    EXPECT_LT(f["max_angle_deviation_deg"].get<double>(), 90.0);
    EXPECT_GT(f["w_total_J_forward"].get<double>(), 0.0);
    // the same inverse: the free check starts from the same design and inverse cost
    EXPECT_EQ(f["w_total_J_inverse"], s["w_total_J_inverse"]);
}

}  // namespace
}  // namespace exotendon
