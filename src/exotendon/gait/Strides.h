#pragma once
/// @file
/// Strides from a trial (§1, §6.3, §10): cut at heel strikes, the whole trial as one
/// periodic stride, or read from a stride CSV; optional cubic resampling; averaging.

#include <cstddef>
#include <string>
#include <vector>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Stride.h"
#include "exotendon/gait/Trial.h"

namespace exotendon {

/// The shortest stride accepted [s]. Human strides last about 0.8-1.6 s even when running; a
/// "stride" below 0.2 s is two heel strikes of one contact, a wrong threshold or a wrong time
/// unit. Shorter strides are refused (InputError naming the stride, its heel strikes and span).
inline constexpr double kMinStrideDuration = 0.2;
/// The fewest samples a stride may have (the trial's own samples inside it, also when it is
/// resampled; and the fewest --resample points). Fewer are refused: the clutch rule, the
/// turning points and the difference operator mean nothing on a handful of points.
inline constexpr std::size_t kMinStrideSamples = 10;

/// The longest stride accepted [s]. Human strides last 0.8-1.6 s, the slowest walking about 2 s;
/// a longer "stride" is a wrong time unit (milliseconds: said so when the stride scaled by 1e-3
/// would be plausible) or heel strikes missed. Longer strides are refused.
inline constexpr double kMaxStrideDuration = 3.0;

/// Throws InputError (naming `source`, `line` when not 0, and what was expected) unless the
/// stride lasts kMinStrideDuration to kMaxStrideDuration and has at least kMinStrideSamples
/// samples.
void checkStrideSize(const std::string& source, const std::string& what, double duration,
                     std::size_t samples, std::size_t line = 0);

/// Strides between consecutive heel strikes `heelStrikes` [s] (at least two, inside the trial).
/// resample = 0: each stride keeps the trial's own samples from the first at or after its heel
/// strike to the last at or before the next (non-periodic), found in one pass over the trial
/// (linear in its length). resample = N: N points spanning
/// exactly [HS_k, HS_{k+1}], both ends included, by cubic spline through the trial. Heel strikes
/// outside the trial's time range are skipped with a warning. Warns when a stride has fewer than
/// 1000 samples (the stiff tendon amplifies difference errors on sparse data). Refuses a stride
/// shorter than kMinStrideDuration or with fewer than kMinStrideSamples trial samples.
std::vector<Stride> cutStrides(const Trial& trial, const std::vector<double>& heelStrikes,
                               std::size_t resample, Warnings& warnings);

/// The whole trial as one periodic stride, period N·Δt (the grid must be uniform to 1e-6
/// relative, beyond the rounding of the time values themselves). A last sample that repeats the
/// first (same angle and moment) is dropped with a warning, and then the period is t_{N−1} − t_0
/// of the original samples. At least kMinStrideSamples samples, kMinStrideDuration to
/// kMaxStrideDuration. `lines` and `file` (optional): the file line of each sample and the file
/// named in messages (default `source`).
Stride periodicStride(std::vector<double> time, std::vector<double> angle,
                      std::vector<double> pfMoment, const std::string& source, Warnings& warnings,
                      const std::vector<std::size_t>& lines = {}, const std::string& file = "");

/// A stride CSV with columns `time` [s], `ankle_angle` [rad] or `ankle_angle_deg` [deg] and
/// `pf_moment` [N·m, plantarflexion positive]; periodic or not, used sample for sample. At least
/// kMinStrideSamples samples, kMinStrideDuration to kMaxStrideDuration, no duplicated or jittered
/// frame (checkTimeSteps).
Stride loadStrideCsv(const std::string& path, bool periodic, Warnings& warnings);

/// `stride` resampled to n points by cubic spline: periodic strides to n points of a uniform
/// grid over one period (no repeated end), others to n points spanning the same interval;
/// n ≥ kMinStrideSamples.
Stride resampleStride(const Stride& stride, std::size_t n);

/// Mean ± SD (n − 1) of several strides on a common grid of n points over 0-100 % of each
/// stride (each resampled first).
struct StrideAverage {
    std::vector<double> percent;               ///< stride phase [%]
    std::vector<double> angleMean, angleSd;    ///< [rad]
    std::vector<double> momentMean, momentSd;  ///< [N·m]
    double meanDuration = 0;                   ///< [s]
};
StrideAverage averageStrides(const std::vector<Stride>& strides, std::size_t n);

}  // namespace exotendon
