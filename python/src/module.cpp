// exotendon._core: the C++ library's façade (<exotendon/api.h>) for Python (pybind11). The
// Python package python/exotendon wraps it in its own API (docs/python.md); these files convert
// and release the GIL, nothing more: every number comes from the same façade calls as the
// program's.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include "Convert.h"
#include "exotendon/api/Defaults.h"
#include "exotendon/core/Compensation.h"
#include "exotendon/core/Metabolics.h"

PYBIND11_MODULE(_core, m) {
    using namespace exotendon;
    using namespace exotendon::python;
    m.doc() = "exotendon's C++ library (use the package exotendon, not this module)";
    registerExceptions(m);
    bindInputs(m);
    bindRuns(m);
    py::dict defaults;  // the program's defaults (api/Defaults.h), for the package's keywords
    defaults["metabolics"] = metabolicModelName(kDefaults.metabolics);
    defaults["compensation"] = toString(kDefaults.compensation);
    defaults["pf_share"] = kDefaults.pfShare;
    defaults["prominence_deg"] = kDefaults.prominenceDeg;
    defaults["side"] = std::string(1, kDefaults.side);
    defaults["grf_threshold_N"] = kDefaults.grfThreshold;
    m.attr("defaults") = defaults;
}
