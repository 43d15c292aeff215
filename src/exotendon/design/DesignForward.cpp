#include "exotendon/design/DesignForward.h"

#include "exotendon/core/Errors.h"
#include "exotendon/design/DesignMap.h"
#include "exotendon/model/AnkleModel.h"

namespace exotendon {

namespace {
double meanOf(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// The split's units on every stride of `evaluator` with `design`: simulated (prescribed) and
// compared with their inverse replays, into `out`
void simulateDesignTriceps(const DesignEvaluator& evaluator, const ModelParams& params,
                           const Design& design, const ForwardOptions& fo,
                           const std::vector<ClutchTiming>& timings, DesignForwardResult& out) {
    const DesignSpec& spec = evaluator.spec();
    const TricepsParams& t = spec.triceps.params;
    const double kFraction = spec.family.hasStiffness() ? design[DesignParam::K] : 0.0;
    const auto soleusPath = makeSoleusPathTable(params, t);
    const std::vector<TricepsSeries> inverse = evaluator.tricepsSeries(design);
    for (std::size_t j = 0; j < inverse.size(); ++j) {
        const Stride& stride = evaluator.strides()[j].stride();
        const TricepsForwardRun run = simulateTriceps(
            t, soleusPath, stride, spec.triceps.kneeAngle.at(j), timings[j], inverse[j], fo);
        const TricepsSeries& noExo = evaluator.splits().at(j)->noExoUnits();
        const auto compare = [&](const StrideSeries& inv, const StrideSeries& fwd,
                                 const StrideSeries& none, const MuscleParams& m,
                                 UnitForwardCheck& check) {
            const auto summarize = [&](const StrideSeries& s) {
                return summarizeStride(s, m, kFraction, 0, 0, params.body.mass, 0, spec.metabolics);
            };
            check.inverse.push_back(summarize(inv));
            check.forward.push_back(summarize(fwd));
            check.deviation.push_back(maxRelativeDeviation(check.inverse.back(),
                                                           check.forward.back(), summarize(none),
                                                           stride.size(), meanOf(inv.momentArm)));
        };
        compare(inverse[j].soleus, run.soleus.strides.at(0), noExo.soleus, t.soleus, out.soleus);
        compare(inverse[j].gastrocnemius, run.gastrocnemius.strides.at(0), noExo.gastrocnemius,
                t.gastrocnemius, out.gastrocnemius);
    }
}
}  // namespace

DesignForwardResult simulateDesign(const DesignEvaluator& evaluator, const AnkleModel& model,
                                   const ModelParams& params, const Design& design,
                                   const ForwardOptions& options) {
    const ExoDevice device = evaluator.forwardDevice(design);
    const DesignSpec& spec = evaluator.spec();
    const auto path = std::make_shared<const PathTable>(model);
    const std::vector<StrideSeries> inverse = evaluator.series(design);
    const double kFraction = spec.family.hasStiffness() ? design[DesignParam::K] : 0.0;
    ForwardOptions fo = options;
    fo.strideCount = 1;
    fo.passiveExcess = spec.passiveExcess;
    fo.clutch = evaluator.clutchOptions(design);
    // the clutch timing the inverse replay of `design` takes on each stride
    const std::vector<ClutchTiming> timings = evaluator.clutchTimings(design);
    const double footInertia = model.getFootInertiaAboutAnkle();
    DesignForwardResult out;
    for (std::size_t j = 0; j < evaluator.strides().size(); ++j) {
        const PreparedStride& p = evaluator.strides()[j];
        const Stride& stride = p.stride();
        const NeuralSignal neural(NeuralSignalKind::Activation, stride.time, inverse[j].activation,
                                  stride.periodic, stride.period);
        const double l0 = inverse[j].fascicleLength.front();
        const double a0 = neural.getValue(stride.time.front());
        ForwardRun run = fo.engine == ForwardEngine::Simbody
                             ? simulateStridesSimbodyWithDevice(params, stride, timings[j], neural,
                                                                device, l0, a0, fo)
                             : simulateStridesWithDevice(params.muscle, path, stride, timings[j],
                                                         footInertia, neural, device, l0, a0, fo);
        // the device's K_EXO as the inverse series carries it (ExoAssistance::stiffness: the
        // linear law's K, else 0); it labels the summary (k_exo, k_rot), nothing simulated
        for (StrideSeries& s : run.strides) s.exoStiffness = inverse[j].exoStiffness;
        // each stride's own C, from its no-exo replay (as the map costs it)
        const double c = compensationCostOf(evaluator.noExo()[j]);
        const auto summarize = [&](const StrideSeries& s) {
            return summarizeStride(s, params.muscle, kFraction, p.replay.meanMomentArm(), c,
                                   params.body.mass, spec.speed, spec.metabolics);
        };
        out.inverse.push_back(summarize(inverse[j]));
        out.forward.push_back(summarize(run.strides.at(0)));
        out.runs.push_back(std::move(run));
    }
    if (spec.triceps.split && fo.mode == ForwardMode::Prescribed)
        simulateDesignTriceps(evaluator, params, design, fo, timings, out);
    return out;
}

}  // namespace exotendon
