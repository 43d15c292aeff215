#pragma once
/// @file
/// Forward simulation of strides (§8) and their energetics (§7).
///
/// simulateStrides() integrates the fast ForwardModel with CvodeIntegrator over N strides in a
/// row (a periodic stride repeats; the clutch re-arms at every heel strike; each simulated stride
/// starts from the previous one's end state) and fills one StrideSeries per simulated stride on
/// the stride's own sample grid (shifted by k·T), from the integrator's interpolated state:
/// lengths, forces and the element velocities come from the model (V_MTU = r·θ̇ from the path,
/// V_CE from the contraction dynamics, V_SEE = V_MTU − V_CE), not from differences.
/// runForward() does that for every stride of a trial and every stiffness of a grid (K_EXO = 0
/// always included: it gives the compensation cost C and the normalisation) and summarises each
/// simulated stride with summarizeStride() (energetics/StrideSummary.h).
///
/// In the forward StrideSeries: m_PF_mtu = r·F_SEE (the muscle's moment as simulated), the demand
/// max(0, m_PF_total − m_EXO) with m_PF_total and the baseline dorsiflexor moment the data's, and
/// the deviations of §6.4 classified as in the inverse replay: passive excess F_SEE − demand where
/// the simulated F_PE exceeds the demand (core/PassiveExcess.h), force deficit demand − F_SEE where
/// the muscle is fully active (a = 1) and still short of the demand. m_DF_mtu = the exo's excess
/// max(0, m_EXO − m_PF_total), plus r·(passive excess) under PassiveExcessPolicy::Compensate; so
/// prescribed kinematics driven by the inverse replay's activation books the same quantities as
/// the replay (§8, consistency).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exotendon/core/ActivationDynamics.h"
#include "exotendon/core/Clutch.h"
#include "exotendon/core/ContractionDynamics.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/StrideSeries.h"
#include "exotendon/core/Triceps.h"
#include "exotendon/core/Units.h"
#include "exotendon/energetics/StrideSummary.h"
#include "exotendon/energetics/SweepStatistics.h"
#include "exotendon/forward/CvodeIntegrator.h"
#include "exotendon/forward/ForwardModel.h"
#include "exotendon/forward/PathTable.h"
#include "exotendon/inverse/TricepsReplay.h"

namespace exotendon {

class AnkleModel;

/// What integrates the forward model.
enum class ForwardEngine {
    Fast,    ///< ForwardModel: the core functions on the path tabulated from Simbody (default)
    Simbody  ///< SimbodyForwardModel: the Simbody system with MuscleForce and ClutchSpringForce,
             ///< realized in every right-hand side (slower; the same equations)
};

/// The triceps surae of a forward run (§13.2): the lumped unit (the default), or also the soleus
/// and the gastrocnemius simulated beside it (simulateTriceps).
struct ForwardTriceps {
    bool split = false;      ///< `--triceps split`
    TricepsParams params{};  ///< both units (split only; io/TricepsFile.h)
    /// per stride of runForward, knee flexion θ_K [rad] per sample (split only)
    std::vector<std::vector<double>> kneeAngle;
};

struct ForwardOptions {
    ForwardMode mode = ForwardMode::Prescribed;
    ForwardEngine engine = ForwardEngine::Fast;
    CvodeOptions integrator;
    ContractionOptions contraction;
    ActivationTimeConstants activationTimeConstants;
    ClutchOptions clutch;  ///< §5 (prominence 1°, 30 %: ClutchOptions' defaults)
    int strideCount = 1;   ///< strides in a row (> 1 needs a periodic stride)
    PassiveExcessPolicy passiveExcess = PassiveExcessPolicy::Deviate;  ///< §6.4, §8
    ForwardTriceps triceps{};  ///< §13.2 (split: prescribed on either engine, free on the fast)
};

/// One forward run of one input stride at one stiffness.
struct ForwardRun {
    std::vector<StrideSeries> strides;      ///< per simulated stride
    IntegratorStats stats;                  ///< over the whole run
    std::vector<IntegratorEvent> events;    ///< every event acted on
    std::vector<double> maxAngleDeviation;  ///< per simulated stride: max |θ − θ_data| [rad]
    std::vector<double> maxAngleDeviationTime;  ///< per simulated stride: where it is [s]
    std::vector<double> rmsAngleDeviation;      ///< per simulated stride [rad]
};

/// Simulates `options.strideCount` strides of `stride` at K_EXO = `exoStiffness` [N/m] with the
/// neural input `neural`, starting from fascicle length `initialFascicleLength` [m] and (with an
/// excitation input) activation `initialActivation` [-]. `clutch` is the clutch timing of the
/// data (calcClutchTiming), `footInertia` the foot's inertia about the ankle [kg·m²].
/// `signals`: the stride's splines, StrideSignals(stride), when the caller holds them (runForward
/// over a stiffness grid, the calibration's evaluations); built here when null.
ForwardRun simulateStrides(const MuscleParams& muscle, std::shared_ptr<const PathTable> path,
                           const Stride& stride, const ClutchTiming& clutch, double footInertia,
                           const NeuralSignal& neural, double exoStiffness,
                           double initialFascicleLength, double initialActivation,
                           const ForwardOptions& options,
                           std::shared_ptr<const StrideSignals> signals = nullptr);

/// What a fit of the muscle to walking reads of a forward stride (§9), per output sample.
struct MuscleTrack {
    std::vector<double> time;              ///< t [s], the stride's sample times
    std::vector<double> activation;        ///< a [-]
    std::vector<double> fascicleLength;    ///< L_CE [m]
    std::vector<double> fascicleVelocity;  ///< V_CE [m/s], lengthening positive
    std::vector<double> pfMomentMtu;       ///< r·F_SEE [N·m]
};

/// One stride of simulateStrides() at K_EXO = 0 under prescribed kinematics
/// (options.mode and options.strideCount are taken as Prescribed and 1) recorded as the muscle's
/// track only: the same integration and the same values as that run's StrideSeries, without
/// computing the exo, the ankle moments and the other series at the outputs (the calibration's
/// evaluations, calibrate/CalibrationProblem.h).
MuscleTrack simulateMuscleTrack(const MuscleParams& muscle, std::shared_ptr<const PathTable> path,
                                const Stride& stride, const ClutchTiming& clutch,
                                double footInertia, const NeuralSignal& neural,
                                double initialFascicleLength, double initialActivation,
                                const ForwardOptions& options,
                                std::shared_ptr<const StrideSignals> signals = nullptr);

/// The same with any device of §11 (core/ExoDevice.h; simulateStrides is this with
/// ExoDevice::linearSpring(K_EXO), bit for bit), on the fast engine: a ratchet spring takes the
/// clutch events of `clutch` and options.clutch (turning points, or events placed by stride
/// percentage or ankle angle: core/ClutchEvents.h), the powered profile its torque at the stride
/// percentage since the last heel strike; in free mode the foot (inertia `footInertia` [kg·m²])
/// answers to the device's moment m_EXO. Its StrideSeries carry the device's F_EXO, m_EXO and
/// P_EXO, and exoStiffness = ExoDevice::linearStiffness().
ForwardRun simulateStridesWithDevice(const MuscleParams& muscle,
                                     std::shared_ptr<const PathTable> path, const Stride& stride,
                                     const ClutchTiming& clutch, double footInertia,
                                     const NeuralSignal& neural, const ExoDevice& device,
                                     double initialFascicleLength, double initialActivation,
                                     const ForwardOptions& options);

/// The same on the Simbody system of record (ClutchSpringForce with the device).
ForwardRun simulateStridesSimbodyWithDevice(const ModelParams& params, const Stride& stride,
                                            const ClutchTiming& clutch, const NeuralSignal& neural,
                                            const ExoDevice& device, double initialFascicleLength,
                                            double initialActivation,
                                            const ForwardOptions& options);

/// The same with the Simbody system of record (ForwardEngine::Simbody): its own AnkleModel from
/// `params`, the foot inertia of its body, CVODE realizing Simbody in every right-hand side
/// (simulateStridesSimbodyWithDevice with ExoDevice::linearSpring(K_EXO)).
ForwardRun simulateStridesSimbody(const ModelParams& params, const Stride& stride,
                                  const ClutchTiming& clutch, const NeuralSignal& neural,
                                  double exoStiffness, double initialFascicleLength,
                                  double initialActivation, const ForwardOptions& options);

/// The StrideSeries of a list of samples (one simulated stride).
StrideSeries makeStrideSeries(const std::vector<ForwardSample>& samples, const MuscleParams& muscle,
                              bool periodic, double period, double exoStiffness,
                              PassiveExcessPolicy policy);

/// Both units of the split triceps at one stiffness, each a ForwardRun of its own.
struct TricepsForwardRun {
    ForwardRun soleus;
    ForwardRun gastrocnemius;
};

/// The soleus and the gastrocnemius of `triceps` (§13.2) simulated under prescribed kinematics
/// (options.mode must be Prescribed), each driven by its own activation from the split inverse
/// replay `inverse` (replayTriceps of `stride` at a stiffness) and integrating its own
/// contraction dynamics (§8): the soleus on `soleusPath` (its Simbody path tabulated, as the
/// lumped unit's), the gastrocnemius on its path over the ankle angle and the knee flexion
/// `kneeFlexion` [rad] (UnitPath). A unit's demand is its equal-stress share of the inverse
/// (pfMomentTotal of its series: the exo acts on the lumped unit's line, §13.2, and does not
/// enter a unit's prescribed contraction); each starts at its inverse's first fascicle length.
/// Throws SettingError (`triceps`) in free mode (simulateTricepsFree).
TricepsForwardRun simulateTriceps(const TricepsParams& triceps,
                                  std::shared_ptr<const PathTable> soleusPath, const Stride& stride,
                                  const std::vector<double>& kneeFlexion,
                                  const ClutchTiming& clutch, const TricepsSeries& inverse,
                                  const ForwardOptions& options);

/// The same on the Simbody engine (ForwardEngine::Simbody): each unit its own Simbody system of
/// `params` (body, clutch) with the soleus's straight path in place of the lumped unit's
/// (forward/SimbodyForwardModel.h), its MuscleForce and a ClutchSpringForce at K_EXO = 0 (as the
/// fast engine's units carry it), θ_A prescribed by a Motion on the foot's pin; the
/// gastrocnemius's system adds the thigh on its knee pin with θ_K prescribed by a Motion from the
/// spline through `kneeFlexion` (the same spline as UnitPath's), both elements on its path through
/// the thigh's and the foot's stations (model/TricepsSkeleton.h). CVODE integrates each unit's
/// contraction state through SimbodyOdeSystem. The same equations as simulateTriceps; throws
/// SettingError (`triceps`) in free mode.
TricepsForwardRun simulateTricepsSimbody(const ModelParams& params, const TricepsParams& triceps,
                                         const Stride& stride,
                                         const std::vector<double>& kneeFlexion,
                                         const ClutchTiming& clutch, const TricepsSeries& inverse,
                                         const ForwardOptions& options);

/// The same on the free foot (§8 mode b; forward/TricepsForwardModel.h): both units pull on the
/// foot through their own ankle moment arms, the knee prescribed, the exo K_EXO = `exoStiffness`
/// [N/m] on the lumped unit's line `exoLine` (§13.2) with the clutch of `clutch` and
/// options.clutch, M_DF and M_ext the lumped free mode's (forward/StrideSignals.h) with the
/// stride's m_PF and the foot's inertia `footInertia` [kg·m²]. Each unit's run holds its series
/// (its share of the demand as under prescribed kinematics, no exo on its line) and the run's
/// statistics, events and the foot's angle deviations (one integration). `signals` as
/// simulateStrides'.
TricepsForwardRun simulateTricepsFree(const TricepsParams& triceps,
                                      std::shared_ptr<const PathTable> soleusPath,
                                      std::shared_ptr<const PathTable> exoLine,
                                      const Stride& stride, const std::vector<double>& kneeFlexion,
                                      const ClutchTiming& clutch, const TricepsSeries& inverse,
                                      double footInertia, double exoStiffness,
                                      const ForwardOptions& options,
                                      std::shared_ptr<const StrideSignals> signals = nullptr);

/// The soleus's path of `triceps` tabulated from the Simbody skeleton of `params` (its rest
/// length and muscle in place of the lumped unit's, as calcSoleusGeometry).
std::shared_ptr<const PathTable> makeSoleusPathTable(const ModelParams& params,
                                                     const TricepsParams& triceps);

/// Where the neural input comes from.
struct ActivationSource {
    enum class Kind {
        Inverse,       ///< the inverse replay's activation at K = inverseKFraction·K_SEE
        InverseSameK,  ///< the inverse replay's activation at the simulated stiffness
        Signal         ///< a given activation or excitation signal (e.g. from a file)
    };
    Kind kind = Kind::Inverse;
    double inverseKFraction = 0;  ///< K / K_SEE [-] for Kind::Inverse
    NeuralSignal signal;          ///< for Kind::Signal
};

/// One input stride at one stiffness.
struct ForwardCondition {
    double kFraction = 0;
    ForwardRun run;
    std::vector<StrideSummary> summaries;  ///< per simulated stride
    /// options.triceps.split only: both units' runs, and their summaries per simulated stride
    /// (summarizeStride of each unit's series with its muscle, as summarizeTriceps)
    TricepsForwardRun triceps;
    std::vector<StrideSummary> soleusSummaries, gastrocnemiusSummaries;
};

struct ForwardStrideResult {
    Stride stride;
    ClutchTiming clutch;
    double meanMomentArm = 0;                  ///< r̄ of the data's angles [m]
    std::vector<double> compensationCost;      ///< C per simulated stride [J/(N·m·s)]
    std::vector<ForwardCondition> conditions;  ///< per stiffness
};

struct ForwardResult {
    ForwardMode mode = ForwardMode::Prescribed;
    PassiveExcessPolicy passiveExcess = PassiveExcessPolicy::Deviate;
    std::vector<double> kFractions;  ///< sorted, starts with 0
    double tendonStiffness = 0;      ///< K_SEE [N/m]
    std::vector<ForwardStrideResult> strides;
    std::vector<SummaryStatistics> statistics;  ///< per stiffness, over all simulated strides
    std::vector<StrideSummary> normalized;      ///< per stiffness, mean / mean at K_EXO = 0
    SweetSpot sweetSpot;
    double meanMomentArm = 0;
    Warnings warnings;
    /// forward simulations run: one per stride and stiffness (K_EXO = 0 included)
    std::size_t simulations = 0;
};

/// Called after every condition: (strides done, strides total, a line of text).
using ForwardProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

/// Forward simulations of every stride at every stiffness fraction of `kFractions`. With
/// options.triceps.split, also the split triceps at every condition (simulateTriceps, or
/// simulateTricepsSimbody on the Simbody engine, driven by the split replay of the lumped drive's
/// demand; in free mode on a free foot of its own, simulateTricepsFree on the fast engine, beside
/// the lumped unit's); it needs the fast engine in free mode, an inverse activation source and
/// one knee series per stride (SettingError `triceps` otherwise).
ForwardResult runForward(const AnkleModel& model, const ModelParams& params,
                         const std::vector<Stride>& strides, const std::vector<double>& kFractions,
                         const ActivationSource& source, const ForwardOptions& options,
                         double speed, const ForwardProgress& progress = {});

/// One condition's forward run, without the summaries (runForward's summaries price every
/// condition against the simulated K_EXO = 0; this runs one simulation only).
struct ForwardConditionRun {
    double kFraction = 0;      ///< K_EXO / K_SEE [-]
    ForwardRun run;            ///< the time series and integrator statistics
    ClutchTiming clutch;       ///< of the data (calcClutchTiming)
    double meanMomentArm = 0;  ///< r̄ [m]
    Warnings warnings;         ///< of preparing the stride
};

/// `stride` simulated forward at K_EXO = kFraction·K_SEE (kFraction finite, ≥ 0) driven by
/// `source`: one simulation, whose run is runForward's at that stiffness, bit for bit (the
/// activation of an inverse source comes from the inverse replay, never from a forward run).
ForwardConditionRun runForwardCondition(const AnkleModel& model, const ModelParams& params,
                                        const Stride& stride, double kFraction,
                                        const ActivationSource& source,
                                        const ForwardOptions& options);

}  // namespace exotendon
