#include "exotendon/core/StrideSeries.h"

namespace exotendon {

std::vector<SeriesColumn> seriesColumns(const StrideSeries& s) {
    return {
        {"time", &s.time},
        {"ankle_angle_rad", &s.angle},
        {"pf_moment_total_Nm", &s.pfMomentTotal},
        {"df_moment_data_Nm", &s.dfMomentData},
        {"exo_moment_Nm", &s.exoMoment},
        {"pf_moment_demand_Nm", &s.pfMomentDemand},
        {"pf_moment_mtu_Nm", &s.pfMomentMtu},
        {"df_moment_mtu_Nm", &s.dfMomentMtu},
        {"moment_arm_m", &s.momentArm},
        {"mtu_length_m", &s.mtuLength},
        {"tendon_length_m", &s.tendonLength},
        {"fascicle_length_m", &s.fascicleLength},
        {"mtu_velocity_m_per_s", &s.mtuVelocity},
        {"tendon_velocity_m_per_s", &s.tendonVelocity},
        {"fascicle_velocity_m_per_s", &s.fascicleVelocity},
        {"exo_engaged", &s.exoEngaged},
        {"exo_force_N", &s.exoForce},
        {"mtu_force_N", &s.mtuForce},
        {"ce_passive_force_N", &s.passiveForce},
        {"ce_active_force_N", &s.activeForce},
        {"force_length_factor", &s.forceLength},
        {"force_velocity_factor", &s.forceVelocity},
        {"activation", &s.activation},
        {"passive_excess_N", &s.passiveExcess},
        {"passive_excess_moment_Nm", &s.passiveExcessMoment},
        {"force_deficit_N", &s.forceDeficit},
        {"mtu_power_W", &s.mtuPower},
        {"ce_power_W", &s.fasciclePower},
        {"see_power_W", &s.tendonPower},
        {"exo_power_W", &s.exoPower},
        {"metabolic_power_W", &s.metabolicPower},
    };
}

}  // namespace exotendon
