#include "exotendon/inverse/InverseReplay.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Muscle.h"

namespace exotendon {

InverseReplay::InverseReplay(const MuscleParams& muscle, const Stride& stride,
                             std::vector<double> mtuLength, std::vector<double> momentArm,
                             const ClutchTiming& clutch)
    : muscle_(muscle),
      stride_(stride),
      mtuLength_(std::move(mtuLength)),
      momentArm_(std::move(momentArm)),
      clutch_(clutch),
      difference_(stride.time, stride.periodic, stride.period) {
    const std::size_t n = stride_.size();
    if (mtuLength_.size() != n || momentArm_.size() != n || stride_.angle.size() != n ||
        stride_.pfMoment.size() != n)
        throw InputError(stride_.source, 0, "", "stride and geometry have different sample counts");
    for (std::size_t i = 0; i < n; ++i)
        if (!(momentArm_[i] > 0))
            throw InputError(
                stride_.source, 0, "",
                "non-positive plantarflexion moment arm at t = " + std::to_string(stride_.time[i]) +
                    " s (ankle angle outside the "
                    "range the MTU path supports)");
    difference_.apply(mtuLength_, mtuVelocity_);
    meanMomentArm_ =
        integrateTrapezoid(stride_.time, momentArm_, stride_.periodic, stride_.period) /
        (stride_.periodic ? stride_.period : stride_.time.back() - stride_.time.front());
    exoSlackLength_ = clutch_.engageIndex < n ? mtuLength_[clutch_.engageIndex]
                                              : std::numeric_limits<double>::quiet_NaN();
}

StrideSeries InverseReplay::run(double exoStiffness) const {
    StrideSeries out;
    run(exoStiffness, out);
    return out;
}

void InverseReplay::run(double kExo, StrideSeries& s) const {
    const MuscleParams& p = muscle_;
    const std::size_t n = stride_.size();
    s.time = stride_.time;
    s.angle = stride_.angle;
    s.periodic = stride_.periodic;
    s.period = stride_.period;
    s.exoStiffness = kExo;
    s.momentArm = momentArm_;
    s.mtuLength = mtuLength_;
    s.mtuVelocity = mtuVelocity_;
    for (auto* v :
         {&s.pfMomentTotal, &s.dfMomentData,   &s.exoMoment,   &s.pfMomentMtu,   &s.dfMomentMtu,
          &s.tendonLength,  &s.fascicleLength, &s.exoEngaged,  &s.exoForce,      &s.mtuForce,
          &s.passiveForce,  &s.activeForce,    &s.forceLength, &s.forceVelocity, &s.activation,
          &s.passiveExcess, &s.forceDeficit,   &s.mtuPower,    &s.fasciclePower, &s.tendonPower,
          &s.exoPower,      &s.metabolicPower})
        v->resize(n);

    for (std::size_t i = 0; i < n; ++i) {
        const bool engaged = clutch_.engaged(i);
        const double r = momentArm_[i];
        const double exoForce = exoSpringForce(kExo, mtuLength_[i], exoSlackLength_, engaged);
        const double exoMoment = exoForce * r;
        const double total = std::max(0.0, stride_.pfMoment[i]);
        const double pfMtu = exoMoment < total ? total - exoMoment : 0.0;
        const double force = pfMtu / r;  // r > 0 checked at construction
        const double tendonLength = tendonLengthAtForce(p, force);
        s.exoEngaged[i] = engaged ? 1.0 : 0.0;
        s.exoForce[i] = exoForce;
        s.exoMoment[i] = exoMoment;
        s.pfMomentTotal[i] = total;
        s.dfMomentData[i] = std::max(0.0, -stride_.pfMoment[i]);
        s.pfMomentMtu[i] = pfMtu;
        s.dfMomentMtu[i] = exoMoment < total ? 0.0 : exoMoment - total;
        s.mtuForce[i] = force;
        s.tendonLength[i] = tendonLength;
        s.fascicleLength[i] = mtuLength_[i] - tendonLength;
    }
    difference_.apply(s.tendonLength, s.tendonVelocity);
    difference_.apply(s.fascicleLength, s.fascicleVelocity);

    for (std::size_t i = 0; i < n; ++i) {
        const double length = s.fascicleLength[i], velocity = s.fascicleVelocity[i];
        const double fl = activeForceLength(p, length);
        const double fv = forceVelocity(p, velocity);
        const double passive = parallelElasticForce(p, length);
        const ActivationSolution a = solveActivation(p, s.mtuForce[i], passive, fl, fv);
        s.forceLength[i] = fl;
        s.forceVelocity[i] = fv;
        s.passiveForce[i] = passive;
        s.activation[i] = a.activation;
        s.passiveExcess[i] = a.passiveExcess;
        s.forceDeficit[i] = a.forceDeficit;
        s.activeForce[i] = a.activation * p.maxIsometricForce * fl * fv;
        s.mtuPower[i] = -s.mtuForce[i] * s.mtuVelocity[i];
        s.fasciclePower[i] = -s.mtuForce[i] * velocity;
        s.tendonPower[i] = -s.mtuForce[i] * s.tendonVelocity[i];
        s.exoPower[i] = -s.exoForce[i] * s.mtuVelocity[i];
        s.metabolicPower[i] = metabolicPower(p, a.activation, velocity);
    }
}

}  // namespace exotendon
