#include "exotendon/forward/SimbodyForwardModel.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/model/TricepsSkeleton.h"

namespace exotendon {

namespace {

/// θ(t) prescribed on the pin from the data's spline (Motion at the position level).
class AngleMotion : public SimTK::Motion::Custom::Implementation {
  public:
    explicit AngleMotion(std::shared_ptr<const StrideSignals> signals)
        : signals_(std::move(signals)) {}
    SimTK::Motion::Level getLevel(const SimTK::State&) const override {
        return SimTK::Motion::Position;
    }
    void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
        q[0] = signals_->getAngle(s.getTime());
    }
    void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* qdot) const override {
        qdot[0] = signals_->getAngularVelocity(s.getTime());
    }
    void calcPrescribedPositionDotDot(const SimTK::State& s, int,
                                      SimTK::Real* qdotdot) const override {
        qdotdot[0] = signals_->getAngularAcceleration(s.getTime());
    }

  private:
    std::shared_ptr<const StrideSignals> signals_;
};

/// θ_K(t) prescribed on the thigh's knee pin from the unit path's knee spline (the split
/// triceps's gastrocnemius, §13.2; Motion at the position level).
class KneeMotion : public SimTK::Motion::Custom::Implementation {
  public:
    explicit KneeMotion(std::shared_ptr<const UnitPath> unitPath) : path_(std::move(unitPath)) {}
    SimTK::Motion::Level getLevel(const SimTK::State&) const override {
        return SimTK::Motion::Position;
    }
    void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
        q[0] = path_->kneeSpline()(s.getTime());
    }
    void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* qdot) const override {
        qdot[0] = path_->kneeSpline().derivative(s.getTime());
    }
    void calcPrescribedPositionDotDot(const SimTK::State& s, int,
                                      SimTK::Real* qdotdot) const override {
        qdotdot[0] = path_->kneeSpline().secondDerivative(s.getTime());
    }

  private:
    std::shared_ptr<const UnitPath> path_;
};

/// M_DF + M_ext of the free ankle (forward/StrideSignals.h) as a mobility torque on the pin.
class AnkleMomentForce : public SimTK::Force::Custom::Implementation {
  public:
    AnkleMomentForce(const AnkleModelSimbody& model, std::shared_ptr<const StrideSignals> signals,
                     const ClutchSpringForce& spring, const MuscleForce& muscle, double footInertia,
                     PassiveExcessPolicy policy)
        : model_(model),
          signals_(std::move(signals)),
          spring_(spring),
          muscle_(muscle),
          inertia_(footInertia),
          policy_(policy) {}
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        const double r = model_.calcPathGeometry(state).momentArm;
        const double passive = muscle_.calcContraction(state).passiveForce;
        const AnkleMoments m =
            calcAnkleMoments(*signals_, inertia_, state.getTime(),
                             spring_.calcExoOutput(state).moment, r * passive, policy_);
        model_.getFoot().applyOneMobilityForce(
            state, 0, m.dfBaseline + m.dfCompensation + m.external, mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

  private:
    const AnkleModelSimbody& model_;
    std::shared_ptr<const StrideSignals> signals_;
    ClutchSpringForce spring_;
    MuscleForce muscle_;
    double inertia_;
    PassiveExcessPolicy policy_;
};

}  // namespace

std::shared_ptr<const MusclePath> SimbodyForwardModel::addPath() {
    AnkleModelSimbody& sb = model_.updSimbody();
    if (!config_.unitPath) return std::make_shared<const AnkleMusclePath>(sb);
    if (!isPrescribed())
        throw SettingError("mode", "free",
                           "SimbodyForwardModel: a unit's path needs prescribed kinematics");
    const SimTK::MobilizedBodyIndex thigh =
        addThigh(sb.updMatter().updMobilizedBody(sb.getShankIndex()), config_.unitPath->path());
    SimTK::Motion::Custom(sb.updMatter().updMobilizedBody(thigh), new KneeMotion(config_.unitPath));
    return std::make_shared<const GastrocnemiusMusclePath>(sb.getMatter(), sb.getFootIndex(), thigh,
                                                           config_.unitPath->path());
}

SimbodyForwardModel::SimbodyForwardModel(const ModelParams& params,
                                         const ForwardModelConfig& config,
                                         std::shared_ptr<const StrideSignals> signals)
    : config_(config), signals_(std::move(signals)), model_(params) {
    AnkleModelSimbody& sb = model_.updSimbody();
    path_ = addPath();
    MuscleForce::Config mc;
    mc.muscle = config_.muscle;
    mc.contraction = config_.contraction;
    mc.activationTimeConstants = config_.activationTimeConstants;
    mc.neural = config_.neural;
    muscle_ = MuscleForce(sb.updForces(), sb.getSystem(), path_, mc);
    spring_ = ClutchSpringForce(sb.updForces(), sb, path_, config_.device, config_.clutch);
    const ClutchSpringForce::Handlers ch = spring_.addEventHandlers(
        sb.updSystem(), signals_->getStartTime(), signals_->getPeriod(), signals_->isPeriodic());
    triggers_.push_back(ch.turn);
    for (const SimTK::TriggeredEventHandler* h : muscle_.addEventHandlers(sb.updSystem()))
        triggers_.push_back(h);
    for (const SimTK::TriggeredEventHandler* h : ch.angleCrossings) triggers_.push_back(h);
    config_.footInertia = model_.getFootInertiaAboutAnkle();
    if (isPrescribed()) {
        SimTK::MobilizedBody& foot = sb.updMatter().updMobilizedBody(sb.getFootIndex());
        SimTK::Motion::Custom(foot, new AngleMotion(signals_));
    } else {
        SimTK::Force::Custom(sb.updForces(),
                             new AnkleMomentForce(sb, signals_, spring_, muscle_,
                                                  config_.footInertia, config_.passiveExcess));
    }
    sb.realizeTopology();
}

SimTK::State SimbodyForwardModel::makeInitialState(double t0, double fascicleLength,
                                                   double activation) const {
    const AnkleModelSimbody& sb = model_.getSimbody();
    SimTK::State state = sb.getDefaultState();
    state.setTime(t0);
    if (isPrescribed()) {
        sb.getSystem().prescribe(state);
    } else {
        sb.getFoot().setOneQ(state, 0, signals_->getAngle(t0));
        sb.getFoot().setOneU(state, 0, signals_->getAngularVelocity(t0));
    }
    muscle_.setNormalizedFascicleLength(state,
                                        fascicleLength / config_.muscle.optimalFascicleLength);
    muscle_.setActivation(state, activation);
    spring_.setClutchState(state, ClutchEventState{});
    spring_.applyHeelStrike(state);
    sb.getSystem().realize(state, SimTK::Stage::Position);
    muscle_.setBranch(state, initialContractionBranch(config_.muscle, config_.contraction,
                                                      muscle_.getActivation(state), fascicleLength,
                                                      path_->calcGeometry(state).length));
    sb.getSystem().realize(state, SimTK::Stage::Velocity);
    return state;
}

ForwardSample SimbodyForwardModel::calcSample(const SimTK::State& state) const {
    const AnkleModelSimbody& sb = model_.getSimbody();
    sb.getSystem().realize(state, SimTK::Stage::Velocity);
    ForwardSample s{};
    s.time = state.getTime();
    s.angle = sb.getFoot().getOneQ(state, 0);
    s.angularVelocity = sb.getFoot().getOneU(state, 0);
    const PathKinematics path = path_->calcKinematics(state);
    s.mtuLength = path.length, s.momentArm = path.momentArm,
    s.mtuVelocity = path.lengtheningVelocity;
    s.fascicleLength = muscle_.getFascicleLength(state);
    s.activation = muscle_.getActivation(state);
    s.excitation = config_.neural.isExcitation() ? config_.neural.getValue(s.time) : 0.0;
    const ContractionResult c = muscle_.calcContraction(state);
    s.fascicleVelocity = c.fascicleVelocity, s.tendonForce = c.tendonForce;
    s.passiveForce = c.passiveForce, s.activeForce = c.activeForce;
    s.forceLength = c.forceLength, s.forceVelocity = c.forceVelocity;
    const ExoOutput exo = spring_.calcExoOutput(state);
    s.exoEngaged = exo.engaged;
    s.exoForce = exo.force, s.exoMoment = exo.moment, s.exoPower = exo.power;
    const AnkleMoments m = calcAnkleMoments(*signals_, config_.footInertia, s.time, s.exoMoment,
                                            s.momentArm * s.passiveForce, config_.passiveExcess);
    s.pfMomentTotal = m.pfMomentTotal, s.dfBaseline = m.dfBaseline,
    s.dfCompensation = m.dfCompensation;
    s.externalMoment = m.external;
    s.branch = muscle_.getBranch(state);
    return s;
}

std::vector<ForwardSample> SimbodyForwardModel::simulateRungeKuttaMerson(
    const SimTK::State& initial, const std::vector<double>& times, double accuracy) const {
    SimTK::RungeKuttaMersonIntegrator integrator(getSystem());
    integrator.setAccuracy(accuracy);
    SimTK::TimeStepper stepper(getSystem(), integrator);
    stepper.initialize(initial);
    std::vector<ForwardSample> out;
    out.reserve(times.size());
    for (double t : times) {
        // stepTo may return early (e.g. at the start of a continuous interval): loop.
        while (stepper.getTime() < t) stepper.stepTo(t);
        out.push_back(calcSample(stepper.getState()));
    }
    return out;
}

// --- SimbodyOdeSystem ---------------------------------------------------------------------------

SimbodyOdeSystem::SimbodyOdeSystem(const SimbodyForwardModel& model, const SimTK::State& initial)
    : model_(model), state_(initial) {}

std::size_t SimbodyOdeSystem::getStateCount() const {
    return static_cast<std::size_t>(model_.isPrescribed() ? state_.getNZ() : state_.getNY());
}

std::vector<double> SimbodyOdeSystem::getY(const SimTK::State& state) const {
    const SimTK::Vector& v = model_.isPrescribed() ? state.getZ() : state.getY();
    std::vector<double> y(static_cast<std::size_t>(v.size()));
    for (int i = 0; i < v.size(); ++i) y[static_cast<std::size_t>(i)] = v[i];
    return y;
}

void SimbodyOdeSystem::load(double t, const double* y) {
    state_.setTime(t);
    if (model_.isPrescribed()) {
        SimTK::Vector& z = state_.updZ();
        for (int i = 0; i < z.size(); ++i) z[i] = y[i];
        model_.getSystem().prescribe(state_);
    } else {
        SimTK::Vector& v = state_.updY();
        for (int i = 0; i < v.size(); ++i) v[i] = y[i];
    }
}

const SimTK::State& SimbodyOdeSystem::updState(double t, const double* y) {
    load(t, y);
    model_.getSystem().realize(state_, SimTK::Stage::Velocity);
    return state_;
}

void SimbodyOdeSystem::calcDerivative(double t, const double* y, double* ydot) {
    load(t, y);
    model_.getSystem().realize(state_, SimTK::Stage::Acceleration);
    const SimTK::Vector& d = model_.isPrescribed() ? state_.getZDot() : state_.getYDot();
    for (int i = 0; i < d.size(); ++i) ydot[i] = d[i];
}

void SimbodyOdeSystem::calcWitnesses(double t, const double* y, double* g) {
    load(t, y);
    model_.getSystem().realize(state_, SimTK::Stage::Dynamics);
    const auto& triggers = model_.getTriggers();
    for (std::size_t k = 0; k < triggers.size(); ++k) g[k] = triggers[k]->getValue(state_);
}

std::vector<SystemEvent> SimbodyOdeSystem::handleWitnessEvents(double t, double* y,
                                                               const std::vector<int>& crossing) {
    load(t, y);
    std::vector<SystemEvent> acted;
    if (crossing[0] != 0) {
        const ForwardSample before = model_.calcSample(state_);
        SystemEvent e;
        e.angle = before.angle;
        e.exoForce = before.exoForce;
        const ClutchTransition tr = model_.getSpring().applyAngleTurn(state_, crossing[0]);
        e.kind = tr == ClutchTransition::Engaged ? SystemEventKind::ClutchEngaged
                                                 : SystemEventKind::ClutchReleased;
        if (tr == ClutchTransition::Engaged) {
            e.exoForce = std::numeric_limits<double>::quiet_NaN();
            e.exoSlackLength = model_.getSpring().getClutchState(state_).slackLength;
        }
        if (tr != ClutchTransition::None) acted.push_back(e);
    }
    const std::array<int, 3> mc = {crossing[1], crossing[2], crossing[3]};
    if (mc != std::array<int, 3>{0, 0, 0} && model_.getMuscle().applyWitnessCrossings(state_, mc))
        acted.push_back(branchSwitchEvent(model_.getMuscle().getBranch(state_), mc));
    // the angle witnesses of clutch events placed by angle (engage first)
    const ClutchEventRule& rule = model_.getConfig().clutch;
    std::size_t k = 4;
    for (ClutchEvent event : {ClutchEvent::Engage, ClutchEvent::Disengage}) {
        if ((event == ClutchEvent::Engage ? rule.engageKind : rule.disengageKind) !=
            ClutchEventSpec::Kind::Angle)
            continue;
        const int direction = crossing[k++];
        if (direction == 0) continue;
        const ForwardSample before = model_.calcSample(state_);
        const ClutchTransition tr = model_.getSpring().applyAngleCrossing(state_, event, direction);
        if (tr != ClutchTransition::None) acted.push_back(clutchEvent(tr, before, state_));
    }
    return acted;
}

SystemEvent SimbodyOdeSystem::clutchEvent(ClutchTransition tr, const ForwardSample& before,
                                          const SimTK::State& after) const {
    SystemEvent e;
    e.angle = before.angle;
    if (tr == ClutchTransition::Engaged) {
        e.kind = SystemEventKind::ClutchEngaged;
        e.exoSlackLength = model_.getSpring().getClutchState(after).slackLength;
    } else {
        e.kind = SystemEventKind::ClutchReleased;
        e.exoForce = before.exoForce;
    }
    return e;
}

double SimbodyOdeSystem::getNextScheduledTime(double t) const {
    const StrideSignals& s = model_.getSignals();
    const double clutchTime = model_.getSpring().getNextClutchTime(state_, t);
    if (!s.isPeriodic()) return clutchTime;
    return std::min(clutchTime, calcNextHeelStrike(s.getStartTime(), s.getPeriod(), t, false));
}

std::vector<SystemEvent> SimbodyOdeSystem::handleScheduledEvent(double t, double* y) {
    load(t, y);
    std::vector<SystemEvent> acted;
    // a clutch event placed by percentage, if one is due at t (as ForwardModel)
    const ForwardSample before = model_.calcSample(state_);
    const ClutchTransition tr = model_.getSpring().applyClutchTime(state_);
    if (tr != ClutchTransition::None) acted.push_back(clutchEvent(tr, before, state_));
    const StrideSignals& s = model_.getSignals();
    if (s.isPeriodic() &&
        calcNextHeelStrike(s.getStartTime(), s.getPeriod(), t, true) <= t + 1e-9 * s.getPeriod()) {
        SystemEvent e;
        e.kind = SystemEventKind::HeelStrike;
        e.angle = before.angle;
        e.clutch = model_.getSpring().applyHeelStrike(state_);
        if (e.clutch == ClutchTransition::Engaged)
            e.exoSlackLength = model_.getSpring().getClutchState(state_).slackLength;
        acted.push_back(e);
    }
    return acted;
}

}  // namespace exotendon
