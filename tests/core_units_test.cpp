// core/Units.h: the conversions at the program's edges (§1).
#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/Units.h"

namespace exotendon {
namespace {

TEST(CoreUnits, DegreesAndStiffness) {
    EXPECT_DOUBLE_EQ(units::fromDegrees(180), M_PI);
    EXPECT_DOUBLE_EQ(units::toDegrees(M_PI / 2), 90);
    EXPECT_DOUBLE_EQ(units::toDegrees(units::fromDegrees(-16.4)), -16.4);
    EXPECT_DOUBLE_EQ(units::toNewtonsPerMillimetre(315400), 315.4);
    EXPECT_DOUBLE_EQ(units::fromNewtonsPerMillimetre(315.4), 315400);
    // The clutch's default prominence is the 1° of §5.
    EXPECT_DOUBLE_EQ(ClutchOptions{}.prominenceThreshold, M_PI / 180);
    EXPECT_DOUBLE_EQ(units::kDefaultProminence, M_PI / 180);
}

}  // namespace
}  // namespace exotendon
