#pragma once
/// @file
/// The forward simulation (§8) of one design (§11): prescribed kinematics (or the free ankle),
/// driven per stride by the activation of the design's own inverse replay (§6), starting from its
/// fascicle length, with the device in the forward model (core/ExoDevice.h: the spring law and
/// lever behind the ratchet — its events automatic, or placed by stride percentage or ankle angle
/// as the inverse replay places them, core/ClutchEvents.h —, the angle-engaged spring, or the
/// powered torque prescribed in time). §8's consistency says that with prescribed kinematics the
/// result reproduces the design's inverse energetics (every §7 quantity within 1 %);
/// tests/design_forward_test.cpp checks it. With the free ankle the foot answers to the device
/// and departs from the data where the muscle and the device do not give the data's moment.

#include <vector>

#include "exotendon/design/DesignEvaluator.h"
#include "exotendon/forward/ForwardSimulation.h"

namespace exotendon {

/// One unit of the split triceps (§13.2) in the forward check, per stride: its inverse and
/// forward summaries and the largest |forward − inverse| / scale (maxRelativeDeviation, scaled
/// by the unit without exo).
struct UnitForwardCheck {
    std::vector<StrideSummary> inverse, forward;
    std::vector<double> deviation;
};

/// Per stride of the evaluator: the design's inverse and forward summaries and the forward run.
struct DesignForwardResult {
    std::vector<StrideSummary> inverse;  ///< summarizeStride of the inverse replay's series
    std::vector<StrideSummary> forward;  ///< summarizeStride of the simulated stride
    std::vector<ForwardRun> runs;
    /// spec.triceps.split under prescribed kinematics (else empty): each unit's check
    UnitForwardCheck soleus, gastrocnemius;
};

/// Simulates `design` on every stride of `evaluator` with the skeleton of `model` (its path
/// tabulated once) and `options` (its mode, prescribed by default; engine fast, or Simbody for
/// the system of record; one stride per input stride; the clutch options are the design's).
/// With spec.triceps.split under prescribed kinematics the soleus and the gastrocnemius are
/// simulated too (simulateTriceps), each driven by its own activation of the design's split
/// inverse replay (DesignEvaluator::tricepsSeries), and compared with it; the device acts on the
/// lumped unit's line (§13.2), so it reaches the units through their shares of the demand. In
/// free mode the units are not simulated. Throws InputError for an invalid design
/// (DesignEvaluator::forwardDevice).
DesignForwardResult simulateDesign(const DesignEvaluator& evaluator, const AnkleModel& model,
                                   const ModelParams& params, const Design& design,
                                   const ForwardOptions& options = {});

}  // namespace exotendon
