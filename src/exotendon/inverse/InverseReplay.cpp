#include "exotendon/inverse/InverseReplay.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exotendon/core/ContractionDynamics.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/Muscle.h"

namespace exotendon {

namespace {
// Substeps of the fully-active integration per sample interval (RK4; the contraction's time
// constant at a = 1 is ≈ F_max·f_L·(df_V/dV)/K_SEE ≈ 0.4 ms for M_bio, so steps of ≈ 0.3 ms at
// 1000 samples per stride are inside RK4's stability range; 16 substeps change no summary
// quantity of the default run by more than 1.2e-8 relative).
constexpr int kFullyActiveSubsteps = 4;

// dL_CE/dt of the fully active muscle (a = 1) at fascicle length `lce` [m] and MTU length
// `mtu` [m]: the series equilibrium solved for V_CE (core/ContractionDynamics.h, active branch).
double fullyActiveVelocity(const MuscleParams& p, double lce, double mtu) {
    static const ContractionOptions options{};
    const double capacity = p.maxIsometricForce * activeForceLength(p, lce);
    const double demand = tendonForce(p, mtu - lce) - parallelElasticForce(p, lce);
    // The active branch of calcContraction at a = 1 (the clamp as there).
    const double fv =
        std::clamp(demand / capacity, options.fvLow, calcForceVelocityHigh(p, options));
    return inverseForceVelocity(p, fv);
}
}  // namespace

InverseReplay::InverseReplay(const MuscleParams& muscle, const Stride& stride,
                             std::vector<double> mtuLength, std::vector<double> momentArm,
                             const ClutchTiming& clutch)
    : muscle_(muscle),
      stride_(stride),
      mtuLength_(std::move(mtuLength)),
      momentArm_(std::move(momentArm)),
      clutch_(clutch),
      difference_(stride.time, stride.periodic, stride.period) {
    validate(muscle_);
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

StrideSeries InverseReplay::run(double exoStiffness, PassiveExcessPolicy policy) const {
    StrideSeries out;
    run(exoStiffness, policy, out);
    return out;
}

ExoAssistance InverseReplay::linearSpringAssistance(double exoStiffness) const {
    const std::size_t n = stride_.size();
    ExoAssistance exo;
    exo.stiffness = exoStiffness;
    for (auto* v : {&exo.moment, &exo.force, &exo.power, &exo.engaged}) v->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool engaged = clutch_.engaged(i);
        const double force = exoSpringForce(exoStiffness, mtuLength_[i], exoSlackLength_, engaged);
        exo.engaged[i] = engaged ? 1.0 : 0.0;
        exo.force[i] = force;
        exo.moment[i] = force * momentArm_[i];
        exo.power[i] = -force * mtuVelocity_[i];
    }
    return exo;
}

void InverseReplay::run(double kExo, PassiveExcessPolicy policy, StrideSeries& s) const {
    run(linearSpringAssistance(kExo), policy, s);
}

void InverseReplay::run(const ExoAssistance& exo, PassiveExcessPolicy policy,
                        StrideSeries& s) const {
    const MuscleParams& p = muscle_;
    const std::size_t n = stride_.size();
    if (exo.moment.size() != n || exo.force.size() != n || exo.power.size() != n ||
        exo.engaged.size() != n)
        throw InputError(stride_.source, 0, "",
                         "exoskeleton assistance has another sample count than the stride");
    s.time = stride_.time;
    s.angle = stride_.angle;
    s.periodic = stride_.periodic;
    s.period = stride_.period;
    s.exoStiffness = exo.stiffness;
    s.momentArm = momentArm_;
    s.mtuLength = mtuLength_;
    s.mtuVelocity = mtuVelocity_;
    for (auto* v : {&s.pfMomentTotal,  &s.dfMomentData,   &s.exoMoment,
                    &s.pfMomentDemand, &s.pfMomentMtu,    &s.dfMomentMtu,
                    &s.tendonLength,   &s.fascicleLength, &s.exoEngaged,
                    &s.exoForce,       &s.mtuForce,       &s.passiveForce,
                    &s.activeForce,    &s.forceLength,    &s.forceVelocity,
                    &s.activation,     &s.passiveExcess,  &s.passiveExcessMoment,
                    &s.forceDeficit,   &s.mtuPower,       &s.fasciclePower,
                    &s.tendonPower,    &s.exoPower,       &s.metabolicPower})
        v->resize(n);

    std::vector<char> passive(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = momentArm_[i];
        const double exoMoment = exo.moment[i];
        const double total = std::max(0.0, stride_.pfMoment[i]);
        const double demand = exoMoment < total ? total - exoMoment : 0.0;
        const double demandForce = demand / r;  // r > 0 checked at construction
        const UnitState unit = calcUnitState(p, mtuLength_[i], demandForce);
        const double excess = unit.passive ? unit.force - demandForce : 0.0;
        passive[i] = unit.passive;
        s.exoEngaged[i] = exo.engaged[i];
        s.exoForce[i] = exo.force[i];
        s.exoPower[i] = exo.power[i];
        s.exoMoment[i] = exoMoment;
        s.pfMomentTotal[i] = total;
        s.dfMomentData[i] = std::max(0.0, -stride_.pfMoment[i]);
        s.pfMomentDemand[i] = demand;
        s.pfMomentMtu[i] = r * unit.force;
        s.passiveExcess[i] = excess;
        s.passiveExcessMoment[i] = r * excess;
        s.dfMomentMtu[i] = (exoMoment < total ? 0.0 : exoMoment - total) +
                           (policy == PassiveExcessPolicy::Compensate ? r * excess : 0.0);
        s.mtuForce[i] = unit.force;
        s.tendonLength[i] = unit.tendonLength;
        s.fascicleLength[i] = unit.fascicleLength;
    }
    std::vector<char> fullyActive(n, 0);
    difference_.apply(s.tendonLength, s.tendonVelocity);
    difference_.apply(s.fascicleLength, s.fascicleVelocity);
    std::vector<char> all(n, 1);
    solveActivations(s, passive, fullyActive, all);
    if (!replaceInfeasible(s, passive, fullyActive)) return;
    // The three-point differences change only on a replaced sample and its two neighbours.
    difference_.apply(s.tendonLength, s.tendonVelocity);
    difference_.apply(s.fascicleLength, s.fascicleVelocity);
    std::vector<char> touched(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (!fullyActive[i]) continue;
        touched[i] = 1;
        if (i > 0 || s.periodic) touched[(i + n - 1) % n] = 1;
        if (i + 1 < n || s.periodic) touched[(i + 1) % n] = 1;
    }
    solveActivations(s, passive, fullyActive, touched);
}

void InverseReplay::solveActivations(StrideSeries& s, const std::vector<char>& passive,
                                     const std::vector<char>& fullyActive,
                                     const std::vector<char>& which) const {
    const MuscleParams& p = muscle_;
    const std::size_t n = stride_.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!which[i]) continue;
        const double length = s.fascicleLength[i], velocity = s.fascicleVelocity[i];
        const double fl = activeForceLength(p, length);
        const double fv = forceVelocity(p, velocity);
        const double passiveForce = parallelElasticForce(p, length);
        // On the passive branch the unit carries F_PE itself: a = 0, nothing to solve. On a
        // fully active stretch the state came from integrating a = 1; the deficit is the demand
        // it leaves unmet.
        ActivationSolution a{0.0, 0.0, 0.0, true};
        if (fullyActive[i]) {
            const double demandForce = s.pfMomentDemand[i] / s.momentArm[i];
            a = {1.0, 0.0, std::max(0.0, demandForce - s.mtuForce[i]), false};
        } else if (!passive[i]) {
            a = solveActivation(p, s.mtuForce[i], passiveForce, fl, fv);
        }
        s.forceLength[i] = fl;
        s.forceVelocity[i] = fv;
        s.passiveForce[i] = passiveForce;
        s.activation[i] = a.activation;
        s.forceDeficit[i] = a.forceDeficit;
        // (fully active: the series equilibrium of the integration, F_MTU − F_PE, holds)
        s.activeForce[i] = fullyActive[i] ? std::max(0.0, s.mtuForce[i] - passiveForce)
                                          : activeFiberForce(p, a.activation, fl, fv);
        s.mtuPower[i] = -s.mtuForce[i] * s.mtuVelocity[i];
        s.fasciclePower[i] = -s.mtuForce[i] * velocity;
        s.tendonPower[i] = -s.mtuForce[i] * s.tendonVelocity[i];
        s.metabolicPower[i] = metabolicPower(p, a.activation, velocity);
    }
}

bool InverseReplay::replaceInfeasible(StrideSeries& s, const std::vector<char>& passive,
                                      std::vector<char>& fullyActive) const {
    const MuscleParams& p = muscle_;
    const std::size_t n = stride_.size();
    bool any = false;
    for (std::size_t i0 = 0; i0 < n; ++i0) {
        if (!(s.forceDeficit[i0] > 0) || fullyActive[i0]) continue;
        any = true;
        // From the last sample before the deficit (its demand state), the fascicle at a = 1
        // shortens as fast as it can; the demand state resumes once it has caught up.
        const std::size_t from = i0 > 0 ? i0 - 1 : 0;
        double lce = s.fascicleLength[from];
        if (i0 == 0) fullyActive[0] = 1;
        for (std::size_t k = std::max<std::size_t>(from + 1, 1); k < n; ++k) {
            const double t0 = s.time[k - 1], t1 = s.time[k];
            const double m0 = s.mtuLength[k - 1], m1 = s.mtuLength[k];
            const double h = (t1 - t0) / kFullyActiveSubsteps;
            const auto mtuAt = [&](double t) { return m0 + (m1 - m0) * (t - t0) / (t1 - t0); };
            for (int step = 0; step < kFullyActiveSubsteps; ++step) {
                const double t = t0 + step * h;
                const double k1 = fullyActiveVelocity(p, lce, mtuAt(t));
                const double k2 = fullyActiveVelocity(p, lce + 0.5 * h * k1, mtuAt(t + 0.5 * h));
                const double k3 = fullyActiveVelocity(p, lce + 0.5 * h * k2, mtuAt(t + 0.5 * h));
                const double k4 = fullyActiveVelocity(p, lce + h * k3, mtuAt(t + h));
                lce += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            }
            // Caught up: the fascicle is as short as the demand needs (F_SEE ≥ demand), so the
            // demand state resumes here.
            if (lce <= s.fascicleLength[k] || passive[k]) break;
            fullyActive[k] = 1;
            s.fascicleLength[k] = lce;
            s.tendonLength[k] = s.mtuLength[k] - lce;
            s.mtuForce[k] = tendonForce(p, s.tendonLength[k]);
            s.pfMomentMtu[k] = s.momentArm[k] * s.mtuForce[k];
        }
    }
    return any;
}

}  // namespace exotendon
