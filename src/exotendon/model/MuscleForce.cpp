#include "exotendon/model/MuscleForce.h"

#include <cmath>
#include <memory>
#include <utility>

namespace exotendon {

class MuscleForce::Impl : public SimTK::Force::Custom::Implementation {
  public:
    Impl(const SimTK::GeneralForceSubsystem& forces, const SimTK::MultibodySystem& system,
         std::shared_ptr<const MusclePath> path, const Config& config)
        : forces_(forces), system_(system), path_(std::move(path)), config_(config) {}

    void realizeTopology(SimTK::State& state) const override {
        const int nz = config_.neural.isExcitation() ? 2 : 1;
        SimTK::Vector z(nz, 1.0);
        if (nz == 2) z[1] = 0.0;
        zIndex_ = forces_.allocateZ(state, z);
        branchIndex_ = forces_.allocateDiscreteVariable(
            state, SimTK::Stage::Position,
            new SimTK::Value<int>(static_cast<int>(ContractionBranch::Passive)));
    }

    void realizeDynamics(const SimTK::State& state) const override {
        const ContractionResult c = calcContraction(state);
        SimTK::Vector& zdot = forces_.updZDot(state);
        zdot[zIndex_] = c.fascicleVelocity / config_.muscle.optimalFascicleLength;
        if (config_.neural.isExcitation())
            zdot[zIndex_ + 1] =
                calcActivationRate(config_.activationTimeConstants,
                                   config_.neural.getValue(state.getTime()), getActivation(state));
    }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        path_->applyTension(state, calcContraction(state).tendonForce, mobilityForces);
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

    ContractionResult calcContraction(const SimTK::State& state) const {
        const PathKinematics path = path_->calcKinematics(state);
        return exotendon::calcContraction(config_.muscle, config_.contraction, getBranch(state),
                                          getActivation(state), getFascicleLength(state),
                                          path.length, path.lengtheningVelocity);
    }

    double getFascicleLength(const SimTK::State& state) const {
        return forces_.getZ(state)[zIndex_] * config_.muscle.optimalFascicleLength;
    }
    double getActivation(const SimTK::State& state) const {
        return config_.neural.isExcitation() ? forces_.getZ(state)[zIndex_ + 1]
                                             : config_.neural.getValue(state.getTime());
    }
    ContractionBranch getBranch(const SimTK::State& state) const {
        return static_cast<ContractionBranch>(
            SimTK::Value<int>::downcast(forces_.getDiscreteVariable(state, branchIndex_)).get());
    }
    void setBranch(SimTK::State& state, ContractionBranch branch) const {
        SimTK::Value<int>::updDowncast(forces_.updDiscreteVariable(state, branchIndex_)).upd() =
            static_cast<int>(branch);
    }

    const SimTK::GeneralForceSubsystem& forces_;
    const SimTK::MultibodySystem& system_;
    std::shared_ptr<const MusclePath> path_;
    Config config_;
    mutable SimTK::ZIndex zIndex_;
    mutable SimTK::DiscreteVariableIndex branchIndex_;
};

namespace {
// Simbody localizes a trigger's zero to within this window [s] (its default, 0.1, is coarse).
constexpr double kEventLocalizationWindow = 1e-6;

/// One contraction witness as a Simbody event trigger.
class BranchTrigger : public SimTK::TriggeredEventHandler {
  public:
    BranchTrigger(const MuscleForce& muscle, const SimTK::MultibodySystem& system, int k)
        : SimTK::TriggeredEventHandler(SimTK::Stage::Velocity),
          muscle_(muscle),
          system_(system),
          k_(k) {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(true);
        getTriggerInfo().setRequiredLocalizationTimeWindow(kEventLocalizationWindow);
    }
    SimTK::Real getValue(const SimTK::State& state) const override {
        return muscle_.calcWitnesses(state)[k_];
    }
    void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override {
        system_.realize(state, SimTK::Stage::Position);
        const double w = muscle_.calcWitnesses(state)[k_];
        std::array<int, kContractionWitnessCount> crossing{};
        crossing[static_cast<std::size_t>(k_)] = w > 0 ? +1 : -1;
        muscle_.applyWitnessCrossings(state, crossing);
    }

  private:
    MuscleForce muscle_;  // a handle: refers to the element owned by the force subsystem
    const SimTK::MultibodySystem& system_;
    int k_;
};
}  // namespace

namespace {
const MuscleForce::Config& checked(const MuscleForce::Config& config) {
    validate(config.muscle);
    return config;
}
}  // namespace

MuscleForce::MuscleForce(SimTK::GeneralForceSubsystem& forces, const AnkleModelSimbody& model,
                         const Config& config)
    : MuscleForce(forces, model.getSystem(), std::make_shared<const AnkleMusclePath>(model),
                  config) {}

MuscleForce::MuscleForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MultibodySystem& system,
                         std::shared_ptr<const MusclePath> path, const Config& config)
    : SimTK::Force::Custom(forces, new Impl(forces, system, std::move(path), checked(config))) {}

const MuscleForce::Impl& MuscleForce::getImpl() const {
    return static_cast<const Impl&>(getImplementation());
}
const MuscleForce::Config& MuscleForce::getConfig() const { return getImpl().config_; }

double MuscleForce::getNormalizedFascicleLength(const SimTK::State& state) const {
    return getImpl().forces_.getZ(state)[getImpl().zIndex_];
}
void MuscleForce::setNormalizedFascicleLength(SimTK::State& state, double value) const {
    getImpl().forces_.updZ(state)[getImpl().zIndex_] = value;
}
double MuscleForce::getFascicleLength(const SimTK::State& state) const {
    return getImpl().getFascicleLength(state);
}
double MuscleForce::getActivation(const SimTK::State& state) const {
    return getImpl().getActivation(state);
}
void MuscleForce::setActivation(SimTK::State& state, double value) const {
    if (getImpl().config_.neural.isExcitation())
        getImpl().forces_.updZ(state)[getImpl().zIndex_ + 1] = value;
}
ContractionBranch MuscleForce::getBranch(const SimTK::State& state) const {
    return getImpl().getBranch(state);
}
void MuscleForce::setBranch(SimTK::State& state, ContractionBranch branch) const {
    getImpl().setBranch(state, branch);
}
ContractionResult MuscleForce::calcContraction(const SimTK::State& state) const {
    return getImpl().calcContraction(state);
}

std::array<double, kContractionWitnessCount> MuscleForce::calcWitnesses(
    const SimTK::State& state) const {
    const Impl& m = getImpl();
    return calcContractionWitnesses(m.config_.muscle, m.config_.contraction, getBranch(state),
                                    getActivation(state), getFascicleLength(state),
                                    m.path_->calcGeometry(state).length);
}

bool MuscleForce::applyWitnessCrossings(
    SimTK::State& state, const std::array<int, kContractionWitnessCount>& crossing) const {
    const Impl& m = getImpl();
    m.system_.realize(state, SimTK::Stage::Position);
    const ContractionBranch current = getBranch(state);
    const ContractionBranch next = selectContractionBranch(
        m.config_.muscle, m.config_.contraction, current, getActivation(state),
        getFascicleLength(state), m.path_->calcGeometry(state).length, crossing);
    if (next == current) return false;
    setBranch(state, next);
    return true;
}

std::array<const SimTK::TriggeredEventHandler*, kContractionWitnessCount>
MuscleForce::addEventHandlers(SimTK::MultibodySystem& system) const {
    std::array<const SimTK::TriggeredEventHandler*, kContractionWitnessCount> handlers{};
    for (int k = 0; k < kContractionWitnessCount; ++k) {
        auto* h = new BranchTrigger(*this, getImpl().system_, k);
        system.addEventHandler(h);  // the system owns it
        handlers[static_cast<std::size_t>(k)] = h;
    }
    return handlers;
}

}  // namespace exotendon
