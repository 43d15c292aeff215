#pragma once
// Where the tests find their data (tests/data/README.md):
//  - the project's own files (tests/data/, data/, models/, …): sourceFile(); the Apache-2.0
//    Rajagopal et al. (2016) trial, copied into tests/data/rajagopal2016/: rajagopal();
//  - data from sources without a licence (OpenSim's subject01, the Luis et al. ultrasound curves,
//    the Moore et al. gait cycles), which the project does not distribute: sharedRaw(), read in
//    place from ONE folder, $EXOTENDON_SHARED_DATA if set, else the CMake cache variable
//    EXOTENDON_SHARED_DATA (default <source tree>/../shared/data/raw). A test that reads such a
//    file first states EXOTENDON_REQUIRE_UNLICENSED(path, …): where a file is absent the test is
//    skipped (GTEST_SKIP, reported as skipped by ctest) with a message naming it. Every such
//    test is listed in tests/unlicensed_tests.txt (checked by scripts/check_unlicensed_skips.py).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>

namespace exotendon::test {

/// The folder of the unlicensed raw data: $EXOTENDON_SHARED_DATA, else the configured default.
inline std::string sharedDataDir() {
    const char* env = std::getenv("EXOTENDON_SHARED_DATA");
    return env && *env ? std::string(env) : std::string(EXOTENDON_SHARED_DATA_DEFAULT);
}
/// A file of the unlicensed raw data (not in the repository; guard with
/// EXOTENDON_REQUIRE_UNLICENSED).
inline std::string sharedRaw(const std::string& relative) {
    return sharedDataDir() + "/" + relative;
}
inline std::string sourceFile(const std::string& relative) {
    return std::string(EXOTENDON_SOURCE_DIR) + "/" + relative;
}
/// A file of the Apache-2.0 Rajagopal et al. (2016) trial, in the repository.
inline std::string rajagopal(const std::string& name) {
    return sourceFile("tests/data/rajagopal2016/" + name);
}
inline const std::string kSubject01 = "osim-models-gait10dof18musc/";

/// The first of `paths` that is not an existing file or folder, or "" when all exist.
inline std::string firstMissing(std::initializer_list<std::string> paths) {
    for (const std::string& p : paths) {
        std::error_code ec;
        if (!std::filesystem::exists(p, ec)) return p;
    }
    return {};
}
inline std::string unlicensedSkipMessage(const std::string& missing) {
    return "unlicensed data not distributed with the project: " + missing +
           " is absent (a source without a licence, tests/data/README.md; set "
           "EXOTENDON_SHARED_DATA to the folder that holds it)";
}

}  // namespace exotendon::test

/// Skips the current test (GTEST_SKIP) unless every path, a file of the unlicensed raw data
/// (test::sharedRaw), exists; the message names the first missing one.
#define EXOTENDON_REQUIRE_UNLICENSED(...)                                                      \
    do {                                                                                       \
        const std::string exotendon_missing_ = ::exotendon::test::firstMissing({__VA_ARGS__}); \
        if (!exotendon_missing_.empty())                                                       \
            GTEST_SKIP() << ::exotendon::test::unlicensedSkipMessage(exotendon_missing_);      \
    } while (0)
