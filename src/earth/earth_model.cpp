#include "pixsrp/earth/earth_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace pixsrp {

namespace {

// Knocke, Ries & Tapley (1988), as Orekit's KnockeRediffusedForceModel has them.
constexpr double kA0 = 0.34, kC0 = 0.0, kC1 = 0.10, kC2 = 0.0, kA2 = 0.29;
constexpr double kE0 = 0.68, kK0 = 0.0, kK1 = -0.07, kK2 = 0.0, kE2 = -0.18;
constexpr double kYear_days = 365.25;

double legendre2(double x) { return 0.5 * (3.0 * x * x - 1.0); }

}  // namespace

EarthModel EarthModel::uniform(double albedo, double exitance_Wpm2) {
  if (!(albedo >= 0.0 && albedo <= 1.0)) throw std::invalid_argument("the albedo must be in [0, 1]");
  if (!(exitance_Wpm2 >= 0.0) || !std::isfinite(exitance_Wpm2)) throw std::invalid_argument("the infrared exitance must be finite and not negative");
  EarthModel m;
  m.kind_ = Kind::Uniform;
  m.albedo_ = albedo;
  m.exitance_Wpm2_ = exitance_Wpm2;
  return m;
}

EarthModel EarthModel::knocke(double daysSinceReference) {
  if (!std::isfinite(daysSinceReference)) throw std::invalid_argument("the date must be finite");
  EarthModel m;
  m.kind_ = Kind::Knocke;
  m.days_ = daysSinceReference;
  return m;
}

double EarthModel::albedo(double sinLatitude) const {
  if (kind_ == Kind::Uniform) return albedo_;
  const double w = 2.0 * std::numbers::pi * days_ / kYear_days;
  const double a1 = kC0 + kC1 * std::cos(w) + kC2 * std::sin(w);
  return kA0 + a1 * sinLatitude + kA2 * legendre2(sinLatitude);
}

double EarthModel::exitance_Wpm2(double sinLatitude, double solar_Wpm2) const {
  if (kind_ == Kind::Uniform) return exitance_Wpm2_;
  const double w = 2.0 * std::numbers::pi * days_ / kYear_days;
  const double e1 = kK0 + kK1 * std::cos(w) + kK2 * std::sin(w);
  return (kE0 + e1 * sinLatitude + kE2 * legendre2(sinLatitude)) * solar_Wpm2 / 4.0;
}

double unixDays(const std::string& iso) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, used = 0;
  double s = 0.0;
  const auto bad = [&](const char* why) { return std::invalid_argument("date '" + iso + "': " + why); };
  if (std::sscanf(iso.c_str(), "%4d-%2d-%2d%n", &y, &mo, &d, &used) != 3 || used != 10) throw bad("expected YYYY-MM-DD[THH:MM[:SS]]");
  std::size_t at = 10;
  if (at < iso.size() && (iso[at] == 'T' || iso[at] == ' ')) {
    int n = 0;
    if (std::sscanf(iso.c_str() + at + 1, "%2d:%2d%n", &h, &mi, &n) != 2 || n != 5) throw bad("expected a time HH:MM after the T");
    at += 1 + static_cast<std::size_t>(n);
    if (at < iso.size() && iso[at] == ':') {
      if (std::sscanf(iso.c_str() + at + 1, "%lf%n", &s, &n) != 1) throw bad("expected seconds after HH:MM:");
      at += 1 + static_cast<std::size_t>(n);
    }
  }
  if (at < iso.size() && iso[at] == 'Z') ++at;
  if (at != iso.size()) throw bad("unexpected characters after the date and time");
  const std::chrono::year_month_day ymd{std::chrono::year{y}, std::chrono::month{static_cast<unsigned>(mo)},
                                        std::chrono::day{static_cast<unsigned>(d)}};
  if (!ymd.ok()) throw bad("no such day");
  if (h > 23 || mi > 59 || !(s >= 0.0 && s < 61.0)) throw bad("no such time of day");
  const auto days = std::chrono::sys_days{ymd}.time_since_epoch().count();
  return static_cast<double>(days) + (h * 3600.0 + mi * 60.0 + s) / 86400.0;
}

double knockeDays(double unix) {
  constexpr std::chrono::year_month_day reference{std::chrono::year{1981}, std::chrono::December, std::chrono::day{22}};
  return unix - static_cast<double>(std::chrono::sys_days{reference}.time_since_epoch().count());
}

EarthPlace earthPlace(double unix, double subLat_deg, double subLon_deg) {
  if (!std::isfinite(unix) || !(std::abs(subLat_deg) <= 90.0) || !std::isfinite(subLon_deg))
    throw std::invalid_argument("the sub-point must have a latitude in [-90, 90] and a finite longitude");
  const double deg = std::numbers::pi / 180.0;
  // The Astronomical Almanac's low-precision Sun (0.01 deg from 1950 to 2050), n days from J2000.
  const double n = unix - 10957.5;
  const double meanLon = 280.460 + 0.9856474 * n, anomaly = (357.528 + 0.9856003 * n) * deg;
  const double eclipticLon = (meanLon + 1.915 * std::sin(anomaly) + 0.020 * std::sin(2.0 * anomaly)) * deg;
  const double obliquity = (23.439 - 4e-7 * n) * deg;
  const Vec3 sunInertial(std::cos(eclipticLon), std::cos(obliquity) * std::sin(eclipticLon), std::sin(obliquity) * std::sin(eclipticLon));
  const double gmst = std::fmod(280.46061837 + 360.98564736629 * n, 360.0) * deg;  // Greenwich mean sidereal time
  const Vec3 sunFixed(std::cos(gmst) * sunInertial.x() + std::sin(gmst) * sunInertial.y(),
                      -std::sin(gmst) * sunInertial.x() + std::cos(gmst) * sunInertial.y(), sunInertial.z());
  const double lat = subLat_deg * deg, lon = subLon_deg * deg;
  const Vec3 up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  const Vec3 zB = -up;  // B's axes in the Earth-fixed frame: +Z to the centre, the Sun in X-Z with x >= 0
  Vec3 xB = sunFixed - sunFixed.dot(zB) * zB;
  if (xB.norm() < 1e-12) xB = Vec3::UnitZ() - Vec3::UnitZ().dot(zB) * zB;  // Sun at the zenith or nadir: X to the north
  if (xB.norm() < 1e-12) xB = Vec3::UnitX();                               // and at a pole too
  xB.normalize();
  const Vec3 yB = zB.cross(xB);
  Mat3 bodyFromFixed;
  bodyFromFixed.row(0) = xB.transpose(), bodyFromFixed.row(1) = yB.transpose(), bodyFromFixed.row(2) = zB.transpose();
  return {(bodyFromFixed * sunFixed).normalized(), bodyFromFixed * Vec3::UnitZ()};
}

Vec3 northForSun(const EarthPlace& place, const Vec3& sun_B, double tolerance_deg) {
  const double deg = 180.0 / std::numbers::pi;
  const double given = std::acos(std::clamp(sun_B.z(), -1.0, 1.0)) * deg, dated = std::acos(std::clamp(place.sun_B.z(), -1.0, 1.0)) * deg;
  if (std::abs(given - dated) > tolerance_deg) {
    char text[200];
    std::snprintf(text, sizeof text, "the Sun of --sun is %.2f deg from the Earth's direction, the Sun of the date at the sub-point %.2f deg",
                  given, dated);
    throw std::invalid_argument(text);
  }
  // Turn about Z_B from the date's Sun azimuth to the given one.
  const double turn = std::atan2(sun_B.y(), sun_B.x()) - std::atan2(place.sun_B.y(), place.sun_B.x());
  const double c = std::cos(turn), s = std::sin(turn);
  const Vec3& n = place.north_B;
  return {c * n.x() - s * n.y(), s * n.x() + c * n.y(), n.z()};
}

}  // namespace pixsrp
