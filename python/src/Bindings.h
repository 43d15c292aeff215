#pragma once
// The parts of the Python module exotendon._core (module.cpp registers them): the inputs (models,
// strides from files or arrays: Inputs.cpp) and the pipelines (sweep, forward, design,
// calibrate: Runs.cpp). Each binds the façade (<exotendon/api.h>) and converts; no number is
// computed here.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "exotendon/api/Warning.h"

namespace exotendon::python {

namespace py = pybind11;

void bindInputs(py::module_& module);
void bindRuns(py::module_& module);

/// The façade's warning records as Python tuples (code, parameter, text).
py::list warningList(const std::vector<Warning>& warnings);

}  // namespace exotendon::python
