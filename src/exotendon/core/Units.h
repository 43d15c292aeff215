#pragma once
/// @file
/// Unit conversions at the edges of the program (§1: SI everywhere inside). Files, options and
/// reports may speak degrees and N/mm; the code converts once, here, by name.

namespace exotendon::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadiansPerDegree = kPi / 180;  ///< [rad/deg]

/// degrees → radians
constexpr double fromDegrees(double degrees) { return degrees * kRadiansPerDegree; }
/// radians → degrees
constexpr double toDegrees(double radians) { return radians / kRadiansPerDegree; }
/// N/m → N/mm (stiffness as reports give it)
constexpr double toNewtonsPerMillimetre(double newtonsPerMetre) { return newtonsPerMetre / 1000; }
/// N/mm → N/m
constexpr double fromNewtonsPerMillimetre(double newtonsPerMillimetre) {
    return newtonsPerMillimetre * 1000;
}

/// The default prominence of a turning point of the ankle, 1° (§5) [rad].
inline constexpr double kDefaultProminence = fromDegrees(1.0);

}  // namespace exotendon::units
