#pragma once
/// @file
/// How the compensatory dorsiflexor moment is priced (§12), and the whole-body estimate's
/// default share.

#include <string>

namespace exotendon {

/// `constant`: W_comp = C·∫m_DF_mtu dt (§7); `muscle`: the modelled dorsiflexor's metabolic cost
/// above its K_EXO = 0 cost (§12).
enum class Compensation { Constant, Muscle };
/// "constant", "muscle"
const char* toString(Compensation c);
/// "constant" or "muscle"; otherwise a ParameterError of the parameter `compensation`.
Compensation parseCompensation(const std::string& name);

/// The plantarflexors' share of whole-body metabolic cost the paper uses (Umberger's estimate,
/// §12), the default of the whole-body estimate [-].
inline constexpr double kDefaultPfShare = 0.27;

}  // namespace exotendon
