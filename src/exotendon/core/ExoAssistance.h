#pragma once
/// @file
/// What an exoskeleton contributes at each sample of one stride (§5, §11): the inverse replay's
/// input for any device — the linear ratchet-clutched spring of §5, the spring laws, levers and
/// engagements of §11, or a powered torque profile. Each device computes these series once per
/// stride; the inverse replay (§6) and the energetics (§7) take them unchanged.

#include <cstddef>
#include <vector>

namespace exotendon {

/// Per-sample exoskeleton series of one stride, one value per sample.
struct ExoAssistance {
    std::vector<double> moment;  ///< m_EXO, plantarflexing positive [N·m]
    std::vector<double> force;   ///< F_EXO along the device's line of action [N]
    std::vector<double> power;  ///< power the device delivers, F_EXO·(−V_EXO) = −m_EXO·θ̇ [W]
    std::vector<double> engaged;  ///< 1 while the device acts (clutch engaged, motor on), else 0
    double stiffness = 0;  ///< K_EXO of a linear spring, for StrideSeries::exoStiffness [N/m]

    std::size_t size() const { return moment.size(); }
};

}  // namespace exotendon
