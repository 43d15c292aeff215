#include "exotendon/model/TricepsSkeleton.h"

namespace exotendon {

namespace {
/// a body for kinematics only (its motion is prescribed; see the file comment of the header)
SimTK::Body::Massless kinematicBody() { return SimTK::Body::Massless(); }

Point2 inPlane(const SimTK::Vec3& v) { return {v[0], v[1]}; }
}  // namespace

TricepsSkeleton::TricepsSkeleton(const TricepsParams& triceps)
    : path_(triceps.gastrocnemiusPath), system_(), matter_(system_) {
    SimTK::MobilizedBody::Weld shank(matter_.updGround(), SimTK::Transform(), kinematicBody(),
                                     SimTK::Transform());
    // the ankle's pin, as model/AnkleModel.h: the common z axis at the ankle centre
    SimTK::MobilizedBody::Pin foot(shank, SimTK::Transform(), kinematicBody(), SimTK::Transform());
    // the knee's pin: z axis at the knee centre, H_K up the shank axis
    SimTK::MobilizedBody::Pin thigh(shank, SimTK::Transform(SimTK::Vec3(0, path_.kneeHeight, 0)),
                                    kinematicBody(), SimTK::Transform());
    footIndex_ = foot.getMobilizedBodyIndex();
    thighIndex_ = thigh.getMobilizedBodyIndex();
    state_ = system_.realizeTopology();
}

GastrocnemiusGeometry TricepsSkeleton::calcGastrocnemiusGeometry(double ankleAngle,
                                                                 double kneeFlexion) const {
    const SimTK::MobilizedBody& foot = matter_.getMobilizedBody(footIndex_);
    const SimTK::MobilizedBody& thigh = matter_.getMobilizedBody(thighIndex_);
    foot.setOneQ(state_, 0, ankleAngle);
    thigh.setOneQ(state_, 0, kneeFlexion);
    system_.realize(state_, SimTK::Stage::Position);
    const auto station = [&](const SimTK::MobilizedBody& body, Point2 p) {
        return inPlane(body.findStationLocationInGround(state_, SimTK::Vec3(p.x, p.y, 0)));
    };
    const Point2 origin = station(thigh, path_.origin);
    const Point2 centre = station(thigh, path_.wrapCentre);
    const Point2 insertion = station(foot, {-path_.insertionPosterior, 0});
    const Point2 knee = station(thigh, {0, 0});
    return gastrocnemiusPathThrough(origin, centre, path_.wrapRadius, insertion, knee);
}

}  // namespace exotendon
