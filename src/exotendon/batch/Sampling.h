#pragma once
/// @file
/// Random numbers that every standard library gives alike, parameter distributions, and the
/// variance-based sensitivity indices of Sobol' estimated from Saltelli's sampling with Jansen's
/// estimators, with bootstrap confidence intervals. Pure functions: no I/O.
///
/// Uniforms: std::mt19937_64 (its output sequence is fixed by the C++ standard) seeded with the
/// seed; each draw u = (⌊x / 2¹¹⌋ + ½) · 2⁻⁵³ of one 64-bit output x, in (0, 1), never 0 or 1.
/// (std:: distributions are not used: their algorithms differ between standard libraries.)
///
/// Distributions, each optionally truncated to [min, max] by inverting the CDF on the truncated
/// range (x = F⁻¹(F(min) + u·(F(max) − F(min)))):
///   uniform(min, max):            x = min + u·(max − min)
///   normal(mean, sd):             x = mean + sd·Φ⁻¹(p)
///   lognormal(median, gsd):       x = median·gsd^Φ⁻¹(p)  (ln x normal, mean ln median, SD ln gsd)
/// Φ(z) = erfc(−z/√2)/2; Φ⁻¹ by Acklam's rational approximation refined by one Halley step
/// (|error| < 1e-13 in p on (1e-300, 1 − 1e-16)).
///
/// Saltelli sampling for d parameters and N base samples: two independent N × d matrices A and B
/// of uniforms (A's row j from draws 2dj … 2dj+d−1 of the generator, B's from the next d), and
/// for each parameter i the matrix AB_i, A with column i taken from B. With f_A, f_B, f_ABi the
/// model outputs and V the variance of the 2N outputs of A and B together (divisor 2N − 1):
///   first-order  S_i  = (V − (1/2N) Σ_j (f_B,j − f_ABi,j)²) / V          (Jansen 1999)
///   total        ST_i = (1/2N) Σ_j (f_A,j − f_ABi,j)² / V                 (Jansen 1999)
/// Confidence intervals: R bootstrap resamples of the N rows (indices drawn with the generator
/// seeded with seed + 1: j = ⌊u·N⌋), each giving S_i and ST_i again; the interval is the
/// (1 − c)/2 and (1 + c)/2 quantiles of the R values (as describeSample's quantiles).

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace exotendon {

/// The documented uniform stream: (0, 1), see the file comment.
class UniformStream {
  public:
    explicit UniformStream(std::uint64_t seed) : engine_(seed) {}
    double next() {
        return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
    }

  private:
    std::mt19937_64 engine_;
};

/// Φ, the standard normal CDF.
double normalCdf(double z);
/// Φ⁻¹ for 0 < p < 1 (±infinity at 0 and 1).
double normalQuantile(double p);

/// A parameter's distribution (see the file comment).
struct Distribution {
    enum class Kind { Uniform, Normal, LogNormal } kind = Kind::Uniform;
    double a = 0, b = 1;  ///< uniform: min, max; normal: mean, sd; lognormal: median, gsd
    double min = -1e308, max = 1e308;  ///< truncation bounds (uniform: = a, b)
    /// The value at probability u ∈ (0, 1) of the (truncated) distribution.
    double quantile(double u) const;
    /// "uniform", "normal" or "lognormal"
    std::string kindName() const;
};

/// The Saltelli design: A, B and the model inputs u ∈ (0, 1)^d to evaluate.
struct SaltelliDesign {
    std::size_t n = 0, d = 0;
    std::vector<std::vector<double>> a, b;  ///< N rows of d uniforms
    /// all rows to evaluate, in this order: A (N rows), B (N rows), AB_1 (N rows), …, AB_d
    std::vector<std::vector<double>> rows() const;
};
/// The design for `d` parameters and `n` base samples from the stream seeded with `seed`.
SaltelliDesign saltelliDesign(std::size_t n, std::size_t d, std::uint64_t seed);

/// Sobol' indices of one output with their bootstrap confidence intervals.
struct SobolIndices {
    std::vector<double> first, total;         ///< S_i, ST_i per parameter (NaN: undefined)
    std::vector<double> firstLow, firstHigh;  ///< confidence interval of S_i
    std::vector<double> totalLow, totalHigh;  ///< of ST_i
    double variance = 0;                      ///< V, in the output's unit squared
    /// false when the output does not vary over the design (V at or below rounding, see
    /// sobolJansen): the indices are then undefined (NaN), not 0 or 1
    bool varies = true;
};
/// Largest spread of an output that counts as rounding noise, relative to its largest magnitude
/// over the design: an output whose standard deviation √V is at most this fraction of max |f|
/// does not vary (a sweet spot computed from sums of ~1000 samples moves by ~1e-14 relative
/// when an input that does not enter it changes; a real effect is orders larger).
constexpr double kSobolNoiseFraction = 1e-9;
/// The indices from the outputs `f` of SaltelliDesign::rows() (N(d + 2) values), with
/// `resamples` bootstrap resamples (seed + 1) at confidence `confidence` (e.g. 0.95). Throws
/// std::invalid_argument for a wrong count. An output that does not vary (√V ≤
/// kSobolNoiseFraction · max |f|) has undefined indices: NaN, `varies` false. A bootstrap
/// resample that does not vary is left out of the confidence intervals.
SobolIndices sobolJansen(const std::vector<double>& f, std::size_t n, std::size_t d,
                         std::size_t resamples, double confidence, std::uint64_t seed);

}  // namespace exotendon
