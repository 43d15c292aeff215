#include "exotendon/io/NeuralSignalFile.h"

#include "exotendon/core/Errors.h"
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
            throw InputError(path, i + 1, hasA ? "activation" : "excitation",
                             "values must lie in [0, 1]");
    if (t.time().size() < 4) throw InputError(path, 0, "", "needs at least 4 rows");
    const bool periodic = stride.periodic && t.time().back() - t.time().front() < stride.period;
    return NeuralSignal(hasA ? NeuralSignalKind::Activation : NeuralSignalKind::Excitation,
                        t.time(), v, periodic, stride.period);
}

}  // namespace exotendon
