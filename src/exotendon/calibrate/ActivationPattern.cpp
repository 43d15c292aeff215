#include "exotendon/calibrate/ActivationPattern.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "exotendon/core/Errors.h"

namespace exotendon {

ActivationPattern::ActivationPattern(std::vector<double> values, bool periodic)
    : values_(std::move(values)), periodic_(periodic) {
    if (values_.size() < kMinNodes || values_.size() > kMaxNodes)
        throw InputError("an activation pattern needs " + std::to_string(kMinNodes) + " to " +
                         std::to_string(kMaxNodes) + " nodes, got " +
                         std::to_string(values_.size()));
    for (std::size_t k = 0; k < values_.size(); ++k)
        if (!std::isfinite(values_[k]) || values_[k] < 0 || values_[k] > 1)
            throw InputError("activation node " + std::to_string(k) + " must lie in [0, 1], got " +
                             std::to_string(values_[k]));
}

double ActivationPattern::phase(std::size_t k) const {
    const double n = static_cast<double>(values_.size());
    return periodic_ ? static_cast<double>(k) / n : static_cast<double>(k) / (n - 1);
}

ActivationPattern ActivationPattern::fromSamples(const Stride& stride,
                                                 const std::vector<double>& activation,
                                                 std::size_t nodeCount) {
    if (activation.size() != stride.size() || stride.size() < 2)
        throw InputError("activation samples do not match the stride");
    const ActivationPattern layout(std::vector<double>(nodeCount, 0.0), stride.periodic);
    std::vector<double> values(nodeCount);
    for (std::size_t k = 0; k < nodeCount; ++k) {
        const double t = stride.time.front() + layout.phase(k) * stride.period;
        const auto it = std::lower_bound(stride.time.begin(), stride.time.end(), t);
        double a;
        if (it == stride.time.begin()) {
            a = activation.front();
        } else if (it == stride.time.end()) {
            // beyond the last sample: a periodic stride wraps to its first sample
            a = stride.periodic ? activation.front() : activation.back();
        } else {
            const std::size_t i = static_cast<std::size_t>(it - stride.time.begin());
            const double w = (t - stride.time[i - 1]) / (stride.time[i] - stride.time[i - 1]);
            a = (1 - w) * activation[i - 1] + w * activation[i];
        }
        values[k] = std::clamp(a, 0.0, 1.0);
    }
    return ActivationPattern(std::move(values), stride.periodic);
}

NeuralSignal ActivationPattern::toSignal(const Stride& stride) const {
    std::vector<double> t(values_.size());
    for (std::size_t k = 0; k < values_.size(); ++k)
        t[k] = stride.time.front() + phase(k) * stride.period;
    return NeuralSignal(NeuralSignalKind::Activation, std::move(t), values_, periodic_,
                        stride.period);
}

std::vector<double> ActivationPattern::sample(const Stride& stride) const {
    const NeuralSignal s = toSignal(stride);
    std::vector<double> a(stride.size());
    for (std::size_t i = 0; i < stride.size(); ++i) a[i] = s.getValue(stride.time[i]);
    return a;
}

}  // namespace exotendon
