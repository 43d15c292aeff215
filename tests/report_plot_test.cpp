// Tests of the sweep figures and report (§10): report/Plot.h and scripts/plot_sweep.py,
// run on real outputs of `exotendon sweep`.
//
// plot_sweep.py gives every plotted artist an SVG id: line_* (data lines), fill_* (shaded
// areas), errorbar_* (error bars), clutch_engage_* / clutch_disengage_* (clutch instants),
// ref_* (reference lines), sweetspot. The tests count them per figure.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "exotendon/report/Plot.h"
#include "support/FolderContents.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

namespace fs = std::filesystem;
using test::folderContents;
using test::quote;
using test::readText;
using test::runApp;
using test::TempDir;

const std::vector<std::string> kStems = {"moments", "peak_forces",   "fascicle_strain",
                                         "powers",  "positive_work", "activation_cost"};
const std::vector<std::string> kNumericFiles = {"summary.csv", "strides.csv", "summary.json"};

std::string plotScript() { return test::sourceFile("scripts/plot_sweep.py"); }

/// Sets (or, with nullopt, unsets) an environment variable for the scope; restores it after.
class ScopedEnv {
  public:
    ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
        if (const char* old = std::getenv(name_.c_str())) old_ = old;
        if (value)
            ::setenv(name_.c_str(), value->c_str(), 1);
        else
            ::unsetenv(name_.c_str());
    }
    ~ScopedEnv() {
        if (old_)
            ::setenv(name_.c_str(), old_->c_str(), 1);
        else
            ::unsetenv(name_.c_str());
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

  private:
    std::string name_;
    std::optional<std::string> old_;
};

/// Runs `exotendon sweep <arguments> --out <outDir>`; fails the test on a non-zero exit.
void runSweep(const std::string& arguments, const fs::path& outDir) {
    const test::AppRun run = runApp("sweep " + arguments + " --out " + quote(outDir.string()));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    ASSERT_TRUE(fs::is_regular_file(outDir / "summary.csv")) << run.output;
}

std::string multiStrideArguments() {
    return "--kinematics " + quote(test::sharedRaw(test::kSubject01 + "subject01_walk_IK.mot")) +
           " --moments " + quote(test::sharedRaw(test::kSubject01 + "subject01_walk_ID.sto")) +
           " --heel-strikes 0.6182,1.2352,1.8522 --resample 1000";
}

/// Makes the figures of a sweep folder unless the program already did (once `sweep` plots by
/// default, its figures are the ones checked).
void ensurePlots(const fs::path& outDir) {
    if (fs::is_directory(outDir / "figures") && fs::is_regular_file(outDir / "report.html")) return;
    const PlotOutcome outcome = makePlots(outDir.string(), plotScript());
    ASSERT_TRUE(outcome.ok) << outcome.message;
    EXPECT_EQ(outcome.exitCode, 0);
}

/// Number of data rows of summary.csv (= stiffnesses of the grid).
int stiffnessCount(const fs::path& outDir) {
    const std::string text = readText((outDir / "summary.csv").string());
    int lines = 0;
    for (char c : text) lines += c == '\n';
    return lines - 1;
}

/// How many SVG elements have an id starting with `prefix`.
int countIds(const std::string& svg, const std::string& prefix) {
    const std::regex re("id=\"" + prefix + "[^\"]*\"");
    return static_cast<int>(
        std::distance(std::sregex_iterator(svg.begin(), svg.end(), re), std::sregex_iterator()));
}

/// Every figure exists as non-empty SVG and PNG; returns the SVG texts by stem.
std::map<std::string, std::string> checkFigureFiles(const fs::path& outDir) {
    std::map<std::string, std::string> svgs;
    for (const std::string& stem : kStems) {
        const fs::path svg = outDir / "figures" / (stem + ".svg");
        const fs::path png = outDir / "figures" / (stem + ".png");
        EXPECT_TRUE(fs::is_regular_file(svg)) << svg;
        EXPECT_TRUE(fs::is_regular_file(png)) << png;
        if (!fs::is_regular_file(svg) || !fs::is_regular_file(png)) continue;
        EXPECT_GT(fs::file_size(png), 1000u) << png;
        const std::string pngText = readText(png.string());
        EXPECT_EQ(pngText.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
        const std::string text = readText(svg.string());
        EXPECT_EQ(text.rfind("<?xml", 0), 0u) << svg;
        EXPECT_NE(text.find("</svg>"), std::string::npos) << svg << " is truncated";
        svgs[stem] = text;
    }
    return svgs;
}

/// Series counts of the six figures.
struct Expected {
    int stiffnesses;
    int momentPanels;
    bool disengages;  ///< the shown stride has a disengage instant
    bool errorBars;   ///< several strides
};

void checkSeriesCounts(const std::map<std::string, std::string>& svgs, const Expected& e) {
    const int errorbars = e.errorBars ? 4 : 0;
    const int dis = e.disengages ? 1 : 0;
    ASSERT_EQ(svgs.size(), kStems.size());
    {
        const std::string& s = svgs.at("moments");
        // per panel: total PF, biological PF (MTU), exo moment; CE active, CE passive, DF comp.
        EXPECT_EQ(countIds(s, "line_"), 3 * e.momentPanels);
        EXPECT_EQ(countIds(s, "line_total_"), e.momentPanels);
        EXPECT_EQ(countIds(s, "line_exo_"), e.momentPanels);
        EXPECT_EQ(countIds(s, "line_biological_"), e.momentPanels);
        EXPECT_EQ(countIds(s, "fill_"), 3 * e.momentPanels);
        EXPECT_EQ(countIds(s, "fill_active_"), e.momentPanels);
        EXPECT_EQ(countIds(s, "fill_passive_"), e.momentPanels);
        EXPECT_EQ(countIds(s, "fill_compensation_"), e.momentPanels);
        EXPECT_EQ(countIds(s, "clutch_engage_"), e.momentPanels);
        EXPECT_EQ(countIds(s, "clutch_disengage_"), dis * e.momentPanels);
    }
    for (const std::string stem : {"peak_forces", "positive_work"}) {
        const std::string& s = svgs.at(stem);
        EXPECT_EQ(countIds(s, "line_"), 4) << stem;
        EXPECT_EQ(countIds(s, "errorbar_"), errorbars) << stem;
        EXPECT_EQ(countIds(s, "clutch_"), 0) << stem;
    }
    {
        const std::string& s = svgs.at("fascicle_strain");
        EXPECT_EQ(countIds(s, "line_"), e.stiffnesses);   // one per stiffness
        EXPECT_EQ(countIds(s, "ref_optimal_length"), 1);  // + the line at L_CE/L_CE0 = 1
        EXPECT_EQ(countIds(s, "clutch_engage_"), 1);
        EXPECT_EQ(countIds(s, "clutch_disengage_"), dis);
    }
    {
        const std::string& s = svgs.at("powers");  // MTU, SEE, CE panels
        EXPECT_EQ(countIds(s, "line_"), 3 * e.stiffnesses);
        for (int p = 0; p < 3; ++p)
            EXPECT_EQ(countIds(s, "line_p" + std::to_string(p) + "_"), e.stiffnesses) << p;
        EXPECT_EQ(countIds(s, "clutch_engage_"), 3);
        EXPECT_EQ(countIds(s, "clutch_disengage_"), 3 * dis);
    }
    {
        const std::string& s = svgs.at("activation_cost");
        // activation per stiffness + integrated activation, W_met, W_comp, W_total
        EXPECT_EQ(countIds(s, "line_activation_"), e.stiffnesses);
        EXPECT_EQ(countIds(s, "line_"), e.stiffnesses + 4);
        EXPECT_EQ(countIds(s, "line_w_total"), 1);
        EXPECT_EQ(countIds(s, "sweetspot"), 1);
        EXPECT_EQ(countIds(s, "errorbar_"), errorbars);
        EXPECT_EQ(countIds(s, "clutch_engage_"), 1);
        EXPECT_EQ(countIds(s, "clutch_disengage_"), dis);
    }
}

/// As Python's html.escape(text, quote=True).
std::string escapeHtml(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#x27;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

/// The report of a sweep folder; `svg`: the figures were drawn with --svg (each PNG linked to its
/// SVG), else the page names no SVG.
void checkReport(const fs::path& outDir, bool svg = true) {
    const std::string html = readText((outDir / "report.html").string());
    ASSERT_FALSE(html.empty());
    for (const std::string& stem : kStems) {
        EXPECT_NE(html.find("<img src=\"figures/" + stem + ".png\""), std::string::npos) << stem;
        EXPECT_NE(html.find("href=\"figures/" + stem + ".png\""), std::string::npos) << stem;
        EXPECT_EQ(html.find("href=\"figures/" + stem + ".svg\"") != std::string::npos, svg) << stem;
    }
    for (const char* link : {"summary.csv", "strides.csv", "summary.json", "series/"})
        EXPECT_NE(html.find("href=\"" + std::string(link) + "\""), std::string::npos) << link;
    for (const char* heading : {"Sweet spot", "Warnings", "Deviations from moment invariance"})
        EXPECT_NE(html.find("<h2>" + std::string(heading) + "</h2>"), std::string::npos) << heading;
    // result first (scripts/report_page.py): the headline, the headline figure, the key table;
    // the inputs, the model's parameters and the strides folded at the end
    const std::size_t headline = html.find("id=\"headline\""),
                      figure = html.find("id=\"headline-figure\""), folded = html.find("<details>");
    EXPECT_LT(headline, figure);
    EXPECT_LT(figure, html.find("<table"));
    EXPECT_LT(html.find("<h2>Sweet spot</h2>"), folded);
    for (const char* fold : {"Inputs", "Model parameters", "Strides and clutch times"}) {
        const std::size_t at = html.find("<details><summary>" + std::string(fold) + "</summary>");
        EXPECT_NE(at, std::string::npos) << fold;
        EXPECT_GE(at, folded) << fold;
    }
    EXPECT_NE(html.find("<meta name=\"viewport\""), std::string::npos);
    EXPECT_NE(html.find("optimal_fascicle_length_m"), std::string::npos);
    // text is escaped: no bare '&' (the model description has one: "Sawicki & Khan")
    const std::regex bareAmpersand("&(?![A-Za-z]+;|#[0-9]+;|#x[0-9A-Fa-f]+;)");
    EXPECT_FALSE(std::regex_search(html, bareAmpersand));
    // every warning of summary.json is listed
    const auto info = nlohmann::json::parse(readText((outDir / "summary.json").string()));
    for (const auto& warning : info.at("warnings"))
        EXPECT_NE(html.find(escapeHtml(warning.get<std::string>())), std::string::npos) << warning;
    EXPECT_EQ(html.find("http://"), std::string::npos) << "the report must work offline";
    EXPECT_EQ(html.find("https://"), std::string::npos) << "the report must work offline";
}

/// Names in `dir` that are neither the sweep outputs nor figures/ and report.html (nor the
/// manifest and the record of the figures written).
std::vector<std::string> leftovers(const fs::path& dir) {
    const std::set<std::string> known = {"summary.csv",
                                         "strides.csv",
                                         "summary.json",
                                         "series",
                                         "figures",
                                         "report.html",
                                         ".exotendon-manifest.json",
                                         ".exotendon-additions.json"};
    std::vector<std::string> extra;
    for (const auto& entry : fs::directory_iterator(dir))
        if (!known.count(entry.path().filename().string()))
            extra.push_back(entry.path().filename().string());
    return extra;
}

TEST(ReportPlot, DefaultSweepGivesEveryFigureWithOneSeriesPerStiffness) {
    TempDir tmp("exotendon_report_plot_default");
    const fs::path out = tmp.path() / "sweep out";  // a space: no shell may split the path
    runSweep("--svg", out);
    ensurePlots(out);
    const int stiffnesses = stiffnessCount(out);
    EXPECT_EQ(stiffnesses, 11);  // the default grid 0:0.1:1
    const auto svgs = checkFigureFiles(out);
    checkSeriesCounts(svgs, {stiffnesses, 4, true, false});
    checkReport(out);
    EXPECT_TRUE(leftovers(out).empty());

    // axis labels with units, and the stiffness colourbar label
    EXPECT_NE(svgs.at("moments").find("% stride"), std::string::npos);
    EXPECT_NE(svgs.at("moments").find("N·m"), std::string::npos);
    EXPECT_NE(svgs.at("positive_work").find("(J)"), std::string::npos);
    EXPECT_NE(svgs.at("fascicle_strain").find("EXO"), std::string::npos);
    EXPECT_NE(svgs.at("activation_cost").find("N·m/rad"), std::string::npos);
}

TEST(ReportPlot, RerunGivesIdenticalFiles) {
    TempDir tmp("exotendon_report_plot_rerun");
    const fs::path out = tmp.path() / "sweep";
    runSweep("--svg", out);
    ensurePlots(out);
    const auto first = folderContents(out);
    const PlotOutcome again = makePlots(out.string(), plotScript(), kDefaultPython, true);
    ASSERT_TRUE(again.ok) << again.message;
    const auto second = folderContents(out);
    ASSERT_EQ(first.size(), second.size());
    for (const auto& [name, text] : first) {
        ASSERT_TRUE(second.count(name)) << name;
        EXPECT_TRUE(second.at(name) == text) << name << " differs between two runs";
    }
    EXPECT_TRUE(leftovers(out).empty());
}

TEST(ReportPlot, SeveralStridesShowErrorBars) {
    EXOTENDON_REQUIRE_UNLICENSED(test::sharedRaw(test::kSubject01 + "subject01_walk_IK.mot"),
                                 test::sharedRaw(test::kSubject01 + "subject01_walk_ID.sto"));
    TempDir tmp("exotendon_report_plot_multi");
    const fs::path out = tmp.path() / "multi";
    runSweep(multiStrideArguments() + " --svg", out);
    ensurePlots(out);
    const auto svgs = checkFigureFiles(out);
    // stride 1 of this trial has no disengaging turn: the clutch stays engaged to its end
    checkSeriesCounts(svgs, {stiffnessCount(out), 4, false, true});
    checkReport(out);
    const std::string html = readText((out / "report.html").string());
    EXPECT_NE(html.find("over 2 strides"), std::string::npos);
    const auto info = nlohmann::json::parse(readText((out / "summary.json").string()));
    EXPECT_FALSE(info.at("warnings").empty());  // checkReport found each of them in the page
}

// A forward simulation's folder has the sweep's tables and series (named ..._n<R>.csv, R the
// stride in a row): `exotendon plot` draws the same figures from its first stride in a row.
TEST(ReportPlot, ForwardFolderGivesTheSweepFiguresOfItsFirstStrideInARow) {
    TempDir tmp("exotendon_report_plot_forward");
    const fs::path out = tmp.path() / "forward out";
    const test::AppRun run =
        runApp("forward --stiffness 0,0.5 --strides 2 --out " + quote(out.string()));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("exotendon plot " + out.string()), std::string::npos) << run.output;
    ASSERT_TRUE(fs::is_regular_file(out / "series" / "stride1_k01_0.500_n2.csv"));
    EXPECT_FALSE(fs::exists(out / "figures"));  // forward makes none itself
    const test::AppRun plot = runApp("plot --svg " + quote(out.string()));
    ASSERT_EQ(plot.exitCode, 0) << plot.output;
    const auto svgs = checkFigureFiles(out);
    checkSeriesCounts(svgs, {2, 2, true, true});  // ± SD over the strides simulated in a row
    checkReport(out);
    const std::string html = readText((out / "report.html").string());
    EXPECT_NE(html.find("<title>exotendon forward report</title>"), std::string::npos);
    EXPECT_NE(html.find("href=\"events.csv\""), std::string::npos);
    EXPECT_NE(html.find("the first of the 2 simulated in a row"), std::string::npos);
    EXPECT_NE(html.find("the data&#x27;s clutch"), std::string::npos);
    EXPECT_EQ(leftovers(out), std::vector<std::string>{"events.csv"});  // the forward's own file
}

// forward --triceps split: the figure `triceps` shows both units' W_met and peak force versus
// stiffness (scripts/plot_triceps.py, from strides.csv's units' columns), one line per unit and
// quantity, a point per stiffness; the lumped forward folder has no such figure.
TEST(ReportPlot, ForwardSplitFolderGivesTheTricepsFigure) {
    TempDir tmp("exotendon_report_plot_forward_split");
    const fs::path split = tmp.path() / "split", lumped = tmp.path() / "lumped";
    for (const auto& [out, triceps] : {std::pair{split, "split"}, std::pair{lumped, "lumped"}}) {
        const test::AppRun run = runApp("forward --mode free --stiffness 0,0.5,1 --triceps " +
                                        std::string(triceps) + " --out " + quote(out.string()));
        ASSERT_EQ(run.exitCode, 0) << run.output;
        const test::AppRun plot = runApp("plot --svg " + quote(out.string()));
        ASSERT_EQ(plot.exitCode, 0) << plot.output;
        checkFigureFiles(out);
    }
    EXPECT_FALSE(fs::exists(lumped / "figures" / "triceps.svg"));
    EXPECT_EQ(readText((lumped / "report.html").string()).find("triceps.png"), std::string::npos);
    const std::string svg = readText((split / "figures" / "triceps.svg").string());
    for (const char* line :
         {"line_sol_w_met", "line_gas_w_met", "line_sol_peak_force", "line_gas_peak_force"})
        EXPECT_GE(countIds(svg, line), 1) << line;  // the line (and its error bars)
    EXPECT_TRUE(fs::is_regular_file(split / "figures" / "triceps.png"));
    EXPECT_NE(readText((split / "report.html").string()).find("triceps.png"), std::string::npos);
}

/// The names of the files in `dir` ending in `extension`.
std::set<std::string> filesEndingIn(const fs::path& dir, const std::string& extension) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == extension) names.insert(entry.path().filename().string());
    return names;
}

// The figures are PNG only unless --svg asks for SVGs too (sweep and plot alike); a plot without
// --svg replaces the figures whole, SVGs included.
TEST(ReportPlot, SvgOnlyWhenAskedFor) {
    TempDir tmp("exotendon_report_plot_svg");
    const fs::path out = tmp.path() / "sweep";
    runSweep("", out);
    const fs::path figures = out / "figures";
    ASSERT_TRUE(fs::is_directory(figures));
    std::set<std::string> pngs, svgs;
    for (const std::string& stem : kStems) {
        pngs.insert(stem + ".png");
        svgs.insert(stem + ".svg");
    }
    EXPECT_EQ(filesEndingIn(figures, ".png"), pngs);
    EXPECT_TRUE(filesEndingIn(figures, ".svg").empty());
    checkReport(out, false);

    const test::AppRun withSvg = runApp("plot --svg " + quote(out.string()));
    ASSERT_EQ(withSvg.exitCode, 0) << withSvg.output;
    EXPECT_EQ(filesEndingIn(figures, ".svg"), svgs);
    EXPECT_EQ(filesEndingIn(figures, ".png"), pngs);
    checkReport(out, true);

    const test::AppRun without = runApp("plot " + quote(out.string()));
    ASSERT_EQ(without.exitCode, 0) << without.output;
    EXPECT_TRUE(filesEndingIn(figures, ".svg").empty());
    checkReport(out, false);
}

TEST(ReportPlot, MissingInterpreterLeavesTheNumbersIntact) {
    TempDir tmp("exotendon_report_plot_nopython");
    const fs::path out = tmp.path() / "sweep";
    const std::string missing = (tmp.path() / "no such python").string();
    ScopedEnv env("EXOTENDON_PYTHON", missing);
    EXPECT_EQ(plotPython(), missing);
    runSweep("", out);  // once sweep plots by default, it must still succeed
    const auto before = folderContents(out);

    const PlotOutcome outcome = makePlots(out.string(), plotScript());
    EXPECT_FALSE(outcome.ok);
    EXPECT_EQ(outcome.exitCode, -1);
    EXPECT_EQ(outcome.message.rfind(missingMatplotlibMessage(missing), 0), 0u) << outcome.message;
    EXPECT_EQ(missingMatplotlibMessage("/usr/bin/python3"),
              "matplotlib is not available for /usr/bin/python3 "
              "(install python3-matplotlib)");

    EXPECT_TRUE(folderContents(out) == before);
    for (const std::string& name : kNumericFiles) EXPECT_TRUE(fs::is_regular_file(out / name));
    EXPECT_FALSE(fs::exists(out / "figures"));
    EXPECT_FALSE(fs::exists(out / "report.html"));
    EXPECT_TRUE(leftovers(out).empty());
}

// A python3 without matplotlib: Debian's interpreter with its site packages switched off (-S),
// behind a wrapper script in `dir`. Skips the test if that interpreter can still import it.
std::string pythonWithoutMatplotlib(const TempDir& dir) {
    const std::string path = dir / "python3";
    {
        std::ofstream script(path);
        script << "#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n";
    }
    fs::permissions(path, fs::perms::owner_all);
    const std::string probe = quote(path) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) ADD_FAILURE() << path << " still imports matplotlib";
    return path;
}

TEST(ReportPlot, PythonWithoutMatplotlibLeavesTheNumbersIntact) {
    TempDir tmp("exotendon_report_plot_nompl");
    const std::string pyenv = pythonWithoutMatplotlib(tmp);
    const fs::path out = tmp.path() / "sweep";
    ScopedEnv env("EXOTENDON_PYTHON", pyenv);
    runSweep("", out);
    const auto before = folderContents(out);

    const PlotOutcome outcome = makePlots(out.string(), plotScript());
    EXPECT_FALSE(outcome.ok);
    EXPECT_EQ(outcome.exitCode, kPlotMissingDependencyExit);
    EXPECT_EQ(outcome.message, missingMatplotlibMessage(pyenv));
    EXPECT_TRUE(folderContents(out) == before);
    EXPECT_FALSE(fs::exists(out / "figures"));
    EXPECT_FALSE(fs::exists(out / "report.html"));
    EXPECT_TRUE(leftovers(out).empty());
}

// The program's exit code says why figures were not made: 5 only for a missing dependency, 1 for
// a script that failed otherwise (a full disk: here an interpreter that fails at once).
TEST(ReportPlot, ExitCodeSaysWhyFiguresWereNotMade) {
    TempDir tmp("exotendon_report_plot_exit");
    const fs::path out = tmp.path() / "sweep";
    runSweep("", out);
    const std::string failing = tmp / "failing-python";
    {
        std::ofstream script(failing);
        script << "#!/bin/sh\necho 'No space left on device' >&2\nexit 1\n";
    }
    fs::permissions(failing, fs::perms::owner_all);
    {
        ScopedEnv env("EXOTENDON_PYTHON", failing);
        const PlotOutcome outcome = makePlots(out.string(), plotScript());
        EXPECT_EQ(outcome.exitCode, 1);
        EXPECT_EQ(plotExitCode(outcome), 1);
        EXPECT_EQ(runApp("plot " + quote(out.string())).exitCode, 1);
    }
    {
        ScopedEnv env("EXOTENDON_PYTHON", tmp / "no such python");
        EXPECT_EQ(plotExitCode(makePlots(out.string(), plotScript())), 5);
        EXPECT_EQ(runApp("plot " + quote(out.string())).exitCode, 5);
    }
    EXPECT_EQ(plotExitCode(makePlots(tmp / "nothing here", plotScript())), 2);
    PlotOutcome killed;
    killed.exitCode = 128 + 9;
    EXPECT_EQ(plotExitCode(killed), 137);
    EXPECT_EQ(plotExitCode(makePlots(out.string(), plotScript())), 0);
}

TEST(ReportPlot, ScriptReportsMissingMatplotlibOnStderrWithExitCode3) {
    TempDir tmp("exotendon_report_plot_stderr");
    const std::string pyenv = pythonWithoutMatplotlib(tmp);
    const std::string log = tmp / "stderr.txt";
    const std::string command = quote(pyenv) + " " + quote(plotScript()) + " " +
                                quote(tmp.path().string()) + " 2>" + quote(log);
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3);
    const std::string text = readText(log);
    EXPECT_NE(text.find("exotendon plot: matplotlib is not available for "), std::string::npos)
        << text;
    EXPECT_NE(text.find("(install python3-matplotlib)\n"), std::string::npos) << text;
}

TEST(ReportPlot, FolderThatIsNoSweepGivesExitCode2AndNoFigures) {
    TempDir tmp("exotendon_report_plot_nosweep");
    const fs::path out = tmp.path() / "empty";
    fs::create_directories(out);
    const PlotOutcome outcome = makePlots(out.string(), plotScript());
    EXPECT_FALSE(outcome.ok);
    EXPECT_EQ(outcome.exitCode, 2);
    EXPECT_NE(outcome.message.find("figures not made"), std::string::npos) << outcome.message;
    EXPECT_TRUE(fs::is_empty(out));

    const PlotOutcome absent = makePlots((tmp.path() / "absent").string(), plotScript());
    EXPECT_FALSE(absent.ok);
    EXPECT_EQ(absent.exitCode, 2);
    EXPECT_FALSE(fs::exists(tmp.path() / "absent"));
}

TEST(ReportPlot, FailedRunKeepsThePreviousFigures) {
    TempDir tmp("exotendon_report_plot_atomic");
    const fs::path out = tmp.path() / "sweep";
    runSweep("", out);
    ensurePlots(out);
    const auto before = folderContents(out / "figures");
    const std::string report = readText((out / "report.html").string());
    ASSERT_EQ(before.size(), kStems.size());  // PNG only (no --svg)

    // a series file goes missing: the script fails before anything is replaced
    ASSERT_TRUE(fs::remove(out / "series" / "stride1_k05_0.500.csv"));
    const PlotOutcome outcome = makePlots(out.string(), plotScript());
    EXPECT_FALSE(outcome.ok);
    EXPECT_EQ(outcome.exitCode, 2);
    EXPECT_TRUE(folderContents(out / "figures") == before);
    EXPECT_EQ(readText((out / "report.html").string()), report);
    EXPECT_TRUE(leftovers(out).empty());
}

TEST(ReportPlot, MissingScriptIsReported) {
    TempDir tmp("exotendon_report_plot_noscript");
    const std::string script = tmp / "plot_sweep.py";
    const PlotOutcome outcome = makePlots(tmp.path().string(), script);
    EXPECT_FALSE(outcome.ok);
    EXPECT_EQ(outcome.exitCode, -1);
    EXPECT_NE(outcome.message.find(script), std::string::npos) << outcome.message;
}

// `exotendon plot DIR` picks the script by what the folder holds.
TEST(ReportPlot, ScriptOfEachKindOfOutputFolder) {
    TempDir tmp("exotendon_report_plot_kinds");
    auto folder = [&](const std::string& name, std::initializer_list<const char*> files) {
        const fs::path dir = tmp.path() / name;
        fs::create_directories(dir);
        for (const char* f : files) std::ofstream(dir / f) << "{}";
        return dir.string();
    };
    EXPECT_EQ(plotScriptOf(folder("sweep", {"summary.csv", "summary.json"})),
              "scripts/plot_sweep.py");
    EXPECT_EQ(plotScriptOf(
                  folder("sweep-calibrated", {"summary.csv", "summary.json", "calibration.json"})),
              "scripts/plot_sweep.py");
    EXPECT_EQ(plotScriptOf(folder("design", {"designs.csv", "optimum.json", "summary.json"})),
              "scripts/plot_design.py");
    EXPECT_EQ(plotScriptOf(folder("calibrate", {"calibration.json", "fit.csv", "model.json"})),
              "scripts/plot_calibration.py");
    EXPECT_EQ(plotScriptOf(folder("uncertainty", {"uncertainty.json", "draws.csv"})),
              "scripts/plot_uncertainty.py");
    EXPECT_EQ(plotScriptOf(folder("batch", {"population.csv", "population_curves.csv"})),
              "scripts/plot_population.py");
    EXPECT_EQ(plotScriptOf((tmp.path() / "absent").string()), "scripts/plot_sweep.py");
    // a folder named like a file of another kind is not taken for one
    EXPECT_EQ(plotScriptOf(folder("odd", {"summary.csv"})), "scripts/plot_sweep.py");
    fs::create_directories(tmp.path() / "odd" / "optimum.json");
    EXPECT_EQ(plotScriptOf((tmp.path() / "odd").string()), "scripts/plot_sweep.py");
}

TEST(ReportPlot, DefaultScriptAndInterpreter) {
    const std::string script = defaultPlotScript("");
    EXPECT_TRUE(fs::is_regular_file(script)) << script;
    EXPECT_EQ(fs::path(script).filename(), "plot_sweep.py");
    {
        ScopedEnv env("EXOTENDON_PYTHON", std::nullopt);
        EXPECT_EQ(plotPython(), "/usr/bin/python3");
        EXPECT_EQ(plotPython("/opt/python"), "/opt/python");
    }
    {
        ScopedEnv env("EXOTENDON_PYTHON", "");
        EXPECT_EQ(plotPython("/opt/python"), "/opt/python");
    }
    {
        ScopedEnv env("EXOTENDON_PYTHON", "/somewhere/python3");
        EXPECT_EQ(plotPython("/opt/python"), "/somewhere/python3");
    }
}

}  // namespace
}  // namespace exotendon
