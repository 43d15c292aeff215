#include "exotendon/model/ClutchSpringForce.h"

#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace exotendon {

class ClutchSpringForce::Impl : public SimTK::Force::Custom::Implementation {
  public:
    Impl(const SimTK::GeneralForceSubsystem& forces, const AnkleModelSimbody& model,
         std::shared_ptr<const MusclePath> path, const ExoDevice& device,
         const ClutchEventRule& rule)
        : forces_(forces), model_(model), path_(std::move(path)), rule_(rule), device_(device) {}

    void realizeTopology(SimTK::State& state) const override {
        const ClutchEventState initial;
        stateIndex_ = forces_.allocateDiscreteVariable(
            state, SimTK::Stage::Dynamics, new SimTK::Value<SimTK::Vec4>(encode(initial)));
    }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        const ExoOutput exo = calcOutput(state);
        model_.getFoot().applyOneMobilityForce(state, 0, -exo.moment, mobilityForces);
    }
    // The device's output (State realized to Velocity): V_MTU = r·θ̇, the stride percentage since
    // the last heel strike.
    ExoOutput calcOutput(const SimTK::State& state) const {
        const PathGeometry path = path_->calcGeometry(state);
        const ClutchEventState clutch = getClutchState(state);
        const double angle = model_.getFoot().getOneQ(state, 0);
        const double omega = model_.getFoot().getOneU(state, 0);
        const double period = rule_.strideDuration;
        const double percent =
            period > 0 ? 100.0 * (state.getTime() - clutch.strideStart) / period : 0.0;
        return exotendon::calcExoOutput(device_, clutch.isEngaged(), clutch.slackLength, angle,
                                        percent, path.length, path.momentArm,
                                        path.momentArm * omega);
    }
    // The law's energy at the current stretch while engaged (State realized to Position).
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
        const ClutchEventState clutch = getClutchState(state);
        return calcExoEnergy(device_, clutch.isEngaged(), clutch.slackLength,
                             model_.getFoot().getOneQ(state, 0), path_->calcGeometry(state).length);
    }

    static SimTK::Vec4 encode(const ClutchEventState& c) {
        return {static_cast<double>(c.phase), c.slackLength, c.strideStart, c.peakAngle};
    }
    static ClutchEventState decode(const SimTK::Vec4& v) {
        ClutchEventState c;
        c.phase = static_cast<ClutchPhase>(static_cast<int>(v[0]));
        c.slackLength = v[1], c.strideStart = v[2], c.peakAngle = v[3];
        return c;
    }
    ClutchEventState getClutchState(const SimTK::State& state) const {
        return decode(
            SimTK::Value<SimTK::Vec4>::downcast(forces_.getDiscreteVariable(state, stateIndex_))
                .get());
    }
    void setClutchState(SimTK::State& state, const ClutchEventState& c) const {
        SimTK::Value<SimTK::Vec4>::updDowncast(forces_.updDiscreteVariable(state, stateIndex_))
            .upd() = encode(c);
    }

    const SimTK::GeneralForceSubsystem& forces_;
    const AnkleModelSimbody& model_;
    std::shared_ptr<const MusclePath> path_;
    ClutchEventRule rule_;
    ExoDevice device_;
    mutable SimTK::DiscreteVariableIndex stateIndex_;
};

namespace {
// Simbody localizes a trigger's zero to within this window [s] (its default, 0.1, is coarse).
constexpr double kEventLocalizationWindow = 1e-6;

class TurnTrigger : public SimTK::TriggeredEventHandler {
  public:
    TurnTrigger(const ClutchSpringForce& spring, const AnkleModelSimbody& model)
        : SimTK::TriggeredEventHandler(SimTK::Stage::Dynamics), spring_(spring), model_(model) {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(true);
        getTriggerInfo().setRequiredLocalizationTimeWindow(kEventLocalizationWindow);
    }
    SimTK::Real getValue(const SimTK::State& state) const override {
        return calcClutchWitness(model_.getFoot().getOneU(state, 0));
    }
    void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override {
        spring_.applyAngleTurn(state, getValue(state) > 0 ? +1 : -1);
    }

  private:
    ClutchSpringForce spring_;
    const AnkleModelSimbody& model_;
};

// θ − θ_event of an event placed by angle; triggers on its direction only (engage rising,
// disengage falling), so the handler knows the direction.
class AngleCrossingTrigger : public SimTK::TriggeredEventHandler {
  public:
    AngleCrossingTrigger(const ClutchSpringForce& spring, const AnkleModelSimbody& model,
                         ClutchEvent event)
        : SimTK::TriggeredEventHandler(SimTK::Stage::Position),
          spring_(spring),
          model_(model),
          event_(event) {
        getTriggerInfo().setTriggerOnRisingSignTransition(event == ClutchEvent::Engage);
        getTriggerInfo().setTriggerOnFallingSignTransition(event == ClutchEvent::Disengage);
        getTriggerInfo().setRequiredLocalizationTimeWindow(kEventLocalizationWindow);
    }
    SimTK::Real getValue(const SimTK::State& state) const override {
        return calcClutchAngleWitness(spring_.getRule(), event_,
                                      model_.getFoot().getOneQ(state, 0));
    }
    void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override {
        spring_.applyAngleCrossing(state, event_, event_ == ClutchEvent::Engage ? +1 : -1);
    }

  private:
    ClutchSpringForce spring_;
    const AnkleModelSimbody& model_;
    ClutchEvent event_;
};

// The clutch events placed by stride percentage.
class ClutchSchedule : public SimTK::ScheduledEventHandler {
  public:
    explicit ClutchSchedule(const ClutchSpringForce& spring) : spring_(spring) {}
    SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrent) const override {
        const double t = state.getTime();
        return spring_.getNextClutchTime(
            state, includeCurrent ? t - 2e-9 * spring_.getRule().strideDuration : t);
    }
    void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override {
        spring_.applyClutchTime(state);
    }

  private:
    ClutchSpringForce spring_;
};

class HeelStrikeSchedule : public SimTK::ScheduledEventHandler {
  public:
    HeelStrikeSchedule(const ClutchSpringForce& spring, double t0, double period)
        : spring_(spring), t0_(t0), period_(period) {}
    SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrent) const override {
        return calcNextHeelStrike(t0_, period_, state.getTime(), includeCurrent);
    }
    void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override {
        spring_.applyHeelStrike(state);
    }

  private:
    ClutchSpringForce spring_;
    double t0_, period_;
};
}  // namespace

ClutchSpringForce::ClutchSpringForce(SimTK::GeneralForceSubsystem& forces,
                                     const AnkleModelSimbody& model, const ExoDevice& device,
                                     const ClutchEventRule& rule)
    : ClutchSpringForce(forces, model, std::make_shared<const AnkleMusclePath>(model), device,
                        rule) {}

ClutchSpringForce::ClutchSpringForce(SimTK::GeneralForceSubsystem& forces,
                                     const AnkleModelSimbody& model,
                                     std::shared_ptr<const MusclePath> path,
                                     const ExoDevice& device, const ClutchEventRule& rule)
    : SimTK::Force::Custom(forces, new Impl(forces, model, std::move(path), device, rule)) {}

ExoOutput ClutchSpringForce::calcExoOutput(const SimTK::State& state) const {
    return getImpl().calcOutput(state);
}

const ClutchSpringForce::Impl& ClutchSpringForce::getImpl() const {
    return static_cast<const Impl&>(getImplementation());
}
const ExoDevice& ClutchSpringForce::getDevice() const { return getImpl().device_; }
const ClutchEventRule& ClutchSpringForce::getRule() const { return getImpl().rule_; }
ClutchEventState ClutchSpringForce::getClutchState(const SimTK::State& state) const {
    return getImpl().getClutchState(state);
}
void ClutchSpringForce::setClutchState(SimTK::State& state, const ClutchEventState& c) const {
    getImpl().setClutchState(state, c);
}

double ClutchSpringForce::calcSpringForce(const SimTK::State& state) const {
    return getImpl().calcOutput(state).force;
}

double ClutchSpringForce::calcPotentialEnergy(const SimTK::State& state) const {
    return getImpl().calcPotentialEnergy(state);
}

ClutchTransition ClutchSpringForce::applyHeelStrike(SimTK::State& state) const {
    const Impl& m = getImpl();
    m.model_.getSystem().realize(state, SimTK::Stage::Position);
    ClutchEventState c = getClutchState(state);
    const ClutchTransition tr = exotendon::applyHeelStrike(m.rule_, c, state.getTime(),
                                                           m.model_.getFoot().getOneQ(state, 0),
                                                           m.path_->calcGeometry(state).length);
    setClutchState(state, c);
    return tr;
}

ClutchTransition ClutchSpringForce::applyAngleTurn(SimTK::State& state, int direction) const {
    const Impl& m = getImpl();
    m.model_.getSystem().realize(state, SimTK::Stage::Position);
    ClutchEventState c = getClutchState(state);
    const ClutchTransition tr = exotendon::applyAngleTurn(m.rule_, c, state.getTime(), direction,
                                                          m.model_.getFoot().getOneQ(state, 0),
                                                          m.path_->calcGeometry(state).length);
    setClutchState(state, c);
    return tr;
}

ClutchTransition ClutchSpringForce::applyAngleCrossing(SimTK::State& state, ClutchEvent event,
                                                       int direction) const {
    const Impl& m = getImpl();
    m.model_.getSystem().realize(state, SimTK::Stage::Position);
    ClutchEventState c = getClutchState(state);
    const ClutchTransition tr = exotendon::applyAngleCrossing(
        m.rule_, c, state.getTime(), event, direction, m.path_->calcGeometry(state).length);
    setClutchState(state, c);
    return tr;
}

ClutchTransition ClutchSpringForce::applyClutchTime(SimTK::State& state) const {
    const Impl& m = getImpl();
    m.model_.getSystem().realize(state, SimTK::Stage::Position);
    ClutchEventState c = getClutchState(state);
    const ClutchTransition tr = exotendon::applyClutchTime(m.rule_, c, state.getTime(),
                                                           m.path_->calcGeometry(state).length);
    setClutchState(state, c);
    return tr;
}

double ClutchSpringForce::getNextClutchTime(const SimTK::State& state, double t) const {
    return calcNextClutchTime(getImpl().rule_, getClutchState(state), t);
}

ClutchSpringForce::Handlers ClutchSpringForce::addEventHandlers(SimTK::MultibodySystem& system,
                                                                double t0, double period,
                                                                bool periodic) const {
    Handlers h{};
    auto* turn = new TurnTrigger(*this, getImpl().model_);
    system.addEventHandler(turn);
    h.turn = turn;
    if (periodic) {
        auto* hs = new HeelStrikeSchedule(*this, t0, period);
        system.addEventHandler(hs);
        h.heelStrike = hs;
    }
    const ClutchEventRule& rule = getImpl().rule_;
    for (ClutchEvent event : {ClutchEvent::Engage, ClutchEvent::Disengage}) {
        if ((event == ClutchEvent::Engage ? rule.engageKind : rule.disengageKind) !=
            ClutchEventSpec::Kind::Angle)
            continue;
        auto* trigger = new AngleCrossingTrigger(*this, getImpl().model_, event);
        system.addEventHandler(trigger);
        h.angleCrossings.push_back(trigger);
    }
    if (rule.hasScheduledEvents()) {
        auto* schedule = new ClutchSchedule(*this);
        system.addEventHandler(schedule);
        h.clutchSchedule = schedule;
    }
    return h;
}

}  // namespace exotendon
