// Determinism: the same inputs give bitwise-identical output folders. The real program runs the
// same sweep twice into the same --out path (summary.json records the command line, --out
// included), and every file is compared byte for byte; a run into another folder differs only in
// that recorded command. Running the README's main command twice also shows that an existing
// result folder is replaced without trouble.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "support/FolderContents.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

namespace fs = std::filesystem;
using test::AppRun;
using test::folderContents;
using test::Folders;
using test::quote;
using test::runApp;
using test::TempDir;

/// Runs `exotendon <args> --out <out>` twice; returns the folder of the second run after checking
/// it equals the first byte for byte.
std::map<std::string, std::string> runTwice(const std::string& args, const std::string& out) {
    const AppRun first = runApp(args + " --out " + quote(out));
    EXPECT_EQ(first.exitCode, 0) << first.output;
    const std::map<std::string, std::string> a = folderContents(out, Folders::Listed);
    const AppRun second = runApp(args + " --out " + quote(out));
    EXPECT_EQ(second.exitCode, 0) << second.output;
    EXPECT_EQ(first.output, second.output);
    const std::map<std::string, std::string> b = folderContents(out, Folders::Listed);
    EXPECT_GT(a.size(), 3u);
    EXPECT_EQ(a.size(), b.size());
    for (const auto& [name, bytes] : a) {
        const auto it = b.find(name);
        if (it == b.end()) {
            ADD_FAILURE() << name << " missing from the second run";
        } else if (it->second != bytes) {
            std::size_t at = 0;
            while (at < bytes.size() && at < it->second.size() && bytes[at] == it->second[at]) ++at;
            ADD_FAILURE() << name << " differs between runs from byte " << at;
        }
    }
    // nothing left beside the folder
    for (const auto& e : fs::directory_iterator(fs::path(out).parent_path()))
        EXPECT_EQ(e.path().filename(), fs::path(out).filename()) << e.path();
    return b;
}

TEST(Determinism, ReadmeMainCommandTwiceIsBitwiseIdentical) {
    TempDir tmp("exotendon-determinism");
    // README / scripts/quickstart.sh: exotendon sweep --out results-default
    const auto a = runTwice("sweep", tmp / "default");
    EXPECT_EQ(a.count("series/stride1_k10_1.000.sto"), 1u);

    // Into another folder: the same bytes once the --out path recorded with the command line
    // (summary.json, report.html) is swapped for the other.
    TempDir other("exotendon-determinism");
    const AppRun run = runApp("sweep --out " + quote(other / "elsewhere"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto b = folderContents(other / "elsewhere", Folders::Listed);
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [name, bytes] : a) {
        std::string swapped = bytes;
        const std::string from = tmp / "default", to = other / "elsewhere";
        for (std::size_t at = swapped.find(from); at != std::string::npos;
             at = swapped.find(from, at + to.size()))
            swapped.replace(at, from.size(), to);
        EXPECT_TRUE(b.count(name) && b.at(name) == swapped) << name;
    }
    const nlohmann::json j = nlohmann::json::parse(a.at("summary.json"));
    EXPECT_EQ(j["inputs"]["command"], "exotendon sweep --out " + tmp / "default");
}

TEST(Determinism, Subject01FromGrfTwiceIsBitwiseIdentical) {
    // Heel strikes from force plates, resampling, moment scaling, cost per distance: every
    // optional stage of the pipeline.
    TempDir tmp("exotendon-determinism");
    const std::string d = test::sharedRaw(test::kSubject01);
    EXOTENDON_REQUIRE_UNLICENSED(d + "subject01_walk_IK.mot", d + "subject01_walk_ID.sto",
                                 d + "subject01_walk_grf.mot");
    runTwice(
        "sweep --kinematics " + quote(d + "subject01_walk_IK.mot") + " --moments " +
            quote(d + "subject01_walk_ID.sto") + " --grf " + quote(d + "subject01_walk_grf.mot") +
            " --resample 1000 --scale-to-mass 72.6 --speed 1.13 --stiffness 0:0.25:1 --no-plots",
        tmp / "subject01");
}

}  // namespace
}  // namespace exotendon
