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
/// file spans less than one period. The file is on the stride's time base (never shifted to
/// it): it must cover the stride from its first sample to its end — a wrapped periodic file may
/// end up to 1.5 of its longest step before the period's end. Throws InputError naming the file,
/// line and column at fault (the time ranges of file and stride for a time base that does not
/// cover the stride).
NeuralSignal loadNeuralSignal(const std::string& path, const Stride& stride);

}  // namespace exotendon
