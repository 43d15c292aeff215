#include "exotendon/io/NeuralSignalFile.h"

#include <algorithm>
#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/io/Table.h"

namespace exotendon {

NeuralSignal loadNeuralSignal(const std::string& path, const Stride& stride) {
    const Table t = readTable(path);
    const bool hasA = t.hasColumn("activation"), hasU = t.hasColumn("excitation");
    if (hasA == hasU)
        throw InputError(path, 0, "",
                         "needs exactly one of the columns 'activation' or 'excitation'");
    const std::vector<double>& v = t.column(hasA ? "activation" : "excitation");
    for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i] < 0 || v[i] > 1)
            throw InputError(path, i < t.rowLines.size() ? t.rowLines[i] : 0,
                             hasA ? "activation" : "excitation",
                             "value " + formatNumber(v[i]) + " (data row " + std::to_string(i + 1) +
                                 "): values must lie in [0, 1]");
    if (t.time().size() < 4) throw InputError(path, 0, "", "needs at least 4 rows");
    const std::vector<double>& time = t.time();
    const double first = time.front(), last = time.back();
    const bool periodic = stride.periodic && last - first < stride.period;

    // The signal is read on the stride's own time base, as a moment file is (Trial.h): never
    // shifted to it. It must cover the stride: from its start (to 0.1 % of the stride's smallest
    // step, the rounding loadTrial allows) to its end, or, for a periodic stride and a file
    // shorter than the period, to within 1.5 of the file's longest step of the period's end (the
    // wrap from the last sample back to the first, interpolated, is then no longer than the
    // file's own sampling).
    double strideStep = stride.period;
    for (std::size_t i = 1; i < stride.time.size(); ++i)
        strideStep = std::min(strideStep, stride.time[i] - stride.time[i - 1]);
    const double tolerance = 1e-3 * strideStep;
    double fileStep = 0;
    for (std::size_t i = 1; i < time.size(); ++i)
        fileStep = std::max(fileStep, time[i] - time[i - 1]);
    const double start = stride.time.front();
    const double end = stride.periodic ? start + stride.period : stride.time.back();
    const bool coversStart = std::abs(first - start) <= tolerance || (!periodic && first < start);
    const bool coversEnd =
        periodic ? end - last <= 1.5 * fileStep + tolerance : last >= end - tolerance;
    if (!coversStart || !coversEnd) {
        const std::string range = "the file's times run from " + formatValue("%.6g", first) +
                                  " to " + formatValue("%.6g", last) + " s, but the stride (" +
                                  stride.source + ") runs from " + formatValue("%.6g", start) +
                                  " to " + formatValue("%.6g", end) + " s";
        throw InputError(
            path, 0, "time",
            range + (coversStart ? "; the file ends too early" : "; the file starts elsewhere") +
                ". The signal is read on the stride's time base (never shifted or wrapped to "
                "it): give it on the same times as the stride" +
                (periodic ? " (a periodic stride's file may end up to 1.5 of its longest step "
                            "before the period's end)"
                          : ""));
    }
    return NeuralSignal(hasA ? NeuralSignalKind::Activation : NeuralSignalKind::Excitation, time, v,
                        periodic, stride.period);
}

}  // namespace exotendon
