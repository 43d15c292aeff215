#include "exotendon/inverse/StridePreparation.h"

#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

namespace exotendon {

void checkStride(const Stride& stride, std::size_t minSamples) {
    const std::string label = "stride " + std::to_string(stride.index);
    if (stride.size() < minSamples)
        throw InputError(stride.source, 0, "",
                         label + " has " + std::to_string(stride.size()) + " samples; at least " +
                             std::to_string(minSamples) + " are needed");
    if (stride.angle.size() != stride.size() || stride.pfMoment.size() != stride.size())
        throw InputError(stride.source, 0, "", label + ": time, angle and moment differ in length");
    for (std::size_t i = 1; i < stride.size(); ++i)
        if (!(stride.time[i] > stride.time[i - 1]))
            throw InputError(
                stride.source, 0, "",
                label + ": sample times must increase strictly (sample " + std::to_string(i) + ")");
    if (!(stride.period > 0) ||
        (stride.periodic && !(stride.period > stride.time.back() - stride.time.front())))
        throw InputError(stride.source, 0, "", label + " has zero duration");
}

PreparedStride prepareStride(const AnkleModel& model, const MuscleParams& muscle,
                             const Stride& stride, const ClutchOptions& clutch,
                             Warnings& warnings) {
    checkStride(stride, 4);
    const std::string label = "stride " + std::to_string(stride.index);
    const ClutchTiming timing =
        calcClutchTiming(stride.time, stride.angle, stride.periodic, stride.period, clutch, label);
    warnings.insert(warnings.end(), timing.warnings.begin(), timing.warnings.end());
    Geometry g = calcGeometry(model, stride.angle);
    return {label,
            InverseReplay(muscle, stride, std::move(g.length), std::move(g.momentArm), timing)};
}

}  // namespace exotendon
