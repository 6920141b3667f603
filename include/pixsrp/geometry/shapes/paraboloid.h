#pragma once
#include "pixsrp/geometry/shapes/facing.h"
#include "pixsrp/geometry/shapes/triangle_mesh.h"

namespace pixsrp {

/// A paraboloid dish given as Ziebart gives it: the centre of its rim circle, its vertex and its
/// rim radius. With z along the axis from the vertex and rho the distance from the axis, the
/// surface is z = h rho^2 / R^2 for rho <= R (depth h, focal length R^2 / 4h). One part.
/// `facing` inward = the concave side (the one a dish antenna points at the sky) is the front.
struct Paraboloid {
  Vec3 rimCenter_m = Vec3::UnitZ();
  Vec3 vertex_m = Vec3::Zero();
  double radius_m = 0.0;
  Facing facing = Facing::Inward;

  Vec3 axis() const { return (rimCenter_m - vertex_m).normalized(); }  // vertex to rim
  double depth_m() const { return (rimCenter_m - vertex_m).norm(); }
};

inline int partCount(const Paraboloid&) { return 1; }
Bounds3 bounds(const Paraboloid& p);
double area_m2(const Paraboloid& p);
inline double partArea_m2(const Paraboloid& p, int) { return area_m2(p); }
inline Bounds3 partBounds(const Paraboloid& p, int) { return bounds(p); }
Vec3 frontNormal(const Paraboloid& p, int part, const Vec3& point);
/// `segments` facets around and segments / 4 (at least 2) rings from the vertex to the rim.
TriangleMesh tessellate(const Paraboloid& p, int segments);

}  // namespace pixsrp
