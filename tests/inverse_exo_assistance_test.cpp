// The inverse replay's device-independent input (core/ExoAssistance.h): the linear spring through
// it is today's replay bit for bit, a device's moment is what the muscle is relieved of, and
// series of another length are refused.
#include <gtest/gtest.h>

#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

struct Fixture {
    ModelParams params = test::baselineParams();
    AnkleModel model{params};
    Stride stride = test::defaultStride();
    Geometry g = calcGeometry(model, stride.angle);
    ClutchTiming clutch = calcClutchTiming(stride.time, stride.angle, stride.periodic,
                                           stride.period, ClutchOptions{}, "stride 1");
    InverseReplay replay{params.muscle, stride, g.length, g.momentArm, clutch};
};

TEST(InverseExoAssistance, LinearSpringThroughAssistanceIsBitIdentical) {
    const Fixture f;
    const double k = 0.7 * f.params.muscle.tendonStiffness;
    const StrideSeries direct = f.replay.run(k);
    StrideSeries viaAssistance;
    f.replay.run(f.replay.linearSpringAssistance(k), PassiveExcessPolicy::Deviate, viaAssistance);
    const auto a = seriesColumns(direct), b = seriesColumns(viaAssistance);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t c = 0; c < a.size(); ++c) EXPECT_EQ(*a[c].values, *b[c].values) << a[c].label;
    EXPECT_EQ(direct.exoStiffness, viaAssistance.exoStiffness);
}

TEST(InverseExoAssistance, LinearSpringAssistanceIsHookeanWhileEngaged) {
    const Fixture f;
    const double k = 200e3;  // [N/m]
    const ExoAssistance exo = f.replay.linearSpringAssistance(k);
    const double slack = f.replay.exoSlackLength();
    for (std::size_t i = 0; i < f.stride.size(); ++i) {
        const bool engaged = i >= f.clutch.engageIndex && i < f.clutch.disengageIndex;
        const double stretch = f.g.length[i] - slack;
        const double force = engaged && stretch > 0 ? k * stretch : 0.0;
        ASSERT_DOUBLE_EQ(exo.force[i], force) << i;
        ASSERT_DOUBLE_EQ(exo.moment[i], force * f.g.momentArm[i]) << i;
        ASSERT_DOUBLE_EQ(exo.power[i], -force * f.replay.mtuVelocity()[i]) << i;
        ASSERT_EQ(exo.engaged[i], engaged ? 1.0 : 0.0) << i;
    }
}

TEST(InverseExoAssistance, DeviceMomentRelievesTheDemand) {
    // A constant 10 N·m assistance over the whole stride: the demand on the MTU is
    // max(0, m_PF_total − 10), the dorsiflexors take the rest, and the series report it.
    const Fixture f;
    const std::size_t n = f.stride.size();
    ExoAssistance exo;
    exo.moment.assign(n, 10.0);
    exo.force.resize(n);
    for (std::size_t i = 0; i < n; ++i) exo.force[i] = 10.0 / f.g.momentArm[i];
    exo.power.assign(n, 0.5);
    exo.engaged.assign(n, 1.0);
    StrideSeries s;
    f.replay.run(exo, PassiveExcessPolicy::Deviate, s);
    for (std::size_t i = 0; i < n; ++i) {
        const double total = std::max(0.0, f.stride.pfMoment[i]);
        ASSERT_DOUBLE_EQ(s.pfMomentDemand[i], std::max(0.0, total - 10.0)) << i;
        ASSERT_DOUBLE_EQ(s.dfMomentMtu[i], std::max(0.0, 10.0 - total)) << i;
        ASSERT_EQ(s.exoMoment[i], 10.0);
        ASSERT_EQ(s.exoPower[i], 0.5);
    }
}

TEST(InverseExoAssistance, RefusesSeriesOfAnotherLength) {
    const Fixture f;
    ExoAssistance exo = f.replay.linearSpringAssistance(1e5);
    exo.power.pop_back();
    StrideSeries s;
    EXPECT_THROW(f.replay.run(exo, PassiveExcessPolicy::Deviate, s), InputError);
}

}  // namespace
}  // namespace exotendon
