#pragma once
/// @file
/// The data of one stride as smooth functions of time for the forward simulation (§8), and
/// the moments of the free ankle that do not come from modelled elements.
///
/// θ(t) and m_PF(t) are cubic splines through the stride's samples (periodic for a periodic
/// stride, so several strides in a row see the same cycle; not-a-knot otherwise). The spline's
/// own derivatives give θ̇ and θ̈ (consistent with θ, C² continuous), which prescribed kinematics
/// and M_ext need.
///
/// Free-ankle equation of motion (θ dorsiflexion positive, all moments [N·m] in that sense):
///     I_foot·θ̈ = −r·F_SEE − r·F_EXO + M_DF + M_ext,
///     M_DF  = max(0, −m_PF(t))                       baseline dorsiflexor moment of the data
///           + max(0, m_EXO + c·r·F_PE − max(0, m_PF(t)))  compensation when the passive
///                                                    plantarflexing elements exceed the demand,
///     c = 1 under PassiveExcessPolicy::Compensate, 0 under Deviate (§8),
///     M_ext = I_foot·θ̈_data(t) − M_net,data(t),  M_net,data = −m_PF (OpenSim's ID sign),
/// so with the inverse's activation at K_EXO = 0 the model's moments equal the data's and θ
/// follows the data.
///
/// Under `deviate` (the default) only the exo's excess over the demand is compensated (§6.2): where
/// the muscle is passively over-stretched (the inverse replay's passive branch, §6.4) the foot
/// answers to the excess and departs from the data, and the departure is reported. Under
/// `compensate` the dorsiflexors also hold what the muscle's parallel elastic element adds beyond
/// the demand, as they hold the exo's excess. The active part of the muscle is never compensated:
/// an activation that gives more than the demand moves the foot. m_PF is plantarflexion positive
/// (§1), hence the minus signs of the plantarflexing elements.

#include <vector>

#include "exotendon/core/CubicSpline.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Stride.h"

namespace exotendon {

class StrideSignals {
  public:
    /// Splines through `stride` (at least 4 samples; throws InputError otherwise).
    explicit StrideSignals(const Stride& stride);

    double getAngle(double t) const { return angle_(t); }                       ///< [rad]
    double getAngularVelocity(double t) const { return angle_.derivative(t); }  ///< [rad/s]
    double getAngularAcceleration(double t) const { return angle_.secondDerivative(t); }
    double getPlantarflexionMoment(double t) const { return moment_(t); }  ///< m_PF [N·m]
    /// θ [rad] and θ̇ [rad/s] at a located point
    double angleAt(const CubicSpline::Point& p) const { return angle_.valueAt(p); }
    double angularVelocityAt(const CubicSpline::Point& p) const { return angle_.derivativeAt(p); }

    /// All four at time t [s] with one interval search (the splines share their knots): the
    /// same values as the getters, bit for bit.
    struct Values {
        double angle;                ///< θ [rad]
        double angularVelocity;      ///< θ̇ [rad/s]
        double angularAcceleration;  ///< θ̈ [rad/s²]
        double moment;               ///< m_PF [N·m]
    };
    Values evaluate(double t) const { return evaluateAt(locate(t)); }
    /// t [s] located on the stride's knots (shared by every spline on them, e.g. an activation
    /// signal on the stride's samples)
    CubicSpline::Point locate(double t) const { return angle_.locatePoint(t); }
    /// the four at a located point
    Values evaluateAt(const CubicSpline::Point& p) const {
        return {angle_.valueAt(p), angle_.derivativeAt(p), angle_.secondDerivativeAt(p),
                moment_.valueAt(p)};
    }

    const CubicSpline& angleSpline() const { return angle_; }  ///< θ(t)

    double getStartTime() const { return start_; }  ///< t_0 [s]
    double getPeriod() const { return period_; }    ///< stride duration T [s]
    bool isPeriodic() const { return periodic_; }

  private:
    CubicSpline angle_, moment_;
    double start_, period_;
    bool periodic_;
};

/// Moments of the free ankle besides the muscle and the exo (see the file comment) [N·m].
struct AnkleMoments {
    double dfBaseline;      ///< max(0, −m_PF(t))
    double dfCompensation;  ///< max(0, m_EXO + c·r·F_PE − max(0, m_PF(t)))
    double external;        ///< M_ext = I_foot·θ̈_data + m_PF(t)
    double pfMomentTotal;   ///< m_PF_total = max(0, m_PF(t))
};

/// The moments at time t [s] given the simulated exo moment m_EXO = r·F_EXO [N·m], the passive
/// muscle moment r·F_PE [N·m] (compensated only under PassiveExcessPolicy::Compensate) and the
/// foot's moment of inertia about the ankle [kg·m²].
AnkleMoments calcAnkleMoments(const StrideSignals& signals, double footInertia, double t,
                              double exoMoment, double passiveMoment, PassiveExcessPolicy policy);
/// The same from the signals' values at t (StrideSignals::evaluate).
AnkleMoments calcAnkleMoments(const StrideSignals::Values& signals, double footInertia,
                              double exoMoment, double passiveMoment, PassiveExcessPolicy policy);

/// θ̈ [rad/s²] of the free ankle: (−r·(F_SEE + F_EXO) + M_DF + M_ext)/I_foot.
inline double calcAnkleAcceleration(double footInertia, double momentArm, double tendonForce,
                                    double exoForce, const AnkleMoments& m) {
    return (-momentArm * (tendonForce + exoForce) + m.dfBaseline + m.dfCompensation + m.external) /
           footInertia;
}

/// θ̈ [rad/s²] of the free ankle from the plantarflexors' moment Σ r_i·F_SEE,i [N·m] (one unit or
/// the split triceps's two) and the device's moment m_EXO [N·m]:
/// (−Σ r_i·F_SEE,i − m_EXO + M_DF + M_ext)/I_foot.
inline double calcAnkleAccelerationOfMoments(double footInertia, double plantarflexorMoment,
                                             double exoMoment, const AnkleMoments& m) {
    return (-plantarflexorMoment - exoMoment + m.dfBaseline + m.dfCompensation + m.external) /
           footInertia;
}

/// θ̈ [rad/s²] of the free ankle with a device of §11 (core/ExoDevice.h), whose moment m_EXO
/// [N·m] is not r·F_EXO (a lever, a powered torque): (−r·F_SEE − m_EXO + M_DF + M_ext)/I_foot.
inline double calcAnkleAccelerationWithExoMoment(double footInertia, double momentArm,
                                                 double tendonForce, double exoMoment,
                                                 const AnkleMoments& m) {
    return calcAnkleAccelerationOfMoments(footInertia, momentArm * tendonForce, exoMoment, m);
}

}  // namespace exotendon
