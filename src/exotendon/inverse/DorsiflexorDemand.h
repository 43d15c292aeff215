#pragma once
/// @file
/// The lumped dorsiflexor's demand (§12) and its replay set-up. The dorsiflexors supply
///   m_DF_total(t) = max(0, −m_PF(t)) + m_DF_mtu(t),
/// the data's own dorsiflexing moment plus the compensation of §6 (with the passive excess under
/// PassiveExcessPolicy::Compensate, which the plantarflexor replay has already added to
/// m_DF_mtu). The same inverse replay (InverseReplay, at K_EXO = 0, on the dorsiflexor's own
/// path and muscle) gives its activation, feasibility and energetics.

#include <vector>

#include "exotendon/core/Clutch.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/core/Stride.h"
#include "exotendon/core/StrideSeries.h"
#include "exotendon/inverse/InverseReplay.h"

namespace exotendon {

/// `stride` with its moment replaced by the dorsiflexor demand of the plantarflexor replay `pf`
/// of that stride: pfMoment[i] = pf.dfMomentData[i] + pf.dfMomentMtu[i] [N·m], ≥ 0 (the
/// replay reads it as the moment its unit must supply). Throws InputError if the sizes differ.
Stride dorsiflexorStride(const Stride& stride, const StrideSeries& pf);

/// The replay of the dorsiflexor demand of `pf`: an InverseReplay of `dorsiflexor.muscle` on the
/// dorsiflexor's path (`length` L_DF [m] and `momentArm` r_DF > 0 [m] per sample, from
/// calcDorsiflexorGeometry), run at K_EXO = 0.
StrideSeries replayDorsiflexor(const DorsiflexorParams& dorsiflexor, const Stride& stride,
                               const StrideSeries& pf, const std::vector<double>& length,
                               const std::vector<double>& momentArm, const ClutchTiming& clutch);
/// Same, writing into `out` (its buffers reused).
void replayDorsiflexor(const DorsiflexorParams& dorsiflexor, const Stride& stride,
                       const StrideSeries& pf, const std::vector<double>& length,
                       const std::vector<double>& momentArm, const ClutchTiming& clutch,
                       StrideSeries& out);

}  // namespace exotendon
