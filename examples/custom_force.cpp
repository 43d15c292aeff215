// Simbody code of your own on the ankle model: a passive torsional ankle spring M = −k·θ as a
// SimTK::Force::Custom element added to the model's force subsystem (the extension path of
// model/AnkleModelSimbody.h), which caches its moment in the State as Simbody elements do.
// Simbody's inline State code is compiled here with this project's flags: with NDEBUG it
// disagrees with Debian's libSimTKcommon about the layout of a cache entry and crashes, so
// this program only runs because exotendon::exotendon adds -UNDEBUG.
// Prints the spring's moment and energy at θ = 10° and checks them against −k·θ and ½·k·θ².
// Usage: custom_force [SHARE_DIR] (default: the package's data folder).
#include <exotendon/exotendon.h>

#include <cmath>
#include <iostream>
#include <string>

namespace {

class AnkleSpring : public SimTK::Force::Custom::Implementation {
  public:
    AnkleSpring(const SimTK::MobilizedBody::Pin& foot, SimTK::SubsystemIndex forces,
                double stiffness)
        : foot_(foot), forces_(forces), stiffness_(stiffness) {}

    void realizeTopology(SimTK::State& state) const override {
        moment_ = state.allocateLazyCacheEntry(forces_, SimTK::Stage::Position,
                                               new SimTK::Value<double>(0.0));
    }
    /// M = −k·θ [N·m], computed once per Position stage
    double moment(const SimTK::State& state) const {
        if (!state.isCacheValueRealized(forces_, moment_)) {
            SimTK::Value<double>::updDowncast(state.updCacheEntry(forces_, moment_)) =
                -stiffness_ * foot_.getOneQ(state, 0);
            state.markCacheValueRealized(forces_, moment_);
        }
        return SimTK::Value<double>::downcast(state.getCacheEntry(forces_, moment_));
    }
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& /*bodyForces*/,
                   SimTK::Vector_<SimTK::Vec3>& /*particleForces*/,
                   SimTK::Vector& mobilityForces) const override {
        foot_.applyOneMobilityForce(state, 0, moment(state), mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
        const double angle = foot_.getOneQ(state, 0);
        return 0.5 * stiffness_ * angle * angle;
    }

  private:
    SimTK::MobilizedBody::Pin foot_;
    SimTK::SubsystemIndex forces_;
    double stiffness_;  // [N·m/rad]
    mutable SimTK::CacheEntryIndex moment_;
};

}  // namespace

int main(int argc, char** argv) {
    const std::string share = argc > 1 ? argv[1] : EXOTENDON_DATA_DIR;
    try {
        exotendon::AnkleModel model(exotendon::loadModelFile(share + "/models/baseline.json"));
        exotendon::AnkleModelSimbody& simbody = model.updSimbody();
        const double stiffness = 100;  // [N·m/rad]
        auto* spring = new AnkleSpring(simbody.getFoot(), simbody.getForces().getMySubsystemIndex(),
                                       stiffness);
        SimTK::Force::Custom(simbody.updForces(), spring);  // the subsystem owns it
        simbody.realizeTopology();

        const double angle = 10 * SimTK::Pi / 180;
        SimTK::State state = simbody.getDefaultState();
        simbody.getFoot().setOneQ(state, 0, angle);
        simbody.getSystem().realize(state, SimTK::Stage::Acceleration);
        const double moment = spring->moment(state);
        const double energy = simbody.getSystem().calcPotentialEnergy(state);
        const exotendon::PathKinematics path = model.calcPathKinematics(angle, 0);

        std::cout << "ankle spring at 10 deg: moment " << moment << " N m, energy " << energy
                  << " J; MTU length " << path.length << " m\n";
        const bool ok = std::abs(moment + stiffness * angle) < 1e-9 &&
                        std::abs(energy - 0.5 * stiffness * angle * angle) < 1e-9;
        std::cout << (ok ? "custom force: ok\n" : "custom force: WRONG\n");
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
