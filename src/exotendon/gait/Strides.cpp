#include "exotendon/gait/Strides.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "exotendon/core/CubicSpline.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/Table.h"

namespace exotendon {

namespace {

void warnIfSparse(const Stride& s, Warnings& warnings) {
    if (s.size() < 1000)
        warnings.push_back("stride " + std::to_string(s.index) + " has " +
                           std::to_string(s.size()) +
                           " samples; the stiff tendon amplifies difference errors on sparse "
                           "data: consider resampling ({resample} 1000)");
}
}  // namespace

void checkStrideSize(const std::string& source, const std::string& what, double duration,
                     std::size_t samples, std::size_t line) {
    if (!(duration >= kMinStrideDuration))
        throw InputError(source, line, "",
                         what + " lasts " + formatValue("%.4f", duration) +
                             " s; a stride must last at least " +
                             formatValue("%.1f", kMinStrideDuration) +
                             " s (check the heel strikes and the time unit, seconds)");
    if (duration > kMaxStrideDuration) {
        const double scaled = duration * 1e-3;
        const bool milliseconds = scaled >= kMinStrideDuration && scaled <= kMaxStrideDuration;
        throw InputError(
            source, line, "",
            what + " lasts " + formatValue("%.4g", duration) + " s; a stride lasts at most " +
                formatValue("%.1f", kMaxStrideDuration) + " s (human strides 0.8-1.6 s). " +
                (milliseconds ? "Scaled by 1e-3 it would last " + formatValue("%.3f", scaled) +
                                    " s: the time looks like milliseconds; give "
                                    "it in seconds"
                              : std::string("Check the heel strikes and the time "
                                            "unit (seconds)")));
    }
    if (samples < kMinStrideSamples)
        throw InputError(source, line, "",
                         what + " has " + std::to_string(samples) +
                             " samples; a stride needs at least " +
                             std::to_string(kMinStrideSamples));
}

static void checkResample(std::size_t n) {
    if (n < kMinStrideSamples)
        throw SettingError(
            "resample", std::to_string(n),
            "needs at least " + std::to_string(kMinStrideSamples) + " points per stride");
}

std::vector<Stride> cutStrides(const Trial& trial, const std::vector<double>& heelStrikes,
                               std::size_t resample, Warnings& warnings) {
    std::vector<double> hs;
    for (double t : heelStrikes) {
        if (t < trial.time.front() || t > trial.time.back())
            warnings.push_back("heel strike at " + formatValue("%.4f", t) +
                               " s lies outside the trial (" +
                               formatValue("%.4f", trial.time.front()) + "-" +
                               formatValue("%.4f", trial.time.back()) + " s); skipped");
        else
            hs.push_back(t);
    }
    std::sort(hs.begin(), hs.end());
    if (hs.size() < 2)
        throw SettingError(
            "", "",
            "need at least two heel strikes inside the trial to cut a stride (found " +
                std::to_string(hs.size()) +
                "); give {heelStrikes}, a GRF file with two or more, or {periodic}",
            trial.source);
    if (resample > 0) checkResample(resample);
    std::optional<CubicSpline> angleSpline, momentSpline;
    if (resample > 0) {
        angleSpline.emplace(trial.time, trial.angle);
        momentSpline.emplace(trial.time, trial.pfMoment);
    }
    std::vector<Stride> strides;
    const std::string& file = trial.timeFile.empty() ? trial.source : trial.timeFile;
    const std::vector<double>& time = trial.time;
    // One pass: the first sample of stride k+1 is found from where stride k began.
    std::size_t first = 0;
    for (std::size_t k = 0; k + 1 < hs.size(); ++k) {
        Stride s;
        s.index = static_cast<int>(k) + 1;
        s.periodic = false;
        const std::string what = "stride " + std::to_string(s.index) + " (heel strikes " +
                                 formatValue("%.4f", hs[k]) + "-" + formatValue("%.4f", hs[k + 1]) +
                                 " s)";
        while (first < time.size() && time[first] < hs[k] - 1e-12) ++first;
        std::size_t end = first;  // one past the stride's last own sample
        while (end < time.size() && time[end] <= hs[k + 1] + 1e-12) ++end;
        const std::size_t own = end - first;  // the trial's samples inside the stride
        const std::size_t lastIndex = end > 0 ? end - 1 : 0;
        const std::size_t line = lastIndex < trial.lines.size() ? trial.lines[lastIndex] : 0;
        checkStrideSize(file, what, hs[k + 1] - hs[k], own, line);
        if (resample > 0) {
            s.time.reserve(resample), s.angle.reserve(resample), s.pfMoment.reserve(resample);
            for (std::size_t j = 0; j < resample; ++j) {
                const double t = j + 1 == resample
                                     ? hs[k + 1]
                                     : hs[k] + (hs[k + 1] - hs[k]) * static_cast<double>(j) /
                                                   static_cast<double>(resample - 1);
                s.time.push_back(t);
                s.angle.push_back((*angleSpline)(t));
                s.pfMoment.push_back((*momentSpline)(t));
            }
        } else {
            s.time.assign(time.begin() + first, time.begin() + end);
            s.angle.assign(trial.angle.begin() + first, trial.angle.begin() + end);
            s.pfMoment.assign(trial.pfMoment.begin() + first, trial.pfMoment.begin() + end);
        }
        s.period = s.time.back() - s.time.front();
        s.source = trial.source + ", heel strikes " + formatValue("%.4f", hs[k]) + "-" +
                   formatValue("%.4f", hs[k + 1]) + " s";
        warnIfSparse(s, warnings);
        strides.push_back(std::move(s));
    }
    return strides;
}

namespace {
/// The decimal rounding of time stamps: the largest 10⁻ᵈ (d = 0 … 9) of which every value is a
/// multiple (to 1e-6 of it), 0 if none (full precision).
double timeQuantum(const std::vector<double>& time) {
    for (int d = 0; d <= 9; ++d) {
        const double scale = std::pow(10.0, d);
        bool all = true;
        for (double t : time) {
            const double x = t * scale;
            if (std::abs(x) > 1e15 || std::abs(x - std::round(x)) > 1e-6) {
                all = false;
                break;
            }
        }
        if (all) return 1 / scale;
    }
    return 0;
}

/// The rounding of time stamps written with a fixed number of significant digits (`%.12g`: the
/// decimals then vary with the magnitude, so timeQuantum finds none): the unit of the last digit
/// at the largest |t| for the fewest digits s ≤ 15 that write every stamp, or 0 if none does.
double significantQuantum(const std::vector<double>& time) {
    const double largest = std::max(std::abs(time.front()), std::abs(time.back()));
    if (!(largest > 0)) return 0;
    for (int s = 1; s <= 15; ++s) {
        bool all = true;
        for (double t : time) {
            if (t == 0) continue;
            const double unit = std::pow(10.0, std::floor(std::log10(std::abs(t))) - s + 1);
            if (std::abs(t / unit - std::round(t / unit)) > 1e-3) {
                all = false;
                break;
            }
        }
        if (all) return std::pow(10.0, std::floor(std::log10(largest)) - s + 1);
    }
    return 0;
}

/// Refuses periodic data that do not close the cycle: the step from the last sample back to the
/// first (which a periodic stride's splines and differences take as one more step) both larger
/// than kWrapJumpFactor × every step among the kWrapNeighbours at either end and larger than
/// kWrapRangeFraction of the signal's range, in angle or moment — the data of part of a stride,
/// or of more than one, taken as one whole stride. Measured on the default stride: the wrap is
/// 0.12–0.82 × its neighbours at 40–1000 samples a stride, 0.03–0.05 % of the range; the first
/// 60 % of it taken as a stride, 3.1–25 × and 25 % (moment); its first 95 %, 100 × and 4.3 %
/// (angle, a jump of 1.4°: a spike of θ̇ of ≈ 1300 °/s in the differences).
constexpr double kWrapJumpFactor = 3, kWrapRangeFraction = 0.01;
constexpr std::size_t kWrapNeighbours = 3;
void checkClosesTheCycle(const std::string& file, const std::vector<double>& time,
                         const std::vector<double>& angle, const std::vector<double>& moment,
                         std::size_t lastLine) {
    const auto check = [&](const std::vector<double>& x, const char* what, double toUnit,
                           const char* unit) {
        const std::size_t n = x.size();
        if (n < 2 * kWrapNeighbours + 2) return;
        double local = 0;
        for (std::size_t i = 1; i <= kWrapNeighbours; ++i)
            local = std::max({local, std::abs(x[i] - x[i - 1]), std::abs(x[n - i] - x[n - i - 1])});
        const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
        const double wrap = std::abs(x.front() - x.back());
        if (wrap > kWrapJumpFactor * local && wrap > kWrapRangeFraction * (*hi - *lo))
            throw SettingError(
                "periodic", "",
                std::string("the data do not close the cycle: the ") + what + " jumps by " +
                    formatValue("%.4g", wrap * toUnit) + " " + unit +
                    " from the last sample (t = " + formatValue("%.6g", time.back()) +
                    " s) back to the first (t = " + formatValue("%.6g", time.front()) + " s), " +
                    formatValue("%.3g", 100 * wrap / (*hi - *lo)) + " % of its range and " +
                    (local > 0 ? formatValue("%.3g", wrap / local) + " ×"
                               : std::string("more than")) +
                    " the steps beside it; a periodic stride runs from one heel strike to the "
                    "sample before the next. Trim the data to one whole stride, or give heel "
                    "strikes instead of {periodic}",
                file, lastLine);
    };
    check(angle, "ankle angle", units::toDegrees(1.0), "deg");
    check(moment, "plantarflexion moment", 1, "N·m");
}
}  // namespace

Stride periodicStride(std::vector<double> time, std::vector<double> angle,
                      std::vector<double> pfMoment, const std::string& source, Warnings& warnings,
                      const std::vector<std::size_t>& lines, const std::string& fileName) {
    const std::string& file = fileName.empty() ? source : fileName;
    auto lineOf = [&](std::size_t i) { return i < lines.size() ? lines[i] : std::size_t(0); };
    const std::size_t lastLine = lineOf(time.empty() ? 0 : time.size() - 1);
    Stride s;
    s.periodic = true;
    s.source = source;
    const std::size_t n = time.size();
    if (n < kMinStrideSamples)
        throw InputError(file, 0, "",
                         "the periodic stride has " + std::to_string(n) +
                             " samples; a stride needs at least " +
                             std::to_string(kMinStrideSamples));
    auto same = [](double a, double b) {
        return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
    };
    double period;
    if (same(angle.front(), angle.back()) && same(pfMoment.front(), pfMoment.back())) {
        period = time.back() - time.front();
        time.pop_back(), angle.pop_back(), pfMoment.pop_back();
        warnings.push_back(source + ": the last sample repeats the first; dropped (period " +
                           formatValue("%.6f", period) + " s)");
    } else {
        period = (time.back() - time.front()) * static_cast<double>(n) / static_cast<double>(n - 1);
    }
    // A grid too long for one stride is refused before its steps are examined.
    checkStrideSize(file, "the periodic stride", period, time.size(), lastLine);
    const double dt = period / static_cast<double>(time.size());
    // Relative check: 1e-6 of the step, plus the rounding of the time values themselves (a time
    // base offset by 1e9 s holds steps only to ~1e-7 s), plus the rounding of time stamps written
    // with few decimals (timeQuantum: each off by up to half of it, a step by up to all of it)
    // where that is at most 1 % of the step.
    const double magnitude = std::max(std::abs(time.front()), std::abs(time.back()));
    const double exact = 1e-6 * dt + 8 * std::numeric_limits<double>::epsilon() * magnitude;
    const double decimals = timeQuantum(time);
    const double quantum = decimals > 0 ? decimals : significantQuantum(time);
    const double tolerance = exact + (quantum <= 0.01 * dt ? quantum : 0.0);
    bool rounded = false;
    for (std::size_t i = 1; i < time.size(); ++i) {
        const double step = time[i] - time[i - 1];
        rounded = rounded || std::abs(step - dt) > exact;
        if (std::abs(step - dt) > tolerance)
            throw SettingError(
                "", "",
                "a periodic stride needs a uniform time grid: the step to sample " +
                    std::to_string(i + 1) + " is " + formatValue("%.9g", step) + " s, " +
                    formatValue("%.3g", 100 * std::abs(step - dt) / dt) + " % off the mean step " +
                    formatValue("%.9g", dt) + " s" +
                    (quantum > 0.01 * dt
                         ? " (the time stamps are rounded to " + formatValue("%.3g", quantum) +
                               " s, too coarse for the step: write them with more decimals)"
                         : std::string("; resample the data onto a uniform grid first ({resample} "
                                       "resamples a periodic stride only once its grid is "
                                       "uniform)")),
                file, lineOf(i), "time");
    }
    if (rounded) {
        // uniform but for the rounding of the stamps: the grid the samples were taken on
        for (std::size_t i = 1; i < time.size(); ++i)
            time[i] = time.front() + static_cast<double>(i) * dt;
        warnings.push_back(
            source + ": the time stamps are rounded to " + formatValue("%.3g", quantum) +
            " s; taken as the uniform grid of the period (step " + formatValue("%.9g", dt) + " s)");
    }
    checkClosesTheCycle(file, time, angle, pfMoment, lastLine);
    s.time = std::move(time), s.angle = std::move(angle), s.pfMoment = std::move(pfMoment);
    s.period = period;
    checkStrideSize(file, "the periodic stride", s.period, s.size(), lastLine);
    warnIfSparse(s, warnings);
    return s;
}

Stride loadStrideCsv(const std::string& path, bool periodic, Warnings& warnings) {
    const Table t = readTable(path);
    if (t.labels.front() != "time") {
        const auto at = std::find(t.labels.begin(), t.labels.end(), "time");
        throw InputError(path, 0, t.labels.front(),
                         "the first column of a stride CSV must be 'time' [s]" +
                             (at == t.labels.end() ? std::string()
                                                   : " ('time' is column " +
                                                         std::to_string(at - t.labels.begin() + 1) +
                                                         "): put it first"));
    }
    checkTimeSteps(t);
    warnings.insert(warnings.end(), t.warnings.begin(), t.warnings.end());
    const bool hasRad = t.hasColumn("ankle_angle"), hasDeg = t.hasColumn("ankle_angle_deg");
    if (hasRad && hasDeg)
        throw InputError(path, 0, "ankle_angle",
                         "both ankle_angle and ankle_angle_deg are present; keep one");
    std::vector<double> angle = angleInRadians(t, hasDeg ? "ankle_angle_deg" : "ankle_angle");
    const std::vector<double>& moment = t.column("pf_moment");
    checkPlantarflexionSign(t.time(), moment, path, "pf_moment", false);
    if (periodic) {
        Stride s = periodicStride(t.time(), std::move(angle), moment, path, warnings, t.rowLines);
        return s;
    }
    Stride s;
    s.time = t.time(), s.angle = std::move(angle), s.pfMoment = moment;
    s.periodic = false;
    s.period = s.time.back() - s.time.front();
    s.source = path;
    checkStrideSize(path, "the stride", s.period, s.size(),
                    t.rowLines.empty() ? 0 : t.rowLines.back());
    warnIfSparse(s, warnings);
    return s;
}

Stride resampleStride(const Stride& stride, std::size_t n) {
    checkResample(n);
    const CubicSpline angle(stride.time, stride.angle, stride.periodic, stride.period);
    const CubicSpline moment(stride.time, stride.pfMoment, stride.periodic, stride.period);
    Stride out = stride;
    out.time.resize(n);
    const double t0 = stride.time.front();
    const double span = stride.periodic ? stride.period : stride.time.back() - t0;
    const double steps = static_cast<double>(stride.periodic ? n : n - 1);
    for (std::size_t j = 0; j < n; ++j) out.time[j] = t0 + span * static_cast<double>(j) / steps;
    if (!stride.periodic) out.time.back() = stride.time.back();
    out.angle = angle(out.time);
    out.pfMoment = moment(out.time);
    return out;
}

StrideAverage averageStrides(const std::vector<Stride>& strides, std::size_t n) {
    if (strides.empty()) throw InputError("no strides to average");
    StrideAverage avg;
    avg.percent.resize(n);
    std::vector<Stride> resampled;
    for (const Stride& s : strides) {
        resampled.push_back(resampleStride(s, n));
        avg.meanDuration += s.period / static_cast<double>(strides.size());
    }
    const bool periodic = strides.front().periodic;
    const double m = static_cast<double>(strides.size());
    for (auto* v : {&avg.angleMean, &avg.angleSd, &avg.momentMean, &avg.momentSd})
        v->assign(n, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
        avg.percent[j] = 100.0 * static_cast<double>(j) / static_cast<double>(periodic ? n : n - 1);
        for (const Stride& s : resampled) {
            avg.angleMean[j] += s.angle[j] / m;
            avg.momentMean[j] += s.pfMoment[j] / m;
        }
        if (strides.size() < 2) continue;
        for (const Stride& s : resampled) {
            avg.angleSd[j] += (s.angle[j] - avg.angleMean[j]) * (s.angle[j] - avg.angleMean[j]);
            avg.momentSd[j] +=
                (s.pfMoment[j] - avg.momentMean[j]) * (s.pfMoment[j] - avg.momentMean[j]);
        }
        avg.angleSd[j] = std::sqrt(avg.angleSd[j] / (m - 1));
        avg.momentSd[j] = std::sqrt(avg.momentSd[j] / (m - 1));
    }
    return avg;
}

}  // namespace exotendon
