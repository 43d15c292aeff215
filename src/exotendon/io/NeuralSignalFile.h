#pragma once
/// @file
/// Reading a neural input for the forward simulation (§8) from a file.

#include <string>

#include "exotendon/core/ActivationDynamics.h"
#include "exotendon/core/Stride.h"

namespace exotendon {

/// A neural signal from a CSV/.sto file with `time` [s] and exactly one of the columns
/// `activation` (used as given) or `excitation` (through the activation dynamics), values in
/// [0, 1], at least 4 rows; periodic with `stride`'s period when the stride is periodic and the
/// file spans less than one period. Throws InputError naming the file, row and column at fault.
NeuralSignal loadNeuralSignal(const std::string& path, const Stride& stride);

}  // namespace exotendon
