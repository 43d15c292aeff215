#pragma once
/// @file
/// Design files (JSON, docs/design.md): the device family, the base design, the map, the
/// constraints and the optimiser in one document. Every key is checked by name: an unknown key,
/// a key given twice, a value of the wrong type or out of range is refused with an InputError
/// naming the file and the field (e.g. "constraints.max_exo_torque_Nm"), and a JSON syntax error
/// with its line and column. Also the command-line forms of the same values.
///
/// Example:
/// @code
/// {
///   "family": "bilinear",
///   "design": {"k": 0.3, "k2": 1.0, "knee": 8, "lever": 1, "engage": "auto", "disengage": "auto"},
///   "map": {"k": "0:0.05:1", "knee": "2:2:16"},
///   "constraints": {"max_exo_torque_Nm": 80, "no_force_deficit": true},
///   "optimise": true,
///   "optimiser": {"max_evaluations": 200}
/// }
/// @endcode

#include <string>

#include "exotendon/core/DesignSpace.h"

namespace exotendon {

/// The spec of the JSON `text`; `source` names it in errors. Fields not given keep the values of
/// `defaults` (family linear, defaultDesign(), nothing mapped, no constraints). The result is
/// validated (validate(DesignSpec)).
DesignSpec parseDesignJson(const std::string& text, const std::string& source,
                           const DesignSpec& defaults);

/// parseDesignJson of the file at `path` (InputError if it cannot be read).
DesignSpec loadDesignFile(const std::string& path, const DesignSpec& defaults);

/// A ratchet event value as written: `auto`, `PCT` or `PCT%` (stride %), `ANGLEdeg`; sets the
/// kind and the value (in % or deg) of `param` (Engage or Disengage) in `design`. `what` names
/// the field or option in errors.
void setEventValue(Design& design, DesignParam param, const std::string& text,
                   const std::string& what);

/// Table knots as written on the command line: `x_mm:F_N,x_mm:F_N,...` (e.g. `0:0,5:200,10:900`);
/// stretches returned in m, forces in N. Throws InputError naming `what`.
void parseTableKnots(const std::string& text, const std::string& what, std::vector<double>& stretch,
                     std::vector<double>& force);

}  // namespace exotendon
