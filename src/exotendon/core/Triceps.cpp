#include "exotendon/core/Triceps.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Differences.h"
#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

namespace {

Point2 minus(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
Point2 plus(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
double norm(Point2 a) { return std::hypot(a.x, a.y); }
/// z of a × b; e·(ẑ × v) = cross(v, e)
double cross(Point2 a, Point2 b) { return a.x * b.y - a.y * b.x; }
/// `p` turned by `angle` about +z
Point2 rotate(Point2 p, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * p.x - s * p.y, s * p.x + c * p.y};
}
Point2 unit(Point2 a) {
    const double n = norm(a);
    return {a.x / n, a.y / n};
}

/// true if the segment from `p` to `q` passes closer than `radius` to `centre`
bool segmentCutsCircle(Point2 p, Point2 q, Point2 centre, double radius) {
    const Point2 pq = minus(q, p), pc = minus(centre, p);
    const double t =
        std::clamp((pc.x * pq.x + pc.y * pq.y) / (pq.x * pq.x + pq.y * pq.y), 0.0, 1.0);
    return norm(minus(plus(p, {t * pq.x, t * pq.y}), centre)) < radius;
}

/// Length of the tangent–arc–tangent path from `p` counter-clockwise around the circle to `q`,
/// and the tangent point where it leaves the circle for `q`.
struct WrappedPath {
    double length;
    Point2 lastTangentPoint;
};
WrappedPath wrapCounterClockwise(Point2 p, Point2 q, Point2 centre, double radius) {
    const Point2 cp = minus(p, centre), cq = minus(q, centre);
    const double dp = norm(cp), dq = norm(cq);
    const double leave = std::atan2(cp.y, cp.x) + std::acos(radius / dp);
    const double arrive = std::atan2(cq.y, cq.x) - std::acos(radius / dq);
    double arc = std::fmod(arrive - leave, 2 * M_PI);
    if (arc < 0) arc += 2 * M_PI;
    const double length =
        std::sqrt(dp * dp - radius * radius) + radius * arc + std::sqrt(dq * dq - radius * radius);
    return {length, plus(centre, {radius * std::cos(arrive), radius * std::sin(arrive)})};
}

}  // namespace

GastrocnemiusGeometry gastrocnemiusGeometry(const GastrocnemiusPath& path, double ankleAngle,
                                            double kneeFlexion) {
    const Point2 knee{0, path.kneeHeight};
    const Point2 origin = plus(knee, rotate(path.origin, kneeFlexion));
    const Point2 centre = plus(knee, rotate(path.wrapCentre, kneeFlexion));
    const Point2 insertion{-path.insertionPosterior * std::cos(ankleAngle),
                           -path.insertionPosterior * std::sin(ankleAngle)};
    return gastrocnemiusPathThrough(origin, centre, path.wrapRadius, insertion, knee);
}

GastrocnemiusGeometry gastrocnemiusPathThrough(Point2 origin, Point2 centre, double radius,
                                               Point2 insertion, Point2 knee) {
    if (!(radius > 0))
        throw SettingError("gastrocnemius.path", formatNumber(radius),
                           "the condyle circle's radius must be > 0 m");
    if (norm(minus(origin, centre)) <= radius || norm(minus(insertion, centre)) <= radius)
        throw SettingError("gastrocnemius.path", "",
                           "the origin and the insertion must lie outside the condyle circle");
    GastrocnemiusGeometry g{};
    Point2 direction{};  // ê at the insertion, pointing into it
    g.wrapped = segmentCutsCircle(origin, insertion, centre, radius);
    if (g.wrapped) {
        const WrappedPath w = wrapCounterClockwise(origin, insertion, centre, radius);
        g.length = w.length;
        direction = unit(minus(insertion, w.lastTangentPoint));
    } else {
        g.length = norm(minus(insertion, origin));
        direction = unit(minus(insertion, origin));
    }
    g.ankleMomentArm = cross(insertion, direction);
    g.kneeMomentArm = cross(minus(insertion, knee), direction);
    return g;
}

GastrocnemiusSeries gastrocnemiusSeries(const GastrocnemiusPath& path,
                                        const std::vector<double>& ankleAngle,
                                        const std::vector<double>& kneeFlexion) {
    if (ankleAngle.size() != kneeFlexion.size())
        throw SettingError("kneeAngle", "",
                           "needs one knee angle per ankle angle (" +
                               std::to_string(ankleAngle.size()) + "), got " +
                               std::to_string(kneeFlexion.size()));
    GastrocnemiusSeries s;
    for (std::size_t i = 0; i < ankleAngle.size(); ++i) {
        const GastrocnemiusGeometry g = gastrocnemiusGeometry(path, ankleAngle[i], kneeFlexion[i]);
        s.length.push_back(g.length);
        s.ankleMomentArm.push_back(g.ankleMomentArm);
        s.kneeMomentArm.push_back(g.kneeMomentArm);
    }
    return s;
}

TricepsShare shareByEqualStress(double demandMoment, double soleusMaxForce, double soleusMomentArm,
                                double gastrocnemiusMaxForce, double gastrocnemiusMomentArm) {
    const double capacity =
        soleusMaxForce * soleusMomentArm + gastrocnemiusMaxForce * gastrocnemiusMomentArm;
    if (!(capacity > 0))
        throw SettingError("momentArm", formatNumber(capacity),
                           "F_max·r summed over soleus and gastrocnemius must be > 0 N·m");
    const double stress = demandMoment / capacity;
    return {stress, stress * soleusMaxForce, stress * gastrocnemiusMaxForce};
}

std::vector<double> kneeMuscleLength(const KneeMuscleParams& unit, bool flexor,
                                     const std::vector<double>& kneeFlexion) {
    const double slope = flexor ? -unit.momentArm : unit.momentArm;
    std::vector<double> length(kneeFlexion.size());
    for (std::size_t i = 0; i < kneeFlexion.size(); ++i)
        length[i] = unit.lengthAtExtension + slope * kneeFlexion[i];
    return length;
}

KneeDemand decomposeKneeMoment(double netKneeMoment, double gastrocnemiusKneeMoment) {
    return {std::max(0.0, netKneeMoment - gastrocnemiusKneeMoment),
            std::max(0.0, gastrocnemiusKneeMoment - netKneeMoment)};
}

const char* toString(KneeCompensation k) {
    switch (k) {
        case KneeCompensation::Constant:
            return "constant";
        case KneeCompensation::Muscle:
            return "muscle";
        default:
            return "none";
    }
}

KneeCompensation parseKneeCompensation(const std::string& name) {
    if (name == "none") return KneeCompensation::None;
    if (name == "constant") return KneeCompensation::Constant;
    if (name == "muscle") return KneeCompensation::Muscle;
    throw SettingError("knee-compensation", name, "unknown choice; known: none, constant, muscle");
}

double kneeCompensationConstant(const std::vector<double>& time,
                                const std::vector<double>& netKneeMoment,
                                const std::vector<double>& withoutExo,
                                const std::vector<double>& withExo, bool periodic, double period,
                                double costPerMomentTime) {
    const std::size_t n = time.size();
    if (netKneeMoment.size() != n || withoutExo.size() != n || withExo.size() != n)
        throw SettingError("kneeMoment", "",
                           "the net and gastrocnemius knee moments need one value per sample");
    std::vector<double> extra(n);
    for (std::size_t i = 0; i < n; ++i) {
        const KneeDemand before = decomposeKneeMoment(netKneeMoment[i], withoutExo[i]);
        const KneeDemand after = decomposeKneeMoment(netKneeMoment[i], withExo[i]);
        extra[i] = (after.flexors - before.flexors) + (after.extensors - before.extensors);
    }
    return costPerMomentTime * integrateTrapezoid(time, extra, periodic, period);
}

void checkTricepsChoice(const TricepsChoice& choice, const std::vector<const Stride*>& strides) {
    if (!choice.split) {
        if (choice.knee != KneeCompensation::None)
            throw SettingError("kneeCompensation", toString(choice.knee),
                               "prices the gastrocnemius's knee moment, which needs {triceps} "
                               "split (the lumped unit crosses the ankle only)");
        return;
    }
    if (choice.kneeAngle.size() != strides.size() || choice.kneeMoment.size() != strides.size())
        throw SettingError("triceps", "split", "needs the knee angle and moment of every stride");
    for (std::size_t i = 0; i < strides.size(); ++i)
        if (choice.kneeAngle[i].size() != strides[i]->size() ||
            choice.kneeMoment[i].size() != strides[i]->size())
            throw SettingError("triceps", "split",
                               "the knee series of stride " + std::to_string(strides[i]->index) +
                                   " have another length than the stride");
}

}  // namespace exotendon
