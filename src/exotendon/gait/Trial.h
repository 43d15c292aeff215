#pragma once
/// @file
/// A walking trial: ankle angle and plantarflexion moment of one leg on one time base, read from
/// the motion files users have (§1, §10).
///
/// Units and signs are never guessed: an OpenSim file's `inDegrees=yes` converts the *angle*
/// column from degrees (never a moment, force or translation: a moment file that carries the flag
/// is read as written, with a warning); a CSV angle column is in radians unless its name ends in
/// `_deg`. An angle column whose magnitude exceeds 90° when read as radians is refused (it is
/// almost surely in degrees), and so is one claimed in degrees whose whole range is below 2°
/// (almost surely radians). Moments from OpenSim inverse dynamics are
/// dorsiflexion-positive; m_PF = −(file value).

#include <string>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/gait/StrideKnee.h"

namespace exotendon {

struct Table;

struct Trial {
    std::vector<double> time;        ///< [s], strictly increasing
    std::vector<double> angle;       ///< θ [rad], dorsiflexion positive
    std::vector<double> pfMoment;    ///< m_PF [N·m], plantarflexion positive
    std::string source;              ///< file names and columns used
    std::string timeFile;            ///< the file whose time base the trial has (kinematics)
    std::vector<std::size_t> lines;  ///< line of each sample in timeFile (1-based; may be empty)
    Warnings warnings;
    /// §13.2: the knee flexion θ_K [rad] (`knee_angle_<side>`, OpenSim's Rajagopal2016 sign:
    /// flexion positive; degrees converted by the file's inDegrees) and the net knee moment m_K
    /// [N·m] (`knee_angle_<side>_moment`, the generalized force in the coordinate's direction:
    /// flexion positive), both negated with TrialColumns::kneeSign Negative, one per sample;
    /// empty when either file lacks its column or the angle does not read flexion positive
    /// (kneeSignMismatch)
    std::vector<double> kneeAngle, kneeMoment;
    /// why the knee series are empty: the file and the column it lacks (empty when present)
    std::string kneeMissing;
};

/// Which columns to take. Empty names mean the defaults for `side`: `ankle_angle_<side>` and
/// `ankle_angle_<side>_moment` (OpenSim names; full-path labels such as
/// `/jointset/ankle_r/ankle_angle_r/value` match too).
struct TrialColumns {
    char side = 'r';           ///< 'r' or 'l'
    std::string angleColumn;   ///< overrides the angle column name
    std::string momentColumn;  ///< overrides the moment column name
    /// how the knee columns are signed (§13.2): Negative negates the knee angle and moment
    KneeFlexionSign kneeSign = KneeFlexionSign::Positive;
};

/// The smallest range [deg] an ankle angle column claimed in degrees may span over a whole file:
/// less is radians labelled as degrees (a walking ankle moves through 20–30°; Trial.cpp).
inline constexpr double kMinAnkleRangeDeg = 2.0;

/// Angle column `name` of `table` in radians (§1: converted only where the file says
/// degrees). Throws InputError naming the file and column when radians are claimed but the
/// values exceed 90°, or degrees are claimed but the whole column spans less than
/// kMinAnkleRangeDeg (radians labelled as degrees).
std::vector<double> angleInRadians(const Table& table, const std::string& name);

/// Throws InputError naming `file` and `column` if the plantarflexion moment m_PF [N·m] (`time`
/// [s] beside it) is dorsiflexing where it is largest in magnitude: walking's ankle moment peaks
/// in plantarflexion at push-off (≈ 1.5 N·m/kg), its dorsiflexion moment after heel strike is a
/// fraction of that, so a negative peak is a flipped sign (§1; signs are never guessed).
/// `openSimSign`: the file holds OpenSim's dorsiflexion-positive moment (m_PF = −value), else
/// m_PF as written (a stride CSV's pf_moment).
void checkPlantarflexionSign(const std::vector<double>& time, const std::vector<double>& pfMoment,
                             const std::string& file, const std::string& column, bool openSimSign);

/// The range [N·m/kg] the peak plantarflexion moment per body mass of walking data may lie in:
/// walking's peaks near 1.5 N·m/kg (checkPlantarflexionSign), so a peak below 0.2 is far below
/// any walking (a moment already normalised to body mass lies near 1.5/m ≈ 0.02 for m = 70 kg),
/// and one above 5 far above it (a factor of 10 too large lies near 15). The bounds are this
/// program's choice, a factor ≈ 7 below and ≈ 3 above the typical peak, not published values.
inline constexpr double kMinPeakMomentPerKg = 0.2, kMaxPeakMomentPerKg = 5.0;
/// walking's typical peak [N·m/kg] (checkPlantarflexionSign), against which a slip is sized
inline constexpr double kTypicalPeakMomentPerKg = 1.5;

/// Throws InputError naming `file` and `column` if the largest plantarflexion moment of
/// `pfMoment` [N·m] (`time` [s] beside it) per `bodyMass` [kg] lies outside
/// [kMinPeakMomentPerKg, kMaxPeakMomentPerKg], naming the likely slip (a moment in N·m/kg, or
/// values ten or more times too large). `massSource` says where the mass comes from. A stride
/// with no plantarflexion moment at all (peak ≤ 0) passes: the sweep reports it as such.
void checkMomentPerBodyMass(const std::vector<double>& time, const std::vector<double>& pfMoment,
                            double bodyMass, const std::string& massSource, const std::string& file,
                            const std::string& column);

/// Reads kinematics (IK .mot/.sto or CSV) and moments (ID .sto, OpenSim sign) and puts them on the
/// kinematics time base over the window both cover (cubic interpolation of the moment when the
/// time bases differ, with a note in `warnings`). Both files' time steps are checked
/// (checkTimeSteps: no duplicated or jittered frame), and the moment's sign over the window
/// (checkPlantarflexionSign). The knee's series when both files have them (Trial::kneeAngle):
/// a knee angle that reaches its largest magnitude below −20° is refused (flexion negative, as
/// gait2392's `knee_angle_r`; this program reads Rajagopal2016's flexion-positive one).
Trial loadTrial(const std::string& kinematicsPath, const std::string& momentsPath,
                const TrialColumns& columns);

}  // namespace exotendon
