#pragma once
/// @file
/// @internal (not installed: a part of the program, apps/exotendon)
/// The memory a run may use, estimated before it starts. A sweep or forward run holds every time
/// series of every stride at every stiffness (StrideSeries: ~30 vectors of doubles) until it
/// writes them: samples × stiffnesses × repeats × kSeriesVectors × 8 bytes. A run whose estimate
/// exceeds the budget (default: half the physical memory; `--max-memory` sets it) is refused
/// before it starts, with the estimate in the message.

#include <cstdint>
#include <string>

namespace exotendon {

class MemoryBudget {
  public:
    /// vectors of doubles per stride series counted by the estimate (StrideSeries has 30; the
    /// difference covers the working copies of the inverse and of the writers)
    static constexpr std::uint64_t kSeriesVectors = 36;
    /// fixed overhead counted besides the series [bytes]
    static constexpr std::uint64_t kBaseBytes = 64ULL << 20;

    /// The default budget: half the physical memory (or 4 GiB when it cannot be read).
    MemoryBudget();
    /// A budget of `bytes`.
    explicit MemoryBudget(std::uint64_t bytes, std::string origin = "memoryBudget");

    /// Parses a size such as `8G`, `512M`, `1.5GB`, `2GiB`, `100000` (bytes); K, M, G, T are
    /// powers of 1024. Throws InputError naming `option` for anything else (negative, NaN, zero,
    /// overflow).
    static MemoryBudget parse(const std::string& text, const std::string& option = "memoryBudget");

    /// physical memory of this machine [bytes], 0 if unknown
    static std::uint64_t physicalMemory();
    /// bytes of the series of `samples` samples (summed over strides) at `conditions` stiffnesses
    /// × repeats; saturates instead of overflowing
    static std::uint64_t seriesBytes(std::uint64_t samples, std::uint64_t conditions);
    /// e.g. "19.5 GB"
    static std::string format(std::uint64_t bytes);

    std::uint64_t bytes() const { return bytes_; }
    /// where the budget comes from, e.g. "half of the 23.4 GB of physical memory"
    const std::string& origin() const { return origin_; }

    /// Throws SettingError unless `estimate` [bytes] fits: "<what> would need about X of memory
    /// (estimated before starting: <held>), above the budget … <advice>, or set {memoryBudget}".
    /// The defaults are those of a sweep or forward run, which hold every time series.
    void check(std::uint64_t estimate, const std::string& what,
               const std::string& held = "every time series is held until written",
               const std::string& advice =
                   "Use a coarser stiffness grid, fewer strides or samples ({resample})") const;

  private:
    std::uint64_t bytes_;
    std::string origin_;
};

}  // namespace exotendon
