#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/NumberText.h"
#include "exotendon/io/OptionParsing.h"
#include "exotendon/sweep/Sweep.h"

namespace exotendon {
namespace {

TEST(IoOptionParsing, StiffnessRangeIsInclusiveAndListsParse) {
    const auto g = parseStiffnessGrid("0:0.1:1");
    ASSERT_EQ(g.size(), 11u);
    EXPECT_NEAR(g.back(), 1.0, 1e-12);
    EXPECT_EQ(parseStiffnessGrid("0.5, 0.2,0.9"), (std::vector<double>{0.5, 0.2, 0.9}));
    EXPECT_EQ(parseStiffnessGrid("0:0.01:1").size(), 101u);
}

TEST(IoOptionParsing, RotationalStiffnessGrid) {
    EXPECT_EQ(parseRotationalStiffnessGrid("0,50,100,180,250"),
              (std::vector<double>{0, 50, 100, 180, 250}));
    const auto g = parseRotationalStiffnessGrid("0:25:250");
    try {  // the library names its parameter; the program passes its option
        parseRotationalStiffnessGrid("-1");
        ADD_FAILURE() << "-1 accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("rotationalStiffnessGrid: rotational stiffnesses must "
                                             "be >= 0"),
                  std::string::npos)
            << e.what();
    }
    ASSERT_EQ(g.size(), 11u);
    EXPECT_EQ(g[4], 100.0);
    for (const std::string bad : {"-50", "abc", "0:0:100", "2e5", "100:10:0"}) {
        try {
            parseRotationalStiffnessGrid(bad, "--stiffness-rot");
            ADD_FAILURE() << bad << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--stiffness-rot"), std::string::npos) << e.what();
        }
    }
}

TEST(IoOptionParsing, BadGridsAreRefusedWithReason) {
    for (const std::string bad :
         {"", "1:0:2", "1:0.1:0", "0:0.1", "-0.1", "nan", "inf", "0,,1", "0:1e-9:1", "x:0.1:1"}) {
        try {
            parseStiffnessGrid(bad, "--stiffness");
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--stiffness"), std::string::npos) << e.what();
        }
    }
}

TEST(IoOptionParsing, HexadecimalNumbersAreRefused) {
    // std::strtod reads "0x10" as 16; no option means hexadecimal, so it is refused by name.
    for (const std::string hex : {"0x10", "0X1p-2", "0:0x1:1", "0.5,0x2"}) {
        try {
            parseStiffnessGrid(hex, "--stiffness");
            ADD_FAILURE() << "accepted '" << hex << "'";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--stiffness: '"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("is not a decimal number"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_THROW(parseNumberList("0.45,0x1", "--heel-strikes"), InputError);
    EXPECT_EQ(parseNumberList("0.45,1e0", "--heel-strikes"), (std::vector<double>{0.45, 1.0}));
    EXPECT_FALSE(finiteNumber("0x10").has_value());
    EXPECT_EQ(finiteNumber("16"), 16.0);
    EXPECT_EQ(finiteNumber("-1.5E+1"), -15.0);
}

TEST(IoOptionParsing, SweepGridGetsZeroSortedUnique) {
    EXPECT_EQ(normalizeStiffnessGrid({0.5, 0.2, 0.5}), (std::vector<double>{0.0, 0.2, 0.5}));
    EXPECT_THROW(normalizeStiffnessGrid({}), InputError);
}

TEST(IoOptionParsing, ClutchEvents) {
    EXPECT_EQ(parseClutchEvent("auto", "--engage").kind, ClutchEventSpec::Kind::Automatic);
    const ClutchEventSpec pct = parseClutchEvent("12.5%", "--engage");
    EXPECT_EQ(pct.kind, ClutchEventSpec::Kind::Percent);
    EXPECT_DOUBLE_EQ(pct.value, 12.5);
    EXPECT_EQ(parseClutchEvent("12", "--engage").kind, ClutchEventSpec::Kind::Percent);
    const ClutchEventSpec angle = parseClutchEvent("-2deg", "--disengage");
    EXPECT_EQ(angle.kind, ClutchEventSpec::Kind::Angle);
    EXPECT_NEAR(angle.value, -2 * M_PI / 180, 1e-15);
    for (const std::string bad : {"100", "-1", "abc", "95deg", "deg", ""})
        EXPECT_THROW(parseClutchEvent(bad, "--engage"), InputError) << bad;
}

TEST(IoOptionParsing, ClutchEventsInOrder) {
    ClutchOptions clutch;
    parseClutchEvents("5", "10%", clutch);
    EXPECT_EQ(clutch.engage.kind, ClutchEventSpec::Kind::Percent);
    EXPECT_DOUBLE_EQ(clutch.engage.value, 5);
    EXPECT_DOUBLE_EQ(clutch.disengage.value, 10);
    parseClutchEvents("auto", "3", clutch);  // an automatic engagement is checked per stride
    EXPECT_EQ(clutch.engage.kind, ClutchEventSpec::Kind::Automatic);
    parseClutchEvents("40", "-2deg", clutch);  // an angle: the first crossing after engagement
    EXPECT_EQ(clutch.disengage.kind, ClutchEventSpec::Kind::Angle);
    for (const auto& [on, off] : {std::pair<std::string, std::string>{"10", "5"}, {"10", "10%"}}) {
        ClutchOptions untouched;
        try {  // the library's parameter names
            parseClutchEvents(on, off, untouched);
            ADD_FAILURE() << on << " / " << off << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("comes at or before engage"), std::string::npos)
                << e.what();
            EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
        }
        try {  // the names a program gives (its options)
            parseClutchEvents(on, off, untouched, "--engage", "--disengage");
            ADD_FAILURE() << on << " / " << off << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("comes at or before --engage"), std::string::npos)
                << e.what();
        }
        EXPECT_EQ(untouched.engage.kind, ClutchEventSpec::Kind::Automatic);
    }
    EXPECT_THROW(parseClutchEvents("10", "abc", clutch), InputError);
}

TEST(IoOptionParsing, NumberLists) {
    EXPECT_EQ(parseNumberList("0.6182,1.8522", "--heel-strikes"),
              (std::vector<double>{0.6182, 1.8522}));
    EXPECT_THROW(parseNumberList("0.6,", "--heel-strikes"), InputError);
}

}  // namespace
}  // namespace exotendon
