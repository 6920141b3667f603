#pragma once
#include <optional>

#include "pixsrp/vec.h"

namespace pixsrp {

/// A flat disc, or a ring when innerRadius_m > 0, in its native geometry (SPEC 2).
/// Front side = the side `normal` points to.
struct Disc {
  Vec3 center_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
  double radius_m = 0.0;
  double innerRadius_m = 0.0;
};

Bounds3 bounds(const Disc& disc);
double area_m2(const Disc& disc);

/// Ray parameter t in (tMin, tMax) where the ray meets the disc or ring, if it does.
std::optional<double> intersect(const Disc& disc, const Vec3& origin, const Vec3& dir, double tMin, double tMax);

/// The hit Embree found in float near ray parameter `tHint`, recomputed in double: the plane solve,
/// without the radius tests (a ray that hit in float may pass a hair outside in double).
double refineHit(const Disc& disc, const Vec3& origin, const Vec3& dir, double tHint);

inline Vec3 frontNormal(const Disc& disc) { return disc.normal; }

}  // namespace pixsrp
