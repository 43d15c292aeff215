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
    return out;
}

TricepsSummary summarizeTriceps(const TricepsParams& triceps, const TricepsSeries& withExo,
                                const TricepsSeries& noExo,
                                const std::vector<double>& netKneeMoment, KneeCompensation pricing,
                                double compensationCost, double bodyMass,
                                MetabolicModel metabolics) {
    if (pricing == KneeCompensation::Muscle)
        throw SettingError("knee-compensation", "muscle",
                           "the lumped knee flexor and extensor are not built yet; choose none "
                           "or constant");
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
    return r;
}

}  // namespace exotendon
