#pragma once
#include "pixsrp/geometry/shapes/facing.h"
#include "pixsrp/geometry/shapes/triangle_mesh.h"

namespace pixsrp {

/// A sphere; front = outside unless `facing` is inward. One part.
struct Sphere {
  Vec3 center_m = Vec3::Zero();
  double radius_m = 0.0;
  Facing facing = Facing::Outward;
};

inline int partCount(const Sphere&) { return 1; }
Bounds3 bounds(const Sphere& s);
double area_m2(const Sphere& s);
inline double partArea_m2(const Sphere& s, int) { return area_m2(s); }
inline Bounds3 partBounds(const Sphere& s, int) { return bounds(s); }
Vec3 frontNormal(const Sphere& s, int part, const Vec3& point);
/// `segments` facets around and segments / 2 (at least 2) bands from pole to pole.
TriangleMesh tessellate(const Sphere& s, int segments);

}  // namespace pixsrp
