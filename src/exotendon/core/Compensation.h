#pragma once
/// @file
/// How the compensatory dorsiflexor moment is priced (§12), the whole-body estimate's default
/// share, and the cost of wearing the device (§13.4).

#include <string>

namespace exotendon {

/// `constant`: W_comp = C·∫m_DF_mtu dt (§7); `muscle`: the modelled dorsiflexor's metabolic cost
/// above its K_EXO = 0 cost (§12).
enum class Compensation { Constant, Muscle };
/// "constant", "muscle"
const char* toString(Compensation c);
/// "constant" or "muscle"; otherwise a SettingError of the parameter `compensation`.
Compensation parseCompensation(const std::string& name);

/// The plantarflexors' share of whole-body metabolic cost the paper uses (Umberger's estimate,
/// §12), the default of the whole-body estimate [-].
inline constexpr double kDefaultPfShare = 0.27;

/// §13.4: the rise of net whole-body metabolic rate per kg of mass added at the feet, as a
/// fraction per kg [1/kg]: 0.08, the middle of the "7.5–8.5% per kg" for mass added at the foot
/// at 1.25 m/s that the article PMC8299804 states (Introduction, its reference 5, which we take
/// to be Browning et al. 2007, Med Sci Sports Exerc 39:515, doi 10.1249/mss.0b013e31802b3562:
/// the same speed; Browning's own results were not read here, its abstract only: 1.25 m/s, loads
/// of 2 and 4 kg per foot and per shank). Read as per kg of the whole added mass (both legs);
/// models/README.md "Device mass".
inline constexpr double kDeviceMassCostPerKg = 0.08;
/// The largest device mass per leg accepted [kg]: the largest foot or shank load Browning et al.
/// 2007 measured (4 kg per foot, abstract); beyond it the coefficient would be extrapolated (and
/// 500 would be grams meant as kilograms).
inline constexpr double kMaxDeviceMassPerLeg = 4.0;

/// W_dev [J], the cost of wearing a device of `massPerLeg` [kg] on each leg, per leg-stride:
/// kDeviceMassCostPerKg × 2·massPerLeg × E_wb / 2, E_wb = 2·`wTotalNoDevice`/`pfShare` the
/// whole-body net cost of the stride that the whole-body estimate implies (§12: the
/// plantarflexors of both legs, each costing `wTotalNoDevice` [J] without exo and device, are
/// `pfShare` of it). The whole-body estimate then rises by kDeviceMassCostPerKg × 2·massPerLeg.
/// 0 when massPerLeg or pfShare is 0.
double deviceMassWork(double massPerLeg, double wTotalNoDevice, double pfShare);
/// Throws a SettingError of `deviceMass` unless 0 ≤ `massPerLeg` ≤ kMaxDeviceMassPerLeg (finite)
/// and, for a mass > 0, `pfShare` > 0 (the cost is priced through the whole-body estimate).
void checkDeviceMass(double massPerLeg, double pfShare);

}  // namespace exotendon
