#include "exotendon/forward/ForwardModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"

namespace exotendon {

SystemEvent branchSwitchEvent(ContractionBranch to, const std::array<int, 3>& crossing) {
    SystemEvent e;
    e.kind = to == ContractionBranch::Active ? SystemEventKind::ActiveBranch
                                             : SystemEventKind::PassiveBranch;
    e.crossing = crossing;
    return e;
}

ForwardModel::ForwardModel(ForwardModelConfig config, std::shared_ptr<const PathTable> path,
                           std::shared_ptr<const StrideSignals> signals)
    : config_(std::move(config)), path_(std::move(path)), signals_(std::move(signals)) {
    validate(config_.muscle);
    if (config_.neural.empty())
        throw SettingError("neural", "empty", "ForwardModel: needs a neural input");
    if (config_.mode == ForwardMode::Free && !(config_.footInertia > 0))
        throw SettingError("footInertia", formatNumber(config_.footInertia),
                           "ForwardModel: the free mode needs the foot's inertia > 0");
    const int base = config_.mode == ForwardMode::Free ? 2 : 0;
    fascicleIndex_ = base;
    activationIndex_ = config_.neural.isExcitation() ? base + 1 : -1;
    stateCount_ = static_cast<std::size_t>(base + (config_.neural.isExcitation() ? 2 : 1));
    neuralOnStrideKnots_ = config_.neural.getSpline().sameKnots(signals_->angleSpline());
    if (config_.unitPath && config_.mode != ForwardMode::Prescribed)
        throw SettingError("mode", "free",
                           "ForwardModel: a unit's path needs prescribed kinematics");
    if (config_.unitPath && !config_.unitPath->kneeSpline().sameKnots(signals_->angleSpline()))
        throw SettingError("unitPath", "",
                           "ForwardModel: the knee spline must share the stride's knots");
}

double ForwardModel::mtuLengthAt(const CubicSpline::Point& p, double angle,
                                 double angularVelocity) const {
    return calcUnitPathValue(*path_, config_.unitPath.get(), p, angle, angularVelocity).length;
}

std::string ForwardModel::getStateName(std::size_t i) const {
    const int k = static_cast<int>(i);
    if (config_.mode == ForwardMode::Free && k == 0) return "ankle_angle_rad";
    if (config_.mode == ForwardMode::Free && k == 1) return "ankle_velocity_rad_per_s";
    if (k == fascicleIndex_) return "fascicle_length_over_L_CE0";
    if (k == activationIndex_) return "activation";
    return OdeSystem::getStateName(i);
}

double ForwardModel::neuralAt(double t, const CubicSpline::Point& stridePoint) const {
    // the same value as NeuralSignal::getValue(t), bit for bit (one interval search less)
    return neuralOnStrideKnots_
               ? std::clamp(config_.neural.getSpline().valueAt(stridePoint), 0.0, 1.0)
               : config_.neural.getValue(t);
}

ForwardSample ForwardModel::calcSample(double t, const double* y) const {
    return evaluate(t, y, false);
}

ForwardSample ForwardModel::calcMuscleSample(double t, const double* y) const {
    return evaluate(t, y, true);
}

ForwardSample ForwardModel::evaluate(double t, const double* y, bool muscleOnly) const {
    const MuscleParams& p = config_.muscle;
    ForwardSample s{};
    s.time = t;
    const CubicSpline::Point point = signals_->locate(t);
    StrideSignals::Values data{};
    if (muscleOnly) {  // θ and θ̇ only
        data.angle = signals_->angleAt(point);
        data.angularVelocity = signals_->angularVelocityAt(point);
    } else {
        data = signals_->evaluateAt(point);
    }
    if (config_.mode == ForwardMode::Free) {
        s.angle = y[0], s.angularVelocity = y[1];
    } else {
        s.angle = data.angle, s.angularVelocity = data.angularVelocity;
    }
    try {
        const UnitPath::Value u =
            calcUnitPathValue(*path_, config_.unitPath.get(), point, s.angle, s.angularVelocity);
        s.mtuLength = u.length, s.momentArm = u.momentArm, s.mtuVelocity = u.velocity;
    } catch (const NumericalError& e) {  // say when, and in what state
        throw NumericalError(std::string(e.what()) + " at t = " + formatValue("%.6f", t) +
                             " s (ankle velocity " + formatValue("%.4g", s.angularVelocity) +
                             " rad/s, L_CE/L_CE0 " + formatValue("%.4g", y[fascicleIndex_]) + ", " +
                             (config_.mode == ForwardMode::Free ? "free" : "prescribed") +
                             " mode)");
    }
    s.fascicleLength = y[fascicleIndex_] * p.optimalFascicleLength;
    const double input = neuralAt(t, point);
    s.excitation = config_.neural.isExcitation() ? input : 0.0;
    s.activation = activationIndex_ >= 0 ? y[activationIndex_] : input;
    const ContractionResult c = calcContraction(p, config_.contraction, branch_, s.activation,
                                                s.fascicleLength, s.mtuLength, s.mtuVelocity);
    s.fascicleVelocity = c.fascicleVelocity;
    s.tendonForce = c.tendonForce, s.passiveForce = c.passiveForce;
    s.activeForce = c.activeForce, s.forceLength = c.forceLength, s.forceVelocity = c.forceVelocity;
    s.branch = branch_;
    if (muscleOnly) return s;
    applyExoOutput(config_.device, clutch_, signals_->getPeriod(), t, s);
    const AnkleMoments m = calcAnkleMoments(data, config_.footInertia, s.exoMoment,
                                            s.momentArm * s.passiveForce, config_.passiveExcess);
    s.pfMomentTotal = m.pfMomentTotal, s.dfBaseline = m.dfBaseline,
    s.dfCompensation = m.dfCompensation;
    s.externalMoment = m.external;
    return s;
}

void ForwardModel::calcDerivative(double t, const double* y, double* ydot) {
    // under prescribed kinematics the exo and the moments do not enter dL_CE/dt or da/dt
    const ForwardSample s = evaluate(t, y, config_.mode == ForwardMode::Prescribed);
    if (config_.mode == ForwardMode::Free) {
        const AnkleMoments m{s.dfBaseline, s.dfCompensation, s.externalMoment, s.pfMomentTotal};
        ydot[0] = s.angularVelocity;
        // a spring on the MTU's line (ρ = 1) pulls with the tendon, −r·(F_SEE + F_EXO); any
        // other device's moment is m_EXO (lever, powered torque)
        ydot[1] = config_.device.actsOnTheMtuLine()
                      ? calcAnkleAcceleration(config_.footInertia, s.momentArm, s.tendonForce,
                                              s.exoForce, m)
                      : calcAnkleAccelerationWithExoMoment(config_.footInertia, s.momentArm,
                                                           s.tendonForce, s.exoMoment, m);
    }
    ydot[fascicleIndex_] = s.fascicleVelocity / config_.muscle.optimalFascicleLength;
    if (activationIndex_ >= 0)
        ydot[activationIndex_] =
            calcActivationRate(config_.activationTimeConstants, s.excitation, s.activation);
}

void ForwardModel::calcWitnesses(double t, const double* y, double* g) {
    double angle = 0, velocity = 0;
    const CubicSpline::Point p = signals_->locate(t);
    if (config_.mode == ForwardMode::Free) {
        angle = y[0], velocity = y[1];
    } else {
        angle = signals_->angleAt(p);
        velocity = signals_->angularVelocityAt(p);
    }
    g[0] = calcClutchWitness(velocity);
    const double activation = activationIndex_ >= 0 ? y[activationIndex_] : neuralAt(t, p);
    const auto w = calcContractionWitnesses(
        config_.muscle, config_.contraction, branch_, activation,
        y[fascicleIndex_] * config_.muscle.optimalFascicleLength, mtuLengthAt(p, angle, velocity));
    for (int k = 0; k < kContractionWitnessCount; ++k) g[1 + k] = w[k];
    calcClutchAngleWitnesses(config_.clutch, angle, g + 1 + kContractionWitnessCount);
}

void calcClutchAngleWitnesses(const ClutchEventRule& rule, double angle, double* g) {
    int k = 0;
    for (ClutchEvent event : {ClutchEvent::Engage, ClutchEvent::Disengage})
        if ((event == ClutchEvent::Engage ? rule.engageKind : rule.disengageKind) ==
            ClutchEventSpec::Kind::Angle)
            g[k++] = calcClutchAngleWitness(rule, event, angle);
}

SystemEvent clutchEvent(ClutchTransition tr, const ClutchSample& before, double slackLength) {
    SystemEvent e;
    e.angle = before.angle;
    if (tr == ClutchTransition::Engaged) {
        e.kind = SystemEventKind::ClutchEngaged;
        e.exoSlackLength = slackLength;
    } else if (tr == ClutchTransition::Released) {
        e.kind = SystemEventKind::ClutchReleased;
        e.exoForce = before.exoForce;
    }
    return e;
}

void applyClutchTurn(const ClutchEventRule& rule, ClutchEventState& state, double t, int direction,
                     const ClutchSample& s, std::vector<SystemEvent>& acted) {
    if (direction == 0) return;
    const ClutchTransition tr = applyAngleTurn(rule, state, t, direction, s.angle, s.mtuLength);
    if (tr != ClutchTransition::None) acted.push_back(clutchEvent(tr, s, state.slackLength));
}

void applyClutchAngleCrossings(const ClutchEventRule& rule, ClutchEventState& state, double t,
                               const int* crossing, const ClutchSample& s,
                               std::vector<SystemEvent>& acted) {
    std::size_t k = 0;
    for (ClutchEvent event : {ClutchEvent::Engage, ClutchEvent::Disengage}) {
        if ((event == ClutchEvent::Engage ? rule.engageKind : rule.disengageKind) !=
            ClutchEventSpec::Kind::Angle)
            continue;
        const int direction = crossing[k++];
        if (direction == 0) continue;
        const ClutchTransition tr =
            applyAngleCrossing(rule, state, t, event, direction, s.mtuLength);
        if (tr != ClutchTransition::None) acted.push_back(clutchEvent(tr, s, state.slackLength));
    }
}

double calcNextScheduledTime(const ClutchEventRule& rule, const ClutchEventState& state,
                             const StrideSignals& signals, double t) {
    const double clutchTime = calcNextClutchTime(rule, state, t);
    if (!signals.isPeriodic()) return clutchTime;
    return std::min(clutchTime,
                    calcNextHeelStrike(signals.getStartTime(), signals.getPeriod(), t, false));
}

std::vector<SystemEvent> applyScheduledClutchEvents(const ClutchEventRule& rule,
                                                    ClutchEventState& state,
                                                    const StrideSignals& signals, double t,
                                                    const ClutchSample& s) {
    std::vector<SystemEvent> acted;
    // a clutch event placed by percentage, if one is due at t (before a heel strike at the same
    // instant: it belongs to the stride now ending)
    const ClutchTransition tr = applyClutchTime(rule, state, t, s.mtuLength);
    if (tr != ClutchTransition::None) acted.push_back(clutchEvent(tr, s, state.slackLength));
    const bool heelStrike =
        signals.isPeriodic() && calcNextHeelStrike(signals.getStartTime(), signals.getPeriod(), t,
                                                   true) <= t + 1e-9 * signals.getPeriod();
    if (heelStrike) {
        SystemEvent e;
        e.kind = SystemEventKind::HeelStrike;
        e.angle = s.angle;
        e.clutch = applyHeelStrike(rule, state, t, s.angle, s.mtuLength);
        if (e.clutch == ClutchTransition::Engaged) e.exoSlackLength = state.slackLength;
        acted.push_back(e);
    }
    return acted;
}

void applyExoOutput(const ExoDevice& device, const ClutchEventState& state, double period, double t,
                    ForwardSample& s) {
    const double percent = period > 0 ? 100.0 * (t - state.strideStart) / period : 0.0;
    const ExoOutput exo = calcExoOutput(device, state.isEngaged(), state.slackLength, s.angle,
                                        percent, s.mtuLength, s.momentArm, s.mtuVelocity);
    s.exoEngaged = exo.engaged;
    s.exoForce = exo.force, s.exoMoment = exo.moment, s.exoPower = exo.power;
}

bool clutchChangesFreeDynamics(const SystemEvent& event) {
    switch (event.kind) {
        case SystemEventKind::ClutchEngaged:
        case SystemEventKind::ClutchReleased:
            return true;
        case SystemEventKind::HeelStrike:
            return event.clutch != ClutchTransition::None;
        default:
            return false;
    }
}

ClutchSample clutchSampleOf(const ForwardSample& s) { return {s.angle, s.mtuLength, s.exoForce}; }

std::vector<SystemEvent> ForwardModel::handleWitnessEvents(double t, double* y,
                                                           const std::vector<int>& crossing) {
    std::vector<SystemEvent> acted;
    const ForwardSample s = calcSample(t, y);
    applyClutchTurn(config_.clutch, clutch_, t, crossing[0], clutchSampleOf(s), acted);
    const std::array<int, 3> muscleCrossing = {crossing[1], crossing[2], crossing[3]};
    if (muscleCrossing != std::array<int, 3>{0, 0, 0}) {
        const ContractionBranch next =
            selectContractionBranch(config_.muscle, config_.contraction, branch_, s.activation,
                                    s.fascicleLength, s.mtuLength, muscleCrossing);
        if (next != branch_) {
            branch_ = next;
            acted.push_back(branchSwitchEvent(next, muscleCrossing));
        }
    }
    applyClutchAngleCrossings(config_.clutch, clutch_, t,
                              crossing.data() + 1 + kContractionWitnessCount, clutchSampleOf(s),
                              acted);
    return acted;
}

double ForwardModel::getNextScheduledTime(double t) const {
    return calcNextScheduledTime(config_.clutch, clutch_, *signals_, t);
}

std::vector<SystemEvent> ForwardModel::handleScheduledEvent(double t, double* y) {
    return applyScheduledClutchEvents(config_.clutch, clutch_, *signals_, t,
                                      clutchSampleOf(calcSample(t, y)));
}

bool ForwardModel::changesDynamics(const SystemEvent& event) const {
    const bool clutch = event.kind == SystemEventKind::ClutchEngaged ||
                        event.kind == SystemEventKind::ClutchReleased ||
                        event.kind == SystemEventKind::HeelStrike;
    return clutch ? config_.mode == ForwardMode::Free && clutchChangesFreeDynamics(event) : true;
}

std::vector<double> ForwardModel::initialize(double t0, double fascicleLength, double activation) {
    std::vector<double> y(stateCount_);
    if (config_.mode == ForwardMode::Free) {
        y[0] = signals_->getAngle(t0);
        y[1] = signals_->getAngularVelocity(t0);
    }
    y[fascicleIndex_] = fascicleLength / config_.muscle.optimalFascicleLength;
    if (activationIndex_ >= 0) y[activationIndex_] = activation;
    clutch_ = ClutchEventState{};
    const double angle = config_.mode == ForwardMode::Free ? y[0] : signals_->getAngle(t0);
    const CubicSpline::Point p0 = signals_->locate(t0);
    const double mtuLength = mtuLengthAt(p0, angle, signals_->angularVelocityAt(p0));
    applyHeelStrike(config_.clutch, clutch_, t0, angle, mtuLength);
    const double a = activationIndex_ >= 0 ? activation : neuralAt(t0, signals_->locate(t0));
    branch_ =
        initialContractionBranch(config_.muscle, config_.contraction, a, fascicleLength, mtuLength);
    return y;
}

}  // namespace exotendon
