#include "pixsrp/shapes/disc.h"

#include <cmath>
#include <numbers>

namespace pixsrp {

Bounds3 bounds(const Disc& disc) {
  // Extent of a circle of radius r with unit normal n along axis i: r sqrt(1 - n_i^2).
  const Vec3 extent = disc.radius_m * (Vec3::Ones() - disc.normal.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  return {disc.center_m - extent, disc.center_m + extent};
}

double area_m2(const Disc& disc) {
  return std::numbers::pi * (disc.radius_m * disc.radius_m - disc.innerRadius_m * disc.innerRadius_m);
}

std::optional<double> intersect(const Disc& disc, const Vec3& origin, const Vec3& dir, double tMin, double tMax) {
  const double denom = disc.normal.dot(dir);
  if (denom == 0.0) return std::nullopt;  // parallel to the plane
  const double t = disc.normal.dot(disc.center_m - origin) / denom;
  if (!(t > tMin && t < tMax)) return std::nullopt;
  const double r2 = (origin + t * dir - disc.center_m).squaredNorm();
  if (r2 > disc.radius_m * disc.radius_m || r2 < disc.innerRadius_m * disc.innerRadius_m) return std::nullopt;
  return t;
}

double refineHit(const Disc& disc, const Vec3& origin, const Vec3& dir, double tHint) {
  const double denom = disc.normal.dot(dir);
  return denom != 0.0 ? disc.normal.dot(disc.center_m - origin) / denom : tHint;
}

}  // namespace pixsrp
