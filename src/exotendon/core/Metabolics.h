#pragma once
/// @file
/// Metabolic power of one lumped muscle (§7, §12): models as small pure functions of one
/// sample's muscle state, each a row of one table (metabolicModelTable: name, column stem, power
/// function, section) from which every per-model column, choice list and help text is made;
/// three are built in, more can be registered (registerMetabolicModel, docs/extending.md).
/// Velocities lengthening-positive, V = 0 counts as shortening, powers [W] positive when the muscle
/// spends energy. Basal rate: off (it belongs to the whole body).
///
/// - `minetti-alexander` (§7, the default; Sawicki & Khan eqs. 8-10): metabolicPower() of
///   core/Muscle.h, P = a·F_max·V_max·f_met(−V_CE/V_max).
/// - `umberger2010` (Umberger et al. 2003, J Biomech 36:1755, with the changes of Umberger 2010,
///   J R Soc Interface 7:1329), as OpenSim 4.6's Umberger2010MuscleMetabolicsProbe computes it
///   with its default settings (UmbergerOptions).
/// - `bhargava2004` (Bhargava, Pandy & Anderson 2004, J Biomech 37:81), as OpenSim 4.6's
///   Bhargava2004MuscleMetabolicsProbe computes it with its default settings (BhargavaOptions).
///
/// Muscle mass (both OpenSim models): m = F_max/σ·ρ·L_CE0 [kg].

#include <cstddef>
#include <string>
#include <vector>

#include "exotendon/core/ModelParams.h"

namespace exotendon {

/// A metabolic model, by its place in the table of models (metabolicModelTable()).
class MetabolicModel {
  public:
    constexpr explicit MetabolicModel(std::size_t index) : index_(index) {}
    /// its row in metabolicModelTable()
    constexpr std::size_t index() const { return index_; }
    friend constexpr bool operator==(MetabolicModel a, MetabolicModel b) {
        return a.index_ == b.index_;
    }
    friend constexpr bool operator!=(MetabolicModel a, MetabolicModel b) { return !(a == b); }
    static const MetabolicModel MinettiAlexander, Umberger2010, Bhargava2004;  ///< built in

  private:
    std::size_t index_;
};
inline constexpr MetabolicModel MetabolicModel::MinettiAlexander{0};
inline constexpr MetabolicModel MetabolicModel::Umberger2010{1};
inline constexpr MetabolicModel MetabolicModel::Bhargava2004{2};

/// At most this many models (built in and registered): per-model results are fixed arrays, so
/// that the replay's loops do not allocate.
inline constexpr std::size_t kMaxMetabolicModels = 8;

struct MetabolicSample;
/// Metabolic power [W] of one muscle at one sample, positive when the muscle spends energy.
using MetabolicPowerFunction = double (*)(const MuscleParams& muscle, const MetabolicSample& x);

/// One metabolic model: the row every per-model column, choice list and help text is made from.
struct MetabolicModelRow {
    std::string name;              ///< as options and files take it, e.g. "umberger2010"
    std::string columnStem;        ///< in column names (w_met_<stem>_J), e.g. "umberger2010"
    MetabolicPowerFunction power;  ///< its per-sample power
    std::string section;           ///< where it is documented, e.g. "docs/model.md §12"
};

/// Every model, in output order: the three built in (minetti-alexander, umberger2010,
/// bhargava2004), then those registered. Register before any sweep runs: the table is not
/// guarded against a registration during a run.
const std::vector<MetabolicModelRow>& metabolicModelTable();
/// Adds `row` to the table and returns its model. Throws SettingError (parameter
/// `metabolics`) for an empty or taken name or column stem, no power function, or a full table
/// (kMaxMetabolicModels).
MetabolicModel registerMetabolicModel(MetabolicModelRow row);
/// Every model of the table, in its order.
std::vector<MetabolicModel> metabolicModels();

/// The model's name ("minetti-alexander", …).
const std::string& metabolicModelName(MetabolicModel model);
/// The name as it appears in column names ("minetti_alexander", …).
const std::string& metabolicModelColumn(MetabolicModel model);
/// The names of every model, comma separated ("minetti-alexander, umberger2010, …"): for help
/// texts and messages.
std::string metabolicModelNames();
/// The model called `name` (as metabolicModelName gives it); otherwise a SettingError of the
/// parameter `metabolics` listing the names known.
MetabolicModel parseMetabolicModel(const std::string& name);

/// Muscle mass [kg]: m = F_max/σ·ρ·L_CE0 (0 if σ ≤ 0).
double muscleMass(const MuscleParams& muscle);

/// One sample of a muscle's state, as the energetics see it.
struct MetabolicSample {
    double excitation;        ///< u ∈ [0, 1] [-] (the inverse replay: u = a)
    double activation;        ///< a ∈ [0, 1] [-]
    double fascicleLength;    ///< L_CE [m]
    double fascicleVelocity;  ///< V_CE [m/s], lengthening positive
    double activeForce;       ///< active fibre force a·F_max·f_L·max(f_V, 0) [N]
    double passiveForce;      ///< F_PE [N]
    double forceLength;       ///< f_L(L_CE) [-]
};

/// Settings of the Umberger model; the defaults are OpenSim 4.6's probe defaults. All three
/// flags false is "Umberger 2010 as published" (there is no single "Uchida" switch).
struct UmbergerOptions {
    double aerobicFactor = 1.5;            ///< S: 1.5 for aerobic activity [-]
    bool recruitmentModel = true;          ///< Bhargava's slow-twitch recruitment (Uchida 2016)
    bool includeNegativeWork = true;       ///< W includes lengthening work; α_L = 4·α_S,ST
    bool forbidNegativeTotalPower = true;  ///< raise the shortening heat so that E ≥ 0
    bool minimumHeatRate = true;           ///< total heat ≥ 1 W/kg (Umberger 2003, p. 104)
};

/// Umberger 2010 metabolic power [W], per unit mass in W/kg then × m:
///   A = u if u > a, else (u + a)/2;
///   f = f_ST, or with the recruitment model u_ST = f_ST·sin(πu/2), u_FT = (1 − f_ST)(1 −
///       cos(πu/2)), f = u_ST/(u_ST + u_FT) (f = 1 at u = 0);
///   h_AM = 128·(1 − f) + 25;  AM = S·A^0.6·h_AM for L̃ ≤ 1, S·A^0.6·(0.4 + 0.6·f_L)·h_AM for
///       L̃ > 1  (L̃ = L_CE/L_CE0);
///   ṽ = V_CE/L_CE0 [L_CE0/s]; V_FT = V_max/L_CE0, V_ST = V_FT/2.5; α_FT = 153/V_FT,
///       α_ST = 100/V_ST;
///   ṽ ≤ 0: SH = S·A²·(min(−α_ST·ṽ, 100)·f − α_FT·ṽ·(1 − f));
///   ṽ > 0: SH = S·A·c_L·α_ST·ṽ, c_L = 4 with negative work, else 0.3;  SH ×= f_L if L̃ > 1;
///   W = −F_act·V_CE/m (F_act clamped ≥ 0; 0 when lengthening without negative work);
///   forbid negative: if AM + SH + W < 0, SH −= AM + SH + W;
///   then the floor: AM + SH ≥ 1 W/kg;   P = m·(AM + SH + W).
double umberger2010Power(const MuscleParams& muscle, const MetabolicSample& x,
                         const UmbergerOptions& options = {});

/// Settings of the Bhargava model; the defaults are OpenSim 4.6's probe defaults.
struct BhargavaOptions {
    double activationSlow = 40;    ///< activation heat constant, slow twitch [W/kg]
    double activationFast = 133;   ///< activation heat constant, fast twitch [W/kg]
    double maintenanceSlow = 74;   ///< maintenance heat constant, slow twitch [W/kg]
    double maintenanceFast = 111;  ///< maintenance heat constant, fast twitch [W/kg]
    bool includeNegativeWork = true;
    bool forbidNegativeTotalPower = true;
    bool minimumHeatRate = true;  ///< total heat ≥ 1 W/kg·m
};

/// The fibre-length dependence g(L̃) of Bhargava's maintenance heat [-]: piecewise linear
/// through (0, 0.5), (0.5, 0.5), (1, 1), (1.5, 0), (2, 0), constant beyond.
double bhargavaLengthDependence(double normalizedLength);

/// Bhargava 2004 metabolic power [W] (excitation u only in the activation and maintenance heats):
///   u_ST = f_ST·sin(πu/2), u_FT = (1 − f_ST)(1 − cos(πu/2));
///   A = m·(40·u_ST + 133·u_FT);  M = m·g(L̃)·(74·u_ST + 111·u_FT);
///   SH = −0.25·(F_act + F_PE)·V_CE for V_CE ≤ 0, 0 for V_CE > 0;
///   W = −F_act·V_CE (0 when lengthening without negative work);
///   forbid negative: if A + M + SH + W < 0, SH −= A + M + SH + W;
///   then the floor: A + M + SH ≥ 1 W/kg·m;   P = A + M + SH + W.
double bhargava2004Power(const MuscleParams& muscle, const MetabolicSample& x,
                         const BhargavaOptions& options = {});

/// minetti-alexander as a row's power function: metabolicPower() of core/Muscle.h at the
/// sample's a and V_CE [W].
double minettiAlexanderPower(const MuscleParams& muscle, const MetabolicSample& x);

/// Metabolic power [W] of `model` at sample `x` (its row's function).
double metabolicPowerOf(MetabolicModel model, const MuscleParams& muscle, const MetabolicSample& x);

}  // namespace exotendon
