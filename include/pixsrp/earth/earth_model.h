#pragma once
// What the Earth radiates (docs/earth-radiation.md): the fraction of sunlight it reflects (albedo)
// and the infrared it emits (exitance), each element a Lambertian radiator. Eigen only.
#include <numbers>
#include <string>

#include "pixsrp/vec.h"

namespace pixsrp {

/// Mean Earth radius of the Earth radiation model (a sphere): the WGS-84 equatorial radius.
inline constexpr double kEarthRadius_m = 6'378'137.0;

/// Albedo and infrared exitance over the Earth.
///
/// - Uniform: albedo a and exitance M everywhere (defaults 0.3 and 239 W/m^2).
/// - Knocke, Ries & Tapley (1988), "Earth radiation pressure effects on satellites", AIAA
///   88-4292, with the coefficients Orekit's KnockeRediffusedForceModel uses: albedo
///   a = a0 + a1 P1(sin phi) + a2 P2(sin phi) and emissivity e = e0 + e1 P1 + e2 P2 (phi the
///   latitude, P1 and P2 Legendre polynomials), with seasonal first-degree terms
///   a1 = c0 + c1 cos(w t) + c2 sin(w t), e1 = k0 + k1 cos(w t) + k2 sin(w t), t from
///   1981-12-22 00:00 UTC and w = 2 pi / 365.25 days; a0 = 0.34, c0 = 0, c1 = 0.10, c2 = 0,
///   a2 = 0.29; e0 = 0.68, k0 = 0, k1 = -0.07, k2 = 0, e2 = -0.18. Exitance M = e E / 4, E the
///   solar irradiance at the Earth.
class EarthModel {
 public:
  enum class Kind { Uniform, Knocke };

  static EarthModel uniform(double albedo = 0.3, double exitance_Wpm2 = 239.0);
  /// `daysSinceReference`: days from 1981-12-22 00:00 UTC (knockeDays).
  static EarthModel knocke(double daysSinceReference);

  Kind kind() const { return kind_; }
  /// "uniform" or "knocke".
  const char* name() const { return kind_ == Kind::Uniform ? "uniform" : "knocke"; }
  /// Albedo at latitude phi (sin phi given; unused by the uniform Earth).
  double albedo(double sinLatitude) const;
  /// Infrared exitance [W/m^2] at latitude phi, the Sun's irradiance at the Earth being `solar_Wpm2`
  /// (the Knocke model's E; the uniform Earth's M is its own).
  double exitance_Wpm2(double sinLatitude, double solar_Wpm2) const;
  /// The uniform Earth's albedo and exitance.
  double uniformAlbedo() const { return albedo_; }
  double uniformExitance_Wpm2() const { return exitance_Wpm2_; }
  double daysSinceReference() const { return days_; }

  /// The radiances [W/m^2/sr] towards the spacecraft of the element of outward unit normal
  /// `normal_B`: reflected sunlight a E cos(zeta) / pi where the element is in `day` (0 on the night
  /// side), and infrared M / pi. The Knocke Earth's latitude is that of `north_B`.
  struct Radiance {
    double albedo_Wpm2sr, ir_Wpm2sr;
  };
  Radiance radiance(const Vec3& normal_B, bool day, const Vec3& sun_B, const Vec3& north_B, double solar_Wpm2) const {
    const double sinLat = kind_ == Kind::Knocke ? normal_B.dot(north_B) : 0.0;
    return {day ? albedo(sinLat) * solar_Wpm2 * normal_B.dot(sun_B) / std::numbers::pi : 0.0, exitance_Wpm2(sinLat, solar_Wpm2) / std::numbers::pi};
  }

 private:
  Kind kind_ = Kind::Uniform;
  double albedo_ = 0.3, exitance_Wpm2_ = 239.0, days_ = 0.0;
};

/// Days from 1970-01-01 00:00 UTC to an ISO 8601 UTC date `YYYY-MM-DD` or
/// `YYYY-MM-DDTHH:MM[:SS[.s]]` (a trailing Z allowed; no leap seconds). Throws
/// std::invalid_argument naming what is wrong.
double unixDays(const std::string& isoDate);

/// Days from the Knocke model's reference epoch, 1981-12-22 00:00 UTC.
double knockeDays(double unixDays);

/// The Earth's place at a date, for the Knocke model's latitudes: a nadir-pointing spacecraft
/// above the point of geocentric latitude and longitude (`subLat_deg`, `subLon_deg`).
struct EarthPlace {
  Vec3 sun_B;    // the Sun's direction from the date (a low-precision ephemeris, ~0.01 deg)
  Vec3 north_B;  // the Earth's rotation axis
};

/// The Sun and the north pole in B at `unixDays` for a spacecraft above the sub-point, B
/// nadir-pointing (+Z_B to the Earth's centre) and yawed so that the Sun lies in its X-Z
/// half-plane with x >= 0 (yaw steering, SPEC 1): the Sun of the Astronomical Almanac's
/// low-precision formulae, the Earth turned by the mean sidereal time.
EarthPlace earthPlace(double unixDays, double subLat_deg, double subLon_deg);

/// The north pole in B when the Sun is at `sun_B` instead: the yaw that brings the date's Sun to
/// sun_B's azimuth about Z_B. Throws std::invalid_argument when their angles from the nadir
/// differ by more than `tolerance_deg` (the two are not one geometry).
Vec3 northForSun(const EarthPlace& place, const Vec3& sun_B, double tolerance_deg = 1.0);

}  // namespace pixsrp
