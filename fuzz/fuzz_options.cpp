// libFuzzer target: parseStiffnessGrid / parseClutchEvent / parseNumberList (see FuzzHarness.h,
// scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>

#include "FuzzHarness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    exotendon::fuzz::fuzzOptions(data, size);
    return 0;
}
