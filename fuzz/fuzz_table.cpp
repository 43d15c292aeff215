// libFuzzer target: parseStorageText / parseCsvText / parseTableText (see FuzzHarness.h,
// scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>

#include "FuzzHarness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    exotendon::fuzz::fuzzTable(data, size);
    return 0;
}
