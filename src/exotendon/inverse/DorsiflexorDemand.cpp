#include "exotendon/inverse/DorsiflexorDemand.h"

#include "exotendon/core/Errors.h"

namespace exotendon {

Stride dorsiflexorStride(const Stride& stride, const StrideSeries& pf) {
    if (pf.dfMomentData.size() != stride.size() || pf.dfMomentMtu.size() != stride.size())
        throw InputError("dorsiflexor demand: the replay and stride " +
                         std::to_string(stride.index) + " differ in length");
    Stride df = stride;
    for (std::size_t i = 0; i < df.size(); ++i)
        df.pfMoment[i] = pf.dfMomentData[i] + pf.dfMomentMtu[i];
    return df;
}

StrideSeries replayDorsiflexor(const DorsiflexorParams& dorsiflexor, const Stride& stride,
                               const StrideSeries& pf, const std::vector<double>& length,
                               const std::vector<double>& momentArm, const ClutchTiming& clutch) {
    StrideSeries out;
    replayDorsiflexor(dorsiflexor, stride, pf, length, momentArm, clutch, out);
    return out;
}

void replayDorsiflexor(const DorsiflexorParams& dorsiflexor, const Stride& stride,
                       const StrideSeries& pf, const std::vector<double>& length,
                       const std::vector<double>& momentArm, const ClutchTiming& clutch,
                       StrideSeries& out) {
    const InverseReplay replay(dorsiflexor.muscle, dorsiflexorStride(stride, pf), length, momentArm,
                               clutch);
    replay.run(0.0, PassiveExcessPolicy::Deviate, out);
}

}  // namespace exotendon
