#include "exotendon/core/PassiveExcess.h"

#include <algorithm>

#include "exotendon/core/ContractionDynamics.h"
#include "exotendon/core/Muscle.h"

namespace exotendon {

const char* toString(PassiveExcessPolicy policy) {
    return policy == PassiveExcessPolicy::Compensate ? "compensate" : "deviate";
}

UnitState calcUnitState(const MuscleParams& p, double mtuLength, double demandForce) {
    const double tendonLength = tendonLengthAtForce(p, demandForce);
    const double fascicleLength = mtuLength - tendonLength;
    if (!(parallelElasticForce(p, fascicleLength) > demandForce))
        return {fascicleLength, tendonLength, demandForce, false};
    const PassiveEquilibrium eq = calcPassiveEquilibrium(p, mtuLength);
    const double tendon = mtuLength - eq.fascicleLength;
    return {eq.fascicleLength, tendon, tendonForce(p, tendon), true};
}

double passiveExcessForce(double force, double passiveForce, double demandForce) {
    return passiveForce > demandForce ? std::max(0.0, force - demandForce) : 0.0;
}

}  // namespace exotendon
