#pragma once
/// @file
/// The knee columns a stride CSV may carry (§13.2, §13.3): `knee_angle` [rad] or
/// `knee_angle_deg` [deg], flexion positive (OpenSim's `knee_angle_r`), and `knee_moment`
/// [N·m], the net knee moment, flexion positive. The embedded default stride has both
/// (data/README.md).

#include <optional>
#include <string>
#include <vector>

#include "exotendon/core/Stride.h"

namespace exotendon {

/// How a file's knee columns are signed (§13.2). The program reads the knee flexion positive
/// (Rajagopal2016's `knee_angle_r`, its ID moment in the coordinate's direction); gait2392-derived
/// models (OpenSim's subject01, Gait10dof18musc) have it flexion negative. Never guessed: the
/// user says which (`--knee-flexion-sign`), and a knee that does not read flexion positive is
/// refused (kneeSignMismatch).
enum class KneeFlexionSign {
    Positive,  ///< as written (the default)
    Negative   ///< the knee angle and the knee moment both negated on reading
};

/// "positive" or "negative"; otherwise a SettingError of `kneeFlexionSign`.
KneeFlexionSign parseKneeFlexionSign(const std::string& name);
/// "positive" or "negative"
const char* toString(KneeFlexionSign sign);

/// A walking knee flexes 60–70° in swing: a knee angle whose largest magnitude is a flexion of
/// more than this [deg] below zero is flexion negative (the program's threshold, not a published
/// value).
inline constexpr double kMinKneeFlexionDeg = 20.0;

/// `angle` and `moment` as read with `sign` (both negated for Negative), in place.
void applyKneeFlexionSign(KneeFlexionSign sign, std::vector<double>& angle,
                          std::vector<double>& moment);

/// Why the knee angle `angle` [rad], read with `sign`, is not flexion positive: empty when its
/// largest magnitude is not below −kMinKneeFlexionDeg; else "the knee angle reaches … deg,
/// flexion negative …" naming the convention and the {kneeFlexionSign} to give.
std::string kneeSignMismatch(const std::vector<double>& angle, KneeFlexionSign sign);

/// The knee's series of one stride, one value per sample.
struct StrideKnee {
    std::vector<double> angle;   ///< knee flexion θ_K [rad]
    std::vector<double> moment;  ///< net knee moment m_K [N·m], flexion positive
};

/// The knee columns of the stride CSV `path` for `stride` (loadStrideCsv of the same file):
/// none (nullopt) when the file has neither; both or neither (InputError naming the missing
/// column); degrees converted; a last row the stride dropped as a repeat of the first dropped
/// too. Throws InputError if the row count matches neither.
std::optional<StrideKnee> loadStrideKnee(const std::string& path, const Stride& stride);

}  // namespace exotendon
