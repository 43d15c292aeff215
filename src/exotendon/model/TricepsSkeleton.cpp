#include "exotendon/model/TricepsSkeleton.h"

namespace exotendon {

namespace {
/// a body for kinematics only (its motion is prescribed; see the file comment of the header)
SimTK::Body::Massless kinematicBody() { return SimTK::Body::Massless(); }

Point2 inPlane(const SimTK::Vec3& v) { return {v[0], v[1]}; }
}  // namespace

SimTK::MobilizedBodyIndex addThigh(SimTK::MobilizedBody& shank, const GastrocnemiusPath& path) {
    // the knee's pin: z axis at the knee centre, H_K up the shank axis
    const SimTK::MobilizedBody::Pin thigh(shank,
                                          SimTK::Transform(SimTK::Vec3(0, path.kneeHeight, 0)),
                                          kinematicBody(), SimTK::Transform());
    return thigh.getMobilizedBodyIndex();
}

GastrocnemiusGeometry calcGastrocnemiusAtStations(const SimTK::State& state,
                                                  const SimTK::MobilizedBody& foot,
                                                  const SimTK::MobilizedBody& thigh,
                                                  const GastrocnemiusPath& path) {
    const auto station = [&](const SimTK::MobilizedBody& body, Point2 p) {
        return inPlane(body.findStationLocationInGround(state, SimTK::Vec3(p.x, p.y, 0)));
    };
    const Point2 origin = station(thigh, path.origin);
    const Point2 centre = station(thigh, path.wrapCentre);
    const Point2 insertion = station(foot, {-path.insertionPosterior, 0});
    const Point2 knee = station(thigh, {0, 0});
    return gastrocnemiusPathThrough(origin, centre, path.wrapRadius, insertion, knee);
}

GastrocnemiusGeometry GastrocnemiusMusclePath::calcGastrocnemiusGeometry(
    const SimTK::State& state) const {
    return calcGastrocnemiusAtStations(state, matter_.getMobilizedBody(foot_),
                                       matter_.getMobilizedBody(thigh_), path_);
}

PathGeometry GastrocnemiusMusclePath::calcGeometry(const SimTK::State& state) const {
    const GastrocnemiusGeometry g = calcGastrocnemiusGeometry(state);
    return {g.length, g.ankleMomentArm};
}

PathKinematics GastrocnemiusMusclePath::calcKinematics(const SimTK::State& state) const {
    const GastrocnemiusGeometry g = calcGastrocnemiusGeometry(state);
    const double ankleRate = matter_.getMobilizedBody(foot_).getOneU(state, 0);
    const double kneeRate = matter_.getMobilizedBody(thigh_).getOneU(state, 0);
    return {g.length, g.ankleMomentArm, g.ankleMomentArm * ankleRate - g.kneeMomentArm * kneeRate};
}

void GastrocnemiusMusclePath::applyTension(const SimTK::State& state, double tension,
                                           SimTK::Vector& mobilityForces) const {
    const GastrocnemiusGeometry g = calcGastrocnemiusGeometry(state);
    matter_.getMobilizedBody(foot_).applyOneMobilityForce(state, 0, -g.ankleMomentArm * tension,
                                                          mobilityForces);
    matter_.getMobilizedBody(thigh_).applyOneMobilityForce(state, 0, g.kneeMomentArm * tension,
                                                           mobilityForces);
}

TricepsSkeleton::TricepsSkeleton(const TricepsParams& triceps)
    : path_(triceps.gastrocnemiusPath), system_(), matter_(system_) {
    SimTK::MobilizedBody::Weld shank(matter_.updGround(), SimTK::Transform(), kinematicBody(),
                                     SimTK::Transform());
    // the ankle's pin, as model/AnkleModel.h: the common z axis at the ankle centre
    SimTK::MobilizedBody::Pin foot(shank, SimTK::Transform(), kinematicBody(), SimTK::Transform());
    footIndex_ = foot.getMobilizedBodyIndex();
    thighIndex_ = addThigh(shank, path_);
    state_ = system_.realizeTopology();
}

GastrocnemiusGeometry TricepsSkeleton::calcGastrocnemiusGeometry(double ankleAngle,
                                                                 double kneeFlexion) const {
    const SimTK::MobilizedBody& foot = matter_.getMobilizedBody(footIndex_);
    const SimTK::MobilizedBody& thigh = matter_.getMobilizedBody(thighIndex_);
    foot.setOneQ(state_, 0, ankleAngle);
    thigh.setOneQ(state_, 0, kneeFlexion);
    system_.realize(state_, SimTK::Stage::Position);
    return calcGastrocnemiusAtStations(state_, foot, thigh, path_);
}

}  // namespace exotendon
