#include "pixsrp/geometry/shapes/paraboloid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/shapes/mesh_builder.h"
#include "geometry/shapes/surface_part.h"
#include "geometry/shapes/axial_quadric.h"

namespace pixsrp {

// With q = x - vertex, z = q.a and K = R^2 / h, the dish is |q_perp|^2 = K z for 0 <= z <= h
// (axial_quadric.h): linear in t when the ray is parallel to the axis. The gradient 2 q_perp - K a
// points to the convex (outer) side.

namespace {
double focalParameter(const Paraboloid& p) { return p.radius_m * p.radius_m / p.depth_m(); }  // K = 4 f

}  // namespace

Bounds3 bounds(const Paraboloid& p) {
  // Extent along +-e_i: u.x = u.v + z (u.a) + rho (u.e_rho), z = rho^2 / K; the largest over the
  // rim circle's directions is u.v + (u.a) rho^2 / K + |u_perp| rho, maximised over rho in [0, R]:
  // at rho = R, or at the interior stationary point when u.a < 0 (a deep dish bulges).
  const Vec3 a = p.axis();
  const double K = focalParameter(p), R = p.radius_m;
  auto reach = [&](double ua, double up) {
    auto f = [&](double rho) { return ua * rho * rho / K + up * rho; };
    double best = std::max(0.0, f(R));
    if (ua < 0.0) {
      const double rho = -up * K / (2.0 * ua);
      if (rho > 0.0 && rho < R) best = std::max(best, f(rho));
    }
    return best;
  };
  Bounds3 b;
  for (int i = 0; i < 3; ++i) {
    const double up = std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
    b.hi[i] = p.vertex_m[i] + reach(a[i], up);
    b.lo[i] = p.vertex_m[i] - reach(-a[i], up);
  }
  return b;
}

double area_m2(const Paraboloid& p) {
  // Surface of revolution of z = h rho^2 / R^2: 2 pi int_0^R rho sqrt(1 + (2 h rho / R^2)^2) d rho.
  const double R = p.radius_m, h = p.depth_m();
  return std::numbers::pi * R / (6.0 * h * h) * (std::pow(R * R + 4.0 * h * h, 1.5) - R * R * R);
}

namespace detail {
AxialQuadric sideQuadric(const Paraboloid& p) { return {p.vertex_m, p.axis(), 0.0, focalParameter(p), 0.0, 0.0, p.depth_m()}; }
}  // namespace detail

Vec3 frontNormal(const Paraboloid& p, int, const Vec3& point) {
  return sign(p.facing) * detail::outwardNormal(detail::sideQuadric(p), point);
}

TriangleMesh tessellate(const Paraboloid& p, int segments) {
  detail::MeshBuilder b;
  Vec3 e1, e2;
  const Vec3 a = p.axis();
  detail::perpendicularFrame(a, e1, e2);
  const int rings = std::max(2, segments / 4);
  const double R = p.radius_m, h = p.depth_m();
  auto at = [&](int j, int k) {
    const double s = static_cast<double>(j) / rings, ang = detail::turn(k, segments);
    return Vec3(p.vertex_m + h * s * s * a + R * s * (std::cos(ang) * e1 + std::sin(ang) * e2));
  };
  const auto vertex = b.vertex(p.vertex_m);
  for (int j = 0; j < rings; ++j)
    for (int k = 0; k < segments; ++k) {
      const Vec3 mid = 0.25 * (at(j, k) + at(j + 1, k) + at(j, k + 1) + at(j + 1, k + 1));
      const Vec3 front = frontNormal(p, 0, mid);
      const auto outer0 = b.vertex(at(j + 1, k)), outer1 = b.vertex(at(j + 1, k + 1));
      if (j == 0) b.triangle(vertex, outer0, outer1, front);
      else b.quad(b.vertex(at(j, k)), outer0, outer1, b.vertex(at(j, k + 1)), front);
    }
  return b.take();
}

namespace detail {

std::vector<SurfacePart> surfaceParts(const Paraboloid& p) { return {{sideQuadric(p), partBounds(p, 0), sign(p.facing)}}; }

}  // namespace detail
}  // namespace pixsrp
