#pragma once
/// @file
/// The design space of §11 as the design map sees it: device families, the named design
/// parameters (in the units a user writes them), one design as a point, the dimensions of a map,
/// the constraints, and the whole problem (DesignSpec). docs/design.md documents the names.
///
/// Parameters (name, unit as written, families):
///   k          K / K_SEE [-]             linear, bilinear (K₁), progressive, angle
///   k2         K₂ / K_SEE [-]            bilinear
///   knee       x₁ [mm]                   bilinear
///   xref       x_ref [mm]                progressive
///   scale      table forces × [-]        table
///   lever      ρ [-]                     every spring
///   engage     [% stride] or [deg]       ratchet springs (linear, bilinear, progressive, table)
///   disengage  [% stride] or [deg]       ratchet springs
///   theta_on   θ_on [deg]                angle
///   onset, peak, release [% stride]      powered
///   torque     τ_peak [N·m]              powered
/// A registered spring law (registerSpringLaw, core/ExoDevice.h) names the law parameters it uses
/// among k, k2, knee, xref and scale in its row and takes their units, ranges and defaults.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/Compensation.h"
#include "exotendon/core/ExoDevice.h"
#include "exotendon/core/Metabolics.h"
#include "exotendon/core/PassiveExcess.h"
#include "exotendon/core/Triceps.h"

namespace exotendon {

/// A device family of §11: the two axes of ExoDevice (core/ExoDevice.h), its engagement and,
/// for springs, its law. Named by the law for springs behind the ratchet clutch ("linear",
/// "bilinear", "progressive", "table" and any registered law: springLawTable()), "angle" for a
/// spring of any law engaged by the ankle angle without a clutch (the law given apart: `law` in
/// design files, --law), "powered".
struct DeviceFamily {
    Engagement engagement = Engagement::Ratchet;
    SpringLaw::Kind law = SpringLaw::Kind::Linear;  ///< springs (ignored by Powered)

    static DeviceFamily ratchet(SpringLaw::Kind law) { return {Engagement::Ratchet, law}; }
    static DeviceFamily angle(SpringLaw::Kind law) { return {Engagement::Angle, law}; }
    static DeviceFamily powered() { return {Engagement::Powered, SpringLaw::Kind::Linear}; }

    bool isSpring() const { return engagement != Engagement::Powered; }
    /// a spring with the table law (its knots are the spec's)
    bool usesTableLaw() const { return isSpring() && law == SpringLaw::Kind::Table; }
    /// whether its designs have the parameter k (K / K_SEE): a spring whose law has a stiffness
    bool hasStiffness() const;
};

/// The family's name (see DeviceFamily): the law's for the ratchet, "angle", "powered".
const char* toString(const DeviceFamily& family);
/// The family named `name` (the angle family with the linear law); throws InputError naming
/// `what` (e.g. "--family") otherwise.
DeviceFamily parseDeviceFamily(const std::string& name, const std::string& what);
/// Every family's name: the laws' (springLawTable()), then "angle or powered" ("linear, bilinear,
/// progressive, table, angle or powered"): for help texts and messages.
std::string deviceFamilyNames();

/// The design parameters, indexes into Design::values.
enum class DesignParam : std::size_t {
    K,
    K2,
    Knee,
    Xref,
    Scale,
    Lever,
    Engage,
    Disengage,
    ThetaOn,
    Onset,
    Peak,
    Release,
    Torque
};
inline constexpr std::size_t kDesignParamCount = 13;

/// Name as written in maps, design files and designs.csv (e.g. "knee").
const char* paramName(DesignParam p);
/// Unit as written (e.g. "mm"; "" for the dimensionless).
const char* paramUnit(DesignParam p);
/// The parameter named `name`; throws InputError naming `what` otherwise (listing the names).
DesignParam parseDesignParam(const std::string& name, const std::string& what);
/// The parameters a design of `family` uses, in output order: the law's (springs), the lever,
/// then the engagement's.
std::vector<DesignParam> paramsOf(const DeviceFamily& family);

/// One design: every parameter's value in its written unit (unused ones are ignored), and how
/// the ratchet's engage and disengage values are read.
struct Design {
    std::array<double, kDesignParamCount> values{};
    ClutchEventSpec::Kind engageKind = ClutchEventSpec::Kind::Automatic;     ///< % or deg
    ClutchEventSpec::Kind disengageKind = ClutchEventSpec::Kind::Automatic;  ///< % or deg

    double& operator[](DesignParam p) { return values[static_cast<std::size_t>(p)]; }
    double operator[](DesignParam p) const { return values[static_cast<std::size_t>(p)]; }
};

/// The default base design: k 0.5, k2 1, knee 10 mm, xref 10 mm, scale 1, lever 1,
/// engage and disengage automatic, theta_on 0 deg, onset 30 %, peak 50 %, release 60 %,
/// torque 30 N·m.
Design defaultDesign();

/// The spring law of a design of spring family `family`, in SI: its parameters from `design`'s
/// values (K = k·K_SEE with `tendonStiffness` K_SEE [N/m], lengths from mm; the table law `table`
/// (scale 1) with its forces and slopes times `scale`). Each law's design parameters, default map
/// and setter are its row of the table of laws (SpringLawRow, core/ExoDevice.h).
SpringLaw springLawOf(const DeviceFamily& family, const Design& design, double tendonStiffness,
                      const SpringLaw& table);
/// The map a family's design gets when none is given (e.g. k=0:0.05:1 for the linear law).
std::vector<std::string> defaultMapOf(const DeviceFamily& family);

/// One mapped dimension: a parameter and its grid values (written units, increasing).
struct MapDimension {
    DesignParam param = DesignParam::K;
    std::vector<double> values;
    /// engage/disengage only: Percent or Angle (the grid's unit, `%` or `deg`)
    ClutchEventSpec::Kind eventKind = ClutchEventSpec::Kind::Percent;
};

/// Parses `name=start:step:stop[unit]` or `name=v1,v2,...[unit]` (unit: `%` or `deg` for
/// engage/disengage, default %; the parameter's own unit, optional, for the others). Throws
/// InputError naming `what` (e.g. "--map") and saying what was expected.
MapDimension parseMapDimension(const std::string& text, const std::string& what);

/// Limits a design must meet (§11); NaN = no such constraint.
struct DesignConstraints {
    double maxExoTorque = std::numeric_limits<double>::quiet_NaN();       ///< peak m_EXO [N·m]
    double maxFascicleStrain = std::numeric_limits<double>::quiet_NaN();  ///< max L_CE/L_CE0 [-]
    /// peak passive-excess moment r·(F_MTU − demand) [N·m]
    double maxPassiveExcessMoment = std::numeric_limits<double>::quiet_NaN();
    bool noForceDeficit = false;  ///< no sample with a force deficit
};

/// The names of the constraint margins, in output order: "exo_torque_margin_Nm",
/// "strain_margin", "passive_excess_margin_Nm", "force_deficit_margin_N" (only those set).
std::vector<std::string> constraintNames(const DesignConstraints& c);

/// The whole design problem.
struct DesignSpec {
    DeviceFamily family;  ///< engagement × spring law (the linear spring behind the ratchet)
    /// the table law: knots, stretch [m] and force [N] (scaled by `scale`)
    std::vector<double> tableStretch, tableForce;
    Design base = defaultDesign();         ///< values of the parameters not mapped
    std::vector<MapDimension> dimensions;  ///< the map: 0 … 3 dimensions
    DesignConstraints constraints;
    bool optimise = false;
    int maxEvaluations = 200;  ///< optimiser budget
    /// the best linear auto-clutch spring is searched over these K / K_SEE (the comparison)
    std::vector<double> linearGrid;
    PassiveExcessPolicy passiveExcess = PassiveExcessPolicy::Deviate;
    /// [rad], of the automatic clutch: the program's and the sweep's 1° (units::kDefaultProminence,
    /// which kDefaults.prominenceDeg also reads)
    double prominenceThreshold = units::kDefaultProminence;
    double speed = 0;  ///< [m/s], 0 = unknown
    /// §12: the metabolic model that drives W_total (and the optimum), the price of the
    /// compensation (`muscle` needs the model's dorsiflexor), the plantarflexors' share of
    /// whole-body cost [-]
    MetabolicModel metabolics = MetabolicModel::MinettiAlexander;
    Compensation compensation = Compensation::Constant;
    double pfShare = kDefaultPfShare;
    double deviceMass = 0;  ///< §13.4: the device's mass per leg [kg], 0 = not worn
    /// §13.2, §13.3: the lumped unit (default) or soleus + gastrocnemius with the knee's price
    /// and the knee series of every stride (checkTricepsChoice); with split each design's
    /// per-stride summary is the split's (inverse/TricepsSplit.h)
    TricepsChoice triceps;
    /// figures only: designs.csv columns to draw a heat map of each over the first two mapped
    /// dimensions (checked against designs.csv's columns by output/DesignOutput.h)
    std::vector<std::string> heatmaps;
};

/// Checks `spec` (family parameters, dimensions used by the family, no dimension twice, at most 3,
/// values in range, table knots) and throws InputError naming `where` (the design file or
/// "options") and the field at fault.
void validate(const DesignSpec& spec, const std::string& where);

/// Checks one design's values for `spec`'s family (k ≥ 0, knee > 0, lever > 0,
/// 0 ≤ engage % < 100, onset < peak < release ≤ 100, torque ≥ 0, …); returns "" if valid, else
/// what is wrong (naming the parameter).
std::string checkDesign(const DesignSpec& spec, const Design& d);

/// Every design of the map (the cartesian product of the dimensions over `spec.base`, the last
/// dimension varying fastest); one design (the base) when nothing is mapped.
std::vector<Design> mapDesigns(const DesignSpec& spec);
/// How many designs mapDesigns(spec) gives (the product of the dimensions' sizes; saturates at
/// the largest std::uint64_t), without making them.
std::uint64_t countDesigns(const DesignSpec& spec);

}  // namespace exotendon
