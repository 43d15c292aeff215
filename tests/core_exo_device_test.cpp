// The device models of §11 (core/ExoDevice.h): each spring law's force and energy against hand
// values, its monotonicity, the energy as the integral of the force (Simpson's rule, computed
// here), the lever, and the powered profile's shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "exotendon/core/Errors.h"
#include "exotendon/core/ExoDevice.h"

namespace exotendon {
namespace {

SpringLaw linear(double k) {
    SpringLaw law;
    law.stiffness = k;
    return law;
}
SpringLaw bilinear(double k1, double k2, double knee) {
    SpringLaw law;
    law.kind = SpringLaw::Kind::Bilinear;
    law.stiffness = k1;
    law.stiffness2 = k2;
    law.knee = knee;
    return law;
}
SpringLaw progressive(double k, double xref) {
    SpringLaw law;
    law.kind = SpringLaw::Kind::Progressive;
    law.stiffness = k;
    law.referenceStretch = xref;
    return law;
}

// ∫ₐᵇ F by composite Simpson on 2000 panels (independent of springEnergy).
double simpson(const SpringLaw& law, double a, double b) {
    const int n = 2000;
    const double h = (b - a) / n;
    double sum = springForce(law, a) + springForce(law, b);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * springForce(law, a + i * h);
    return sum * h / 3;
}
// ∫₀ˣ F, split where the law has a kink (the knee) or a knot, so that Simpson's rule integrates
// smooth pieces.
double simpson(const SpringLaw& law, double x) {
    std::vector<double> breaks = law.tableStretch;
    if (law.kind == SpringLaw::Kind::Bilinear) breaks.push_back(law.knee);
    breaks.push_back(0);
    breaks.push_back(x);
    std::sort(breaks.begin(), breaks.end());
    double sum = 0;
    for (std::size_t k = 0; k + 1 < breaks.size() && breaks[k] < x; ++k)
        sum += simpson(law, breaks[k], std::min(breaks[k + 1], x));
    return sum;
}

TEST(CoreExoDevice, LinearLawHandValues) {
    const SpringLaw law = linear(1000);  // [N/m]
    EXPECT_DOUBLE_EQ(springForce(law, 0.01), 10.0);
    EXPECT_DOUBLE_EQ(springEnergy(law, 0.01), 0.05);
    EXPECT_EQ(springForce(law, -0.01), 0.0);
    EXPECT_EQ(springEnergy(law, -0.01), 0.0);
    EXPECT_EQ(springForce(law, 0.0), 0.0);
}

TEST(CoreExoDevice, BilinearLawHandValues) {
    const SpringLaw law = bilinear(1000, 3000, 0.01);
    EXPECT_DOUBLE_EQ(springForce(law, 0.005), 5.0);
    EXPECT_DOUBLE_EQ(springForce(law, 0.01), 10.0);
    EXPECT_DOUBLE_EQ(springForce(law, 0.02), 40.0);  // 10 + 3000·0.01
    EXPECT_DOUBLE_EQ(springEnergy(law, 0.005), 0.0125);
    EXPECT_DOUBLE_EQ(springEnergy(law, 0.02), 0.3);  // 0.05 + 10·0.01 + ½·3000·0.01²
}

TEST(CoreExoDevice, ProgressiveLawHandValues) {
    const SpringLaw law = progressive(1000, 0.01);
    EXPECT_DOUBLE_EQ(springForce(law, 0.01), 20.0);                  // 1000·0.01·(1 + 1)
    EXPECT_DOUBLE_EQ(springForce(law, 0.005), 7.5);                  // 1000·0.005·1.5
    EXPECT_NEAR(springEnergy(law, 0.01), 0.05 + 1.0 / 30.0, 1e-15);  // K(x²/2 + x³/(3x_ref))
}

TEST(CoreExoDevice, TableLawHandValues) {
    // Knots (0, 0), (10 mm, 10 N), (20 mm, 40 N): secants 1000, 3000 N/m; Fritsch–Carlson slopes
    // 1000, 2000, 3000 (no limiting: α² + β² ≤ 9 on both intervals).
    const SpringLaw law = makeTableLaw({0, 0.01, 0.02}, {0, 10, 40});
    ASSERT_EQ(law.tableSlope.size(), 3u);
    EXPECT_DOUBLE_EQ(law.tableSlope[0], 1000);
    EXPECT_DOUBLE_EQ(law.tableSlope[1], 2000);
    EXPECT_DOUBLE_EQ(law.tableSlope[2], 3000);
    EXPECT_DOUBLE_EQ(springForce(law, 0.01), 10.0);
    EXPECT_DOUBLE_EQ(springForce(law, 0.02), 40.0);
    // midpoint of the first interval: 0.01·1000·0.125 + 10·0.5 + 0.01·2000·(−0.125) = 3.75
    EXPECT_NEAR(springForce(law, 0.005), 3.75, 1e-12);
    // beyond the last knot: linear with the end slope
    EXPECT_NEAR(springForce(law, 0.03), 70.0, 1e-12);
    // ∫ over an interval: h(F₀ + F₁)/2 + h²(m₀ − m₁)/12
    EXPECT_NEAR(springEnergy(law, 0.01), 0.05 - 1e-4 * 1000 / 12, 1e-15);
    EXPECT_NEAR(springEnergy(law, 0.02), 0.05 - 1e-4 * 1000 / 12 + 0.25 - 1e-4 * 1000 / 12, 1e-14);
    EXPECT_NEAR(springEnergy(law, 0.03), springEnergy(law, 0.02) + 40 * 0.01 + 0.5 * 3000 * 1e-4,
                1e-14);
}

TEST(CoreExoDevice, TableLawLimitsSlopesToStayMonotone) {
    // Secants 100 and 9900 N/m: the plain averaged slope 5000 at the middle knot gives
    // α² + β² = 1 + 50² > 9 on the first interval, so both slopes are scaled by 3/√(α² + β²).
    const SpringLaw law = makeTableLaw({0, 0.01, 0.02}, {0, 1, 100});
    const double scale = 3 / std::sqrt(1 + 2500.0);
    EXPECT_NEAR(law.tableSlope[0], scale * 100, 1e-9);
    // the second interval then sees α = m₁/δ₁ with the limited m₁, and needs no more limiting
    EXPECT_NEAR(law.tableSlope[1], scale * 5000, 1e-9);
    // a flat stretch stays exactly flat
    const SpringLaw flat = makeTableLaw({0, 0.01, 0.02, 0.03}, {0, 0, 50, 50});
    for (double x = 0; x <= 0.01; x += 0.0005) EXPECT_EQ(springForce(flat, x), 0.0) << x;
    for (double x = 0.02; x <= 0.03; x += 0.0005) EXPECT_NEAR(springForce(flat, x), 50.0, 1e-12);
}

TEST(CoreExoDevice, EveryLawIsNonDecreasingAndItsEnergyIsTheIntegral) {
    const std::vector<SpringLaw> laws = {
        linear(2e5), bilinear(1e5, 4e5, 0.004), progressive(1e5, 0.003),
        makeTableLaw({0, 0.002, 0.004, 0.006, 0.01}, {0, 10, 300, 320, 2000}),
        makeTableLaw({0, 0.01, 0.02}, {0, 1, 100})};
    for (std::size_t l = 0; l < laws.size(); ++l) {
        double previous = 0;
        for (int i = 0; i <= 3000; ++i) {
            const double x = 1.5e-2 * i / 3000;
            const double f = springForce(laws[l], x);
            EXPECT_GE(f, previous) << "law " << l << " at x = " << x;
            previous = f;
        }
        for (double x : {0.001, 0.0033, 0.007, 0.012}) {
            const double e = springEnergy(laws[l], x);
            EXPECT_NEAR(e, simpson(laws[l], x), 1e-9 * std::max(1.0, e))
                << "law " << l << " x " << x;
        }
    }
}

TEST(CoreExoDevice, TableKnotsAreValidatedByName) {
    const auto message = [](std::vector<double> x, std::vector<double> f) {
        try {
            makeTableLaw(std::move(x), std::move(f), "spring.table");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(message({0, 0.01}, {0, 5}), "") << "a valid table must pass";
    for (const auto& [x, f, what] :
         std::vector<std::tuple<std::vector<double>, std::vector<double>, std::string>>{
             {{0, 0.02, 0.01}, {0, 1, 2}, "stretches must increase"},
             {{0, 0.01, 0.02}, {0, 5, 4}, "forces must not decrease"},
             {{0.001, 0.01}, {0, 5}, "first knot"},
             {{0, 0.01}, {1, 5}, "first knot"},
             {{0}, {0}, "at least 2 knots"},
             {{0, 0.01}, {0, 5, 6}, "stretches but"},
             {{0, NAN}, {0, 5}, "not finite"}}) {
        const std::string m = message(x, f);
        EXPECT_NE(m.find("spring.table"), std::string::npos) << m;
        EXPECT_NE(m.find(what), std::string::npos) << m;
    }
}

TEST(CoreExoDevice, LawParametersAreValidatedByName) {
    const auto message = [](const SpringLaw& law) {
        try {
            validate(law, "spring");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(message(bilinear(1, 2, 0.01)), "");
    EXPECT_NE(message(bilinear(1, 2, 0)).find("spring.knee_m"), std::string::npos);
    EXPECT_NE(message(bilinear(1, -2, 0.01)).find("spring.stiffness2_N_per_m"), std::string::npos);
    EXPECT_NE(message(progressive(1, -1)).find("spring.reference_stretch_m"), std::string::npos);
    EXPECT_NE(message(linear(NAN)).find("spring.stiffness_N_per_m"), std::string::npos);
}

TEST(CoreExoDevice, SpringAssistanceWithALever) {
    // Three samples, L_EXO0 = 0.30 m, ρ = 2: stretch 2·(L − 0.30), moment arm 2·r.
    SpringDevice device;
    device.law = linear(1000);
    device.leverRatio = 2;
    const std::vector<double> length = {0.29, 0.305, 0.31}, arm = {0.04, 0.05, 0.06},
                              velocity = {0.1, 0.2, -0.3};
    ExoAssistance out;
    calcSpringAssistance(device, length, arm, velocity, {1, 1, 0}, 0.30, out);
    EXPECT_EQ(out.force[0], 0.0);  // slack
    EXPECT_NEAR(out.force[1], 1000 * 2 * 0.005, 1e-9);
    EXPECT_EQ(out.force[2], 0.0);  // disengaged
    EXPECT_NEAR(out.moment[1], 10 * 2 * 0.05, 1e-9);
    EXPECT_NEAR(out.power[1], -10 * 2 * 0.2, 1e-9);
    EXPECT_EQ(out.engaged, (std::vector<double>{1, 1, 0}));
    EXPECT_EQ(out.stiffness, 1000.0);
}

TEST(CoreExoDevice, AngleEngagementActsAboveThetaOn) {
    EXPECT_EQ(angleEngagement({-0.1, 0.05, 0.1, 0.2, 0.1}, 0.1),
              (std::vector<char>{0, 0, 0, 1, 0}));
}

TEST(CoreExoDevice, PoweredProfileOnsetPeakReleaseAndZeroEndSlopes) {
    PoweredProfile p{20, 45, 60, 50};
    validate(p);
    EXPECT_EQ(poweredTorque(p, 10), 0.0);
    EXPECT_EQ(poweredTorque(p, 20), 0.0);
    EXPECT_DOUBLE_EQ(poweredTorque(p, 45), 50.0);
    EXPECT_DOUBLE_EQ(poweredTorque(p, 32.5), 25.0);  // the rise's midpoint: 3/4 − 2/8 = ½
    EXPECT_DOUBLE_EQ(poweredTorque(p, 52.5), 25.0);  // the fall's midpoint
    EXPECT_EQ(poweredTorque(p, 60), 0.0);
    EXPECT_EQ(poweredTorque(p, 80), 0.0);
    // Zero slope at the four ends: a one-sided difference over h falls like h (the cubic's
    // τ ≈ 3·τ_peak·(h/Δ)²), while the steepest slope is 1.5·τ_peak/Δ.
    const double h = 1e-4;
    for (const auto& [at, sign] :
         std::vector<std::pair<double, double>>{{20, +1}, {45, -1}, {45, +1}, {60, -1}}) {
        const double slope = (poweredTorque(p, at + sign * h) - poweredTorque(p, at)) / h;
        EXPECT_LT(std::abs(slope), 1e-2) << at;
    }
    EXPECT_NEAR((poweredTorque(p, 32.5 + h) - poweredTorque(p, 32.5 - h)) / (2 * h), 1.5 * 50 / 25,
                1e-6);
    for (double q = 0; q <= 100; q += 0.01) EXPECT_GE(poweredTorque(p, q), 0.0);
}

TEST(CoreExoDevice, PoweredProfileIsValidatedByName) {
    const auto message = [](PoweredProfile p) {
        try {
            validate(p);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message({50, 45, 60, 10}).find("powered.peak_percent"), std::string::npos);
    EXPECT_NE(message({20, 45, 40, 10}).find("powered.release_percent"), std::string::npos);
    EXPECT_NE(message({20, 45, 101, 10}).find("powered.release_percent"), std::string::npos);
    EXPECT_NE(message({-1, 45, 60, 10}).find("powered.onset_percent"), std::string::npos);
    EXPECT_NE(message({20, 45, 60, -1}).find("powered.peak_torque_Nm"), std::string::npos);
}

TEST(CoreExoDevice, PoweredAssistance) {
    PoweredProfile p{20, 45, 60, 50};
    ExoAssistance out;
    calcPoweredAssistance(p, {10, 32.5, 45, 70}, {0.05, 0.05, 0.04, 0.05}, {1, -2, 3, 4}, out);
    EXPECT_EQ(out.moment, (std::vector<double>{0, 25, 50, 0}));
    EXPECT_DOUBLE_EQ(out.force[2], 50 / 0.04);
    EXPECT_DOUBLE_EQ(out.power[1], 50.0);    // −τ·θ̇ = −25·(−2)
    EXPECT_DOUBLE_EQ(out.power[2], -150.0);  // the motor absorbs while the ankle dorsiflexes
    EXPECT_EQ(out.engaged, (std::vector<double>{0, 1, 1, 0}));
}

}  // namespace
}  // namespace exotendon
