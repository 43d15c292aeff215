#include "exotendon/core/ContractionDynamics.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Muscle.h"

namespace exotendon {

PassiveEquilibrium calcPassiveEquilibrium(const MuscleParams& p, double mtuLength) {
    const double free = mtuLength - p.tendonSlackLength;  // L_CE with a slack-length tendon
    const double delta = free - p.optimalFascicleLength;
    if (delta <= 0) return {free, 1.0};
    const double s = p.curves.flWidth * p.optimalFascicleLength;
    const double c = p.maxIsometricForce / (p.tendonStiffness * s * s);
    const double root = std::sqrt(1 + 4 * c * delta);
    return {p.optimalFascicleLength + 2 * delta / (1 + root), 1 / root};
}

double calcForceVelocityHigh(const MuscleParams& p, const ContractionOptions& o) {
    return forceVelocity(p, o.maxLengtheningFactor * p.maxShorteningVelocity);
}

ContractionResult calcContraction(const MuscleParams& p, const ContractionOptions& o,
                                  ContractionBranch branch, double activation,
                                  double fascicleLength, double mtuLength, double mtuVelocity) {
    ContractionResult r{};
    r.tendonForce = tendonForce(p, mtuLength - fascicleLength);
    r.passiveForce = parallelElasticForce(p, fascicleLength);
    r.forceLength = activeForceLength(p, fascicleLength);
    if (branch == ContractionBranch::Active) {
        const double capacity = activation * p.maxIsometricForce * r.forceLength;
        // capacity ≥ C_off > 0 and D/C within (fvLow, fvHigh) while the branch is active; the
        // clamp only guards the inverse against rounding at a located switch.
        const double fv = std::clamp((r.tendonForce - r.passiveForce) / capacity, o.fvLow,
                                     calcForceVelocityHigh(p, o));
        r.fascicleVelocity = inverseForceVelocity(p, fv);
    } else {
        const PassiveEquilibrium eq = calcPassiveEquilibrium(p, mtuLength);
        r.fascicleVelocity =
            eq.slope * mtuVelocity + (eq.fascicleLength - fascicleLength) / o.passiveTimeConstant;
    }
    r.forceVelocity = forceVelocity(p, r.fascicleVelocity);
    r.activeForce = activeFiberForce(p, activation, r.forceLength, r.forceVelocity);
    return r;
}

std::array<double, kContractionWitnessCount> calcContractionWitnesses(
    const MuscleParams& p, const ContractionOptions& o, ContractionBranch branch, double activation,
    double fascicleLength, double mtuLength) {
    const double capacity = activation * p.maxIsometricForce * activeForceLength(p, fascicleLength);
    const double demand =
        tendonForce(p, mtuLength - fascicleLength) - parallelElasticForce(p, fascicleLength);
    const double threshold =
        (branch == ContractionBranch::Active ? o.capacityOff : o.capacityOn) * p.maxIsometricForce;
    // The demand bounds use max(C, C_thr): in the passive branch with C → 0 the tendon relaxes to
    // D = 0, and D ∓ fv·C would hover at zero (a storm of spurious roots); with the floor they
    // keep a margin of 0.05·C_on and 1.5·C_on there. In the active branch C ≥ C_off = C_thr.
    const double bound = std::max(capacity, threshold);
    return {capacity - threshold, demand - o.fvLow * bound,
            calcForceVelocityHigh(p, o) * bound - demand};
}

ContractionBranch selectContractionBranch(
    const MuscleParams& p, const ContractionOptions& o, ContractionBranch current,
    double activation, double fascicleLength, double mtuLength,
    const std::array<int, kContractionWitnessCount>& crossing) {
    const auto w = calcContractionWitnesses(p, o, current, activation, fascicleLength, mtuLength);
    bool allPositive = true;
    for (int k = 0; k < kContractionWitnessCount; ++k) {
        const bool positive = crossing[k] != 0 ? crossing[k] > 0 : w[k] > 0;
        allPositive = allPositive && positive;
    }
    return allPositive ? ContractionBranch::Active : ContractionBranch::Passive;
}

ContractionBranch initialContractionBranch(const MuscleParams& p, const ContractionOptions& o,
                                           double activation, double fascicleLength,
                                           double mtuLength) {
    return selectContractionBranch(p, o, ContractionBranch::Passive, activation, fascicleLength,
                                   mtuLength, {0, 0, 0});
}

}  // namespace exotendon
