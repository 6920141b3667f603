#include "pixsrp/geometry/shapes/disc.h"

#include <cmath>
#include <numbers>

#include "geometry/shapes/mesh_builder.h"
#include "geometry/shapes/surface_part.h"
#include "geometry/shapes/quadratic.h"

namespace pixsrp {

Bounds3 bounds(const Disc& disc) { return detail::circleBounds(disc.center_m, disc.normal, disc.radius_m); }

double area_m2(const Disc& disc) {
  return std::numbers::pi * (disc.radius_m * disc.radius_m - disc.innerRadius_m * disc.innerRadius_m);
}

std::optional<double> intersect(const Disc& disc, int, const Vec3& origin, const Vec3& dir, double tMin, double tMax) {
  const double denom = disc.normal.dot(dir);
  if (denom == 0.0) return std::nullopt;  // parallel to the plane
  const double t = discPlaneT(disc.normal, disc.center_m, origin, denom, 0.0);
  if (!(t > tMin && t < tMax)) return std::nullopt;
  const double r2 = (origin + t * dir - disc.center_m).squaredNorm();
  if (r2 > disc.radius_m * disc.radius_m || r2 < disc.innerRadius_m * disc.innerRadius_m) return std::nullopt;
  return t;
}

double refineHit(const Disc& disc, int, const Vec3& origin, const Vec3& dir, double tHint) {
  const double denom = disc.normal.dot(dir);
  return discPlaneT(disc.normal, disc.center_m, origin, denom, tHint);
}

TriangleMesh tessellate(const Disc& disc, int segments) {
  detail::MeshBuilder b;
  Vec3 e1, e2;
  detail::perpendicularFrame(disc.normal, e1, e2);
  auto at = [&](double r, int k) {
    const double a = detail::turn(k, segments);
    return disc.center_m + r * (std::cos(a) * e1 + std::sin(a) * e2);
  };
  if (disc.innerRadius_m > 0.0) {
    for (int k = 0; k < segments; ++k) {
      const auto a = b.vertex(at(disc.innerRadius_m, k)), bb = b.vertex(at(disc.radius_m, k));
      const auto c = b.vertex(at(disc.radius_m, k + 1)), d = b.vertex(at(disc.innerRadius_m, k + 1));
      b.quad(a, bb, c, d, disc.normal);
    }
  } else {
    const auto centre = b.vertex(disc.center_m);
    for (int k = 0; k < segments; ++k) b.triangle(centre, b.vertex(at(disc.radius_m, k)), b.vertex(at(disc.radius_m, k + 1)), disc.normal);
  }
  return b.take();
}

namespace detail {

std::vector<SurfacePart> surfaceParts(const Disc& d) { return {{d, bounds(d)}}; }

}  // namespace detail
}  // namespace pixsrp
