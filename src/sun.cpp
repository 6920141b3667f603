#include "pixsrp/sun.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pixsrp {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Vec3 sunFromLatLon(double lat_deg, double lon_deg) {
  const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

void latLonFromSun(const Vec3& sun_B, double& lat_deg, double& lon_deg) {
  lat_deg = std::asin(std::clamp(sun_B.z(), -1.0, 1.0)) / kDeg;
  lon_deg = std::atan2(sun_B.y(), sun_B.x()) / kDeg;
}

Vec3 sunFromEps(double eps_deg) { return sunFromEpsPerturbed(eps_deg, 0.0); }

Vec3 sunFromEpsPerturbed(double eps_deg, double perturb_deg) {
  const double e = eps_deg * kDeg, d = perturb_deg * kDeg;
  return {std::cos(d) * std::sin(e), -std::sin(d), std::cos(d) * std::cos(e)};
}

}  // namespace pixsrp
