#include "exotendon/core/Compensation.h"

#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"

namespace exotendon {

const char* toString(Compensation c) { return c == Compensation::Muscle ? "muscle" : "constant"; }

Compensation parseCompensation(const std::string& name) {
    if (name == "constant") return Compensation::Constant;
    if (name == "muscle") return Compensation::Muscle;
    throw SettingError("compensation", name, "unknown choice; known: constant, muscle");
}

double deviceMassWork(double massPerLeg, double wTotalNoDevice, double pfShare) {
    if (!(massPerLeg > 0) || !(pfShare > 0)) return 0.0;
    const double wholeBody = 2 * wTotalNoDevice / pfShare;  // both legs' strides [J]
    return kDeviceMassCostPerKg * 2 * massPerLeg * wholeBody / 2;
}

void checkDeviceMass(double massPerLeg, double pfShare) {
    if (!(std::isfinite(massPerLeg) && massPerLeg >= 0 && massPerLeg <= kMaxDeviceMassPerLeg))
        throw SettingError("deviceMass", formatNumber(massPerLeg),
                           "the device's mass per leg must lie in [0, " +
                               formatNumber(kMaxDeviceMassPerLeg) +
                               "] kg (the largest foot load of the added-mass coefficient's "
                               "source, docs/model.md §13.4; 500 would be grams)");
    if (massPerLeg > 0 && !(pfShare > 0))
        throw SettingError("deviceMass", formatNumber(massPerLeg),
                           "a device mass is priced through the whole-body estimate and needs a "
                           "plantarflexor share {pfShare} > 0");
}

}  // namespace exotendon
