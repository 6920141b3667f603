#pragma once
// The side of every curved primitive as one kind of surface (internal): a quadric of revolution,
// rho^2 = c0 + c1 z + c2 z^2 for zMin <= z <= zMax, with z along the unit axis from `origin` and
// rho the distance from the axis:
//   cylinder  rho^2 = r^2                          z in [0, h]
//   cone      rho^2 = k^2 (h - z)^2, k = R / h     z in [0, h]  (base at z = 0)
//   dish      rho^2 = (R^2 / h) z                  z in [0, h]  (vertex at z = 0)
//   sphere    rho^2 = r^2 - z^2                    any z       (origin at the centre)
// Along a ray split along and across the axis (z = oa + t da, q_perp = op + t dp) it is the
// quadratic (dp.dp - c2 da^2) t^2 + (2 op.dp - c1 da - 2 c2 oa da) t + op.op - c0 - c1 oa - c2 oa^2.
// The axis and coefficients are worked out once, so the traversal's many tests cost no root.
#include <optional>

#include "pixsrp/geometry/shapes/cone.h"
#include "pixsrp/geometry/shapes/cylinder.h"
#include "pixsrp/geometry/shapes/paraboloid.h"
#include "pixsrp/geometry/shapes/sphere.h"
#include "geometry/shapes/quadratic.h"

namespace pixsrp::detail {

struct AxialQuadric {
  Vec3 origin = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;
  double zMin = -INFINITY, zMax = INFINITY;

  struct Coefficients {
    double a, b, c, oa, da;
  };
  Coefficients along(const Vec3& o, const Vec3& d) const {
    const AxialRay r = axial(o, d, origin, axis);
    return {r.dp.squaredNorm() - c2 * r.da * r.da, 2.0 * r.op.dot(r.dp) - c1 * r.da - 2.0 * c2 * r.oa * r.da,
            r.op.squaredNorm() - c0 - c1 * r.oa - c2 * r.oa * r.oa, r.oa, r.da};
  }
};

/// First root in (tMin, tMax) whose point lies in the axial range.
inline std::optional<double> intersect(const AxialQuadric& q, const Vec3& o, const Vec3& d, double tMin, double tMax) {
  const auto k = q.along(o, d);
  return firstRoot(solveQuadratic(k.a, k.b, k.c), tMin, tMax, [&](double t) {
    const double z = k.oa + t * k.da;
    return z >= q.zMin && z <= q.zMax;
  });
}

/// The root nearest Embree's float t (see nearestRoot). The tracer refines its hits with
/// quadric_lanes.h, which restates this and outwardNormal lane by lane, bit for bit
/// (QuadricLanes.EveryLaneIsTheScalarRefinementBitForBit): a change here is a change there.
inline double refineHit(const AxialQuadric& q, const Vec3& o, const Vec3& d, double tHint) {
  const auto k = q.along(o, d);
  return nearestRoot(k.a, k.b, k.c, tHint);
}

/// Unit normal at a point of the surface on the side away from the axis (the convex side of a dish,
/// the outside of a sphere): the gradient 2 q_perp - (c1 + 2 c2 z) a of rho^2 - c0 - c1 z - c2 z^2.
/// At a cone's apex, where it vanishes, the axis.
inline Vec3 outwardNormal(const AxialQuadric& q, const Vec3& point) {
  const Vec3 r = point - q.origin;
  const double z = r.dot(q.axis);
  const Vec3 g = 2.0 * (r - z * q.axis) - (q.c1 + 2.0 * q.c2 * z) * q.axis;
  const double len = g.norm();
  return len > 0.0 ? Vec3(g / len) : q.axis;
}

AxialQuadric sideQuadric(const Cylinder& c);
AxialQuadric sideQuadric(const Cone& c);
AxialQuadric sideQuadric(const Paraboloid& p);
AxialQuadric sideQuadric(const Sphere& s);

}  // namespace pixsrp::detail
