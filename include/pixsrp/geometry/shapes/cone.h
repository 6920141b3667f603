#pragma once
#include "pixsrp/geometry/shapes/disc.h"
#include "pixsrp/geometry/shapes/facing.h"

namespace pixsrp {

/// A right circular cone from the centre of its base circle (radius `radius_m`) to its apex.
/// Parts: 0 = the side; 1 = the base cap when `cap`. `facing` as for Cylinder.
struct Cone {
  Vec3 base_m = Vec3::Zero();
  Vec3 apex_m = Vec3::UnitZ();
  double radius_m = 0.0;
  Facing facing = Facing::Outward;
  bool cap = false;

  Vec3 axis() const { return (apex_m - base_m).normalized(); }  // base to apex
  double height_m() const { return (apex_m - base_m).norm(); }
  double slant_m() const;
};

inline int partCount(const Cone& c) { return c.cap ? 2 : 1; }
Bounds3 bounds(const Cone& c);
double area_m2(const Cone& c);
double partArea_m2(const Cone& c, int part);
Disc capDisc(const Cone& c);
inline Bounds3 partBounds(const Cone& c, int part) { return part == 0 ? bounds(c) : bounds(capDisc(c)); }
Vec3 frontNormal(const Cone& c, int part, const Vec3& point);
TriangleMesh tessellate(const Cone& c, int segments);

}  // namespace pixsrp
