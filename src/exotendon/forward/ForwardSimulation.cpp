#include "exotendon/forward/ForwardSimulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Muscle.h"
#include "exotendon/forward/SimbodyForwardModel.h"
#include "exotendon/forward/TricepsForwardModel.h"
#include "exotendon/forward/UnitPath.h"
#include "exotendon/inverse/DorsiflexorDemand.h"
#include "exotendon/inverse/StridePreparation.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

namespace {
/// Room for `n` samples in every series of `s`
void reserveSeries(StrideSeries& s, std::size_t n) {
    for (auto* v : {&s.time,
                    &s.angle,
                    &s.pfMomentTotal,
                    &s.dfMomentData,
                    &s.exoMoment,
                    &s.pfMomentDemand,
                    &s.pfMomentMtu,
                    &s.dfMomentMtu,
                    &s.momentArm,
                    &s.mtuLength,
                    &s.tendonLength,
                    &s.fascicleLength,
                    &s.mtuVelocity,
                    &s.tendonVelocity,
                    &s.fascicleVelocity,
                    &s.exoEngaged,
                    &s.exoForce,
                    &s.mtuForce,
                    &s.passiveForce,
                    &s.activeForce,
                    &s.forceLength,
                    &s.forceVelocity,
                    &s.activation,
                    &s.passiveExcess,
                    &s.passiveExcessMoment,
                    &s.forceDeficit,
                    &s.mtuPower,
                    &s.fasciclePower,
                    &s.tendonPower,
                    &s.exoPower,
                    &s.metabolicPower})
        v->reserve(n);
}

/// Appends the simulated sample `x` to `s`, its derived quantities (demand, passive excess,
/// deficit, powers) as the inverse replay defines them
void appendSample(StrideSeries& s, const ForwardSample& x, const MuscleParams& muscle,
                  PassiveExcessPolicy policy) {
    const double demand = std::max(0.0, x.pfMomentTotal - x.exoMoment);
    const double demandForce = demand / x.momentArm;
    const double excess = passiveExcessForce(x.tendonForce, x.passiveForce, demandForce);
    // fully active as the inverse replay's a = 1; an activation input interpolated through
    // the replay's samples meets 1 at a knot only to its rounding (≈ 1e-14 below)
    const double deficit =
        x.activation >= 1.0 - 1e-12 ? std::max(0.0, demandForce - x.tendonForce) : 0.0;
    s.time.push_back(x.time);
    s.angle.push_back(x.angle);
    s.pfMomentTotal.push_back(x.pfMomentTotal);
    s.dfMomentData.push_back(x.dfBaseline);
    s.exoMoment.push_back(x.exoMoment);
    s.pfMomentDemand.push_back(demand);
    s.pfMomentMtu.push_back(x.momentArm * x.tendonForce);
    s.dfMomentMtu.push_back(
        std::max(0.0, x.exoMoment - x.pfMomentTotal) +
        (policy == PassiveExcessPolicy::Compensate ? x.momentArm * excess : 0.0));
    s.momentArm.push_back(x.momentArm);
    s.mtuLength.push_back(x.mtuLength);
    s.tendonLength.push_back(x.mtuLength - x.fascicleLength);
    s.fascicleLength.push_back(x.fascicleLength);
    s.mtuVelocity.push_back(x.mtuVelocity);
    s.tendonVelocity.push_back(x.mtuVelocity - x.fascicleVelocity);
    s.fascicleVelocity.push_back(x.fascicleVelocity);
    s.exoEngaged.push_back(x.exoEngaged ? 1.0 : 0.0);
    s.exoForce.push_back(x.exoForce);
    s.mtuForce.push_back(x.tendonForce);
    s.passiveForce.push_back(x.passiveForce);
    s.activeForce.push_back(x.activeForce);
    s.forceLength.push_back(x.forceLength);
    s.forceVelocity.push_back(x.forceVelocity);
    s.activation.push_back(x.activation);
    s.passiveExcess.push_back(excess);
    s.passiveExcessMoment.push_back(x.momentArm * excess);
    s.forceDeficit.push_back(deficit);
    s.mtuPower.push_back(-x.tendonForce * x.mtuVelocity);
    s.fasciclePower.push_back(-x.tendonForce * x.fascicleVelocity);
    s.tendonPower.push_back(-x.tendonForce * (x.mtuVelocity - x.fascicleVelocity));
    s.exoPower.push_back(x.exoPower);
    s.metabolicPower.push_back(metabolicPower(muscle, x.activation, x.fascicleVelocity));
}
}  // namespace

StrideSeries makeStrideSeries(const std::vector<ForwardSample>& samples, const MuscleParams& muscle,
                              bool periodic, double period, double exoStiffness,
                              PassiveExcessPolicy policy) {
    StrideSeries s;
    s.periodic = periodic;
    s.period = period;
    s.exoStiffness = exoStiffness;
    reserveSeries(s, samples.size());
    for (const ForwardSample& x : samples) appendSample(s, x, muscle, policy);
    return s;
}

namespace {

void checkStrideCount(const Stride& stride, const ForwardOptions& options) {
    if (options.strideCount < 1)
        throw SettingError("strideCount", std::to_string(options.strideCount),
                           "the number of strides in a row must be at least 1");
    if (options.strideCount > 1 && !stride.periodic)
        throw SettingError("strideCount", std::to_string(options.strideCount),
                           "several strides in a row need a periodic stride ({periodic} or the "
                           "default stride); this one was cut from a trial",
                           stride.source);
}

ForwardModelConfig makeConfig(const MuscleParams& muscle, const Stride& stride,
                              const ClutchTiming& clutch, double footInertia,
                              const NeuralSignal& neural, const ExoDevice& device,
                              const ForwardOptions& options) {
    ForwardModelConfig config;
    config.mode = options.mode;
    config.muscle = muscle;
    config.contraction = options.contraction;
    config.activationTimeConstants = options.activationTimeConstants;
    config.neural = neural;
    config.device = device;
    config.clutch =
        makeClutchEventRule(clutch, stride.time, stride.angle, stride.period, options.clutch,
                            options.mode == ForwardMode::Free ? ClutchGuard::AngleDrop
                                                              : ClutchGuard::DataTurningPoints);
    config.footInertia = footInertia;
    config.passiveExcess = options.passiveExcess;
    return config;
}

// The integrator's options for a run, both engines. Prescribed kinematics: one state (two with
// activation dynamics), so a Jacobian is one right-hand side; a fresh one at every linear-solver
// setup keeps the Newton iteration converging through the stiff transient after a switch to the
// active branch (the capacity a·F_max·f_L starts at its threshold there), which saves more steps
// than it costs.
CvodeOptions integratorOptionsFor(const ForwardOptions& options) {
    CvodeOptions o = options.integrator;
    if (options.mode == ForwardMode::Prescribed && o.jacobianEvalFrequency == 0)
        o.jacobianEvalFrequency = 1;
    return o;
}

// The output times of `count` strides of `stride` in a row (the k-th shifted by k·T) and the end
// of the run: a periodic run ends at the next heel strike.
struct RunTimes {
    std::vector<double> outputs;
    double end = 0;
};
RunTimes runTimesOf(const Stride& stride, std::size_t count) {
    const std::size_t n = stride.size();
    RunTimes r;
    r.outputs.resize(n * count);
    for (std::size_t k = 0; k < count; ++k)
        for (std::size_t i = 0; i < n; ++i)
            r.outputs[k * n + i] = stride.time[i] + static_cast<double>(k) * stride.period;
    r.end = stride.periodic ? stride.time.front() + static_cast<double>(count) * stride.period
                            : r.outputs.back();
    return r;
}

// The fast model of a run and its integrator, initialised at the stride's start, handed to
// `use(model, integrator)`; `signals` are built from `stride` when null.
template <typename Use>
auto withFastModel(ForwardModelConfig config, std::shared_ptr<const PathTable> path,
                   const Stride& stride, std::shared_ptr<const StrideSignals> signals,
                   const ForwardOptions& options, double initialFascicleLength,
                   double initialActivation, const Use& use) {
    if (!signals) signals = std::make_shared<const StrideSignals>(stride);
    ForwardModel model(std::move(config), std::move(path), std::move(signals));
    CvodeIntegrator integrator(model, integratorOptionsFor(options));
    const double t0 = stride.time.front();
    integrator.initialize(t0, model.initialize(t0, initialFascicleLength, initialActivation));
    return use(model, integrator);
}

// The strides of one run of N units on one foot: `integrator` taken through the stride's
// samples (shifted by k·T for the k-th stride in a row) in one integrate() call, `sampleAt(t, y)`
// giving every quantity of each unit at a sample (`muscles` theirs); a periodic run ends at the
// next heel strike (the first sample of the stride after). Each unit's run has the run's
// statistics, events and the foot's angle deviations.
template <std::size_t N, typename SampleAt>
std::array<ForwardRun, N> collectUnitStrides(CvodeIntegrator& integrator, const SampleAt& sampleAt,
                                             const std::array<const MuscleParams*, N>& muscles,
                                             const Stride& stride, double exoStiffness,
                                             const ForwardOptions& options) {
    std::array<ForwardRun, N> runs;
    const std::size_t n = stride.size();
    const RunTimes times = runTimesOf(stride, static_cast<std::size_t>(options.strideCount));
    std::array<std::vector<ForwardSample>, N> samples;
    for (auto& unit : samples) unit.resize(n);
    double maxDev = 0, maxDevTime = 0, sumSq = 0;
    integrator.integrate(times.outputs, times.end, [&](std::size_t j, double t, const double* y) {
        const std::size_t i = j % n;
        if (i == 0) maxDev = 0, maxDevTime = t, sumSq = 0;
        const std::array<ForwardSample, N> x = sampleAt(t, y);
        for (std::size_t u = 0; u < N; ++u) samples[u][i] = x[u];
        const double dev = x[0].angle - stride.angle[i];
        if (std::abs(dev) > maxDev) maxDev = std::abs(dev), maxDevTime = t;
        sumSq += dev * dev;
        if (i + 1 < n) return;
        for (std::size_t u = 0; u < N; ++u) {
            runs[u].strides.push_back(makeStrideSeries(samples[u], *muscles[u], stride.periodic,
                                                       stride.period, exoStiffness,
                                                       options.passiveExcess));
            runs[u].maxAngleDeviation.push_back(maxDev);
            runs[u].maxAngleDeviationTime.push_back(maxDevTime);
            runs[u].rmsAngleDeviation.push_back(std::sqrt(sumSq / static_cast<double>(n)));
        }
    });
    for (ForwardRun& run : runs)
        run.stats = integrator.getStats(), run.events = integrator.getEvents();
    return runs;
}

// The strides of one run of one unit (collectUnitStrides with N = 1).
template <typename SampleAt>
ForwardRun collectStrides(CvodeIntegrator& integrator, const SampleAt& sampleAt,
                          const MuscleParams& muscle, const Stride& stride, double exoStiffness,
                          const ForwardOptions& options) {
    const auto one = [&](double t, const double* y) {
        return std::array<ForwardSample, 1>{sampleAt(t, y)};
    };
    return std::move(
        collectUnitStrides<1>(integrator, one, {&muscle}, stride, exoStiffness, options)[0]);
}

}  // namespace

namespace {
ForwardRun simulateFast(const MuscleParams& muscle, std::shared_ptr<const PathTable> path,
                        const Stride& stride, const ClutchTiming& clutch, double footInertia,
                        const NeuralSignal& neural, const ExoDevice& device,
                        double initialFascicleLength, double initialActivation,
                        const ForwardOptions& options,
                        std::shared_ptr<const StrideSignals> signals) {
    checkStrideCount(stride, options);
    ForwardModelConfig config =
        makeConfig(muscle, stride, clutch, footInertia, neural, device, options);
    // the series carry the linear law's K_EXO (0 for other devices)
    const double exoStiffness = device.linearStiffness();
    return withFastModel(std::move(config), std::move(path), stride, std::move(signals), options,
                         initialFascicleLength, initialActivation,
                         [&](const ForwardModel& model, CvodeIntegrator& integrator) {
                             return collectStrides(
                                 integrator,
                                 [&](double t, const double* v) { return model.calcSample(t, v); },
                                 muscle, stride, exoStiffness, options);
                         });
}
}  // namespace

ForwardRun simulateStrides(const MuscleParams& muscle, std::shared_ptr<const PathTable> path,
                           const Stride& stride, const ClutchTiming& clutch, double footInertia,
                           const NeuralSignal& neural, double exoStiffness,
                           double initialFascicleLength, double initialActivation,
                           const ForwardOptions& options,
                           std::shared_ptr<const StrideSignals> signals) {
    return simulateFast(muscle, std::move(path), stride, clutch, footInertia, neural,
                        ExoDevice::linearSpring(exoStiffness), initialFascicleLength,
                        initialActivation, options, std::move(signals));
}

namespace {
// Integrates the Simbody system built from `params` and `config` by CVODE, the strides collected
// as the fast engine's are.
ForwardRun simulateSimbody(const ModelParams& params, const ForwardModelConfig& config,
                           std::shared_ptr<const StrideSignals> signals, const Stride& stride,
                           double exoStiffness, double initialFascicleLength,
                           double initialActivation, const ForwardOptions& options) {
    const SimbodyForwardModel model(params, config, std::move(signals));
    const double t0 = stride.time.front();
    const SimTK::State initial =
        model.makeInitialState(t0, initialFascicleLength, initialActivation);
    SimbodyOdeSystem system(model, initial);
    CvodeIntegrator integrator(system, integratorOptionsFor(options));
    integrator.initialize(t0, system.getY(initial));
    return collectStrides(
        integrator,
        [&](double t, const double* v) { return model.calcSample(system.updState(t, v)); },
        params.muscle, stride, exoStiffness, options);
}
}  // namespace

MuscleTrack simulateMuscleTrack(const MuscleParams& muscle, std::shared_ptr<const PathTable> path,
                                const Stride& stride, const ClutchTiming& clutch,
                                double footInertia, const NeuralSignal& neural,
                                double initialFascicleLength, double initialActivation,
                                const ForwardOptions& options,
                                std::shared_ptr<const StrideSignals> signals) {
    ForwardOptions o = options;
    o.mode = ForwardMode::Prescribed;
    o.strideCount = 1;
    const std::size_t n = stride.size();
    MuscleTrack track;
    for (auto* v : {&track.time, &track.activation, &track.fascicleLength, &track.fascicleVelocity,
                    &track.pfMomentMtu})
        v->resize(n);
    withFastModel(makeConfig(muscle, stride, clutch, footInertia, neural, ExoDevice(), o),
                  std::move(path), stride, std::move(signals), o, initialFascicleLength,
                  initialActivation, [&](const ForwardModel& model, CvodeIntegrator& integrator) {
                      const RunTimes times = runTimesOf(stride, 1);  // as collectStrides
                      integrator.integrate(
                          times.outputs, times.end, [&](std::size_t i, double t, const double* y) {
                              const ForwardSample x = model.calcMuscleSample(t, y);
                              track.time[i] = x.time;
                              track.activation[i] = x.activation;
                              track.fascicleLength[i] = x.fascicleLength;
                              track.fascicleVelocity[i] = x.fascicleVelocity;
                              track.pfMomentMtu[i] =
                                  x.momentArm * x.tendonForce;  // as makeStrideSeries
                          });
                  });
    return track;
}

ForwardRun simulateStridesWithDevice(const MuscleParams& muscle,
                                     std::shared_ptr<const PathTable> path, const Stride& stride,
                                     const ClutchTiming& clutch, double footInertia,
                                     const NeuralSignal& neural, const ExoDevice& device,
                                     double initialFascicleLength, double initialActivation,
                                     const ForwardOptions& options) {
    return simulateFast(muscle, std::move(path), stride, clutch, footInertia, neural, device,
                        initialFascicleLength, initialActivation, options, nullptr);
}

ForwardRun simulateStridesSimbodyWithDevice(const ModelParams& params, const Stride& stride,
                                            const ClutchTiming& clutch, const NeuralSignal& neural,
                                            const ExoDevice& device, double initialFascicleLength,
                                            double initialActivation,
                                            const ForwardOptions& options) {
    checkStrideCount(stride, options);
    auto signals = std::make_shared<const StrideSignals>(stride);
    return simulateSimbody(
        params, makeConfig(params.muscle, stride, clutch, 0.0, neural, device, options), signals,
        stride, device.linearStiffness(), initialFascicleLength, initialActivation, options);
}

ForwardRun simulateStridesSimbody(const ModelParams& params, const Stride& stride,
                                  const ClutchTiming& clutch, const NeuralSignal& neural,
                                  double exoStiffness, double initialFascicleLength,
                                  double initialActivation, const ForwardOptions& options) {
    return simulateStridesSimbodyWithDevice(params, stride, clutch, neural,
                                            ExoDevice::linearSpring(exoStiffness),
                                            initialFascicleLength, initialActivation, options);
}

namespace {
/// `params` with the soleus's path of `triceps` and `muscle` in place of the lumped unit's: the
/// ankle model of a unit of the split triceps (the gastrocnemius's adds its thigh to it)
ModelParams unitModelParams(const ModelParams& params, const TricepsParams& triceps,
                            const MuscleParams& muscle) {
    ModelParams unit = params;
    unit.geometry = triceps.soleusPath;
    unit.muscle = muscle;
    return unit;
}
}  // namespace

std::shared_ptr<const PathTable> makeSoleusPathTable(const ModelParams& params,
                                                     const TricepsParams& triceps) {
    return std::make_shared<const PathTable>(
        AnkleModel(unitModelParams(params, triceps, triceps.soleus)));
}

namespace {
/// What drives one unit of the split triceps from its inverse: its stride (the demand its share
/// of the inverse), its activation and the configuration (the exo at K_EXO = 0: it acts on the
/// lumped unit's line, §13.2), with `unitPath` (null: the straight path)
struct UnitDrive {
    Stride stride;
    NeuralSignal neural;
    ForwardModelConfig config;
};
UnitDrive unitDrive(const MuscleParams& muscle, std::shared_ptr<const UnitPath> unitPath,
                    const Stride& stride, const ClutchTiming& clutch, const StrideSeries& inverse,
                    const ForwardOptions& options) {
    UnitDrive d{stride,
                NeuralSignal(NeuralSignalKind::Activation, stride.time, inverse.activation,
                             stride.periodic, stride.period),
                {}};
    d.stride.pfMoment = inverse.pfMomentTotal;  // its share of the demand
    d.config =
        makeConfig(muscle, d.stride, clutch, 0.0, d.neural, ExoDevice::linearSpring(0.0), options);
    d.config.unitPath = std::move(unitPath);
    return d;
}

/// One unit of the split triceps driven by its inverse `inverse` on `path` (or `unitPath`), on
/// the fast engine
ForwardRun simulateUnit(const MuscleParams& muscle, std::shared_ptr<const PathTable> path,
                        std::shared_ptr<const UnitPath> unitPath, const Stride& stride,
                        const ClutchTiming& clutch, const StrideSeries& inverse,
                        const ForwardOptions& options) {
    UnitDrive d = unitDrive(muscle, std::move(unitPath), stride, clutch, inverse, options);
    const double a0 = d.neural.getValue(stride.time.front());
    return withFastModel(std::move(d.config), std::move(path), d.stride, nullptr, options,
                         inverse.fascicleLength.front(), a0,
                         [&](const ForwardModel& model, CvodeIntegrator& integrator) {
                             return collectStrides(
                                 integrator,
                                 [&](double t, const double* v) { return model.calcSample(t, v); },
                                 muscle, d.stride, 0.0, options);
                         });
}

/// The same on the Simbody engine: the unit's own system (`unitParams`, unitModelParams) with
/// its force elements on the straight path or on `unitPath` (its thigh's motion prescribed)
ForwardRun simulateUnitSimbody(const ModelParams& unitParams,
                               std::shared_ptr<const UnitPath> unitPath, const Stride& stride,
                               const ClutchTiming& clutch, const StrideSeries& inverse,
                               const ForwardOptions& options) {
    const UnitDrive d =
        unitDrive(unitParams.muscle, std::move(unitPath), stride, clutch, inverse, options);
    return simulateSimbody(unitParams, d.config, std::make_shared<const StrideSignals>(d.stride),
                           d.stride, 0.0, inverse.fascicleLength.front(),
                           d.neural.getValue(stride.time.front()), options);
}

/// Refuses the split triceps in free mode (SettingError `triceps`)
void checkPrescribedTriceps(const ForwardOptions& options) {
    if (options.mode != ForwardMode::Prescribed)
        throw SettingError("triceps", "split",
                           "simulates the split triceps under prescribed kinematics; the free "
                           "foot's is simulateTricepsFree");
}

/// Refuses what simulateTriceps cannot simulate (free mode; the stride count as every run)
void checkTricepsRun(const Stride& stride, const ForwardOptions& options) {
    checkPrescribedTriceps(options);
    checkStrideCount(stride, options);
}
}  // namespace

TricepsForwardRun simulateTriceps(const TricepsParams& triceps,
                                  std::shared_ptr<const PathTable> soleusPath, const Stride& stride,
                                  const std::vector<double>& kneeFlexion,
                                  const ClutchTiming& clutch, const TricepsSeries& inverse,
                                  const ForwardOptions& options) {
    checkTricepsRun(stride, options);
    const auto gastrocnemiusPath =
        std::make_shared<const UnitPath>(triceps.gastrocnemiusPath, stride, kneeFlexion);
    TricepsForwardRun run;
    run.soleus =
        simulateUnit(triceps.soleus, soleusPath, nullptr, stride, clutch, inverse.soleus, options);
    run.gastrocnemius = simulateUnit(triceps.gastrocnemius, soleusPath, gastrocnemiusPath, stride,
                                     clutch, inverse.gastrocnemius, options);
    return run;
}

TricepsForwardRun simulateTricepsSimbody(const ModelParams& params, const TricepsParams& triceps,
                                         const Stride& stride,
                                         const std::vector<double>& kneeFlexion,
                                         const ClutchTiming& clutch, const TricepsSeries& inverse,
                                         const ForwardOptions& options) {
    checkTricepsRun(stride, options);
    const auto gastrocnemiusPath =
        std::make_shared<const UnitPath>(triceps.gastrocnemiusPath, stride, kneeFlexion);
    TricepsForwardRun run;
    run.soleus = simulateUnitSimbody(unitModelParams(params, triceps, triceps.soleus), nullptr,
                                     stride, clutch, inverse.soleus, options);
    run.gastrocnemius =
        simulateUnitSimbody(unitModelParams(params, triceps, triceps.gastrocnemius),
                            gastrocnemiusPath, stride, clutch, inverse.gastrocnemius, options);
    return run;
}

namespace {
/// One unit of the split triceps on the free foot, driven by its inverse `inverse`
TricepsForwardUnit freeUnit(const MuscleParams& muscle, std::shared_ptr<const PathTable> path,
                            std::shared_ptr<const UnitPath> unitPath, const Stride& stride,
                            const StrideSeries& inverse) {
    TricepsForwardUnit u;
    u.muscle = muscle;
    u.path = std::move(path);
    u.unitPath = std::move(unitPath);
    u.activation = NeuralSignal(NeuralSignalKind::Activation, stride.time, inverse.activation,
                                stride.periodic, stride.period);
    return u;
}
}  // namespace

TricepsForwardRun simulateTricepsFree(const TricepsParams& triceps,
                                      std::shared_ptr<const PathTable> soleusPath,
                                      std::shared_ptr<const PathTable> exoLine,
                                      const Stride& stride, const std::vector<double>& kneeFlexion,
                                      const ClutchTiming& clutch, const TricepsSeries& inverse,
                                      double footInertia, double exoStiffness,
                                      const ForwardOptions& options,
                                      std::shared_ptr<const StrideSignals> signals) {
    checkStrideCount(stride, options);
    ForwardOptions free = options;
    free.mode = ForwardMode::Free;
    if (!signals) signals = std::make_shared<const StrideSignals>(stride);
    const auto gastrocnemiusPath =
        std::make_shared<const UnitPath>(triceps.gastrocnemiusPath, stride, kneeFlexion);
    TricepsForwardModel model(
        makeConfig(triceps.soleus, stride, clutch, footInertia, NeuralSignal(),
                   ExoDevice::linearSpring(exoStiffness), free),
        {freeUnit(triceps.soleus, std::move(soleusPath), nullptr, stride, inverse.soleus),
         freeUnit(triceps.gastrocnemius, nullptr, gastrocnemiusPath, stride,
                  inverse.gastrocnemius)},
        std::move(exoLine), std::move(signals));
    CvodeIntegrator integrator(model, integratorOptionsFor(free));
    const double t0 = stride.time.front();
    integrator.initialize(t0, model.initialize(t0, {inverse.soleus.fascicleLength.front(),
                                                    inverse.gastrocnemius.fascicleLength.front()}));
    std::array<ForwardRun, 2> runs = collectUnitStrides<2>(
        integrator, [&](double t, const double* y) { return model.calcSample(t, y).units; },
        {&triceps.soleus, &triceps.gastrocnemius}, stride, 0.0, free);
    return {std::move(runs[0]), std::move(runs[1])};
}

namespace {
/// The neural input of a condition at K_EXO = `kExo`: the given signal, or the activation of the
/// inverse replay (`inverse`, at the same stiffness, or the source's)
/// The inverse replay whose activation drives the condition at K_EXO = `kExo` (`inverse`, the
/// replay at that stiffness, or the source's)
StrideSeries driveOf(const ActivationSource& source, const InverseReplay& replay,
                     const StrideSeries& inverse, double kExo, const ModelParams& params,
                     const ForwardOptions& options) {
    const double kInv = source.kind == ActivationSource::Kind::InverseSameK
                            ? kExo
                            : source.inverseKFraction * params.muscle.tendonStiffness;
    return kInv == kExo ? inverse : replay.run(kInv, options.passiveExcess);
}

NeuralSignal neuralInputOf(const ActivationSource& source, const InverseReplay& replay,
                           const StrideSeries& inverse, double kExo, const Stride& stride,
                           const ModelParams& params, const ForwardOptions& options) {
    if (source.kind == ActivationSource::Kind::Signal) return source.signal;
    const StrideSeries drive = driveOf(source, replay, inverse, kExo, params, options);
    return NeuralSignal(NeuralSignalKind::Activation, stride.time, drive.activation,
                        stride.periodic, stride.period);
}

/// §12: the dorsiflexor's replay on the simulated stride `sim`'s angles and demand, added to
/// `summary`; the no-exo condition's summary `noExo` (nullptr: this is it) prices the compensation
void addSimulatedDorsiflexor(StrideSummary& summary, const StrideSeries& sim, const Stride& stride,
                             const AnkleModel& model, const ModelParams& params,
                             const ClutchTiming& clutch, const StrideSummary* noExo, double speed) {
    Stride simStride = stride;
    simStride.time = sim.time;
    simStride.angle = sim.angle;
    simStride.pfMoment.assign(sim.size(), 0.0);
    const Geometry g = calcDorsiflexorGeometry(model, sim.angle);
    addDorsiflexor(
        summary,
        replayDorsiflexor(params.dorsiflexor, simStride, sim, g.length, g.momentArm, clutch),
        params.dorsiflexor.muscle, MetabolicModel::MinettiAlexander);
    applyCompensation(summary, noExo ? noExo->dfWMetNoExo : summary.dfWMet, Compensation::Constant,
                      params.body.mass, speed);
}

/// The summaries of condition `c` (grid point `j`; j = 0 is the no-exo condition whose costs the
/// others are priced against, fs.compensationCost filled there)
void summarizeCondition(ForwardCondition& c, std::size_t j, ForwardStrideResult& fs,
                        const AnkleModel& model, const ModelParams& params, double speed) {
    for (std::size_t s = 0; s < c.run.strides.size(); ++s) {
        const auto summarize = [&](double cost) {
            return summarizeStride(c.run.strides[s], params.muscle, c.kFraction, fs.meanMomentArm,
                                   cost, params.body.mass, speed);
        };
        if (j == 0) fs.compensationCost.push_back(compensationCostOf(summarize(0.0)));
        StrideSummary summary = summarize(fs.compensationCost[s]);
        const StrideSummary* noExo = j == 0 ? nullptr : &fs.conditions.front().summaries[s];
        if (params.hasDorsiflexor)
            addSimulatedDorsiflexor(summary, c.run.strides[s], fs.stride, model, params, fs.clutch,
                                    noExo, speed);
        const double totalNoExo = noExo ? noExo->wTotal : summary.wTotal;
        setWholeBodyChange(summary, totalNoExo, kDefaultPfShare);
        c.summaries.push_back(summary);
    }
}

/// The forward run of `stride` at K_EXO = `kFrac`·K_SEE (one simulation), as every condition of
/// runForward runs: from the inverse replay's fascicle length at that stiffness, driven by
/// `source` (the replay's activation at the source's stiffness, or the given signal).
ForwardRun simulateCondition(const ModelParams& params, const PreparedStride& prepared,
                             const ClutchTiming& clutch, std::shared_ptr<const PathTable> path,
                             double footInertia, std::shared_ptr<const StrideSignals> signals,
                             const Stride& stride, double kFrac, const ActivationSource& source,
                             const ForwardOptions& options) {
    const InverseReplay& replay = prepared.replay;
    const double kExo = kFrac * params.muscle.tendonStiffness;
    const StrideSeries inverse = replay.run(kExo, options.passiveExcess);
    const NeuralSignal neural =
        neuralInputOf(source, replay, inverse, kExo, stride, params, options);
    const double a0 = neural.getValue(stride.time.front());
    return options.engine == ForwardEngine::Simbody
               ? simulateStridesSimbody(params, stride, clutch, neural, kExo,
                                        inverse.fascicleLength.front(), a0, options)
               : simulateStrides(params.muscle, std::move(path), stride, clutch, footInertia,
                                 neural, kExo, inverse.fascicleLength.front(), a0, options,
                                 std::move(signals));
}

/// Refuses a split triceps that runForward cannot simulate (SettingError `triceps`)
void checkTricepsForward(const ForwardOptions& options, const ActivationSource& source,
                         std::size_t strideCount) {
    if (options.mode == ForwardMode::Free && options.engine != ForwardEngine::Fast)
        throw SettingError("triceps", "split",
                           "the split triceps's free foot is simulated on the fast engine only "
                           "(the Simbody engine takes the split under prescribed kinematics)");
    if (source.kind == ActivationSource::Kind::Signal)
        throw SettingError("triceps", "split",
                           "each unit is driven by the split inverse replay's activation; a "
                           "given neural signal drives the lumped unit only");
    if (options.triceps.kneeAngle.size() != strideCount)
        throw SettingError("triceps", "split",
                           "needs one knee-angle series per stride (" +
                               std::to_string(strideCount) + "), got " +
                               std::to_string(options.triceps.kneeAngle.size()));
}

/// The split triceps of condition `c`: both units replayed on the demand of `drive` (the lumped
/// drive's replay), simulated, and summarised per simulated stride
/// (free mode: on the free foot, `foot` the lumped unit's path the exo acts along, the foot's
/// inertia and the stride's signals)
struct FreeFoot {
    std::shared_ptr<const PathTable> exoLine;
    double inertia = 0;
    std::shared_ptr<const StrideSignals> signals;
};
void addTricepsCondition(ForwardCondition& c, const ForwardOptions& options,
                         std::shared_ptr<const PathTable> soleusPath, const Stride& stride,
                         const std::vector<double>& kneeAngle, const TricepsPaths& paths,
                         const ClutchTiming& clutch, const StrideSeries& drive,
                         const ModelParams& params, const FreeFoot& foot) {
    const TricepsParams& t = options.triceps.params;
    const TricepsSeries inverse =
        replayTriceps(t, stride, drive, paths, clutch, options.passiveExcess);
    c.triceps = options.mode == ForwardMode::Free
                    ? simulateTricepsFree(t, std::move(soleusPath), foot.exoLine, stride, kneeAngle,
                                          clutch, inverse, foot.inertia,
                                          c.kFraction * params.muscle.tendonStiffness, options,
                                          foot.signals)
                : options.engine == ForwardEngine::Simbody
                    ? simulateTricepsSimbody(params, t, stride, kneeAngle, clutch, inverse, options)
                    : simulateTriceps(t, std::move(soleusPath), stride, kneeAngle, clutch, inverse,
                                      options);
    const auto summarize = [&](const StrideSeries& s, const MuscleParams& m) {
        return summarizeStride(s, m, c.kFraction, 0, 0, params.body.mass, 0);
    };
    for (const StrideSeries& s : c.triceps.soleus.strides)
        c.soleusSummaries.push_back(summarize(s, t.soleus));
    for (const StrideSeries& s : c.triceps.gastrocnemius.strides)
        c.gastrocnemiusSummaries.push_back(summarize(s, t.gastrocnemius));
}

/// The statistics over strides per grid point and the sweet spot
void summarizeGrid(ForwardResult& result) {
    const std::size_t nk = result.kFractions.size();
    std::vector<double> momentArms;
    for (const ForwardStrideResult& fs : result.strides) momentArms.push_back(fs.meanMomentArm);
    std::vector<std::vector<StrideSummary>> perStiffness(nk);
    for (std::size_t j = 0; j < nk; ++j)
        for (const ForwardStrideResult& fs : result.strides)
            perStiffness[j].insert(perStiffness[j].end(), fs.conditions[j].summaries.begin(),
                                   fs.conditions[j].summaries.end());
    StiffnessSummary summary = summarizeStiffnessGrid(result.kFractions, perStiffness, momentArms);
    result.meanMomentArm = summary.meanMomentArm;
    result.statistics = std::move(summary.statistics);
    result.normalized = std::move(summary.normalized);
    result.sweetSpot = summary.sweetSpot;
}
}  // namespace

ForwardResult runForward(const AnkleModel& model, const ModelParams& params,
                         const std::vector<Stride>& strides, const std::vector<double>& kFractions,
                         const ActivationSource& source, const ForwardOptions& options,
                         double speed, const ForwardProgress& progress) {
    if (strides.empty()) throw InputError("no stride to simulate");
    ForwardResult result;
    result.mode = options.mode;
    result.passiveExcess = options.passiveExcess;
    result.kFractions = normalizeStiffnessGrid(kFractions);
    result.tendonStiffness = params.muscle.tendonStiffness;
    const std::size_t nk = result.kFractions.size();
    const auto path = std::make_shared<const PathTable>(model);
    const double footInertia = model.getFootInertiaAboutAnkle();
    const std::size_t total = strides.size() * nk;
    std::size_t done = 0;
    const bool split = options.triceps.split;
    if (split) checkTricepsForward(options, source, strides.size());
    const auto soleusPath = split ? makeSoleusPathTable(params, options.triceps.params) : nullptr;

    for (std::size_t si = 0; si < strides.size(); ++si) {
        const Stride& stride = strides[si];
        const PreparedStride prepared =
            prepareStride(model, params.muscle, stride, options.clutch, result.warnings);
        const InverseReplay& replay = prepared.replay;
        const auto signals = std::make_shared<const StrideSignals>(stride);  // every stiffness
        ForwardStrideResult fs;
        fs.stride = stride;
        fs.clutch = prepared.clutch();
        fs.meanMomentArm = replay.meanMomentArm();
        const TricepsPaths tricepsPaths =
            split ? calcTricepsPaths(params, options.triceps.params, stride,
                                     options.triceps.kneeAngle[si])
                  : TricepsPaths{};
        for (std::size_t j = 0; j < nk; ++j) {
            const double kFrac = result.kFractions[j];
            ForwardCondition c;
            c.kFraction = kFrac;
            c.run = simulateCondition(params, prepared, fs.clutch, path, footInertia, signals,
                                      stride, kFrac, source, options);
            ++result.simulations;
            summarizeCondition(c, j, fs, model, params, speed);
            if (split) {  // the lumped drive's replay again (the same bits), its demand shared
                const double kExo = kFrac * params.muscle.tendonStiffness;
                const StrideSeries inverse = replay.run(kExo, options.passiveExcess);
                addTricepsCondition(c, options, soleusPath, stride, options.triceps.kneeAngle[si],
                                    tricepsPaths, fs.clutch,
                                    driveOf(source, replay, inverse, kExo, params, options), params,
                                    {path, footInertia, signals});
            }
            ++done;
            if (progress)
                progress(done, total,
                         prepared.label + ", k = " + formatValue("%.3f", kFrac) + ": " +
                             std::to_string(c.run.stats.steps) + " steps, " +
                             std::to_string(c.run.events.size()) + " events");
            fs.conditions.push_back(std::move(c));
        }
        result.strides.push_back(std::move(fs));
    }
    summarizeGrid(result);
    return result;
}

ForwardConditionRun runForwardCondition(const AnkleModel& model, const ModelParams& params,
                                        const Stride& stride, double kFraction,
                                        const ActivationSource& source,
                                        const ForwardOptions& options) {
    if (!(kFraction >= 0) || !std::isfinite(kFraction))
        throw SettingError("kFraction", formatNumber(kFraction), "must be finite and >= 0");
    ForwardConditionRun out;
    out.kFraction = kFraction;
    const PreparedStride prepared =
        prepareStride(model, params.muscle, stride, options.clutch, out.warnings);
    out.clutch = prepared.clutch();
    out.meanMomentArm = prepared.replay.meanMomentArm();
    out.run = simulateCondition(
        params, prepared, out.clutch, std::make_shared<const PathTable>(model),
        model.getFootInertiaAboutAnkle(), std::make_shared<const StrideSignals>(stride), stride,
        kFraction, source, options);
    return out;
}

}  // namespace exotendon
