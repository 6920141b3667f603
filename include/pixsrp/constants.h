#pragma once
// Physical constants and defaults of docs/conventions.md.

namespace pixsrp {

inline constexpr double kSpeedOfLight_mps = 299'792'458.0;
inline constexpr double kDefaultFlux_Wpm2 = 1361.0;          // irradiance at 1 AU
inline constexpr double kAstronomicalUnit_m = 149'597'870'700.0;
inline constexpr double kDefaultPitch_m = 5e-3;
inline constexpr int kDefaultBounces = 3;
/// Creases of a mesh at most this sharp (between triangle normals) are smooth (Component::smoothAngle_deg).
inline constexpr double kDefaultSmoothAngle_deg = 30.0;
inline constexpr unsigned long long kDefaultSeed = 20040101;  // diffuse rays: fixed, so runs repeat

}  // namespace pixsrp
