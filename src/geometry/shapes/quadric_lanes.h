#pragma once
// Hits on the sides of curved primitives (AxialQuadric) refined in double lane against lane
// (internal): for each lane, the root of the side's quadratic nearest Embree's float t
// (nearestRoot) and the front normal there (frontSign x outwardNormal), written out component by
// component in the order Eigen evaluates axial_quadric.h's arithmetic (no FMA, the same sums in
// the same order), so that the compiler does several lanes at once. RayScene refines every
// quadric side through it, one lane or a packet's; a change to nearestRoot or outwardNormal is a
// change here too (QuadricLanes.EveryLaneIsTheScalarRefinementBitForBit holds them together).
#include "geometry/shapes/axial_quadric.h"

namespace pixsrp::detail {

/// Up to 16 lanes, each its own side and ray (in the side's frame): in, the side, the ray and
/// Embree's t; out, the refined t and the unit front normal at origin + t dir.
struct QuadricHitLanes {
  static constexpr int kLanes = 16;
  alignas(32) double baseX[kLanes], baseY[kLanes], baseZ[kLanes];  // AxialQuadric::origin
  alignas(32) double axisX[kLanes], axisY[kLanes], axisZ[kLanes];  // unit
  alignas(32) double c0[kLanes], c1[kLanes], c2[kLanes];
  alignas(32) double frontSign[kLanes];  // SurfacePart::frontSign
  alignas(32) double originX[kLanes], originY[kLanes], originZ[kLanes];
  alignas(32) double dirX[kLanes], dirY[kLanes], dirZ[kLanes];
  alignas(32) double tHint[kLanes];
  alignas(32) double t[kLanes];
  alignas(32) double normalX[kLanes], normalY[kLanes], normalZ[kLanes];

  /// Lane k's side and ray.
  void set(int k, const AxialQuadric& q, double sign, const Vec3& origin, const Vec3& dir, double hint) {
    baseX[k] = q.origin.x(), baseY[k] = q.origin.y(), baseZ[k] = q.origin.z();
    axisX[k] = q.axis.x(), axisY[k] = q.axis.y(), axisZ[k] = q.axis.z();
    c0[k] = q.c0, c1[k] = q.c1, c2[k] = q.c2;
    frontSign[k] = sign;
    originX[k] = origin.x(), originY[k] = origin.y(), originZ[k] = origin.z();
    dirX[k] = dir.x(), dirY[k] = dir.y(), dirZ[k] = dir.z();
    tHint[k] = hint;
  }
  Vec3 normal(int k) const { return {normalX[k], normalY[k], normalZ[k]}; }
};

/// Refines lanes 0 .. n-1 (n <= 16).
void refineQuadricLanes(int n, QuadricHitLanes& lanes);

}  // namespace pixsrp::detail
