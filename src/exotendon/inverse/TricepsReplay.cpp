#include "exotendon/inverse/TricepsReplay.h"

#include <string>

#include "exotendon/core/Differences.h"
#include "exotendon/core/Errors.h"
#include "exotendon/inverse/InverseReplay.h"

namespace exotendon {

TricepsPaths calcTricepsPaths(const ModelParams& model, const TricepsParams& triceps,
                              const Stride& stride, const std::vector<double>& kneeFlexion) {
    TricepsPaths p;
    p.soleus = calcSoleusGeometry(model, triceps, stride.angle);
    GastrocnemiusSeries g =
        gastrocnemiusSeries(triceps.gastrocnemiusPath, stride.angle, kneeFlexion);
    p.gastrocnemius.length = std::move(g.length);
    p.gastrocnemius.momentArm = std::move(g.ankleMomentArm);
    p.gastrocnemiusKneeMomentArm = std::move(g.kneeMomentArm);
    p.kneeFlexion = kneeFlexion;
    return p;
}

TricepsSeries replayTriceps(const TricepsParams& triceps, const Stride& stride,
                            const StrideSeries& pf, const TricepsPaths& paths,
                            const ClutchTiming& clutch, PassiveExcessPolicy policy) {
    const std::size_t n = stride.size();
    if (pf.pfMomentDemand.size() != n || paths.soleus.momentArm.size() != n ||
        paths.gastrocnemius.momentArm.size() != n || paths.gastrocnemiusKneeMomentArm.size() != n)
        throw InputError("triceps replay: the replay, the paths and stride " +
                         std::to_string(stride.index) + " differ in length");
    Stride soleus = stride, gastrocnemius = stride;
    for (std::size_t i = 0; i < n; ++i) {
        const double rS = paths.soleus.momentArm[i], rG = paths.gastrocnemius.momentArm[i];
        const TricepsShare share =
            shareByEqualStress(pf.pfMomentDemand[i], triceps.soleus.maxIsometricForce, rS,
                               triceps.gastrocnemius.maxIsometricForce, rG);
        soleus.pfMoment[i] = share.soleusForce * rS;
        gastrocnemius.pfMoment[i] = share.gastrocnemiusForce * rG;
    }
    TricepsSeries out;
    InverseReplay(triceps.soleus, soleus, paths.soleus.length, paths.soleus.momentArm, clutch)
        .run(0.0, policy, out.soleus);
    InverseReplay(triceps.gastrocnemius, gastrocnemius, paths.gastrocnemius.length,
                  paths.gastrocnemius.momentArm, clutch)
        .run(0.0, policy, out.gastrocnemius);
    out.gastrocnemiusKneeMoment.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        out.gastrocnemiusKneeMoment[i] =
            out.gastrocnemius.mtuForce[i] * paths.gastrocnemiusKneeMomentArm[i];
    out.kneeFlexion = paths.kneeFlexion;
    return out;
}

KneeDemandSeries kneeDemands(const std::vector<double>& netKneeMoment,
                             const TricepsSeries& series) {
    const std::size_t n = series.gastrocnemiusKneeMoment.size();
    if (netKneeMoment.size() != n)
        throw SettingError("kneeMoment", "",
                           "needs one net knee moment per sample (" + std::to_string(n) +
                               "), got " + std::to_string(netKneeMoment.size()));
    KneeDemandSeries d{std::vector<double>(n), std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) {
        const KneeDemand k =
            decomposeKneeMoment(netKneeMoment[i], series.gastrocnemiusKneeMoment[i]);
        d.flexors[i] = k.flexors, d.extensors[i] = k.extensors;
    }
    return d;
}

StrideSeries replayKneeMuscle(const TricepsParams& triceps, bool flexor,
                              const std::vector<double>& demand, const StrideSeries& like,
                              const std::vector<double>& kneeFlexion) {
    const char* name = flexor ? "knee_flexor" : "knee_extensor";
    if (!triceps.hasKneeMuscles)
        throw SettingError(name, "", "the triceps file gives no knee muscles (§13.3)");
    const std::size_t n = like.time.size();
    if (demand.size() != n || kneeFlexion.size() != n)
        throw SettingError("kneeAngle", "",
                           "the knee muscles need one knee angle and demand per sample (" +
                               std::to_string(n) + ")");
    const KneeMuscleParams& unit = flexor ? triceps.kneeFlexor : triceps.kneeExtensor;
    Stride stride;
    stride.time = like.time, stride.angle = kneeFlexion, stride.pfMoment = demand;
    stride.periodic = like.periodic, stride.period = like.period;
    stride.source = name;
    InverseReplay replay(unit.muscle, stride, kneeMuscleLength(unit, flexor, kneeFlexion),
                         std::vector<double>(n, unit.momentArm), ClutchTiming{});
    return replay.run(0.0, PassiveExcessPolicy::Deviate);
}

namespace {

/// The knee muscles' summaries on the demands of `series`; returns W_met,knee of `metabolics`.
double priceKneeMuscles(const TricepsParams& triceps, const TricepsSeries& series,
                        const std::vector<double>& netKneeMoment, double bodyMass,
                        MetabolicModel metabolics, StrideSummary& flexor, StrideSummary& extensor) {
    const KneeDemandSeries d = kneeDemands(netKneeMoment, series);
    const StrideSeries& like = series.gastrocnemius;
    const auto summary = [&](bool isFlexor, const std::vector<double>& demand) {
        const KneeMuscleParams& unit = isFlexor ? triceps.kneeFlexor : triceps.kneeExtensor;
        const StrideSeries s =
            replayKneeMuscle(triceps, isFlexor, demand, like, series.kneeFlexion);
        return summarizeStride(s, unit.muscle, 0, 0, 0, bodyMass, 0, metabolics);
    };
    flexor = summary(true, d.flexors);
    extensor = summary(false, d.extensors);
    return flexor.wMet + extensor.wMet;
}

}  // namespace

TricepsSummary summarizeTriceps(const TricepsParams& triceps, const TricepsSeries& withExo,
                                const TricepsSeries& noExo,
                                const std::vector<double>& netKneeMoment, KneeCompensation pricing,
                                double compensationCost, double bodyMass,
                                MetabolicModel metabolics) {
    const StrideSeries& gas = withExo.gastrocnemius;
    const auto summary = [&](const StrideSeries& s, const MuscleParams& m) {
        return summarizeStride(s, m, 0, 0, 0, bodyMass, 0, metabolics);
    };
    TricepsSummary r;
    r.soleus = summary(withExo.soleus, triceps.soleus);
    r.gastrocnemius = summary(gas, triceps.gastrocnemius);
    for (std::size_t i = 0; i < r.wMetModel.size(); ++i)
        r.wMetModel[i] = r.soleus.wMetModel[i] + r.gastrocnemius.wMetModel[i];
    r.wMet = r.soleus.wMet + r.gastrocnemius.wMet;
    r.intGastrocnemiusKneeMoment =
        integrateTrapezoid(gas.time, withExo.gastrocnemiusKneeMoment, gas.periodic, gas.period);
    r.wCompKneeConstant = kneeCompensationConstant(
        gas.time, netKneeMoment, noExo.gastrocnemiusKneeMoment, withExo.gastrocnemiusKneeMoment,
        gas.periodic, gas.period, compensationCost);
    r.wCompKnee = pricing == KneeCompensation::Constant ? r.wCompKneeConstant : 0.0;
    if (pricing == KneeCompensation::Muscle) {
        StrideSummary flexorNoExo, extensorNoExo;
        const double wMetKnee = priceKneeMuscles(triceps, withExo, netKneeMoment, bodyMass,
                                                 metabolics, r.kneeFlexor, r.kneeExtensor);
        r.wMetKneeNoExo = priceKneeMuscles(triceps, noExo, netKneeMoment, bodyMass, metabolics,
                                           flexorNoExo, extensorNoExo);
        r.wCompKneeMuscle = wMetKnee - r.wMetKneeNoExo;
        r.wCompKnee = r.wCompKneeMuscle;
    }
    return r;
}

}  // namespace exotendon
