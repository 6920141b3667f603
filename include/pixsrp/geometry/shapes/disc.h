#pragma once
#include <optional>

#include "pixsrp/geometry/shapes/triangle_mesh.h"
#include "pixsrp/vec.h"

namespace pixsrp {

/// A flat disc, or a ring when innerRadius_m > 0, in its native geometry (see docs/spacecraft-file.md).
/// Front side = the side `normal` points to. One part (part 0).
struct Disc {
  Vec3 center_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
  double radius_m = 0.0;
  double innerRadius_m = 0.0;
};

// The analytic-shape interface, shared by every curved primitive (see shape.h). A shape is made
// of parts (a capped cylinder: side and two caps); Embree sees one user primitive per part.
inline int partCount(const Disc&) { return 1; }
Bounds3 bounds(const Disc& disc);
double area_m2(const Disc& disc);
inline double partArea_m2(const Disc& disc, int) { return area_m2(disc); }
inline Bounds3 partBounds(const Disc& disc, int) { return bounds(disc); }

/// The ray parameter at which the ray from (ox, oy, oz) meets the plane through (cx, cy, cz) of
/// normal (nx, ny, nz), `denom` being that normal . the ray's direction; `tHint` where the ray
/// runs in the plane (denom 0). The one arithmetic of a disc's plane, for intersect, refineHit,
/// RayScene's flat refinement and strikeDiscRayLanes's lanes, which must agree to the bit.
inline double discPlaneT(double nx, double ny, double nz, double cx, double cy, double cz, double ox, double oy, double oz, double denom,
                         double tHint) {
  return denom != 0.0 ? ((nx * (cx - ox) + ny * (cy - oy)) + nz * (cz - oz)) / denom : tHint;
}
inline double discPlaneT(const Vec3& normal, const Vec3& center_m, const Vec3& origin, double denom, double tHint) {
  return discPlaneT(normal.x(), normal.y(), normal.z(), center_m.x(), center_m.y(), center_m.z(), origin.x(), origin.y(), origin.z(), denom, tHint);
}

/// Ray parameter t in (tMin, tMax) where the ray meets the disc or ring, if it does.
std::optional<double> intersect(const Disc& disc, int part, const Vec3& origin, const Vec3& dir, double tMin, double tMax);

/// The hit Embree found in float near ray parameter `tHint`, recomputed in double: the plane solve,
/// without the radius tests (a ray that hit in float may pass a hair outside in double).
double refineHit(const Disc& disc, int part, const Vec3& origin, const Vec3& dir, double tHint);

inline Vec3 frontNormal(const Disc& disc, int, const Vec3&) { return disc.normal; }

/// `segments` chords around the rim (and the hole); front side wound counter-clockwise.
TriangleMesh tessellate(const Disc& disc, int segments);

}  // namespace pixsrp
