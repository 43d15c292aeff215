#pragma once
/// @file
/// The triceps surae as soleus + gastrocnemius (§13.2) and the knee's compensation (§13.3):
/// pure geometry in the sagittal plane, the equal-stress sharing of the ankle demand and the
/// decomposition of the knee moment. Parameters: models/triceps_rajagopal2016.json
/// (io/TricepsFile.h), documented in docs/model.md §13.
///
/// Frame: the shank's, x anterior, y up, z lateral (right leg), origin at the ankle centre; the
/// knee centre lies on the shank axis at (0, H_K). Ankle angle θ_A dorsiflexion-positive turns
/// the foot about +z (§3); knee flexion θ_K, flexion-positive (OpenSim's `knee_angle_r`), turns
/// the thigh about +z relative to the shank (flexion takes the hip backward). The common
/// calcaneal insertion (the Achilles tendon's) is the lumped unit's, d posterior of the ankle at
/// the joint's height: Q(θ_A) = (−d·cos θ_A, −d·sin θ_A).
///
/// Soleus: uniarticular, the lumped unit's straight path (§3) with its own rest length:
/// L_SOL(θ_A)² = h² + d² + 2·h·d·sin θ_A (closedFormLength of model/Geometry.h).
/// Gastrocnemius: from an origin P on the thigh, around the femoral condyles (a circle of centre
/// C and radius R fixed on the thigh) on their posterior side, to Q. Where the straight segment
/// PQ cuts the circle the path is tangent–arc–tangent (the string travels counter-clockwise
/// from P's tangent point to Q's), else straight:
///     L = √(|P−C|² − R²) + R·Δφ + √(|Q−C|² − R²),
///     Δφ = (β_Q − acos(R/|Q−C|)) − (β_P + acos(R/|P−C|))  (mod 2π),  β_X = atan2(X − C).
/// Its moment arms (envelope theorem: the gradient of L in an end point is the unit tangent ê
/// of the path there, ê pointing into that end): plantarflexion r_A = ∂L/∂θ_A =
/// ê_Q·(ẑ × (Q − A)), knee flexion r_K = −∂L/∂θ_K = ê_Q·(ẑ × (Q − K)) (flexion shortens it:
/// r_K > 0; moving Q about K by −dθ_K is moving the thigh by +dθ_K). These are −∂L/∂θ of §13.2
/// in each joint's moment convention (plantarflexion, knee flexion positive).

#include <string>
#include <vector>

#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"

namespace exotendon {

/// A point of the sagittal plane [m].
struct Point2 {
    double x;  ///< anterior [m]
    double y;  ///< up [m]
};

/// The gastrocnemius's path (see the file comment). Thigh points are relative to the knee
/// centre, in the thigh frame with the knee extended (θ_K = 0: the thigh frame is the shank's).
struct GastrocnemiusPath {
    double kneeHeight;          ///< H_K: knee centre above the ankle centre [m]
    Point2 origin;              ///< P on the thigh, relative to the knee centre [m]
    Point2 wrapCentre;          ///< C of the condyle circle, relative to the knee centre [m]
    double wrapRadius;          ///< R > 0 [m]
    double insertionPosterior;  ///< d: the calcaneal insertion posterior of the ankle [m]
};

/// A lumped uniarticular knee muscle of §13.3 (the knee flexor or the knee extensor): a Hill unit
/// of §4 on a knee-only path of constant moment arm r, L(θ_K) = L_ext − r·θ_K for the flexor
/// (flexion shortens it) and L_ext + r·θ_K for the extensor (kneeMuscleLength).
struct KneeMuscleParams {
    MuscleParams muscle;
    double momentArm = 0;          ///< r > 0, in the unit's own sense (flexion or extension) [m]
    double lengthAtExtension = 0;  ///< L_ext, the path's length at θ_K = 0 [m]
    double pennation = 0;          ///< at L_CE0, as the source states it [rad]; not modelled
};

/// Both units of §13.2, each a lumped Hill unit of §4 (curves: the lumped unit's), and the knee
/// muscles of §13.3 where the file gives them.
struct TricepsParams {
    MuscleParams soleus;
    GeometryParams soleusPath;  ///< rest length L_SOL0 at θ_A = 0, insertion d
    MuscleParams gastrocnemius;
    GastrocnemiusPath gastrocnemiusPath;
    double soleusPennation;         ///< at L_CE0, as the source states it [rad]; not modelled
    double gastrocnemiusPennation;  ///< at L_CE0, as the source states it [rad]; not modelled
    bool hasKneeMuscles = false;    ///< the file gives `knee_flexor` and `knee_extensor`
    KneeMuscleParams kneeFlexor;    ///< §13.3's lumped uniarticular knee flexor
    KneeMuscleParams kneeExtensor;  ///< §13.3's lumped knee extensor
    std::string name;               ///< e.g. "Rajagopal2016 triceps surae"
    std::string source;             ///< where the values come from (free text)
};

/// The gastrocnemius's path at one posture.
struct GastrocnemiusGeometry {
    double length;          ///< L_GAS [m]
    double ankleMomentArm;  ///< r_A = ∂L/∂θ_A [m]; > 0: its tension plantarflexes
    double kneeMomentArm;   ///< r_K = −∂L/∂θ_K [m]; > 0: its tension flexes the knee
    bool wrapped;           ///< the path touches the condyle circle
};

/// L_GAS, r_A, r_K at ankle angle θ_A and knee flexion θ_K [rad]. Throws SettingError
/// (`gastrocnemius.path`) if R ≤ 0 or an end point lies inside the circle.
GastrocnemiusGeometry gastrocnemiusGeometry(const GastrocnemiusPath& path, double ankleAngle,
                                            double kneeFlexion);

/// The same path through given points of the shank's frame (the ankle centre at the origin):
/// the origin P and the condyle circle's centre C (radius `radius`) where the thigh puts them,
/// the insertion Q where the foot puts it, the knee centre K (e.g. from the Simbody skeleton's
/// stations, model/TricepsSkeleton.h). gastrocnemiusGeometry() is this at its own points.
GastrocnemiusGeometry gastrocnemiusPathThrough(Point2 origin, Point2 centre, double radius,
                                               Point2 insertion, Point2 knee);

/// The gastrocnemius's path over a stride: one posture per sample.
struct GastrocnemiusSeries {
    std::vector<double> length;          ///< L_GAS [m]
    std::vector<double> ankleMomentArm;  ///< r_A [m]
    std::vector<double> kneeMomentArm;   ///< r_K [m]
};
/// gastrocnemiusGeometry() at every sample (ankle angle, knee flexion [rad]); throws
/// SettingError (`kneeAngle`) if the two series differ in length.
GastrocnemiusSeries gastrocnemiusSeries(const GastrocnemiusPath& path,
                                        const std::vector<double>& ankleAngle,
                                        const std::vector<double>& kneeFlexion);

/// Equal stress (§13.2): each unit's tendon force is s·F_max,i, the common factor fixed by the
/// plantarflexion demand m ≥ 0 in closed form, s = m/(F_max,SOL·r_SOL + F_max,GAS·r_A) [-]; so
/// F_SOL·r_SOL + F_GAS·r_A = m. Throws SettingError if the denominator is not positive.
struct TricepsShare {
    double stress;              ///< s = F_i/F_max,i [-]
    double soleusForce;         ///< F_SOL [N]
    double gastrocnemiusForce;  ///< F_GAS [N]
};
TricepsShare shareByEqualStress(double demandMoment, double soleusMaxForce, double soleusMomentArm,
                                double gastrocnemiusMaxForce, double gastrocnemiusMomentArm);

/// The knee muscles' demands beside the gastrocnemius (§13.3), flexion positive: with the net
/// knee moment m_K held, the other flexors supply max(0, m_K − m_K,GAS) and the extensors
/// max(0, m_K,GAS − m_K) [N·m].
struct KneeDemand {
    double flexors;    ///< [N·m] ≥ 0
    double extensors;  ///< [N·m] ≥ 0
};
KneeDemand decomposeKneeMoment(double netKneeMoment, double gastrocnemiusKneeMoment);

/// A knee muscle's path length at each knee flexion θ_K [rad]: L_ext − r·θ_K for the flexor
/// (`flexor` true), L_ext + r·θ_K for the extensor [m].
std::vector<double> kneeMuscleLength(const KneeMuscleParams& unit, bool flexor,
                                     const std::vector<double>& kneeFlexion);

/// `--knee-compensation`: none (the paper), constant (C of §7 per N·m·s of the knee muscles'
/// extra demand), muscle (the lumped knee flexor and extensor replayed on their demands, §13.3;
/// inverse/TricepsReplay.h).
enum class KneeCompensation { None, Constant, Muscle };
/// "none", "constant", "muscle"
const char* toString(KneeCompensation k);
/// "none", "constant" or "muscle"; otherwise a SettingError of `knee-compensation`.
KneeCompensation parseKneeCompensation(const std::string& name);

/// Constant pricing of §13.3 on a sampled stride (one value per sample of `time` [s], trapezoid
/// rule of §7, closed around the cycle when `periodic`): W_comp,knee =
/// C·∫[(D_F(K) − D_F(0)) + (D_E(K) − D_E(0))] dt [J], D the demands of decomposeKneeMoment at
/// stiffness K (the gastrocnemius's knee moment `withExo`) and at K_EXO = 0 (`withoutExo`), C of
/// §7 [J/(N·m·s)]. Its sign is the knee muscles': positive where they must supply more (the
/// gastrocnemius flexes less in a flexing phase), negative where they are spared (it flexes less
/// against the extensors). Throws SettingError (`kneeMoment`) if the series lengths differ.
double kneeCompensationConstant(const std::vector<double>& time,
                                const std::vector<double>& netKneeMoment,
                                const std::vector<double>& withoutExo,
                                const std::vector<double>& withExo, bool periodic, double period,
                                double costPerMomentTime);

/// The triceps choice of a run that sweeps or designs (§13.2, §13.3).
struct TricepsChoice {
    bool split = false;                              ///< false: the lumped unit (the paper)
    KneeCompensation knee = KneeCompensation::None;  ///< prices W_comp,knee (split only)
    TricepsParams params;                            ///< both units (split only)
    /// per stride of the run, one value per sample (split only): knee flexion θ_K [rad] and
    /// the net knee moment m_K [N·m], both flexion positive
    std::vector<std::vector<double>> kneeAngle, kneeMoment;
    /// where the knee series come from (for messages), per stride
    std::vector<std::string> kneeSource;
};

/// Refuses a choice that cannot work (SettingError naming the option): knee compensation
/// other than none with the lumped unit; split without one knee series per stride, or with a
/// series of another length than its stride.
void checkTricepsChoice(const TricepsChoice& choice, const std::vector<const Stride*>& strides);

}  // namespace exotendon
