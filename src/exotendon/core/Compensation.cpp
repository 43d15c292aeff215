#include "exotendon/core/Compensation.h"

#include "exotendon/core/Errors.h"

namespace exotendon {

const char* toString(Compensation c) { return c == Compensation::Muscle ? "muscle" : "constant"; }

Compensation parseCompensation(const std::string& name) {
    if (name == "constant") return Compensation::Constant;
    if (name == "muscle") return Compensation::Muscle;
    throw ParameterError("compensation", name, "unknown choice; known: constant, muscle");
}

}  // namespace exotendon
