// End-to-end runs of `exotendon forward` (issue 4).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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
        const auto j = nlohmann::json::parse(test::readText(out + "/summary.json"));
        EXPECT_EQ(j["program"], "exotendon forward");
        EXPECT_EQ(j["options"]["mode"], mode);
        EXPECT_GT(j["strides"][0]["runs"][1]["integrator"]["steps"].get<long>(), 100);
        EXPECT_FALSE(j["strides"][0]["runs"][1]["events"].empty());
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

}  // namespace
}  // namespace exotendon
