#pragma once
/// @file
/// The façade's inputs: a Model (a model file or parameters) and the strides to analyse, read
/// from the files the program reads or built from arrays with the same checks (units and signs
/// are never guessed: §1, gait/Trial.h). Everything in SI units: angles in rad (dorsiflexion
/// positive), moments in N·m (plantarflexion positive), times in s.
///
/// Thread safety: every function here may be called from several threads at once; a Model is
/// immutable and may be shared between threads.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "exotendon/api/Defaults.h"
#include "exotendon/api/Warning.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/gait/Trial.h"

namespace exotendon {

class AnkleModel;

/// The muscle, tendon, body and device of one model file (§2-§5), with its Simbody skeleton
/// built once. Copies share the (immutable) model.
class Model {
  public:
    /// Reads and validates a model file (io/ModelFile.h); throws InputError or
    /// ParameterError naming the file and key.
    static Model fromFile(const std::string& path);
    /// The installed model `name` ("baseline" or "default_stride_calibrated"), found as the
    /// program finds it (io/Resources.h).
    static Model installed(const std::string& name);
    /// Validates `params` (ParameterError naming the key) and builds the model.
    static Model fromParameters(const ModelParams& params);

    const ModelParams& parameters() const { return *params_; }
    /// the path it was read from (empty for fromParameters)
    const std::string& file() const { return file_; }
    /// the Simbody skeleton, for the layers' own functions
    const AnkleModel& ankle() const { return *ankle_; }

  private:
    Model(ModelParams params, std::string file);
    std::shared_ptr<const ModelParams> params_;
    std::shared_ptr<const AnkleModel> ankle_;
    std::string file_;
};

/// Strides ready for the pipelines, with what was read and what was noticed.
struct LoadedStrides {
    std::vector<Stride> strides;
    std::vector<double> heelStrikes;  ///< [s], when cut at heel strikes
    std::string description;          ///< what the input was
    std::vector<std::string> files;   ///< input files read
    Warnings warningTexts;            ///< the warnings as the layers give them (`{name}` kept)
    /// §13.2: the knee of each stride, held as a Stride on the same samples (angle: knee flexion
    /// θ_K [rad], pfMoment: the net knee moment m_K [N·m], both flexion positive), cut, resampled
    /// and scaled as the strides; empty when the input has no knee angle and moment
    std::vector<Stride> knees;
    std::string kneeMissing;  ///< why `knees` is empty: the file and the column it lacks
    /// the warnings as records
    std::vector<Warning> warnings() const { return toWarnings(warningTexts); }
};

/// How a trial becomes strides, and the scaling applied to every input.
struct StrideCutting {
    /// the whole trial is one stride that repeats (else it is cut at heelStrikes, or at the
    /// heel strikes of a GRF file)
    bool periodic = false;
    std::vector<double> heelStrikes;  ///< [s], two or more
    std::size_t resample = 0;         ///< points per stride, 0 = as sampled
    /// the subject's mass [kg]: the moments are scaled by model mass / scaleToMass (0 = none)
    double scaleToMass = 0;
};

/// The files of a run, as the program's options name them. With neither `stride` nor
/// `kinematics`/`moments`: the embedded default stride (data/default_stride.csv).
struct StrideFiles {
    std::string stride;               ///< a stride CSV (time, ankle_angle[_deg], pf_moment)
    std::string kinematics, moments;  ///< IK and ID files (.mot/.sto/CSV), together
    std::string grf, grfColumn;       ///< a GRF file for the heel strikes, its column
    double grfThreshold = kDefaults.grfThreshold;  ///< [N]
    char side = kDefaults.side;                    ///< 'r' or 'l'
    std::string angleColumn, momentColumn;         ///< override the OpenSim column names
    /// how the knee columns are signed (§13.2; gait/StrideKnee.h): Negative negates the knee
    /// angle and moment of an OpenSim trial or a stride CSV on reading
    KneeFlexionSign kneeFlexionSign = KneeFlexionSign::Positive;
    StrideCutting cutting;
    /// the calling program's argv[0], to find the installed default stride (may be empty)
    std::string argv0;

    /// true when no stride input is given (the embedded default stride)
    bool usesDefaultStride() const {
        return stride.empty() && kinematics.empty() && moments.empty();
    }
};

/// The strides of `files`, checked against the model's body mass (checkMomentPerBodyMass), as
/// the program reads them. Throws InputError (a SettingError for a bad setting) naming the
/// file, line and column, or the parameter.
LoadedStrides loadStrides(const Model& model, const StrideFiles& files);
/// The same with the model's parameters only (what the checks need).
LoadedStrides loadStrides(const ModelParams& params, const StrideFiles& files);

enum class AngleUnit { Radians, Degrees };
enum class MomentSign {
    Plantarflexion,  ///< m_PF as given: plantarflexion positive
    OpenSim          ///< OpenSim inverse dynamics: dorsiflexion positive, m_PF = −value
};

/// A trial held in arrays (e.g. numpy arrays of IK/ID results), one value per sample.
struct ArrayTrial {
    std::vector<double> time;    ///< [s], strictly increasing, uniform steps (checkTimeSteps)
    std::vector<double> angle;   ///< ankle angle, dorsiflexion positive, in `angleUnit`
    std::vector<double> moment;  ///< ankle moment [N·m], with `momentSign`
    AngleUnit angleUnit = AngleUnit::Radians;
    MomentSign momentSign = MomentSign::Plantarflexion;
    std::string name = "arrays";  ///< names the trial in messages ("<name>, column angle: …")
};

/// The trial of `arrays` with loadTrial's checks: equal lengths, finite values, time steps,
/// the angle's unit (radians beyond ±90° or degrees spanning less than kMinAnkleRangeDeg are
/// refused) and the moment's sign (checkPlantarflexionSign). Throws InputError naming
/// `arrays.name`, the column and the sample.
Trial trialFromArrays(const ArrayTrial& arrays);

/// The strides of `arrays` (trialFromArrays, then cut or taken as periodic as `cutting` says),
/// checked against the model's body mass.
LoadedStrides stridesFromArrays(const Model& model, const ArrayTrial& arrays,
                                const StrideCutting& cutting);

}  // namespace exotendon
