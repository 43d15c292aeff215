#include "exotendon/forward/TricepsForwardModel.h"

#include <algorithm>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Triceps.h"

namespace exotendon {

namespace {
void checkUnit(const TricepsForwardUnit& u, const StrideSignals& signals) {
    validate(u.muscle);
    if (u.activation.empty() || u.activation.isExcitation() ||
        !u.activation.getSpline().sameKnots(signals.angleSpline()))
        throw SettingError("activation", "",
                           "TricepsForwardModel: each unit needs an activation input on the "
                           "stride's knots");
    if (!u.path && !u.unitPath)
        throw SettingError("path", "", "TricepsForwardModel: each unit needs a path");
    if (u.unitPath && !u.unitPath->kneeSpline().sameKnots(signals.angleSpline()))
        throw SettingError("unitPath", "",
                           "TricepsForwardModel: the knee spline must share the stride's knots");
}
}  // namespace

TricepsForwardModel::TricepsForwardModel(ForwardModelConfig foot,
                                         std::array<TricepsForwardUnit, kUnits> units,
                                         std::shared_ptr<const PathTable> exoLine,
                                         std::shared_ptr<const StrideSignals> signals)
    : foot_(std::move(foot)),
      units_(std::move(units)),
      exoLine_(std::move(exoLine)),
      signals_(std::move(signals)) {
    if (foot_.mode != ForwardMode::Free || !(foot_.footInertia > 0))
        throw SettingError("mode", "prescribed",
                           "TricepsForwardModel: the free foot, with its inertia > 0");
    for (const TricepsForwardUnit& u : units_) checkUnit(u, *signals_);
}

std::string TricepsForwardModel::getStateName(std::size_t i) const {
    static const char* const kNames[] = {"ankle_angle_rad", "ankle_velocity_rad_per_s",
                                         "soleus_fascicle_length_over_L_CE0",
                                         "gastrocnemius_fascicle_length_over_L_CE0"};
    return i < 2 + kUnits ? kNames[i] : OdeSystem::getStateName(i);
}

ForwardSample TricepsForwardModel::unitSample(std::size_t u, double t, const CubicSpline::Point& p,
                                              const double* y) const {
    const TricepsForwardUnit& unit = units_[u];
    ForwardSample s{};
    s.time = t, s.angle = y[0], s.angularVelocity = y[1];
    const UnitPath::Value path = calcUnitPathValue(
        *(unit.path ? unit.path : exoLine_), unit.unitPath.get(), p, s.angle, s.angularVelocity);
    s.mtuLength = path.length, s.momentArm = path.momentArm, s.mtuVelocity = path.velocity;
    s.fascicleLength = y[2 + u] * unit.muscle.optimalFascicleLength;
    s.activation = std::clamp(unit.activation.getSpline().valueAt(p), 0.0, 1.0);
    const ContractionResult c =
        calcContraction(unit.muscle, foot_.contraction, branches_[u], s.activation,
                        s.fascicleLength, s.mtuLength, s.mtuVelocity);
    s.fascicleVelocity = c.fascicleVelocity;
    s.tendonForce = c.tendonForce, s.passiveForce = c.passiveForce;
    s.activeForce = c.activeForce, s.forceLength = c.forceLength, s.forceVelocity = c.forceVelocity;
    s.branch = branches_[u];
    return s;
}

void TricepsForwardModel::addMoments(Sample& out, const StrideSignals::Values& data) const {
    ForwardSample& f = out.foot;
    ForwardSample &sol = out.units[0], &gas = out.units[1];
    const double demand = std::max(0.0, data.moment - f.exoMoment);
    const TricepsShare share =
        shareByEqualStress(demand, units_[0].muscle.maxIsometricForce, sol.momentArm,
                           units_[1].muscle.maxIsometricForce, gas.momentArm);
    const double shares[kUnits] = {share.soleusForce * sol.momentArm,
                                   share.gastrocnemiusForce * gas.momentArm};
    double passive = demand;  // + Σ each unit's passive excess over its share (see the file)
    for (std::size_t u = 0; u < kUnits; ++u) {
        ForwardSample& x = out.units[u];
        StrideSignals::Values own = data;
        own.moment = shares[u];  // as a unit under prescribed kinematics books it
        const AnkleMoments m =
            calcAnkleMoments(own, 0.0, 0.0, x.momentArm * x.passiveForce, foot_.passiveExcess);
        x.pfMomentTotal = m.pfMomentTotal, x.dfBaseline = m.dfBaseline;
        x.dfCompensation = m.dfCompensation, x.externalMoment = m.external;
        passive += std::max(0.0, x.momentArm * x.passiveForce - shares[u]);
    }
    const AnkleMoments m =
        calcAnkleMoments(data, foot_.footInertia, f.exoMoment, passive, foot_.passiveExcess);
    f.pfMomentTotal = m.pfMomentTotal, f.dfBaseline = m.dfBaseline;
    f.dfCompensation = m.dfCompensation, f.externalMoment = m.external;
}

TricepsForwardModel::Sample TricepsForwardModel::calcSample(double t, const double* y) const {
    const CubicSpline::Point p = signals_->locate(t);
    Sample out;
    for (std::size_t u = 0; u < kUnits; ++u) out.units[u] = unitSample(u, t, p, y);
    ForwardSample& f = out.foot;
    f.time = t, f.angle = y[0], f.angularVelocity = y[1];
    const PathTable::Value line = exoLine_->calcPath(f.angle);  // the exo's (§13.2)
    f.mtuLength = line.length, f.momentArm = line.momentArm;
    f.mtuVelocity = line.momentArm * f.angularVelocity;
    applyExoOutput(foot_.device, clutch_, signals_->getPeriod(), t, f);
    addMoments(out, signals_->evaluateAt(p));
    return out;
}

void TricepsForwardModel::calcDerivative(double t, const double* y, double* ydot) {
    const Sample s = calcSample(t, y);
    const ForwardSample& f = s.foot;
    const AnkleMoments m{f.dfBaseline, f.dfCompensation, f.externalMoment, f.pfMomentTotal};
    double pfMoment = 0;
    for (const ForwardSample& u : s.units) pfMoment += u.momentArm * u.tendonForce;
    ydot[0] = f.angularVelocity;
    ydot[1] = calcAnkleAccelerationOfMoments(foot_.footInertia, pfMoment, f.exoMoment, m);
    for (std::size_t u = 0; u < kUnits; ++u)
        ydot[2 + u] = s.units[u].fascicleVelocity / units_[u].muscle.optimalFascicleLength;
}

void TricepsForwardModel::calcWitnesses(double t, const double* y, double* g) {
    const CubicSpline::Point p = signals_->locate(t);
    g[0] = calcClutchWitness(y[1]);
    for (std::size_t u = 0; u < kUnits; ++u) {
        const TricepsForwardUnit& unit = units_[u];
        const double a = std::clamp(unit.activation.getSpline().valueAt(p), 0.0, 1.0);
        const double length = calcUnitPathValue(*(unit.path ? unit.path : exoLine_),
                                                unit.unitPath.get(), p, y[0], y[1])
                                  .length;
        const auto w =
            calcContractionWitnesses(unit.muscle, foot_.contraction, branches_[u], a,
                                     y[2 + u] * unit.muscle.optimalFascicleLength, length);
        for (int k = 0; k < kContractionWitnessCount; ++k)
            g[1 + u * kContractionWitnessCount + static_cast<std::size_t>(k)] = w[k];
    }
    calcClutchAngleWitnesses(foot_.clutch, y[0], g + 1 + kUnits * kContractionWitnessCount);
}

std::vector<SystemEvent> TricepsForwardModel::handleWitnessEvents(
    double t, double* y, const std::vector<int>& crossing) {
    std::vector<SystemEvent> acted;
    const Sample s = calcSample(t, y);
    applyClutchTurn(foot_.clutch, clutch_, t, crossing[0], clutchSampleOf(s.foot), acted);
    for (std::size_t u = 0; u < kUnits; ++u) {
        const std::size_t k = 1 + u * kContractionWitnessCount;
        const std::array<int, 3> unitCrossing = {crossing[k], crossing[k + 1], crossing[k + 2]};
        if (unitCrossing == std::array<int, 3>{0, 0, 0}) continue;
        const ForwardSample& x = s.units[u];
        const ContractionBranch next =
            selectContractionBranch(units_[u].muscle, foot_.contraction, branches_[u], x.activation,
                                    x.fascicleLength, x.mtuLength, unitCrossing);
        if (next == branches_[u]) continue;
        branches_[u] = next;
        acted.push_back(branchSwitchEvent(next, unitCrossing));
    }
    applyClutchAngleCrossings(foot_.clutch, clutch_, t,
                              crossing.data() + 1 + kUnits * kContractionWitnessCount,
                              clutchSampleOf(s.foot), acted);
    return acted;
}

double TricepsForwardModel::getNextScheduledTime(double t) const {
    return calcNextScheduledTime(foot_.clutch, clutch_, *signals_, t);
}

std::vector<SystemEvent> TricepsForwardModel::handleScheduledEvent(double t, double* y) {
    return applyScheduledClutchEvents(foot_.clutch, clutch_, *signals_, t,
                                      clutchSampleOf(calcSample(t, y).foot));
}

bool TricepsForwardModel::changesDynamics(const SystemEvent& event) const {
    const bool clutch = event.kind == SystemEventKind::ClutchEngaged ||
                        event.kind == SystemEventKind::ClutchReleased ||
                        event.kind == SystemEventKind::HeelStrike;
    return clutch ? clutchChangesFreeDynamics(event) : true;
}

std::vector<double> TricepsForwardModel::initialize(
    double t0, const std::array<double, kUnits>& fascicleLength) {
    std::vector<double> y(2 + kUnits);
    y[0] = signals_->getAngle(t0);
    y[1] = signals_->getAngularVelocity(t0);
    for (std::size_t u = 0; u < kUnits; ++u)
        y[2 + u] = fascicleLength[u] / units_[u].muscle.optimalFascicleLength;
    clutch_ = ClutchEventState{};
    applyHeelStrike(foot_.clutch, clutch_, t0, y[0], exoLine_->calcPath(y[0]).length);
    const Sample s = calcSample(t0, y.data());
    for (std::size_t u = 0; u < kUnits; ++u)
        branches_[u] =
            initialContractionBranch(units_[u].muscle, foot_.contraction, s.units[u].activation,
                                     fascicleLength[u], s.units[u].mtuLength);
    return y;
}

}  // namespace exotendon
