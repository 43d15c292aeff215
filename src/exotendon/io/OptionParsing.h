#pragma once
/// @file
/// @internal (not installed: a part of the program, apps/exotendon)
/// Parsers of command-line values that carry meaning (§5, §7): the stiffness grid, clutch
/// event placements and lists of times. Each throws InputError naming the option and saying what
/// was expected.

#include <string>
#include <vector>

#include "exotendon/core/Clutch.h"

namespace exotendon {

/// The largest stiffness fraction accepted (100 × K_SEE ≈ 31.5 kN/mm: far beyond any
/// exoskeleton; §5 sweeps 0 … 1). A bound keeps K_EXO·ΔL finite downstream.
inline constexpr double kMaxStiffnessFraction = 100.0;

/// Stiffness grid as fractions of K_SEE: `start:step:stop` (inclusive of stop within 1e-9·step;
/// at most 100 001 points) or a comma-separated list (`0,0.2,0.5`). Values must be finite,
/// ≥ 0 and ≤ kMaxStiffnessFraction; a range needs step > 0 and stop ≥ start. `option` names the
/// value in errors (a program passes its option, e.g. "--stiffness").
std::vector<double> parseStiffnessGrid(const std::string& text,
                                       const std::string& option = "stiffnessGrid");

/// The largest rotational stiffness accepted [N·m/rad] (≈ 190 × K_SEE·r̄² of M_bio).
inline constexpr double kMaxRotationalStiffness = 1e5;

/// Stiffness grid in device units, K_EXO·r̄² [N·m/rad], in the same forms as parseStiffnessGrid;
/// values finite, ≥ 0 and ≤ kMaxRotationalStiffness. `option` names the value in errors (the
/// program passes "--stiffness-rot").
std::vector<double> parseRotationalStiffnessGrid(
    const std::string& text, const std::string& option = "rotationalStiffnessGrid");

/// A clutch event: `PCT` or `PCT%` (stride percentage, 0 ≤ PCT < 100) or `ANGLEdeg` (ankle angle
/// in degrees, dorsiflexion positive, e.g. `-2deg`), or `auto`. `option` names the option in
/// errors (e.g. "--engage").
ClutchEventSpec parseClutchEvent(const std::string& text, const std::string& option);

/// `engage` and `disengage` parsed by parseClutchEvent into `clutch`, named in errors as
/// `engageOption` and `disengageOption` (the program passes "--engage" and "--disengage"). Two
/// stride percentages must come in order (disengage after engage): otherwise the clutch would hold
/// for no part of the stride, and the error says so.
void parseClutchEvents(const std::string& engage, const std::string& disengage,
                       ClutchOptions& clutch, const std::string& engageOption = "engage",
                       const std::string& disengageOption = "disengage");

/// Comma-separated finite numbers (e.g. heel-strike times [s]); `option` names it in errors.
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

}  // namespace exotendon
