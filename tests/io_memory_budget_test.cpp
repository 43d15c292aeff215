// Issue 18, bounded memory: the estimate and the budget, without running anything.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "exotendon/core/Errors.h"
#include "exotendon/io/MemoryBudget.h"

namespace exotendon {
namespace {

TEST(IoMemoryBudget, EstimateGrowsWithSamplesTimesConditions) {
    const std::uint64_t one = MemoryBudget::seriesBytes(1000, 1);
    EXPECT_EQ(one, 1000 * MemoryBudget::kSeriesVectors * 8 + MemoryBudget::kBaseBytes);
    // the 10^5-level grid of the default stride: tens of GB
    const std::uint64_t fine = MemoryBudget::seriesBytes(1000, 100001);
    EXPECT_GT(fine, 25'000'000'000ULL);
    EXPECT_LT(fine, 35'000'000'000ULL);
    // saturates instead of wrapping around
    EXPECT_EQ(MemoryBudget::seriesBytes(std::numeric_limits<std::uint64_t>::max(), 1000),
              std::numeric_limits<std::uint64_t>::max());
}

TEST(IoMemoryBudget, RefusesPastTheBudgetNamingTheEstimate) {
    const MemoryBudget budget(8ULL << 30);
    EXPECT_NO_THROW(budget.check(MemoryBudget::seriesBytes(1000, 11), "the sweep"));
    try {
        budget.check(MemoryBudget::seriesBytes(1000, 100001), "the sweep");
        FAIL() << "28.9 GB fit an 8 GiB budget";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the sweep would need about 28.9 GB"), std::string::npos) << what;
        EXPECT_NE(what.find("budget of 8.6 GB"), std::string::npos) << what;
    }
    // the default is half the physical memory
    const MemoryBudget byDefault;
    if (MemoryBudget::physicalMemory() > 0) {
        EXPECT_EQ(byDefault.bytes(), MemoryBudget::physicalMemory() / 2);
        EXPECT_NE(byDefault.origin().find("half of the"), std::string::npos);
    }
}

TEST(IoMemoryBudget, ParsesSizesAndRefusesNonsense) {
    EXPECT_EQ(MemoryBudget::parse("8G").bytes(), 8ULL << 30);
    EXPECT_EQ(MemoryBudget::parse("512M").bytes(), 512ULL << 20);
    EXPECT_EQ(MemoryBudget::parse("1.5GB").bytes(), 3ULL << 29);
    EXPECT_EQ(MemoryBudget::parse("2GiB").bytes(), 2ULL << 30);
    EXPECT_EQ(MemoryBudget::parse("100000").bytes(), 100000u);
    EXPECT_EQ(MemoryBudget::parse(" 4k ").bytes(), 4096u);
    for (const char* bad : {"", "nan", "inf", "-1G", "0", "8X", "G", "1e30T", "1e999"})
        EXPECT_THROW(MemoryBudget::parse(bad), InputError) << bad;
}

}  // namespace
}  // namespace exotendon
