// Spring laws as rows of one table (core/ExoDevice.h: SpringLawRow, registerSpringLaw): a law
// registered from a test (tests/support/TestSpringLaw.h, F = K·x²/x_ref) gives its force and
// energy by hand, becomes a family with its design parameters and default map, is listed and
// parsed by name, and the table refuses a duplicate or incomplete row. Every law of the table,
// built in or registered, stores the integral of its force.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "exotendon/core/DesignSpace.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/ExoDevice.h"
#include "support/TestSpringLaw.h"

namespace exotendon {
namespace {

std::string refusal(const SpringLawRow& row) {
    try {
        registerSpringLaw(row);
    } catch (const SettingError& e) {
        return e.what();
    }
    return "";
}

TEST(SpringLawRegistry, RegisteredLawHandValues) {
    const SpringLaw law = test::quadraticSpring(1000, 0.01);
    // x = 20 mm: F = 1000·0.02²/0.01 = 40 N, E = 1000·0.02³/(3·0.01) = 0.8/3 J
    EXPECT_NEAR(springForce(law, 0.02), 40.0, 1e-12);
    EXPECT_NEAR(springEnergy(law, 0.02), 0.8 / 3.0, 1e-14);
    EXPECT_EQ(springForce(law, -0.01), 0.0);
    EXPECT_EQ(springEnergy(law, 0.0), 0.0);
    EXPECT_NO_THROW(validate(law, "spring"));
    SpringLaw bad = law;
    bad.parameters[1] = 0;
    EXPECT_THROW(validate(bad, "spring"), InputError);
    SpringDevice spring;
    spring.law = bad;
    try {
        ExoDevice::ratchetSpring(spring, "spring");
        ADD_FAILURE() << "an invalid registered law made a device";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("spring.reference_stretch_m"), std::string::npos);
    }
}

TEST(SpringLawRegistry, RegisteredLawIsAFamilyWithItsDesignParameters) {
    const SpringLawKind law = test::quadraticLaw();
    EXPECT_STREQ(toString(law), "test-quadratic");
    EXPECT_EQ(parseSpringLawKind("test-quadratic", "--law"), law);
    EXPECT_NE(springLawNames().find("progressive, table or test-quadratic"), std::string::npos)
        << springLawNames();
    EXPECT_NE(deviceFamilyNames().find("test-quadratic, angle or powered"), std::string::npos);
    const DeviceFamily ratchet = parseDeviceFamily("test-quadratic", "--family");
    EXPECT_EQ(ratchet.engagement, Engagement::Ratchet);
    EXPECT_EQ(ratchet.law, law);
    EXPECT_TRUE(ratchet.hasStiffness());
    EXPECT_FALSE(ratchet.usesTableLaw());
    using P = DesignParam;
    EXPECT_EQ(paramsOf(ratchet),
              (std::vector<P>{P::K, P::Xref, P::Lever, P::Engage, P::Disengage}));
    EXPECT_EQ(paramsOf(DeviceFamily::angle(law)),
              (std::vector<P>{P::K, P::Xref, P::Lever, P::ThetaOn}));
    EXPECT_EQ(defaultMapOf(ratchet), std::vector<std::string>{"k=0:0.5:1"});
    // a design's values in their written units become SI: K = k·K_SEE, x_ref from mm
    Design d = defaultDesign();
    d[P::K] = 0.25;
    d[P::Xref] = 8;
    const SpringLaw si = springLawOf(ratchet, d, 40000, SpringLaw{});
    EXPECT_EQ(si.kind, law);
    EXPECT_EQ(si.parameters, (std::vector<double>{10000, 0.008}));
}

TEST(SpringLawRegistry, RefusesADuplicateOrIncompleteRow) {
    test::quadraticLaw();
    const std::size_t before = springLawTable().size();
    EXPECT_NE(refusal(test::quadraticLawRow()).find("exists"), std::string::npos);
    SpringLawRow linear = test::quadraticLawRow();
    linear.name = "linear";
    EXPECT_NE(refusal(linear).find("exists"), std::string::npos);
    SpringLawRow angle = test::quadraticLawRow();
    angle.name = "angle";
    EXPECT_NE(refusal(angle).find("device family"), std::string::npos);
    SpringLawRow noForce = test::quadraticLawRow();
    noForce.name = "test-no-force";
    noForce.force = nullptr;
    EXPECT_NE(refusal(noForce).find("force"), std::string::npos);
    SpringLawRow unnamed = test::quadraticLawRow();
    unnamed.name = "";
    EXPECT_NE(refusal(unnamed).find("name"), std::string::npos);
    EXPECT_EQ(springLawTable().size(), before) << "a refused row must not enter the table";
    EXPECT_THROW(parseSpringLawKind("test-no-force", "--law"), InputError);
}

// A law of the table with its parameters set to typical values (K = 20 kN/m, knee and x_ref
// 5 mm, a three-knot table).
SpringLaw typicalLaw(SpringLawKind kind) {
    if (kind == SpringLawKind::Table) return makeTableLaw({0, 0.005, 0.01}, {0, 100, 600});
    SpringLaw law;
    law.kind = kind;
    law.stiffness = 20000;
    law.stiffness2 = 40000;
    law.knee = law.referenceStretch = 0.005;
    law.parameters = {20000, 0.005};
    return law;
}

TEST(SpringLawRegistry, EveryLawsEnergyIsTheIntegralOfItsForce) {
    test::quadraticLaw();
    for (SpringLawKind kind : springLaws()) {
        if (kind.index() > test::quadraticLaw().index()) continue;  // rows of other tests
        const SpringLaw law = typicalLaw(kind);
        // Simpson's rule on 2000 intervals up to 15 mm (beyond the knee and the last knot)
        const double x = 0.015, h = x / 2000;
        double integral = springForce(law, 0) + springForce(law, x);
        for (int i = 1; i < 2000; ++i) integral += (i % 2 ? 4 : 2) * springForce(law, i * h);
        integral *= h / 3;
        EXPECT_NEAR(springEnergy(law, x), integral, 1e-9 * integral) << toString(kind);
    }
}

}  // namespace
}  // namespace exotendon
