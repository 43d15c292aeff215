#pragma once
// M_bio parameters (§2) built by hand for tests that must not depend on the model-file
// loader; tests of the loader check that models/baseline.json gives the same values.
#include "exotendon/core/ModelParams.h"

namespace exotendon::test {

inline ModelParams baselineParams() {
    ModelParams p;
    p.name = "M_bio";
    p.body.mass = 70.0;
    p.body.height = 1.70;
    p.body.shankLength = 0.40;
    p.body.shankMassFraction = 0.0465;
    p.body.shankComFraction = 0.433;
    p.body.shankGyrationFraction = 0.302;
    p.body.footMassFraction = 0.0145;
    p.body.footLengthFraction = 0.152;
    p.body.footComFraction = 0.50;
    p.body.footGyrationFraction = 0.475;
    p.muscle.maxIsometricForce = 6000.0;
    p.muscle.maxShorteningVelocity = 0.326;
    p.muscle.optimalFascicleLength = 0.039528;
    p.muscle.tendonSlackLength = 0.326472;
    p.muscle.tendonStiffness = 315400.0;
    p.muscle.curves.curveSet = "geyer2010";
    p.muscle.curves.flWidth = 0.56;
    p.muscle.curves.flResidual = 0.05;
    p.muscle.curves.fvShapeK = 5.0;
    p.muscle.curves.fvEccentricN = 1.5;
    p.muscle.curves.fvEccentricSlope = 7.56;
    p.geometry.mtuRestLength = 0.366;
    p.muscle.metabolics = {250000.0, 1059.7, 0.67};
    p.geometry.insertionPosterior = 0.041;
    // the dorsiflexor of models/baseline.json (docs/model.md §12)
    p.hasDorsiflexor = true;
    p.dorsiflexor.muscle = p.muscle;  // the curves are the plantarflexors'
    p.dorsiflexor.muscle.maxIsometricForce = 2116.8;
    p.dorsiflexor.muscle.maxShorteningVelocity = 0.8184;
    p.dorsiflexor.muscle.optimalFascicleLength = 0.08184;
    p.dorsiflexor.muscle.tendonSlackLength = 0.28424;
    p.dorsiflexor.muscle.tendonStiffness = 151984.0;
    p.dorsiflexor.muscle.metabolics = {250000.0, 1059.7, 0.7};
    p.dorsiflexor.mtuRestLength = 0.36608;
    p.dorsiflexor.insertionAnterior = 0.04;
    return p;
}

}  // namespace exotendon::test
