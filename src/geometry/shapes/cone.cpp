#include "pixsrp/geometry/shapes/cone.h"

#include <cmath>
#include <numbers>

#include "geometry/shapes/mesh_builder.h"
#include "geometry/shapes/surface_part.h"
#include "geometry/shapes/axial_quadric.h"

namespace pixsrp {

// With q = x - base, z = q.a along the axis towards the apex and k = R / h, the side is
// |q_perp|^2 = k^2 (h - z)^2 for 0 <= z <= h (axial_quadric.h); the range test drops the mirrored
// nappe beyond the apex.

double Cone::slant_m() const { return std::hypot(radius_m, height_m()); }

Bounds3 bounds(const Cone& c) {
  Bounds3 b = detail::circleBounds(c.base_m, c.axis(), c.radius_m);
  b.extend(c.apex_m);  // a cone is the convex hull of its base circle and its apex
  return b;
}

double partArea_m2(const Cone& c, int part) {
  return part == 0 ? std::numbers::pi * c.radius_m * c.slant_m() : std::numbers::pi * c.radius_m * c.radius_m;
}

double area_m2(const Cone& c) { return partArea_m2(c, 0) + (c.cap ? partArea_m2(c, 1) : 0.0); }

Disc capDisc(const Cone& c) { return {c.base_m, sign(c.facing) * Vec3(-c.axis()), c.radius_m, 0.0}; }

namespace detail {
AxialQuadric sideQuadric(const Cone& c) {
  const double h = c.height_m(), k2 = (c.radius_m / h) * (c.radius_m / h);
  return {c.base_m, c.axis(), k2 * h * h, -2.0 * k2 * h, k2, 0.0, h};
}
}  // namespace detail

Vec3 frontNormal(const Cone& c, int part, const Vec3& point) {
  if (part != 0) return capDisc(c).normal;
  // The gradient is cos(alpha) e_rho + sin(alpha) a on the surface, tan(alpha) = R / h.
  return sign(c.facing) * detail::outwardNormal(detail::sideQuadric(c), point);
}

TriangleMesh tessellate(const Cone& c, int segments) {
  detail::MeshBuilder b;
  Vec3 e1, e2;
  const Vec3 a = c.axis();
  detail::perpendicularFrame(a, e1, e2);
  const double L = c.slant_m();
  const auto apex = b.vertex(c.apex_m);
  for (int k = 0; k < segments; ++k) {
    const double a0 = detail::turn(k, segments), a1 = detail::turn(k + 1, segments);
    const Vec3 r0 = std::cos(a0) * e1 + std::sin(a0) * e2, r1 = std::cos(a1) * e1 + std::sin(a1) * e2;
    const Vec3 front = sign(c.facing) * ((c.height_m() / L) * (r0 + r1).normalized() + (c.radius_m / L) * a);
    b.triangle(apex, b.vertex(c.base_m + c.radius_m * r0), b.vertex(c.base_m + c.radius_m * r1), front);
  }
  if (c.cap) b.append(tessellate(capDisc(c), segments));
  return b.take();
}

namespace detail {

/// The side, then the base disc when capped.
std::vector<SurfacePart> surfaceParts(const Cone& c) {
  std::vector<SurfacePart> parts{{sideQuadric(c), partBounds(c, 0), sign(c.facing)}};
  if (partCount(c) > 1) parts.push_back({capDisc(c), partBounds(c, 1)});
  return parts;
}

}  // namespace detail
}  // namespace pixsrp
