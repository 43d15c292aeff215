#include "exotendon/api/Inputs.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "exotendon/core/Format.h"
#include "exotendon/gait/HeelStrikes.h"
#include "exotendon/gait/StrideKnee.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/io/Resources.h"
#include "exotendon/io/Table.h"
#include "exotendon/model/AnkleModel.h"

namespace exotendon {

Model::Model(ModelParams params, std::string file)
    : params_(std::make_shared<const ModelParams>(std::move(params))),
      ankle_(std::make_shared<const AnkleModel>(*params_)),
      file_(std::move(file)) {}

Model Model::fromFile(const std::string& path) { return Model(loadModelFile(path), path); }

Model Model::installed(const std::string& name) {
    return fromFile(findResource("models/" + name + ".json", ""));
}

Model Model::fromParameters(const ModelParams& params) {
    validateModel(params, "");
    return Model(params, "");
}

namespace {

/// The heel strikes of files.grf (vertical force rising through grfThreshold)
void heelStrikesFromGrf(const StrideFiles& f, LoadedStrides& out) {
    HeelStrikeOptions hs;
    hs.threshold = f.grfThreshold;
    GrfHeelStrikes found = detectHeelStrikesInFile(f.grf, f.grfColumn, f.side, hs);
    out.warningTexts.insert(out.warningTexts.end(), found.warnings.begin(), found.warnings.end());
    const std::string column = found.column;
    out.heelStrikes = std::move(found.times);
    out.files.push_back(f.grf);
    out.description += ", heel strikes from " + f.grf + " [" + column + "]";
    if (out.heelStrikes.size() < 2)
        throw SettingError("", "",
                           f.grf + ", column " + column + ": found " +
                               std::to_string(out.heelStrikes.size()) +
                               " heel strike(s) (vertical force rising through " +
                               formatValue("%g", f.grfThreshold) +
                               " N); a stride needs two. Check {side}, {grfColumn} or "
                               "{grfThreshold}, or use {heelStrikes}");
}

/// `trial` as one periodic stride or cut at out.heelStrikes
std::vector<Stride> cutTrialStrides(const Trial& trial, const StrideCutting& cutting,
                                    const std::vector<double>& heelStrikes, Warnings& warnings) {
    if (!cutting.periodic) return cutStrides(trial, heelStrikes, cutting.resample, warnings);
    return {periodicStride(trial.time, trial.angle, trial.pfMoment, trial.source, warnings,
                           trial.lines, trial.timeFile)};
}

/// `trial` cut into out.strides, and its knee (Trial::kneeAngle) the same way into out.knees
void cutTrial(const Trial& trial, const StrideCutting& cutting, LoadedStrides& out) {
    out.strides = cutTrialStrides(trial, cutting, out.heelStrikes, out.warningTexts);
    out.kneeMissing = trial.kneeMissing;
    if (trial.kneeAngle.empty()) return;
    Trial knee = trial;  // the knee's series in the places of the ankle's
    knee.angle = trial.kneeAngle;
    knee.pfMoment = trial.kneeMoment;
    Warnings repeated;  // the strides' own warnings say it
    out.knees = cutTrialStrides(knee, cutting, out.heelStrikes, repeated);
    for (std::size_t i = 0; i < out.knees.size(); ++i) {
        Stride& k = out.knees[i];
        // a periodic trial's last sample dropped as a repeat of the first by the ankle only
        if (k.size() == out.strides[i].size() + 1) {
            k.time.pop_back(), k.angle.pop_back(), k.pfMoment.pop_back();
            k.period = out.strides[i].period;
        }
        if (k.size() != out.strides[i].size())
            throw InputError(trial.timeFile, 0, "knee_angle",
                             "the knee's last sample repeats its first where the ankle's does "
                             "not; cut the trial at heel strikes");
    }
}

/// The strides of files.kinematics and files.moments: the whole input periodic, or cut at heel
/// strikes
void loadTrialStrides(const StrideFiles& f, LoadedStrides& out) {
    if (f.kinematics.empty() || f.moments.empty())
        throw SettingError("", "", "{kinematics} and {moments} go together");
    const int eventSources = !f.grf.empty() + !f.cutting.heelStrikes.empty() + f.cutting.periodic;
    if (eventSources != 1)
        throw SettingError("", "",
                           "with {kinematics}/{moments} give exactly one of {grf}, "
                           "{heelStrikes} or {periodic}");
    TrialColumns columns;
    columns.side = f.side;
    columns.angleColumn = f.angleColumn;
    columns.momentColumn = f.momentColumn;
    columns.kneeSign = f.kneeFlexionSign;
    const Trial trial = loadTrial(f.kinematics, f.moments, columns);
    out.warningTexts = trial.warnings;
    out.files = {f.kinematics, f.moments};
    out.description = trial.source;
    if (!f.cutting.periodic) {
        if (!f.grf.empty())
            heelStrikesFromGrf(f, out);
        else
            out.heelStrikes = f.cutting.heelStrikes;
    }
    cutTrial(trial, f.cutting, out);
}

/// The knee columns of the stride CSV `path` (gait/StrideKnee.h), read with `sign`, into
/// out.knees beside its stride; else why not into out.kneeMissing
void loadStrideFileKnee(const std::string& path, KneeFlexionSign sign, LoadedStrides& out) {
    try {  // a fault of the knee columns matters to --triceps split only, which names it
        std::optional<StrideKnee> knee = loadStrideKnee(path, out.strides.back());
        if (!knee) {
            out.kneeMissing =
                path + " has no columns knee_angle (or knee_angle_deg) and knee_moment";
            return;
        }
        applyKneeFlexionSign(sign, knee->angle, knee->moment);
        const std::string mismatch = kneeSignMismatch(knee->angle, sign);
        if (!mismatch.empty()) {
            out.kneeMissing = path + ", column knee_angle: " + mismatch;
            return;
        }
        Stride k = out.strides.back();  // the knee's series in the places of the ankle's
        k.angle = knee->angle;
        k.pfMoment = knee->moment;
        out.knees.push_back(std::move(k));
    } catch (const InputError& e) {
        out.kneeMissing = e.what();
    }
}

/// The stride of files.stride, or the embedded default stride
void loadStrideFile(const StrideFiles& f, LoadedStrides& out) {
    const bool useDefault = f.stride.empty();
    const std::string path =
        useDefault ? findResource("data/default_stride.csv", f.argv0) : f.stride;
    out.strides.push_back(loadStrideCsv(path, useDefault || f.cutting.periodic, out.warningTexts));
    loadStrideFileKnee(path, f.kneeFlexionSign, out);
    out.files = {path};
    out.description = useDefault ? "default stride (data/default_stride.csv: Rajagopal et al. "
                                   "2016 trial, 1.25 m/s, scaled to 70 kg)"
                                 : path;
}

/// scaleToMass: the moments scaled by model mass / subject mass
void scaleMoments(double scaleToMass, const ModelParams& params, LoadedStrides& out) {
    const std::string value = formatValue("%g", scaleToMass);
    if (scaleToMass < kMinBodyMass || scaleToMass > kMaxBodyMass)
        throw SettingError("scaleToMass", value,
                           "a subject mass of " + value + " kg is not plausible; expected " +
                               formatValue("%g", kMinBodyMass) + " to " +
                               formatValue("%g", kMaxBodyMass) + " kg");
    const double factor = params.body.mass / scaleToMass;
    for (Stride& k : out.knees)
        for (double& m : k.pfMoment) m *= factor;
    for (Stride& s : out.strides)
        for (std::size_t i = 0; i < s.pfMoment.size(); ++i) {
            s.pfMoment[i] *= factor;
            if (!std::isfinite(s.pfMoment[i]))
                throw SettingError("scaleToMass", value,
                                   "scaling the moments by " + formatValue("%g", factor) +
                                       " overflows at sample " + std::to_string(i + 1) + " of " +
                                       s.source);
        }
}

/// Resampling, scaling and the moment's size against the body mass (Trial.h), for every input
void finishStrides(const StrideCutting& cutting, bool cutAtHeelStrikes, const ModelParams& params,
                   const std::string& momentFile, const std::string& momentColumn,
                   LoadedStrides& out) {
    if (cutting.resample > 0 && !cutAtHeelStrikes) {
        for (Stride& s : out.strides) s = resampleStride(s, cutting.resample);
        for (Stride& k : out.knees) k = resampleStride(k, cutting.resample);
    }
    if (cutting.scaleToMass > 0) scaleMoments(cutting.scaleToMass, params, out);
    for (const Stride& s : out.strides)
        checkMomentPerBodyMass(s.time, s.pfMoment, params.body.mass,
                               cutting.scaleToMass > 0
                                   ? "the model's body.mass_kg (the moments scaled to it from "
                                     "the subject's mass)"
                                   : "the model's body.mass_kg",
                               momentFile, momentColumn);
}

}  // namespace

LoadedStrides loadStrides(const Model& model, const StrideFiles& files) {
    return loadStrides(model.parameters(), files);
}

LoadedStrides loadStrides(const ModelParams& params, const StrideFiles& files) {
    LoadedStrides out;
    const bool trialInput = !files.kinematics.empty() || !files.moments.empty();
    if (trialInput && !files.stride.empty())
        throw SettingError("", "", "give either {stride} or {kinematics}/{moments}, not both");
    if (!trialInput && (!files.grf.empty() || !files.cutting.heelStrikes.empty()))
        throw SettingError("", "", "{grf} and {heelStrikes} need {kinematics} and {moments}");
    if (trialInput)
        loadTrialStrides(files, out);
    else
        loadStrideFile(files, out);
    const std::string momentColumn = !trialInput ? "pf_moment"
                                     : files.momentColumn.empty()
                                         ? std::string("ankle_angle_") + files.side + "_moment"
                                         : files.momentColumn;
    finishStrides(files.cutting, trialInput && !files.cutting.periodic, params,
                  trialInput ? files.moments : out.files.front(), momentColumn, out);
    return out;
}

namespace {

/// Equal lengths and finite values of every column of `a`.
void checkArrayValues(const ArrayTrial& a) {
    const std::pair<const char*, const std::vector<double>*> columns[] = {
        {"time", &a.time}, {"angle", &a.angle}, {"moment", &a.moment}};
    for (const auto& [name, values] : columns) {
        if (values->size() != a.time.size())
            throw InputError(a.name, 0, name,
                             "has " + std::to_string(values->size()) + " values, time has " +
                                 std::to_string(a.time.size()) + " (one value per sample)");
        for (std::size_t i = 0; i < values->size(); ++i)
            if (!std::isfinite((*values)[i]))
                throw InputError(a.name, 0, name,
                                 "sample " + std::to_string(i + 1) + " is " +
                                     formatValue("%g", (*values)[i]) +
                                     ", expected a finite number");
    }
    if (a.time.size() < kMinStrideSamples)
        throw InputError(a.name, 0, "time",
                         "has " + std::to_string(a.time.size()) +
                             " samples; a stride needs at least " +
                             std::to_string(kMinStrideSamples));
}

/// The angle in radians, refusing the unit slips loadTrial refuses (gait/Trial.h).
std::vector<double> arrayAngleInRadians(const ArrayTrial& a) {
    std::vector<double> angle = a.angle;
    if (a.angleUnit == AngleUnit::Degrees) {
        const auto [lo, hi] = std::minmax_element(angle.begin(), angle.end());
        if (*hi - *lo < kMinAnkleRangeDeg)
            throw InputError(a.name, 0, "angle",
                             "the ankle angle spans only " + formatValue("%.3g", *hi - *lo) +
                                 " deg (" + formatValue("%.4g", *lo) + " to " +
                                 formatValue("%.4g", *hi) +
                                 " deg), but a walking ankle moves through 20-30 deg: the values "
                                 "look like radians labelled as degrees (give the angle unit as "
                                 "radians; at least " +
                                 formatValue("%g", kMinAnkleRangeDeg) + " deg of range is needed)");
        for (double& x : angle) x = units::fromDegrees(x);
        return angle;
    }
    const auto extreme = std::max_element(
        angle.begin(), angle.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
    if (std::abs(*extreme) > M_PI / 2)
        throw InputError(a.name, 0, "angle",
                         "sample " + std::to_string(extreme - angle.begin() + 1) +
                             ": ankle angle of " + formatValue("%.6g", *extreme) + " rad (" +
                             formatValue("%.6g", units::toDegrees(*extreme)) +
                             " deg) is beyond ±90°: the values look like degrees labelled as "
                             "radians (give the angle unit as degrees)");
    return angle;
}

}  // namespace

Trial trialFromArrays(const ArrayTrial& a) {
    checkArrayValues(a);
    Table table;  // the time steps are checked as a file's are
    table.source = a.name;
    table.labels = {"time", "angle", "moment"};
    table.columns = {a.time, a.angle, a.moment};
    checkTimeSteps(table);
    Trial trial;
    trial.time = a.time;
    trial.angle = arrayAngleInRadians(a);
    trial.pfMoment = a.moment;
    const bool openSim = a.momentSign == MomentSign::OpenSim;
    if (openSim)
        for (double& m : trial.pfMoment) m = -m;
    checkPlantarflexionSign(trial.time, trial.pfMoment, a.name, "moment", openSim);
    trial.source = a.name;
    trial.timeFile = a.name;
    return trial;
}

LoadedStrides stridesFromArrays(const Model& model, const ArrayTrial& arrays,
                                const StrideCutting& cutting) {
    LoadedStrides out;
    const Trial trial = trialFromArrays(arrays);
    out.description = arrays.name;
    if (!cutting.periodic) out.heelStrikes = cutting.heelStrikes;
    if (!cutting.periodic && cutting.heelStrikes.size() < 2)
        throw SettingError("heelStrikes", std::to_string(cutting.heelStrikes.size()) + " times",
                           "a stride needs two heel strikes; give two or more, or {periodic}");
    cutTrial(trial, cutting, out);
    finishStrides(cutting, !cutting.periodic, model.parameters(), arrays.name, "moment", out);
    return out;
}

}  // namespace exotendon
