// Fuzz regressions: every input kept in fuzz/regressions/<target>/ (inputs that once crashed a
// parser or broke an invariant) and every seed in fuzz/corpus/<target>/ goes through the same
// entry point as the libFuzzer target (fuzz/FuzzHarness.h), in the normal build.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "FuzzHarness.h"
#include "support/Paths.h"
#include "support/RunApp.h"

namespace exotendon {
namespace {

namespace fs = std::filesystem;

/// Feeds every file below fuzz/<kind>/<target>/ to the target; returns how many.
std::size_t replay(const std::string& kind, const std::string& target) {
    const fuzz::Target run = fuzz::targetByName(target);
    EXPECT_NE(run, nullptr) << target;
    if (!run) return 0;
    const fs::path dir = test::sourceFile("fuzz/" + kind + "/" + target);
    if (!fs::is_directory(dir)) return 0;
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        const std::string bytes = test::readText(e.path().string());
        try {
            run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::exception& ex) {
            ADD_FAILURE() << e.path() << ": " << ex.what();
        }
        ++n;
    }
    return n;
}

TEST(FuzzRegressions, Table) {
    replay("regressions", "table");
    EXPECT_GT(replay("corpus", "table"), 5u);
}

TEST(FuzzRegressions, Model) {
    replay("regressions", "model");
    EXPECT_GT(replay("corpus", "model"), 3u);
}

TEST(FuzzRegressions, Options) {
    EXPECT_GT(replay("regressions", "options"), 0u);
    EXPECT_GT(replay("corpus", "options"), 5u);
}

TEST(FuzzRegressions, HarnessRefusesNothingValid) {
    // The harness itself: valid inputs parse and pass every invariant check.
    const std::string table = "time,a\n0,1\n0.5,2\n";
    EXPECT_NO_THROW(
        fuzz::fuzzTable(reinterpret_cast<const std::uint8_t*>(table.data()), table.size()));
    const std::string model = test::readText(test::sourceFile("models/baseline.json"));
    EXPECT_NO_THROW(
        fuzz::fuzzModel(reinterpret_cast<const std::uint8_t*>(model.data()), model.size()));
}

}  // namespace
}  // namespace exotendon
