// simulateMuscleTrack (forward/ForwardSimulation.h), the calibration's forward stride: the same
// integration and the same values, bit for bit, as the StrideSeries of simulateStrides.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "exotendon/forward/ForwardSimulation.h"
#include "exotendon/inverse/InverseReplay.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"
#include "support/TestParams.h"
#include "support/TestStrides.h"

namespace exotendon {
namespace {

// Every value of the track equals the full run's, at every sample.
void expectSameBits(const MuscleTrack& track, const StrideSeries& full) {
    ASSERT_EQ(track.time.size(), full.size());
    const std::vector<std::pair<const std::vector<double>*, const std::vector<double>*>> pairs = {
        {&track.time, &full.time},
        {&track.activation, &full.activation},
        {&track.fascicleLength, &full.fascicleLength},
        {&track.fascicleVelocity, &full.fascicleVelocity},
        {&track.pfMomentMtu, &full.pfMomentMtu}};
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::vector<double>&a = *pairs[k].first, &b = *pairs[k].second;
        ASSERT_EQ(a.size(), b.size()) << "series " << k;
        for (std::size_t i = 0; i < a.size(); ++i)
            ASSERT_EQ(a[i], b[i]) << "series " << k << ", sample " << i;
    }
}

void checkStride(const Stride& stride, NeuralSignalKind kind) {
    const ModelParams params = test::baselineParams();
    const AnkleModel model(params);
    const ClutchTiming clutch = calcClutchTiming(stride.time, stride.angle, stride.periodic,
                                                 stride.period, ClutchOptions{}, "stride 1");
    const Geometry g = calcGeometry(model, stride.angle);
    const InverseReplay replay(params.muscle, stride, g.length, g.momentArm, clutch);
    const StrideSeries inv = replay.run(0.0);
    const NeuralSignal neural(kind, stride.time, inv.activation, stride.periodic, stride.period);
    const auto path = std::make_shared<const PathTable>(model);
    ForwardOptions options;
    options.integrator.relativeTolerance = 1e-7;  // as the calibration
    const ForwardRun full =
        simulateStrides(params.muscle, path, stride, clutch, model.getFootInertiaAboutAnkle(),
                        neural, 0.0, inv.fascicleLength[0], 0.0, options);
    ASSERT_EQ(full.strides.size(), 1u);
    ASSERT_GT(full.stats.steps, 100);
    // the track takes prescribed kinematics and one stride whatever the options say
    options.mode = ForwardMode::Free;
    options.strideCount = 3;
    const MuscleTrack track =
        simulateMuscleTrack(params.muscle, path, stride, clutch, model.getFootInertiaAboutAnkle(),
                            neural, inv.fascicleLength[0], 0.0, options);
    expectSameBits(track, full.strides[0]);
}

TEST(ForwardMuscleTrack, EqualsTheFullRunBitForBitPeriodic) {
    checkStride(test::defaultStride(), NeuralSignalKind::Activation);
}

TEST(ForwardMuscleTrack, EqualsTheFullRunBitForBitWithExcitationAndNonPeriodic) {
    Stride stride = test::defaultStride();
    stride.periodic = false;  // ends at its last sample; the excitation passes the dynamics
    checkStride(stride, NeuralSignalKind::Excitation);
}

}  // namespace
}  // namespace exotendon
