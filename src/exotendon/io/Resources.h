#pragma once
/// @file
/// Where the program finds its own files (models/, data/): $EXOTENDON_HOME if set, then the
/// install prefix's share/exotendon beside the executable, then the source tree it was built
/// from.

#include <string>

namespace exotendon {

/// Path of the project file `relative` (e.g. "models/baseline.json"); throws InputError listing
/// the places searched when none has it. `argv0` is the program's argv[0] (may be empty).
std::string findResource(const std::string& relative, const std::string& argv0);

}  // namespace exotendon
