// End-to-end runs of `exotendon forward` (issue 4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/CsvCells.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

TEST(ForwardApp, PrescribedAndFreeRunsWriteTheirOutputs) {
    test::TempDir tmp("exotendon-forward");
    for (const std::string mode : {"prescribed", "free"}) {
        const std::string out = tmp / mode;
        const test::AppRun r = test::runApp(
            "forward --mode " + mode + " --stiffness 0,0.2 --strides 2 --out " + test::quote(out));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find("clutch engaged"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("steps"), std::string::npos);
        if (mode == "free") {
            EXPECT_NE(r.output.find("max angle deviation"), std::string::npos);
        }
        for (const char* f : {"summary.csv", "strides.csv", "events.csv", "summary.json",
                              "series/stride1_k01_0.200_n2.sto", "series/stride1_k00_0.000_n1.csv"})
            EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
        // no --speed: the cost per distance is unknown, an empty cell (issue 31)
        for (const char* f : {"/summary.csv", "/strides.csv"})
            for (const std::string& cell :
                 test::csvColumnCells(test::readText(out + f), "met_cost_J_per_kg_m"))
                EXPECT_EQ(cell, "") << f;
        const auto j = nlohmann::json::parse(test::readText(out + "/summary.json"));
        EXPECT_EQ(j["program"], "exotendon forward");
        EXPECT_EQ(j["options"]["mode"], mode);
        EXPECT_GT(j["strides"][0]["runs"][1]["integrator"]["steps"].get<long>(), 100);
        EXPECT_FALSE(j["strides"][0]["runs"][1]["events"].empty());
    }
}

// --triceps split (§13.2): per-unit columns in strides.csv and per-unit series, only when split;
// driven at each stiffness by its own split replay, each unit's W_met falls with the exo; the
// units' columns are absent under lumped.
TEST(ForwardApp, TricepsSplitWritesPerUnitColumnsAndSeries) {
    test::TempDir tmp("exotendon-forward");
    const std::string split = tmp / "split", lumped = tmp / "lumped";
    test::AppRun r =
        test::runApp("forward --triceps split --activation-from-k same --stiffness 0,0.5 --out " +
                     test::quote(split));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string strides = test::readText(split + "/strides.csv");
    for (const char* unit : {"soleus", "gastrocnemius"}) {
        const std::vector<std::string> wMet =
            test::csvColumnCells(strides, std::string(unit) + "_w_met_J");
        ASSERT_EQ(wMet.size(), 2u) << unit;
        EXPECT_LT(std::stod(wMet[1]), std::stod(wMet[0])) << unit;
        EXPECT_TRUE(
            std::filesystem::exists(split + "/series/stride1_k01_0.500_n1_" + unit + ".sto"))
            << unit;
    }
    EXPECT_EQ(nlohmann::json::parse(test::readText(split + "/summary.json"))["options"]["triceps"],
              "split");
    r = test::runApp("forward --stiffness 0,0.5 --out " + test::quote(lumped));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(test::readText(lumped + "/strides.csv").find("soleus_"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(lumped + "/series/stride1_k01_0.500_n1_soleus.sto"));
    EXPECT_EQ(test::readText(lumped + "/strides.csv").find("triceps_max_angle_deviation_deg"),
              std::string::npos);
}

// --triceps split --mode free (§8 b): the foot free under both units; strides.csv gains the split
// foot's angle deviation beside the units' columns. At K_EXO = 0 under compensate (the soleus's
// passive excess held, forward_triceps_test.cpp) the foot follows the data within 0.5°; with the
// exo driven by the no-exo activation it departs.
TEST(ForwardApp, TricepsSplitInFreeMode) {
    test::TempDir tmp("exotendon-forward");
    const std::string out = tmp / "free";
    const test::AppRun r = test::runApp(
        "forward --triceps split --mode free --passive-excess compensate --stiffness 0,0.5 --out " +
        test::quote(out));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string strides = test::readText(out + "/strides.csv");
    const std::vector<std::string> dev =
        test::csvColumnCells(strides, "triceps_max_angle_deviation_deg");
    ASSERT_EQ(dev.size(), 2u);
    EXPECT_LE(std::stod(dev[0]), 0.5);
    EXPECT_GT(std::stod(dev[1]), 2.0);
    for (const char* unit : {"soleus", "gastrocnemius"})
        EXPECT_GT(std::stod(test::csvColumnCells(strides, std::string(unit) + "_w_met_J").at(0)),
                  1.0)
            << unit;
    EXPECT_EQ(nlohmann::json::parse(test::readText(out + "/summary.json"))["options"]["mode"],
              "free");
}

// --triceps split on an OpenSim trial: the knee of its IK file, cut at the heel strikes and
// resampled as the stride is (the forward reads the input's knee, not only a stride CSV's).
TEST(ForwardApp, TricepsSplitOnAnOpenSimTrial) {
    test::TempDir tmp("exotendon-forward");
    const std::string raj = test::sourceFile("tests/data/rajagopal2016/");
    const test::AppRun r = test::runApp(
        "forward --triceps split --activation-from-k same --stiffness 0.5 --kinematics " +
        test::quote(raj + "coordinates.sto") + " --moments " + test::quote(raj + "id_walk.sto") +
        " --heel-strikes 0.45,1.4112 --resample 500 --model " +
        test::quote(test::sourceFile("models/baseline.json")) + " --out " +
        test::quote(tmp / "trial"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string strides = test::readText(tmp / "trial" + "/strides.csv");
    for (const char* unit : {"soleus", "gastrocnemius"}) {
        const std::vector<std::string> wMet =
            test::csvColumnCells(strides, std::string(unit) + "_w_met_J");
        ASSERT_EQ(wMet.size(), 2u) << unit;  // K_EXO = 0 and 0.5
        EXPECT_GT(std::stod(wMet[0]), 0.0) << unit;
    }
    // and in free mode, the foot under both units: at K_EXO = 0 under compensate it follows the
    // trial within 0.5°; the exo, on the no-exo activation, moves it off
    const test::AppRun free = test::runApp(
        "forward --triceps split --mode free --passive-excess compensate --stiffness 0,0.5 "
        "--kinematics " +
        test::quote(raj + "coordinates.sto") + " --moments " + test::quote(raj + "id_walk.sto") +
        " --heel-strikes 0.45,1.4112 --resample 500 --model " +
        test::quote(test::sourceFile("models/baseline.json")) + " --out " +
        test::quote(tmp / "trial-free"));
    ASSERT_EQ(free.exitCode, 0) << free.output;
    const std::string freeStrides = test::readText(tmp / "trial-free" + "/strides.csv");
    const std::vector<std::string> dev =
        test::csvColumnCells(freeStrides, "triceps_max_angle_deviation_deg");
    ASSERT_EQ(dev.size(), 2u);
    EXPECT_LE(std::stod(dev[0]), 0.5);
    EXPECT_GT(std::stod(dev[1]), 2.0);
    EXPECT_GT(std::stod(test::csvColumnCells(freeStrides, "gastrocnemius_w_met_J").at(0)), 0.0);
}

// --triceps split --engine simbody (each unit its own Simbody system, the knee prescribed by a
// Motion) on the default stride and on the OpenSim trial: every per-unit column of strides.csv
// equals the fast engine's to 1e-5 of its scale (the larger of the cell and the column's cell at
// K_EXO = 0) at rtol 1e-9, where both runs' integration errors lie below 1e-6 of it (measured:
// 2e-7; ForwardTriceps.TheSimbodyEngineEqualsTheFastEngineUnitByUnit compares every §7 quantity).
TEST(ForwardApp, TricepsSplitOnTheSimbodyEngineWritesTheFastEnginesUnits) {
    test::TempDir tmp("exotendon-forward");
    const std::string raj = test::sourceFile("tests/data/rajagopal2016/");
    const std::string trial = " --kinematics " + test::quote(raj + "coordinates.sto") +
                              " --moments " + test::quote(raj + "id_walk.sto") +
                              " --heel-strikes 0.45,1.4112 --resample 500 --model " +
                              test::quote(test::sourceFile("models/baseline.json"));
    for (const std::string& input : {std::string(), trial}) {
        std::vector<std::vector<std::string>> rows[2];
        for (int e = 0; e < 2; ++e) {
            const std::string out = tmp / (std::string(e ? "simbody" : "fast") +
                                           (input.empty() ? "-default" : "-trial"));
            const test::AppRun r = test::runApp(
                std::string("forward --triceps split --engine ") + (e ? "simbody" : "fast") +
                " --activation-from-k same --stiffness 0.5 --rtol 1e-9 --atol 1e-11" + input +
                " --out " + test::quote(out));
            ASSERT_EQ(r.exitCode, 0) << r.output;
            rows[e] = test::csvRows(test::readText(out + "/strides.csv"));
        }
        const auto& fast = rows[0];
        const auto& simbody = rows[1];
        ASSERT_EQ(fast.size(), 3u);  // labels, K_EXO = 0 and 0.5
        ASSERT_EQ(simbody.size(), fast.size());
        ASSERT_EQ(simbody[0], fast[0]);
        std::size_t compared = 0;
        for (std::size_t j = 0; j < fast[0].size(); ++j) {
            const std::string& name = fast[0][j];
            if (name.rfind("soleus_", 0) != 0 && name.rfind("gastrocnemius_", 0) != 0) continue;
            for (std::size_t i = 1; i < fast.size(); ++i) {
                const double x = std::stod(fast[i][j]), y = std::stod(simbody[i][j]);
                const double scale = std::max({std::abs(x), std::abs(std::stod(fast[1][j])), 1e-9});
                EXPECT_LE(std::abs(x - y), 1e-5 * scale)
                    << (input.empty() ? "default stride" : "trial") << ", row " << i << ", " << name
                    << ": fast " << x << " simbody " << y;
                ++compared;
            }
        }
        EXPECT_GE(compared, 2u * 2u * 10u);  // both rows, both units, their columns
    }
}

// --engage/--disengage place the clutch events as in the sweep (stride % or ankle angle), for
// both modes and both engines' options; the data's clutch and the simulated events agree.
TEST(ForwardApp, PlacedClutchEventsByPercentAndAngle) {
    test::TempDir tmp("exotendon-forward");
    for (const std::string mode : {"prescribed", "free"}) {
        const std::string out = tmp / ("pct-" + mode);
        const test::AppRun r = test::runApp("forward --mode " + mode +
                                            " --stiffness 0.3 --engage 20% --disengage 55 " +
                                            "--out " + test::quote(out));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const auto j = nlohmann::json::parse(test::readText(out + "/summary.json"));
        EXPECT_EQ(j["options"]["engage"], "20%");
        EXPECT_EQ(j["options"]["disengage"], "55");
        const auto& st = j["strides"][0];
        const double T = st["duration_s"].get<double>();
        const double dt = T / (st["samples"].get<double>() - 1);
        // the data's clutch: the first samples at or after 20 % and 55 % of the stride
        EXPECT_GE(st["clutch_data"]["engage"]["percent"].get<double>(), 20.0 - 1e-9);
        EXPECT_LT(st["clutch_data"]["engage"]["percent"].get<double>(), 20.0 + 100 * dt / T);
        EXPECT_GE(st["clutch_data"]["disengage"]["percent"].get<double>(), 55.0 - 1e-9);
        EXPECT_LT(st["clutch_data"]["disengage"]["percent"].get<double>(), 55.0 + 100 * dt / T);
        // the simulated stride acts on them at those times
        double engaged = -1, released = -1;
        for (const auto& e : st["runs"][1]["events"]) {
            if (e["event"] == "clutch_engaged" && engaged < 0) engaged = e["time_s"].get<double>();
            if (e["event"] == "clutch_released" && released < 0)
                released = e["time_s"].get<double>();
        }
        const double t0 = st["clutch_data"]["engage"]["time_s"].get<double>() -
                          st["clutch_data"]["engage"]["percent"].get<double>() / 100 * T;
        EXPECT_NEAR(engaged - t0, 0.20 * T, dt + 1e-9) << mode;
        EXPECT_NEAR(released - t0, 0.55 * T, dt + 1e-9) << mode;
    }
    {
        // by angle: engage where θ first rises through -5°, in prescribed mode at the data's
        // crossing
        const std::string out = tmp / "angle";
        const test::AppRun r =
            test::runApp("forward --stiffness 0.3 --engage -5deg --out " + test::quote(out));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const auto j = nlohmann::json::parse(test::readText(out + "/summary.json"));
        const auto& st = j["strides"][0];
        const double angle = st["clutch_data"]["engage"]["angle_deg"].get<double>();
        EXPECT_GE(angle, -5.0);
        EXPECT_LT(angle, -4.0);
        bool found = false;
        for (const auto& e : st["runs"][1]["events"])
            if (e["event"] == "clutch_engaged") {
                found = true;
                EXPECT_NEAR(e["angle_deg"].get<double>(), -5.0, 0.5);
            }
        EXPECT_TRUE(found);
    }
    // a bad placement is refused naming the option, before anything is written
    for (const std::string bad : {"--engage 120", "--disengage 10degrees", "--engage -95deg"}) {
        const std::string out = tmp / "bad";
        const test::AppRun r =
            test::runApp("forward --stiffness 0 " + bad + " --out " + test::quote(out));
        EXPECT_EQ(r.exitCode, 2) << bad << "\n" << r.output;
        EXPECT_NE(r.output.find(bad.substr(0, bad.find(' '))), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(out)) << bad;
    }
}

TEST(ForwardApp, ExcitationFileAndBadInputs) {
    test::TempDir tmp("exotendon-forward");
    {
        std::ofstream f(tmp / "u.csv");
        f << "time,excitation\n";
        for (int i = 0; i < 100; ++i)
            f << i * 0.0114 << "," << (i > 40 && i < 60 ? 0.5 : 0.01) << "\n";
    }
    const test::AppRun ok =
        test::runApp("forward --stiffness 0 --activation " + test::quote(tmp / "u.csv") +
                     " --out " + test::quote(tmp / "u"));
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_NE(ok.output.find("excitation from"), std::string::npos) << ok.output;
    EXPECT_NE(test::runApp("forward --mode sideways").exitCode, 0);
    const test::AppRun bad =
        test::runApp("forward --stiffness 0 --activation " + test::quote(tmp / "missing.csv") +
                     " --out " + test::quote(tmp / "x"));
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
}

// --tau-act and --tau-deact shape an excitation's activation dynamics; with an activation input
// (the inverse replay's, by default) they change nothing, and the run says so.
TEST(ForwardApp, ActivationTimeConstantsWithoutAnExcitationAreWarnedOf) {
    test::TempDir tmp("exotendon-forward");
    const test::AppRun inverse =
        test::runApp("forward --stiffness 0 --tau-act 0.02 --out " + test::quote(tmp / "a"));
    ASSERT_EQ(inverse.exitCode, 0) << inverse.output;
    EXPECT_NE(inverse.output.find("warning: --tau-act and --tau-deact have no effect: the neural "
                                  "input is an activation (inverse replay at k = 0 K_SEE)"),
              std::string::npos)
        << inverse.output;
    EXPECT_NE(
        test::readText(tmp / "a/summary.json").find("--tau-act and --tau-deact have no effect"),
        std::string::npos);
    const test::AppRun plain =
        test::runApp("forward --stiffness 0 --out " + test::quote(tmp / "b"));
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    EXPECT_EQ(plain.output.find("--tau-act"), std::string::npos) << plain.output;
}

}  // namespace
}  // namespace exotendon
