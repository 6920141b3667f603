#pragma once
#include "pixsrp/geometry/shapes/disc.h"
#include "pixsrp/geometry/shapes/facing.h"

namespace pixsrp {

/// A right circular cylinder from the centre of its base circle to the centre of its top circle.
/// Parts: 0 = the side; 1 = the base cap and 2 = the top cap when `caps`. With `facing` outward the
/// front of every part is outside the closed body; inward, the inside is the front.
struct Cylinder {
  Vec3 base_m = Vec3::Zero();
  Vec3 top_m = Vec3::UnitZ();
  double radius_m = 0.0;
  Facing facing = Facing::Outward;
  bool caps = false;

  Vec3 axis() const { return (top_m - base_m).normalized(); }
  double height_m() const { return (top_m - base_m).norm(); }
};

inline int partCount(const Cylinder& c) { return c.caps ? 3 : 1; }
Bounds3 bounds(const Cylinder& c);
double area_m2(const Cylinder& c);
double partArea_m2(const Cylinder& c, int part);
/// Cap `part` (1 = base, 2 = top) as a disc whose normal is that cap's front normal.
Disc capDisc(const Cylinder& c, int part);
/// Bounds of one part (Embree's per-primitive bounds): a cap's are a flat disc's.
inline Bounds3 partBounds(const Cylinder& c, int part) { return part == 0 ? bounds(c) : bounds(capDisc(c, part)); }
/// Unit front normal at a point of part `part`.
Vec3 frontNormal(const Cylinder& c, int part, const Vec3& point);
/// `segments` facets around, vertices on the true surface.
TriangleMesh tessellate(const Cylinder& c, int segments);

}  // namespace pixsrp
