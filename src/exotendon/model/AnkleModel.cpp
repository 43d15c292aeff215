#include "exotendon/model/AnkleModel.h"

#include <cmath>
#include <sstream>
#include <string>

#include "exotendon/core/Errors.h"
#include "exotendon/model/AnkleModelSimbody.h"

namespace exotendon {

namespace {

std::string str(double value) {
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
}

void requirePositive(double value, const std::string& key) {
    if (!std::isfinite(value) || value <= 0.0)
        throw ParameterError(key, "must be a finite number > 0, got " + str(value));
}

/// lo < value < hi (open) or lo <= value <= hi (closed)
void requireInRange(double value, double lo, double hi, bool open, const std::string& key) {
    const bool ok =
        std::isfinite(value) && (open ? (value > lo && value < hi) : (value >= lo && value <= hi));
    if (!ok) {
        const std::string range =
            (open ? "(" : "[") + str(lo) + ", " + str(hi) + (open ? ")" : "]");
        throw ParameterError(key, "must lie in " + range + ", got " + str(value));
    }
}

const ModelParams& validated(const ModelParams& params) {
    const BodyParams& b = params.body;
    requirePositive(b.mass, "body.mass_kg");
    requirePositive(b.height, "body.height_m");
    requirePositive(b.shankLength, "body.shank_length_m");
    requireInRange(b.shankMassFraction, 0, 1, true, "body.shank_mass_fraction");
    requireInRange(b.shankComFraction, 0, 1, false, "body.shank_com_fraction_from_knee");
    requireInRange(b.shankGyrationFraction, 0, 1, true, "body.shank_gyration_fraction");
    requireInRange(b.footMassFraction, 0, 1, true, "body.foot_mass_fraction");
    requireInRange(b.footLengthFraction, 0, 1, true, "body.foot_length_fraction_of_height");
    requireInRange(b.footComFraction, 0, 1, false, "body.foot_com_fraction_from_ankle");
    requireInRange(b.footGyrationFraction, 0, 1, true, "body.foot_gyration_fraction");

    const GeometryParams& g = params.geometry;
    requirePositive(g.mtuRestLength, "geometry.mtu_rest_length_m");
    requirePositive(g.insertionPosterior, "geometry.insertion_posterior_m");
    if (g.insertionPosterior >= g.mtuRestLength)
        throw ParameterError("geometry.insertion_posterior_m",
                             "the insertion's distance from the ankle centre (" +
                                 str(g.insertionPosterior) +
                                 " m) must be less than the MTU rest length "
                                 "geometry.mtu_rest_length_m (" +
                                 str(g.mtuRestLength) + " m)");
    if (g.originHeight() > b.shankLength)
        throw ParameterError(
            "geometry.mtu_rest_length_m",
            "puts the MTU origin at h = sqrt(L_MTU0² − d²) = " + str(g.originHeight()) +
                " m above the ankle, beyond the knee (body.shank_length_m = " + str(b.shankLength) +
                " m); the origin must lie on the shank");
    return params;
}

SegmentProperties calcSegments(const BodyParams& b) {
    SegmentProperties s{};
    s.shankLength = b.shankLength;
    s.shankMass = b.shankMassFraction * b.mass;
    s.shankComHeight = (1.0 - b.shankComFraction) * b.shankLength;  // fraction is from the knee
    s.shankInertiaAboutCom = s.shankMass * std::pow(b.shankGyrationFraction * b.shankLength, 2);
    s.footLength = b.footLengthFraction * b.height;
    s.footMass = b.footMassFraction * b.mass;
    s.footComAnterior = b.footComFraction * s.footLength;
    s.footInertiaAboutCom = s.footMass * std::pow(b.footGyrationFraction * s.footLength, 2);
    return s;
}

/// Simbody body whose origin is the joint centre, with its COM at `com` (body frame) and an
/// isotropic central inertia; Simbody's MassProperties take the inertia about the body origin.
SimTK::Body::Rigid makeBody(double mass, const SimTK::Vec3& com, double inertiaAboutCom) {
    const SimTK::Inertia aboutOrigin =
        SimTK::Inertia(inertiaAboutCom).shiftFromMassCenter(-com, mass);
    return SimTK::Body::Rigid(SimTK::MassProperties(mass, com, aboutOrigin));
}

}  // namespace

// --- AnkleModelSimbody ---------------------------------------------------------------------------

AnkleModelSimbody::AnkleModelSimbody(const ModelParams& params)
    : params_(validated(params)),
      segments_(calcSegments(params_.body)),
      system_(),
      matter_(system_),
      forces_(system_),
      originInShank_(0, params_.geometry.originHeight(), 0),
      insertionInFoot_(-params_.geometry.insertionPosterior, 0, 0) {
    const SegmentProperties& s = segments_;
    // Shank: frame = Ground (ankle centre at the origin, long axis +y).
    SimTK::MobilizedBody::Weld shank(
        matter_.updGround(), SimTK::Transform(),
        makeBody(s.shankMass, SimTK::Vec3(0, s.shankComHeight, 0), s.shankInertiaAboutCom),
        SimTK::Transform());
    // Foot: pin about the common z axis of the parent (shank) and child frames at the ankle.
    SimTK::MobilizedBody::Pin foot(
        shank, SimTK::Transform(),
        makeBody(s.footMass, SimTK::Vec3(s.footComAnterior, 0, 0), s.footInertiaAboutCom),
        SimTK::Transform());
    if (params_.hasDorsiflexor) {
        dfOriginInShank_ = SimTK::Vec3(0, params_.dorsiflexor.originHeight(), 0);
        dfInsertionInFoot_ = SimTK::Vec3(params_.dorsiflexor.insertionAnterior, 0, 0);
    }
    shankIndex_ = shank.getMobilizedBodyIndex();
    footIndex_ = foot.getMobilizedBodyIndex();
    realizeTopology();
}

const SimTK::MobilizedBody& AnkleModelSimbody::getShank() const {
    return matter_.getMobilizedBody(shankIndex_);
}

const SimTK::MobilizedBody::Pin& AnkleModelSimbody::getFoot() const {
    return SimTK::MobilizedBody::Pin::downcast(matter_.getMobilizedBody(footIndex_));
}

void AnkleModelSimbody::realizeTopology() const {
    defaultState_ = system_.realizeTopology();
    scratchState_ = defaultState_;
}

void AnkleModelSimbody::refreshIfStale() const {
    if (!system_.systemTopologyHasBeenRealized() ||
        defaultState_.getSystemTopologyStageVersion() != system_.getSystemTopologyCacheVersion())
        realizeTopology();
}

const SimTK::State& AnkleModelSimbody::getDefaultState() const {
    refreshIfStale();
    return defaultState_;
}

SimTK::Vec3 AnkleModelSimbody::calcPathVector(const SimTK::State& state) const {
    return getFoot().findStationLocationInGround(state, insertionInFoot_) -
           getShank().findStationLocationInGround(state, originInShank_);
}

PathGeometry AnkleModelSimbody::calcPathGeometry(const SimTK::State& state) const {
    return calcStraightPath(state, originInShank_, insertionInFoot_);
}

PathGeometry AnkleModelSimbody::calcDorsiflexorPathGeometry(const SimTK::State& state) const {
    if (!params_.hasDorsiflexor)
        throw ParameterError("dorsiflexor",
                             "the model has no dorsiflexor block (docs/model.md §12)");
    const PathGeometry g = calcStraightPath(state, dfOriginInShank_, dfInsertionInFoot_);
    return {g.length, -g.momentArm};  // dorsiflexion shortens it: r_DF = −dL_DF/dθ
}

PathGeometry AnkleModelSimbody::calcStraightPath(const SimTK::State& state,
                                                 const SimTK::Vec3& origin,
                                                 const SimTK::Vec3& insertion) const {
    const SimTK::MobilizedBody::Pin& foot = getFoot();
    const SimTK::Vec3 insertionInGround = foot.findStationLocationInGround(state, insertion);
    const SimTK::Vec3 path =
        insertionInGround - getShank().findStationLocationInGround(state, origin);
    const double length = path.norm();
    if (!(length > 0.0) || !std::isfinite(length))
        throw NumericalError("MTU path length is " + str(length) +
                             " m (origin and insertion coincide?)");

    // dL_MTU/dθ = ê·(dp_I/dθ − dp_O/dθ), the stations' velocities per unit θ̇ (Position stage):
    // the origin is on the shank, which the pin does not move; the insertion is on the foot, whose
    // velocity in the shank per unit θ̇ is the pin's hinge column H = (ω, v) at the foot's origin
    // (Simbody's V_PB_G), so dp_I/dθ = v + ω × (p_I − p_B). The same as the station Jacobian's
    // column, without building it (tests/model_ankle_test.cpp compares them).
    const SimTK::SpatialVec hinge = foot.getHCol(state, SimTK::MobilizerUIndex(0));
    const SimTK::Vec3 arm = insertionInGround - foot.getBodyOriginLocation(state);
    const SimTK::Vec3 insertionVelocity = hinge[1] + hinge[0] % arm;
    return {length, SimTK::dot(path / length, insertionVelocity)};
}

PathKinematics AnkleModelSimbody::calcPathKinematics(const SimTK::State& state) const {
    const PathGeometry geometry = calcPathGeometry(state);
    const SimTK::Vec3 direction = calcPathVector(state) / geometry.length;
    const SimTK::Vec3 relativeVelocity =
        getFoot().findStationVelocityInGround(state, insertionInFoot_) -
        getShank().findStationVelocityInGround(state, originInShank_);
    return {geometry.length, geometry.momentArm, SimTK::dot(direction, relativeVelocity)};
}

PathKinematics AnkleModelSimbody::calcPathKinematics(double angle, double angularVelocity) const {
    refreshIfStale();
    const SimTK::MobilizedBody::Pin& foot = getFoot();
    foot.setOneQ(scratchState_, 0, angle);
    foot.setOneU(scratchState_, 0, angularVelocity);
    system_.realize(scratchState_, SimTK::Stage::Velocity);
    return calcPathKinematics(scratchState_);
}

// --- AnkleModel ----------------------------------------------------------------------------------

AnkleModel::AnkleModel(const ModelParams& params)
    : simbody_(std::make_unique<AnkleModelSimbody>(params)) {}
AnkleModel::~AnkleModel() = default;
AnkleModel::AnkleModel(AnkleModel&&) noexcept = default;
AnkleModel& AnkleModel::operator=(AnkleModel&&) noexcept = default;

PathKinematics AnkleModel::calcPathKinematics(double angle, double angularVelocity) const {
    return simbody_->calcPathKinematics(angle, angularVelocity);
}

const ModelParams& AnkleModel::getParams() const { return simbody_->getParams(); }
double AnkleModel::getShankLength() const { return simbody_->getSegments().shankLength; }
double AnkleModel::getShankMass() const { return simbody_->getSegments().shankMass; }
double AnkleModel::getShankComHeight() const { return simbody_->getSegments().shankComHeight; }
double AnkleModel::getShankInertiaAboutCom() const {
    return simbody_->getSegments().shankInertiaAboutCom;
}
double AnkleModel::getFootLength() const { return simbody_->getSegments().footLength; }
double AnkleModel::getFootMass() const { return simbody_->getSegments().footMass; }
double AnkleModel::getFootComAnterior() const { return simbody_->getSegments().footComAnterior; }
double AnkleModel::getFootInertiaAboutCom() const {
    return simbody_->getSegments().footInertiaAboutCom;
}
double AnkleModel::getFootInertiaAboutAnkle() const {
    const AnkleModelSimbody& s = *simbody_;
    // The foot's body frame origin is on the pin axis, so its inertia about the body origin is the
    // inertia about the ankle; the pin's axis is the body's z.
    return s.getFoot().getDefaultMassProperties().getInertia().getMoments()[2];
}
double AnkleModel::getOriginHeight() const { return simbody_->getOriginInShank()[1]; }
double AnkleModel::getInsertionPosterior() const { return -simbody_->getInsertionInFoot()[0]; }

const AnkleModelSimbody& AnkleModel::getSimbody() const { return *simbody_; }
AnkleModelSimbody& AnkleModel::updSimbody() { return *simbody_; }

}  // namespace exotendon
