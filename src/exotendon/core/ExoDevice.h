#pragma once
/// @file
/// The exoskeleton devices of §11: spring laws F_EXO(x) with their energies, the lever ratio ρ,
/// the engagement (a ratchet clutch with its events, an angle θ_on, or the powered four-parameter
/// torque profile) and ExoDevice, one type with two orthogonal axes — Engagement × spring law
/// (SpringLaw::Kind, a row of the table of laws) — validated at construction. The linear spring of
/// §5 is the ratchet device with the linear law (ExoDevice::linearSpring). Each device yields an
/// ExoAssistance for a stride (one value per sample), which the inverse replay (§6) and the
/// energetics (§7) take unchanged, and its output at one instant for the forward simulation (§8).
///
/// A spring law is one row of one table (SpringLawRow: name, design parameters, default map, F,
/// E, validation): the built-in laws are rows in ExoDevice.cpp, more are registered
/// (registerSpringLaw, docs/extending.md) and every choice list, family and output takes them
/// from the table. A new engagement rule touches Engagement here (calcExoOutput, calcExoEnergy, the
/// factory), design/DesignEvaluator.cpp (its per-stride assistance) and core/DesignSpace.cpp
/// (its parameters, family name and default map). docs/architecture.md lists them.
///
/// Springs, per sample i (x the spring's stretch, L_EXO0 the MTU length at engagement):
///   x_i = ρ·(L_MTU,i − L_EXO0), F_EXO,i = F(x_i) while engaged (0 for x ≤ 0 or disengaged),
///   m_EXO,i = F_EXO,i·ρ·r_i, P_EXO,i = −F_EXO,i·ρ·V_MTU,i (= −m_EXO·θ̇, the power it delivers).
/// With the linear law and ρ = 1 this is the spring of §5 bit for bit.
/// Powered, per sample: m_EXO,i = τ(p_i) (p_i the stride percentage), F_EXO,i = τ/r_i (the
/// equivalent force on the MTU's line of action), P_EXO,i = −τ·θ̇_i, θ̇ = D·θ with the stride's
/// difference operator; the motor's positive and negative work are ∫max(P, 0) and ∫min(P, 0).

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "exotendon/core/ExoAssistance.h"

namespace exotendon {

/// A spring law, by its place in the table of laws (springLawTable()).
class SpringLawKind {
  public:
    constexpr explicit SpringLawKind(std::size_t index) : index_(index) {}
    /// its row in springLawTable()
    constexpr std::size_t index() const { return index_; }
    friend constexpr bool operator==(SpringLawKind a, SpringLawKind b) {
        return a.index_ == b.index_;
    }
    friend constexpr bool operator!=(SpringLawKind a, SpringLawKind b) { return !(a == b); }
    /// built in: F = K·x; F = K₁·x for x ≤ x₁, K₁·x₁ + K₂·(x − x₁) beyond; F = K·x·(1 + x/x_ref)
    /// (stiffening); a monotone cubic (Fritsch–Carlson) through force–stretch knots
    static const SpringLawKind Linear, Bilinear, Progressive, Table;

  private:
    std::size_t index_;
};
inline constexpr SpringLawKind SpringLawKind::Linear{0};
inline constexpr SpringLawKind SpringLawKind::Bilinear{1};
inline constexpr SpringLawKind SpringLawKind::Progressive{2};
inline constexpr SpringLawKind SpringLawKind::Table{3};

/// A spring law F(x), x the stretch beyond slack [m]; every law is 0 at x ≤ 0 and non-decreasing.
/// The built-in laws keep their parameters in the named fields, a registered law in `parameters`.
struct SpringLaw {
    using Kind = SpringLawKind;
    Kind kind = Kind::Linear;
    double stiffness = 0;         ///< K (linear, progressive) or K₁ (bilinear) [N/m] ≥ 0
    double stiffness2 = 0;        ///< K₂ of the bilinear law beyond the knee [N/m] ≥ 0
    double knee = 0;              ///< x₁ of the bilinear law [m] > 0
    double referenceStretch = 0;  ///< x_ref of the progressive law [m] > 0
    /// table knots: stretch [m], strictly increasing, the first 0; force [N], non-decreasing,
    /// the first 0; beyond the last knot the law continues linearly with the end slope
    std::vector<double> tableStretch, tableForce;
    /// dF/dx at each knot [N/m]: set by makeTableLaw (Fritsch–Carlson), not by hand
    std::vector<double> tableSlope;
    /// a registered law's parameters in SI, in the order of its row's designParameters
    std::vector<double> parameters;
};

/// One spring law: the row every law's name, choice list, design parameters, default map and
/// formulas are taken from. F and E are called only for x > 0 (both are 0 at x ≤ 0).
struct SpringLawRow {
    std::string name;  ///< as families, --law and design files take it, e.g. "bilinear"
    /// the design parameters that set it (core/DesignSpace.h names, in output order, e.g. "k",
    /// "knee"): their units, ranges and defaults are the design parameters'
    std::vector<std::string> designParameters;
    /// the map a ratchet design of this law gets when none is given, e.g. {"k=0:0.05:1"}
    std::vector<std::string> defaultMap;
    /// sets the law from the design parameters' values in SI (K = k·K_SEE [N/m], lengths [m],
    /// the dimensionless as written), in the order of designParameters
    void (*set)(const std::vector<double>& si, SpringLaw& law);
    double (*force)(const SpringLaw& law, double x);   ///< F(x) [N], x > 0 [m]
    double (*energy)(const SpringLaw& law, double x);  ///< E(x) = ∫₀ˣ F dx [J], x > 0 [m]
    /// throws InputError naming `name` + "." + the faulty parameter (e.g. "spring.knee_m")
    void (*validate)(const SpringLaw& law, const std::string& name);
    std::string section;  ///< where it is documented, e.g. "docs/model.md §11"
};

/// Every law, in order: the four built in (linear, bilinear, progressive, table), then those
/// registered. Register at start-up, before any design runs: the table is not guarded against a
/// registration during a run. References to rows stay valid when more are registered.
const std::deque<SpringLawRow>& springLawTable();
/// Adds `row` to the table and returns its law. Throws SettingError (parameter `spring_law`)
/// for an empty or taken name, a name taken by another device family ("angle", "powered"), or a
/// missing set, force, energy or validate function.
SpringLawKind registerSpringLaw(SpringLawRow row);
/// Every law of the table, in its order.
std::vector<SpringLawKind> springLaws();
/// The law's row.
const SpringLawRow& springLawRow(SpringLawKind law);
/// The names of every law, comma separated with "or" before the last ("linear, bilinear,
/// progressive or table"): for help texts and messages.
std::string springLawNames();

/// The table law through the knots (x_k [m], F_k [N]) with monotone cubic Hermite slopes
/// (Fritsch & Carlson 1980): secants δ_k = (F_{k+1} − F_k)/(x_{k+1} − x_k); inner slopes
/// m_k = (δ_{k−1} + δ_k)/2 (0 where either secant is 0), end slopes m_0 = δ_0,
/// m_{n−1} = δ_{n−2}; then on each interval with α = m_k/δ_k, β = m_{k+1}/δ_k: if α² + β² > 9
/// both are scaled by 3/√(α² + β²) (δ_k = 0: both 0). This keeps the cubic non-decreasing.
/// Throws InputError naming `name` (e.g. "spring.table") if the knots are fewer than 2, of
/// unequal count, not starting at (0, 0), not strictly increasing in stretch, decreasing in force
/// or not finite.
SpringLaw makeTableLaw(std::vector<double> stretch, std::vector<double> force,
                       const std::string& name = "spring.table");

/// Throws InputError naming `name` and the faulty parameter (e.g. "spring.knee_m") if `law` has
/// a negative or non-finite stiffness, a knee or reference stretch ≤ 0 where its kind needs one,
/// a table not made by makeTableLaw, or (its row's validate) a registered law's parameter out of
/// range; also for a kind that is not in the table.
void validate(const SpringLaw& law, const std::string& name = "spring");

/// F(x) [N] at stretch x [m] (0 for x ≤ 0):
///   linear K·x; bilinear K₁·x (x ≤ x₁), K₁·x₁ + K₂·(x − x₁) (x > x₁); progressive K·x·(1 +
///   x/x_ref); table: on [x_k, x_{k+1}], h = x_{k+1} − x_k, s = (x − x_k)/h, the cubic Hermite F =
///   F_k·h00(s) + h·m_k·h10(s) + F_{k+1}·h01(s) + h·m_{k+1}·h11(s), h00 = 2s³ − 3s² + 1, h10 = s³ −
///   2s² + s, h01 = −2s³ + 3s², h11 = s³ − s²; beyond the last knot F_{n−1} + m_{n−1}·(x −
///   x_{n−1}); a registered law: its row's force.
double springForce(const SpringLaw& law, double x);

/// Energy stored at stretch x [m], E(x) = ∫₀ˣ F dx [J] (0 for x ≤ 0):
///   linear K·x²/2; bilinear K₁·x²/2 (x ≤ x₁), K₁·x₁²/2 + K₁·x₁·(x − x₁) + K₂·(x − x₁)²/2;
///   progressive K·(x²/2 + x³/(3·x_ref)); table: the Hermite integrals
///   ∫₀ᵘ h00 = u⁴/2 − u³ + u, ∫₀ᵘ h10 = u⁴/4 − 2u³/3 + u²/2, ∫₀ᵘ h01 = −u⁴/2 + u³,
///   ∫₀ᵘ h11 = u⁴/4 − u³/3 (times h, the h·m terms times h²), summed over the intervals; a
///   registered law: its row's energy.
double springEnergy(const SpringLaw& law, double x);

/// What a device delivers at one instant.
struct ExoOutput {
    double force = 0;   ///< F_EXO along its line of action [N] (powered: τ/r)
    double moment = 0;  ///< m_EXO, plantarflexing positive [N·m]
    double power = 0;   ///< power delivered, −m_EXO·θ̇ [W]
    bool engaged = false;
};

/// A spring exoskeleton of §11: law, lever and engagement.
struct SpringDevice {
    SpringLaw law;
    double leverRatio = 1;  ///< ρ > 0: moment arm ρ·r, stretch ρ·(L_MTU − L_EXO0) [-]
};

/// A spring's assistance over a stride (see the file comment): `mtuLength` L_MTU [m],
/// `momentArm` r [m], `mtuVelocity` V_MTU [m/s] per sample; `engaged[i]` true while it may act;
/// `slackLength` L_EXO0 [m] (the MTU length at engagement; NaN if it never engages). `stiffness`
/// goes to ExoAssistance::stiffness. Reuses the buffers of `out`.
void calcSpringAssistance(const SpringDevice& device, const std::vector<double>& mtuLength,
                          const std::vector<double>& momentArm,
                          const std::vector<double>& mtuVelocity, const std::vector<char>& engaged,
                          double slackLength, ExoAssistance& out);

/// One sample of a spring's assistance (the file comment's formulas): `engaged` whether it may
/// act, `mtuLength` L_MTU [m], `slackLength` L_EXO0 [m], `momentArm` r [m], `mtuVelocity` V_MTU
/// [m/s]. calcSpringAssistance is this per sample.
ExoOutput calcSpringOutput(const SpringDevice& spring, bool engaged, double mtuLength,
                           double slackLength, double momentArm, double mtuVelocity);

/// Samples where an `angle` engagement (§11, no clutch) acts: θ_i > θ_on [rad], in stance and
/// swing alike. Its slack length is L_MTU(θ_on) (dorsiflexion lengthens the path, §3, so the
/// spring is stretched exactly where θ > θ_on).
std::vector<char> angleEngagement(const std::vector<double>& angle, double thetaOn);

/// The four-parameter powered profile (§11): percentages of the stride, onset < peak < release,
/// peak torque [N·m] ≥ 0.
struct PoweredProfile {
    double onsetPercent = 0;    ///< torque starts rising [% stride]
    double peakPercent = 0;     ///< torque peaks [% stride]
    double releasePercent = 0;  ///< torque is 0 again [% stride]
    double peakTorque = 0;      ///< τ_peak [N·m]
};

/// Throws InputError naming `name` and the parameter (e.g. "powered.peak_percent") unless
/// 0 ≤ onset < peak < release ≤ 100 and 0 ≤ τ_peak, all finite.
void validate(const PoweredProfile& profile, const std::string& name = "powered");

/// τ(p) [N·m] at stride percentage p: 0 outside [onset, release]; rising
/// τ_peak·(3s² − 2s³), s = (p − onset)/(peak − onset), on [onset, peak]; falling
/// τ_peak·(1 − 3s² + 2s³), s = (p − peak)/(release − peak), on [peak, release]. Both cubics have
/// zero slope at their ends.
double poweredTorque(const PoweredProfile& profile, double percent);

/// Whether the powered profile acts at stride percentage p: onset ≤ p < release.
bool poweredActs(const PoweredProfile& profile, double percent);

/// The powered profile's assistance over a stride: `percent` p_i [% stride], `momentArm` r_i [m]
/// (> 0), `angularVelocity` θ̇_i [rad/s] per sample (see the file comment). Engaged while
/// onset ≤ p < release. Reuses the buffers of `out`.
void calcPoweredAssistance(const PoweredProfile& profile, const std::vector<double>& percent,
                           const std::vector<double>& momentArm,
                           const std::vector<double>& angularVelocity, ExoAssistance& out);

/// The first axis of a device (§11): how it engages. The second, for springs, is the law
/// (SpringLaw::Kind); the two are orthogonal, so every law goes with every spring engagement.
enum class Engagement {
    /// a spring behind the ratchet clutch: engaged between its events (automatic turning points,
    /// stride percentage or ankle angle: ClutchEventSpec of core/Clutch.h), L_EXO0 = L_MTU at
    /// engagement
    Ratchet,
    Angle,   ///< a spring acting while θ > θ_on, no clutch, slack length L_MTU(θ_on)
    Powered  ///< the powered torque profile over the stride (no spring)
};

/// "ratchet", "angle", "powered".
const char* toString(Engagement engagement);
/// The law's name (its row's: "linear", "bilinear", "progressive", "table", …).
const char* toString(SpringLaw::Kind law);
/// The law named `name` (toString); throws InputError naming `what` (e.g. "--law") and listing
/// the laws otherwise.
SpringLaw::Kind parseSpringLawKind(const std::string& name, const std::string& what);

/// Throws InputError naming `name` and the parameter (e.g. "spring.lever") unless the law is
/// valid (validate(SpringLaw)) and the lever ratio ρ finite and > 0.
void validate(const SpringDevice& spring, const std::string& name = "spring");

/// Any device of §11: an engagement (Engagement) with, for springs, a spring law and lever
/// (SpringDevice), or the powered profile. Made only by the factories below, which validate
/// every parameter (InputError naming it), so a device cannot exist invalid. The linear spring
/// of §5 is the ratchet device with the linear law and ρ = 1 (linearSpring), bit for bit.
class ExoDevice {
  public:
    /// The linear spring of §5 at K_EXO = 0 behind the ratchet.
    ExoDevice() = default;
    /// The linear spring of §5 at K_EXO = `stiffness` [N/m] ≥ 0 behind the ratchet (ρ = 1).
    static ExoDevice linearSpring(double stiffness, const std::string& name = "spring");
    /// `spring` behind the ratchet clutch (its events are the clutch rule's).
    static ExoDevice ratchetSpring(const SpringDevice& spring, const std::string& name = "spring");
    /// `spring` acting while θ > `thetaOn` θ_on [rad] (finite), with the slack length
    /// `slackLength` L_MTU(θ_on) [m] (finite, > 0).
    static ExoDevice angleSpring(const SpringDevice& spring, double thetaOn, double slackLength,
                                 const std::string& name = "spring");
    /// The powered `profile` (validate(PoweredProfile)).
    static ExoDevice powered(const PoweredProfile& profile, const std::string& name = "powered");

    Engagement engagement() const { return engagement_; }
    bool isSpring() const { return engagement_ != Engagement::Powered; }
    /// law and lever (springs; the linear law at K = 0 for the powered profile)
    const SpringDevice& spring() const { return spring_; }
    double thetaOn() const { return thetaOn_; }                        ///< θ_on [rad] (Angle)
    double angleSlackLength() const { return angleSlack_; }            ///< L_MTU(θ_on) [m] (Angle)
    const PoweredProfile& poweredProfile() const { return powered_; }  ///< (Powered)
    /// K of a spring with the linear law (ExoAssistance::stiffness, StrideSeries::exoStiffness),
    /// else 0 [N/m]
    double linearStiffness() const;
    /// true for a spring on the MTU's line of action (ρ = 1): its moment is exactly r·F_EXO, and
    /// the free ankle of §8 takes it as −r·(F_SEE + F_EXO) (forward/StrideSignals.h)
    bool actsOnTheMtuLine() const { return isSpring() && spring_.leverRatio == 1; }

  private:
    Engagement engagement_ = Engagement::Ratchet;
    SpringDevice spring_;
    double thetaOn_ = 0, angleSlack_ = 0;
    PoweredProfile powered_;
};

/// `device` at one instant: ratchet springs take `clutchEngaged` and `clutchSlackLength` L_EXO0
/// [m] (the clutch's state), angle springs `angle` θ [rad], the powered profile `percent` (of the
/// stride [%]); all take L_MTU `mtuLength` [m], r `momentArm` [m] (> 0) and V_MTU `mtuVelocity`
/// [m/s] = r·θ̇. The formulas are the file comment's, per sample (P = −F·ρ·V_MTU for springs,
/// −τ·V_MTU/r for the powered profile).
ExoOutput calcExoOutput(const ExoDevice& device, bool clutchEngaged, double clutchSlackLength,
                        double angle, double percent, double mtuLength, double momentArm,
                        double mtuVelocity);

/// The energy a spring `device` stores at one instant [J]: springEnergy(law, ρ·(L_MTU − L_EXO0))
/// while engaged (the arguments as calcExoOutput's), else 0; 0 for the powered profile (a motor
/// stores none). Its rate is the power the spring absorbs, −P_EXO, wherever the stretch changes
/// continuously (L_EXO0 is fixed while engaged).
double calcExoEnergy(const ExoDevice& device, bool clutchEngaged, double clutchSlackLength,
                     double angle, double mtuLength);

}  // namespace exotendon
