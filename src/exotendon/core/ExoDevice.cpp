#include "exotendon/core/ExoDevice.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

namespace {
void require(bool ok, const std::string& name, const std::string& message) {
    if (!ok) throw InputError(name + ": " + message);
}

// Interval k of the table holding x (x_k ≤ x < x_{k+1}); the last interval for x beyond it.
std::size_t tableInterval(const SpringLaw& law, double x) {
    const auto& xs = law.tableStretch;
    const auto it = std::upper_bound(xs.begin(), xs.end(), x);
    const std::size_t k = static_cast<std::size_t>(it - xs.begin());
    return k == 0 ? 0 : std::min(k - 1, xs.size() - 2);
}
}  // namespace

SpringLaw makeTableLaw(std::vector<double> stretch, std::vector<double> force,
                       const std::string& name) {
    const std::size_t n = stretch.size();
    require(
        n == force.size(), name,
        "has " + std::to_string(n) + " stretches but " + std::to_string(force.size()) + " forces");
    if (n < 2) throw InputError(name + ": needs at least 2 knots (got " + std::to_string(n) + ")");
    for (std::size_t k = 0; k < n; ++k)
        require(std::isfinite(stretch[k]) && std::isfinite(force[k]), name,
                "knot " + std::to_string(k + 1) + " is not finite");
    require(stretch[0] == 0 && force[0] == 0, name,
            "the first knot must be (0 m, 0 N): every law is zero at zero stretch");
    for (std::size_t k = 1; k < n; ++k) {
        require(stretch[k] > stretch[k - 1], name,
                "stretches must increase strictly (knot " + std::to_string(k + 1) + ": " +
                    formatValue("%g", stretch[k]) + " m after " +
                    formatValue("%g", stretch[k - 1]) + " m)");
        require(force[k] >= force[k - 1], name,
                "forces must not decrease (knot " + std::to_string(k + 1) + ": " +
                    formatValue("%g", force[k]) + " N after " + formatValue("%g", force[k - 1]) +
                    " N)");
    }
    std::vector<double> secant(n - 1), slope(n);
    for (std::size_t k = 0; k + 1 < n; ++k)
        secant[k] = (force[k + 1] - force[k]) / (stretch[k + 1] - stretch[k]);  // x increasing
    slope[0] = secant[0];
    slope[n - 1] = secant[n - 2];
    for (std::size_t k = 1; k + 1 < n; ++k)
        slope[k] = secant[k - 1] == 0 || secant[k] == 0 ? 0.0 : 0.5 * (secant[k - 1] + secant[k]);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (secant[k] == 0) {
            slope[k] = slope[k + 1] = 0;
            continue;
        }
        const double alpha = slope[k] / secant[k], beta = slope[k + 1] / secant[k];
        const double r2 = alpha * alpha + beta * beta;
        if (r2 > 9) {
            const double tau = 3 / std::sqrt(r2);  // r2 > 9 > 0
            slope[k] = tau * alpha * secant[k];
            slope[k + 1] = tau * beta * secant[k];
        }
    }
    SpringLaw law;
    law.kind = SpringLaw::Kind::Table;
    law.tableStretch = std::move(stretch);
    law.tableForce = std::move(force);
    law.tableSlope = std::move(slope);
    return law;
}

namespace {
void nonNegative(double v, const std::string& name, const char* key) {
    require(std::isfinite(v) && v >= 0, name + "." + key,
            "must be a finite number >= 0 (got " + formatValue("%g", v) + ")");
}
void positive(double v, const std::string& name, const char* key) {
    require(std::isfinite(v) && v > 0, name + "." + key,
            "must be a finite number > 0 (got " + formatValue("%g", v) + ")");
}

// The built-in laws, one group of functions each (the header's formulas), x > 0.
double linearForce(const SpringLaw& law, double x) { return law.stiffness * x; }
double linearEnergy(const SpringLaw& law, double x) { return 0.5 * law.stiffness * x * x; }
void validateLinear(const SpringLaw& law, const std::string& name) {
    nonNegative(law.stiffness, name, "stiffness_N_per_m");
}

double bilinearForce(const SpringLaw& law, double x) {
    return x <= law.knee ? law.stiffness * x
                         : law.stiffness * law.knee + law.stiffness2 * (x - law.knee);
}
double bilinearEnergy(const SpringLaw& law, double x) {
    if (x <= law.knee) return 0.5 * law.stiffness * x * x;
    const double beyond = x - law.knee;
    return 0.5 * law.stiffness * law.knee * law.knee + law.stiffness * law.knee * beyond +
           0.5 * law.stiffness2 * beyond * beyond;
}
void validateBilinear(const SpringLaw& law, const std::string& name) {
    nonNegative(law.stiffness, name, "stiffness_N_per_m");
    nonNegative(law.stiffness2, name, "stiffness2_N_per_m");
    positive(law.knee, name, "knee_m");
}

double progressiveForce(const SpringLaw& law, double x) {
    return law.stiffness * x * (1 + x / law.referenceStretch);  // x_ref > 0 (validate)
}
double progressiveEnergy(const SpringLaw& law, double x) {
    return law.stiffness * (0.5 * x * x + x * x * x / (3 * law.referenceStretch));
}
void validateProgressive(const SpringLaw& law, const std::string& name) {
    nonNegative(law.stiffness, name, "stiffness_N_per_m");
    positive(law.referenceStretch, name, "reference_stretch_m");
}

double tableForce(const SpringLaw& law, double x) {
    const std::size_t n = law.tableStretch.size();
    if (x >= law.tableStretch[n - 1])
        return law.tableForce[n - 1] + law.tableSlope[n - 1] * (x - law.tableStretch[n - 1]);
    const std::size_t k = tableInterval(law, x);
    const double h = law.tableStretch[k + 1] - law.tableStretch[k];  // > 0 (makeTableLaw)
    const double s = (x - law.tableStretch[k]) / h;
    const double s2 = s * s, s3 = s2 * s;
    return law.tableForce[k] * (2 * s3 - 3 * s2 + 1) + h * law.tableSlope[k] * (s3 - 2 * s2 + s) +
           law.tableForce[k + 1] * (-2 * s3 + 3 * s2) + h * law.tableSlope[k + 1] * (s3 - s2);
}
double tableEnergy(const SpringLaw& law, double x) {
    const auto& xs = law.tableStretch;
    const auto& fs = law.tableForce;
    const auto& ms = law.tableSlope;
    const std::size_t n = xs.size();
    // ∫ over interval k from x_k to x_k + u·h
    const auto partial = [&](std::size_t k, double u) {
        const double h = xs[k + 1] - xs[k];
        const double u2 = u * u, u3 = u2 * u, u4 = u3 * u;
        return h * (fs[k] * (0.5 * u4 - u3 + u) + fs[k + 1] * (-0.5 * u4 + u3)) +
               h * h *
                   (ms[k] * (0.25 * u4 - 2.0 / 3.0 * u3 + 0.5 * u2) +
                    ms[k + 1] * (0.25 * u4 - u3 / 3.0));
    };
    double energy = 0;
    std::size_t k = 0;
    for (; k + 1 < n && xs[k + 1] <= x; ++k) energy += partial(k, 1.0);
    if (k + 1 < n) return energy + partial(k, (x - xs[k]) / (xs[k + 1] - xs[k]));
    const double beyond = x - xs[n - 1];
    return energy + fs[n - 1] * beyond + 0.5 * ms[n - 1] * beyond * beyond;
}
void validateTable(const SpringLaw& law, const std::string& name) {
    require(law.tableStretch.size() >= 2 && law.tableSlope.size() == law.tableStretch.size() &&
                law.tableForce.size() == law.tableStretch.size(),
            name + ".table", "must be made by makeTableLaw (knots and their slopes)");
}

std::deque<SpringLawRow>& lawTable() {
    static std::deque<SpringLawRow> rows = {
        {"linear",
         {"k"},
         {"k=0:0.05:1"},
         [](const std::vector<double>& si, SpringLaw& l) { l.stiffness = si[0]; },
         &linearForce,
         &linearEnergy,
         &validateLinear,
         "docs/model.md §5, §11"},
        {"bilinear",
         {"k", "k2", "knee"},
         {"k=0:0.1:1", "knee=2:2:16"},
         [](const std::vector<double>& si, SpringLaw& l) {
             l.stiffness = si[0];
             l.stiffness2 = si[1];
             l.knee = si[2];
         },
         &bilinearForce,
         &bilinearEnergy,
         &validateBilinear,
         "docs/model.md §11"},
        {"progressive",
         {"k", "xref"},
         {"k=0:0.1:1", "xref=2:2:16"},
         [](const std::vector<double>& si, SpringLaw& l) {
             l.stiffness = si[0];
             l.referenceStretch = si[1];
         },
         &progressiveForce,
         &progressiveEnergy,
         &validateProgressive,
         "docs/model.md §11"},
        // the table's knots come with the design (its forces and slopes times `scale`)
        {"table",
         {"scale"},
         {"scale=0:0.1:2"},
         [](const std::vector<double>& si, SpringLaw& l) {
             for (double& f : l.tableForce) f *= si[0];
             for (double& m : l.tableSlope) m *= si[0];
         },
         &tableForce,
         &tableEnergy,
         &validateTable,
         "docs/model.md §11"},
    };
    return rows;
}
}  // namespace

const std::deque<SpringLawRow>& springLawTable() { return lawTable(); }

SpringLawKind registerSpringLaw(SpringLawRow row) {
    std::deque<SpringLawRow>& rows = lawTable();
    const auto fail = [&](const std::string& why) {
        throw SettingError("spring_law", row.name, why);
    };
    if (row.name.empty()) fail("a spring law needs a name");
    if (!row.set || !row.force || !row.energy || !row.validate)
        fail("a spring law needs its set, force, energy and validate functions");
    if (row.name == toString(Engagement::Angle) || row.name == toString(Engagement::Powered))
        fail("the name is a device family's");
    for (const SpringLawRow& r : rows)
        if (r.name == row.name) fail("a spring law of this name exists");
    rows.push_back(std::move(row));
    return SpringLawKind(rows.size() - 1);
}

std::vector<SpringLawKind> springLaws() {
    std::vector<SpringLawKind> all;
    for (std::size_t i = 0; i < lawTable().size(); ++i) all.emplace_back(i);
    return all;
}

const SpringLawRow& springLawRow(SpringLawKind law) {
    if (law.index() >= lawTable().size())
        throw InputError("spring law " + std::to_string(law.index()) + ": not in the table");
    return lawTable()[law.index()];
}

std::string springLawNames() {
    const std::deque<SpringLawRow>& rows = lawTable();
    std::string names;
    for (std::size_t i = 0; i < rows.size(); ++i)
        names += (i == 0 ? "" : i + 1 == rows.size() ? " or " : ", ") + rows[i].name;
    return names;
}

void validate(const SpringLaw& law, const std::string& name) {
    springLawRow(law.kind).validate(law, name);
}

double springForce(const SpringLaw& law, double x) {
    return x > 0 ? springLawRow(law.kind).force(law, x) : 0.0;
}

double springEnergy(const SpringLaw& law, double x) {
    return x > 0 ? springLawRow(law.kind).energy(law, x) : 0.0;
}

void calcSpringAssistance(const SpringDevice& device, const std::vector<double>& mtuLength,
                          const std::vector<double>& momentArm,
                          const std::vector<double>& mtuVelocity, const std::vector<char>& engaged,
                          double slackLength, ExoAssistance& out) {
    const std::size_t n = mtuLength.size();
    if (momentArm.size() != n || mtuVelocity.size() != n || engaged.size() != n)
        throw InputError(
            "spring assistance: length, moment arm, velocity and engagement have "
            "different sample counts");
    out.stiffness = device.law.kind == SpringLaw::Kind::Linear ? device.law.stiffness : 0.0;
    for (auto* v : {&out.moment, &out.force, &out.power, &out.engaged}) v->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const ExoOutput o = calcSpringOutput(device, engaged[i] != 0, mtuLength[i], slackLength,
                                             momentArm[i], mtuVelocity[i]);
        out.engaged[i] = o.engaged ? 1.0 : 0.0;
        out.force[i] = o.force;
        out.moment[i] = o.moment;
        out.power[i] = o.power;
    }
}

std::vector<char> angleEngagement(const std::vector<double>& angle, double thetaOn) {
    std::vector<char> on(angle.size());
    for (std::size_t i = 0; i < angle.size(); ++i) on[i] = angle[i] > thetaOn;
    return on;
}

void validate(const PoweredProfile& p, const std::string& name) {
    const auto finite = [&](double v, const char* key) {
        require(std::isfinite(v), name + "." + key, "must be finite");
    };
    finite(p.onsetPercent, "onset_percent");
    finite(p.peakPercent, "peak_percent");
    finite(p.releasePercent, "release_percent");
    finite(p.peakTorque, "peak_torque_Nm");
    require(p.onsetPercent >= 0, name + ".onset_percent",
            "must be >= 0 (got " + formatValue("%g", p.onsetPercent) + ")");
    require(p.peakPercent > p.onsetPercent, name + ".peak_percent",
            "must be after the onset (" + formatValue("%g", p.peakPercent) +
                " <= " + formatValue("%g", p.onsetPercent) + ")");
    require(p.releasePercent > p.peakPercent, name + ".release_percent",
            "must be after the peak (" + formatValue("%g", p.releasePercent) +
                " <= " + formatValue("%g", p.peakPercent) + ")");
    require(p.releasePercent <= 100, name + ".release_percent",
            "must be <= 100 (got " + formatValue("%g", p.releasePercent) + ")");
    require(p.peakTorque >= 0, name + ".peak_torque_Nm",
            "must be >= 0 (got " + formatValue("%g", p.peakTorque) + ")");
}

bool poweredActs(const PoweredProfile& p, double percent) {
    return percent >= p.onsetPercent && percent < p.releasePercent;
}

double poweredTorque(const PoweredProfile& p, double percent) {
    if (!(percent > p.onsetPercent) || !(percent < p.releasePercent)) return 0.0;
    if (percent <= p.peakPercent) {
        const double s = (percent - p.onsetPercent) / (p.peakPercent - p.onsetPercent);  // > 0
        return p.peakTorque * s * s * (3 - 2 * s);
    }
    const double s = (percent - p.peakPercent) / (p.releasePercent - p.peakPercent);  // > 0
    return p.peakTorque * (1 - s * s * (3 - 2 * s));
}

void calcPoweredAssistance(const PoweredProfile& profile, const std::vector<double>& percent,
                           const std::vector<double>& momentArm,
                           const std::vector<double>& angularVelocity, ExoAssistance& out) {
    const std::size_t n = percent.size();
    if (momentArm.size() != n || angularVelocity.size() != n)
        throw InputError(
            "powered assistance: percent, moment arm and angular velocity have "
            "different sample counts");
    out.stiffness = 0;
    for (auto* v : {&out.moment, &out.force, &out.power, &out.engaged}) v->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double torque = poweredTorque(profile, percent[i]);
        out.engaged[i] = poweredActs(profile, percent[i]) ? 1.0 : 0.0;
        out.moment[i] = torque;
        out.force[i] = momentArm[i] > 0 ? torque / momentArm[i] : 0.0;
        out.power[i] = -torque * angularVelocity[i];
    }
}

const char* toString(Engagement engagement) {
    switch (engagement) {
        case Engagement::Ratchet:
            return "ratchet";
        case Engagement::Angle:
            return "angle";
        case Engagement::Powered:
            return "powered";
    }
    return "?";
}

const char* toString(SpringLaw::Kind law) { return springLawRow(law).name.c_str(); }

SpringLaw::Kind parseSpringLawKind(const std::string& name, const std::string& what) {
    for (SpringLaw::Kind law : springLaws())
        if (name == toString(law)) return law;
    throw InputError(what + ": unknown spring law '" + name + "'; expected " + springLawNames());
}

void validate(const SpringDevice& spring, const std::string& name) {
    validate(spring.law, name);
    require(std::isfinite(spring.leverRatio) && spring.leverRatio > 0, name + ".lever",
            "must be a finite number > 0 (got " + formatValue("%g", spring.leverRatio) + ")");
}

ExoDevice ExoDevice::linearSpring(double stiffness, const std::string& name) {
    SpringDevice spring;
    spring.law.stiffness = stiffness;
    return ratchetSpring(spring, name);
}

ExoDevice ExoDevice::ratchetSpring(const SpringDevice& spring, const std::string& name) {
    validate(spring, name);
    ExoDevice device;
    device.spring_ = spring;
    return device;
}

ExoDevice ExoDevice::angleSpring(const SpringDevice& spring, double thetaOn, double slackLength,
                                 const std::string& name) {
    validate(spring, name);
    require(std::isfinite(thetaOn), name + ".theta_on", "must be a finite angle");
    require(std::isfinite(slackLength) && slackLength > 0, name + ".slack_length_m",
            "must be a finite length > 0 (got " + formatValue("%g", slackLength) + ")");
    ExoDevice device;
    device.engagement_ = Engagement::Angle;
    device.spring_ = spring;
    device.thetaOn_ = thetaOn;
    device.angleSlack_ = slackLength;
    return device;
}

ExoDevice ExoDevice::powered(const PoweredProfile& profile, const std::string& name) {
    validate(profile, name);
    ExoDevice device;
    device.engagement_ = Engagement::Powered;
    device.powered_ = profile;
    return device;
}

double ExoDevice::linearStiffness() const {
    return isSpring() && spring_.law.kind == SpringLaw::Kind::Linear ? spring_.law.stiffness : 0.0;
}

ExoOutput calcSpringOutput(const SpringDevice& spring, bool engaged, double mtuLength,
                           double slackLength, double momentArm, double mtuVelocity) {
    // ρ = 1: ρ·(L − L_EXO0) is L − L_EXO0 exactly and the moment F·(ρ·r) is F·r, so the linear
    // law is the linear spring of §5 bit for bit
    const double rho = spring.leverRatio;
    ExoOutput out;
    out.engaged = engaged;
    out.force = engaged ? springForce(spring.law, rho * (mtuLength - slackLength)) : 0.0;
    out.moment = out.force * (rho * momentArm);
    out.power = -out.force * (rho * mtuVelocity);
    return out;
}

namespace {
// Whether spring `device` acts at one instant and its slack length L_EXO0 [m]: the clutch's for
// the ratchet, θ > θ_on and L_MTU(θ_on) for the angle engagement.
struct SpringEngagement {
    bool engaged;
    double slackLength;
};
SpringEngagement springEngagement(const ExoDevice& device, bool clutchEngaged,
                                  double clutchSlackLength, double angle) {
    if (device.engagement() == Engagement::Angle)
        return {angle > device.thetaOn(), device.angleSlackLength()};
    return {clutchEngaged, clutchSlackLength};
}
}  // namespace

ExoOutput calcExoOutput(const ExoDevice& device, bool clutchEngaged, double clutchSlackLength,
                        double angle, double percent, double mtuLength, double momentArm,
                        double mtuVelocity) {
    ExoOutput out;
    if (!device.isSpring()) {
        const PoweredProfile& p = device.poweredProfile();
        const double torque = poweredTorque(p, percent);
        out.engaged = poweredActs(p, percent);
        out.moment = torque;
        out.force = momentArm > 0 ? torque / momentArm : 0.0;
        out.power = -out.force * mtuVelocity;
        return out;
    }
    const SpringEngagement e = springEngagement(device, clutchEngaged, clutchSlackLength, angle);
    return calcSpringOutput(device.spring(), e.engaged, mtuLength, e.slackLength, momentArm,
                            mtuVelocity);
}

double calcExoEnergy(const ExoDevice& device, bool clutchEngaged, double clutchSlackLength,
                     double angle, double mtuLength) {
    if (!device.isSpring()) return 0.0;
    const SpringEngagement e = springEngagement(device, clutchEngaged, clutchSlackLength, angle);
    return e.engaged ? springEnergy(device.spring().law,
                                    device.spring().leverRatio * (mtuLength - e.slackLength))
                     : 0.0;
}

}  // namespace exotendon
