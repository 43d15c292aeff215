#pragma once
/// @file
/// Every time series of one stride at one exoskeleton stiffness (§6, §7): what the inverse
/// replay (and later the forward simulation) produces and the energetics consume. Plain vectors,
/// one value per sample. Lengths [m], velocities [m/s] lengthening-positive, forces [N],
/// moments [N·m], powers [W] positive when the element delivers energy (force × shortening
/// velocity), activation [-].

#include <cstddef>
#include <string>
#include <vector>

namespace exotendon {

struct StrideSeries {
    // --- the stride
    std::vector<double> time;   ///< [s]
    std::vector<double> angle;  ///< θ [rad], dorsiflexion positive
    bool periodic = false;      ///< one periodic cycle (integrals close around it)
    double period = 0;          ///< stride duration [s]
    double exoStiffness = 0;    ///< K_EXO [N/m]
    // --- moments
    std::vector<double> pfMomentTotal;   ///< m_PF_total = max(0, m_PF) [N·m]
    std::vector<double> dfMomentData;    ///< dorsiflexing part of the data, max(0, −m_PF) [N·m]
    std::vector<double> exoMoment;       ///< m_EXO = F_EXO·r [N·m]
    std::vector<double> pfMomentDemand;  ///< demand on the MTU, max(0, m_PF_total − m_EXO) [N·m]
    std::vector<double> pfMomentMtu;     ///< moment the MTU delivers, m_PF_mtu = r·F_MTU [N·m]
    std::vector<double> dfMomentMtu;     ///< compensatory dorsiflexor moment m_DF_mtu [N·m]
    // --- geometry and element lengths
    std::vector<double> momentArm;       ///< r = dL_MTU/dθ [m]
    std::vector<double> mtuLength;       ///< L_MTU = L_EXO [m]
    std::vector<double> tendonLength;    ///< L_SEE [m]
    std::vector<double> fascicleLength;  ///< L_CE [m]
    // --- velocities (one difference operator, §6.3)
    std::vector<double> mtuVelocity;       ///< V_MTU = V_EXO [m/s]
    std::vector<double> tendonVelocity;    ///< V_SEE [m/s]
    std::vector<double> fascicleVelocity;  ///< V_CE [m/s]
    // --- forces
    std::vector<double> exoEngaged;    ///< 1 while the clutch is engaged, else 0 [-]
    std::vector<double> exoForce;      ///< F_EXO [N]
    std::vector<double> mtuForce;      ///< F_MTU = F_SEE [N]
    std::vector<double> passiveForce;  ///< F_PE [N]
    std::vector<double> activeForce;   ///< CE active force produced, a·F_max·f_L·max(f_V, 0) [N]
    std::vector<double> forceLength;   ///< f_L [-]
    std::vector<double> forceVelocity;  ///< f_V [-]
    std::vector<double> activation;     ///< a ∈ [0, 1] [-]
    std::vector<double> passiveExcess;  ///< F_MTU − demand on the passive branch, else 0 [N]
    std::vector<double> passiveExcessMoment;  ///< r·passiveExcess [N·m]
    std::vector<double> forceDeficit;         ///< unmet force where a = 1 is not enough, else 0 [N]
    // --- powers (§7)
    std::vector<double> mtuPower;        ///< F_MTU·(−V_MTU) [W]
    std::vector<double> fasciclePower;   ///< CE: F_MTU·(−V_CE) [W]
    std::vector<double> tendonPower;     ///< SEE: F_MTU·(−V_SEE) [W]
    std::vector<double> exoPower;        ///< F_EXO·(−V_EXO) [W]
    std::vector<double> metabolicPower;  ///< CE metabolic power P_met [W]

    std::size_t size() const { return time.size(); }
};

/// One named column of a StrideSeries for output: label with its unit (e.g. "exo_force_N").
struct SeriesColumn {
    const char* label;
    const std::vector<double>* values;
};

/// Every time series of `s` in a fixed order, time first (the column set of the per-condition
/// .sto/.csv outputs).
std::vector<SeriesColumn> seriesColumns(const StrideSeries& s);

}  // namespace exotendon
