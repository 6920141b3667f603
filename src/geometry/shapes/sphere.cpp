#include "pixsrp/geometry/shapes/sphere.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/shapes/mesh_builder.h"
#include "geometry/shapes/surface_part.h"
#include "geometry/shapes/axial_quadric.h"

namespace pixsrp {

Bounds3 bounds(const Sphere& s) { return {s.center_m - Vec3::Constant(s.radius_m), s.center_m + Vec3::Constant(s.radius_m)}; }

double area_m2(const Sphere& s) { return 4.0 * std::numbers::pi * s.radius_m * s.radius_m; }

namespace detail {
// |x - c|^2 = r^2 as rho^2 = r^2 - z^2 about any axis through the centre, with no range test.
AxialQuadric sideQuadric(const Sphere& s) { return {s.center_m, Vec3::UnitZ(), s.radius_m * s.radius_m, 0.0, -1.0}; }
}  // namespace detail

Vec3 frontNormal(const Sphere& s, int, const Vec3& point) { return sign(s.facing) * detail::outwardNormal(detail::sideQuadric(s), point); }

TriangleMesh tessellate(const Sphere& s, int segments) {
  detail::MeshBuilder b;
  const int bands = std::max(2, segments / 2);
  auto at = [&](int j, int k) {
    const double polar = std::numbers::pi * j / bands, ang = detail::turn(k, segments);
    return Vec3(s.center_m + s.radius_m * Vec3(std::sin(polar) * std::cos(ang), std::sin(polar) * std::sin(ang), std::cos(polar)));
  };
  for (int j = 0; j < bands; ++j)
    for (int k = 0; k < segments; ++k) {
      const Vec3 front = sign(s.facing) * (at(j, k) + at(j + 1, k + 1) - 2.0 * s.center_m);
      if (j == 0) b.triangle(b.vertex(at(0, 0)), b.vertex(at(1, k)), b.vertex(at(1, k + 1)), front);
      else if (j == bands - 1) b.triangle(b.vertex(at(j, k)), b.vertex(at(j, k + 1)), b.vertex(at(bands, 0)), front);
      else b.quad(b.vertex(at(j, k)), b.vertex(at(j + 1, k)), b.vertex(at(j + 1, k + 1)), b.vertex(at(j, k + 1)), front);
    }
  return b.take();
}

namespace detail {

std::vector<SurfacePart> surfaceParts(const Sphere& s) { return {{sideQuadric(s), partBounds(s, 0), sign(s.facing)}}; }

}  // namespace detail
}  // namespace pixsrp
