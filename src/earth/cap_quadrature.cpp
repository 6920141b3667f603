#include "pixsrp/earth/cap_quadrature.h"

#include <stdexcept>
#include <string>

namespace pixsrp {

void checkCap(double altitude_m, double earthRadius_m, const Vec3& sun_B, const CapRule& rule) {
  if (!(altitude_m > 0.0) || !std::isfinite(altitude_m)) throw std::invalid_argument("the altitude must be positive and finite");
  if (!(earthRadius_m > 0.0) || !std::isfinite(earthRadius_m)) throw std::invalid_argument("the Earth's radius must be positive");
  if (rule.rings < 7 || rule.rings % 7 != 0 || rule.rings > 700)
    throw std::invalid_argument("the cap's rings must be a multiple of 7 (panels of the 7-point Gauss-Kronrod rule), up to 700, not " +
                                std::to_string(rule.rings));
  if (rule.azimuths < 4 || rule.azimuths % 2 != 0 || rule.azimuths > 720)
    throw std::invalid_argument("the cap's azimuths must be even, from 4 to 720, not " + std::to_string(rule.azimuths));
  if (!sun_B.allFinite() || std::abs(sun_B.norm() - 1.0) > 1e-9) throw std::invalid_argument("the Sun direction must be a unit vector");
}

CapQuadrature capQuadrature(double altitude_m, double earthRadius_m, const Vec3& sun_B, const CapRule& rule) {
  checkCap(altitude_m, earthRadius_m, sun_B, rule);
  CapQuadrature q;
  q.capHalfAngle_rad = std::asin(earthRadius_m / (earthRadius_m + altitude_m));
  q.rule = rule;
  forEachCapNode(altitude_m, earthRadius_m, sun_B, rule, [&](const CapNode& n) { q.nodes.push_back(n); });
  return q;
}

}  // namespace pixsrp
