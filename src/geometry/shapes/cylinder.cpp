#include "pixsrp/geometry/shapes/cylinder.h"

#include <cmath>
#include <numbers>

#include "geometry/shapes/mesh_builder.h"
#include "geometry/shapes/surface_part.h"
#include "geometry/shapes/axial_quadric.h"

namespace pixsrp {

// The side is |q_perp|^2 = r^2 for 0 <= q.a <= h, q = x - base (axial_quadric.h).

Bounds3 bounds(const Cylinder& c) {
  Bounds3 b = detail::circleBounds(c.base_m, c.axis(), c.radius_m);
  b.extend(detail::circleBounds(c.top_m, c.axis(), c.radius_m));
  return b;
}

double partArea_m2(const Cylinder& c, int part) {
  return part == 0 ? 2.0 * std::numbers::pi * c.radius_m * c.height_m() : std::numbers::pi * c.radius_m * c.radius_m;
}

double area_m2(const Cylinder& c) {
  double sum = 0.0;
  for (int p = 0; p < partCount(c); ++p) sum += partArea_m2(c, p);
  return sum;
}

Disc capDisc(const Cylinder& c, int part) {
  const Vec3 outward = part == 1 ? Vec3(-c.axis()) : c.axis();
  return {part == 1 ? c.base_m : c.top_m, sign(c.facing) * outward, c.radius_m, 0.0};
}

namespace detail {
AxialQuadric sideQuadric(const Cylinder& c) { return {c.base_m, c.axis(), c.radius_m * c.radius_m, 0.0, 0.0, 0.0, c.height_m()}; }
}  // namespace detail

Vec3 frontNormal(const Cylinder& c, int part, const Vec3& point) {
  if (part != 0) return capDisc(c, part).normal;
  return sign(c.facing) * detail::outwardNormal(detail::sideQuadric(c), point);
}

TriangleMesh tessellate(const Cylinder& c, int segments) {
  detail::MeshBuilder b;
  Vec3 e1, e2;
  const Vec3 a = c.axis();
  detail::perpendicularFrame(a, e1, e2);
  auto radial = [&](int k) { return Vec3(std::cos(detail::turn(k, segments)) * e1 + std::sin(detail::turn(k, segments)) * e2); };
  for (int k = 0; k < segments; ++k) {
    const Vec3 r0 = radial(k), r1 = radial(k + 1);
    const auto p0 = b.vertex(c.base_m + c.radius_m * r0), p1 = b.vertex(c.base_m + c.radius_m * r1);
    const auto p2 = b.vertex(c.top_m + c.radius_m * r1), p3 = b.vertex(c.top_m + c.radius_m * r0);
    b.quad(p0, p1, p2, p3, sign(c.facing) * (r0 + r1));
  }
  if (c.caps)
    for (int part = 1; part <= 2; ++part) b.append(tessellate(capDisc(c, part), segments));
  return b.take();
}

namespace detail {

/// The side, then the two caps when closed (parts 1 and 2).
std::vector<SurfacePart> surfaceParts(const Cylinder& c) {
  std::vector<SurfacePart> parts{{sideQuadric(c), partBounds(c, 0), sign(c.facing)}};
  for (int p = 1; p < partCount(c); ++p) parts.push_back({capDisc(c, p), partBounds(c, p)});
  return parts;
}

}  // namespace detail
}  // namespace pixsrp
