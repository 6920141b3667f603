#pragma once
// Hits on the sides of curved primitives (AxialQuadric) refined in double lane against lane
// (internal): for each lane, the root of the side's quadratic nearest Embree's float t
// (nearestRoot) and the front normal there (frontSign x outwardNormal), written out component by
// component in the order Eigen evaluates axial_quadric.h's arithmetic (no FMA, the same sums in
// the same order), so that the compiler does several lanes at once. RayScene refines every
// quadric side through it, one lane or a packet's; a change to nearestRoot or outwardNormal is a
// change here too (QuadricLanes.EveryLaneIsTheScalarRefinementBitForBit holds them together).
#include <cmath>

#include "geometry/shapes/axial_quadric.h"
#include "support/lane_clones.h"

namespace pixsrp::detail {

/// Up to 16 lanes, each its own side and ray (in the side's frame): in, the side, the ray and
/// Embree's t; out, the refined t and the unit front normal at origin + t dir. (Lanes refined on
/// one side they share, refineQuadricLanesIn's QuadricSideLane, need only their rays: setRay.)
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
    setSide(k, q, sign, dir);
    setRay(k, origin, hint);
  }
  /// Lane k's side (front sign `sign`) and the ray's direction.
  void setSide(int k, const AxialQuadric& q, double sign, const Vec3& dir) {
    baseX[k] = q.origin.x(), baseY[k] = q.origin.y(), baseZ[k] = q.origin.z();
    axisX[k] = q.axis.x(), axisY[k] = q.axis.y(), axisZ[k] = q.axis.z();
    c0[k] = q.c0, c1[k] = q.c1, c2[k] = q.c2;
    frontSign[k] = sign;
    dirX[k] = dir.x(), dirY[k] = dir.y(), dirZ[k] = dir.z();
  }
  /// Lane k's ray origin and Embree's t.
  void setRay(int k, const Vec3& origin, double hint) {
    originX[k] = origin.x(), originY[k] = origin.y(), originZ[k] = origin.z();
    tHint[k] = hint;
  }
  Vec3 normal(int k) const { return {normalX[k], normalY[k], normalZ[k]}; }
};

/// AxialQuadric::along for one lane, written out as Eigen evaluates it: the ray split along and
/// across the axis (axial()), from its origin less the side's (rx, ry, rz), its direction, the
/// side's unit axis and coefficients; the quadratic's a, b, c and the ray's oa, da along the axis.
/// The lanes that refine a side's hits (below) and those that test a callback's rays against a
/// side (part_hit_lanes.cpp) both take it.
struct AlongLane {
  double a, b, c, oa, da;
};
PIXSRP_LANE_INLINE AlongLane alongLane(double rx, double ry, double rz, double dx, double dy, double dz, double ax, double ay, double az,
                                       double c0, double c1, double c2) {
  const double oa = (rx * ax + ry * ay) + rz * az;
  const double da = (dx * ax + dy * ay) + dz * az;
  const double opx = rx - oa * ax, opy = ry - oa * ay, opz = rz - oa * az;
  const double dpx = dx - da * ax, dpy = dy - da * ay, dpz = dz - da * az;
  const double a = ((dpx * dpx + dpy * dpy) + dpz * dpz) - c2 * da * da;
  const double b = (2.0 * ((opx * dpx + opy * dpy) + opz * dpz) - c1 * da) - 2.0 * c2 * oa * da;
  const double c = ((((opx * opx + opy * opy) + opz * opz) - c0) - c1 * oa) - c2 * oa * oa;
  return {a, b, c, oa, da};
}

/// Refines lanes 0 .. n-1 (n <= 16).
void refineQuadricLanes(int n, QuadricHitLanes& lanes);

/// A lane's side and ray direction as rootQuadricLane and normalQuadricLane read them (QuadricHitLanes::setSide).
struct QuadricSideLane {
  double baseX, baseY, baseZ, axisX, axisY, axisZ, c0, c1, c2, frontSign, dirX, dirY, dirZ;
};
PIXSRP_LANE_INLINE QuadricSideLane sideLane(const QuadricHitLanes& L, int k) {
  return {L.baseX[k], L.baseY[k], L.baseZ[k], L.axisX[k], L.axisY[k], L.axisZ[k], L.c0[k], L.c1[k], L.c2[k],
          L.frontSign[k], L.dirX[k], L.dirY[k], L.dirZ[k]};
}
/// The same for every lane: side q, front sign `sign`, direction `dir`.
inline QuadricSideLane sideLane(const AxialQuadric& q, double sign, const Vec3& dir) {
  return {q.origin.x(), q.origin.y(), q.origin.z(), q.axis.x(), q.axis.y(), q.axis.z(), q.c0, q.c1, q.c2, sign, dir.x(), dir.y(), dir.z()};
}

/// The refinement of lane k (its origin and t from L) on side S, lane k's own (sideLane(L, k)) or
/// one side all lanes share, first half: lane k's refined t (L.t[k]), nearestRoot's.
PIXSRP_LANE_INLINE void rootQuadricLane(QuadricHitLanes& L, int k, const QuadricSideLane& S) {
  const double rx = L.originX[k] - S.baseX, ry = L.originY[k] - S.baseY, rz = L.originZ[k] - S.baseZ;
  const auto [a, b, c, oa, da] = alongLane(rx, ry, rz, S.dirX, S.dirY, S.dirZ, S.axisX, S.axisY, S.axisZ, S.c0, S.c1, S.c2);
  // nearestRoot: the discriminant clamped at zero (std::max keeps a NaN), every candidate
  // computed and taken only where nearestRoot would consider it (no branch: the lanes go together).
  const double hint = L.tHint[k];
  const double raw = b * b - 4.0 * a * c;
  const double disc = raw < 0.0 ? 0.0 : raw;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const bool qNonZero = q != 0.0, aNonZero = a != 0.0;
  const double tA = q / a, tB = c / q, tC = -0.5 * b / a;
  double best = hint, bestGap = INFINITY;
  const double gapA = std::abs(tA - hint);
  const bool takeA = qNonZero & aNonZero & (std::abs(tA) < INFINITY) & (gapA < bestGap);
  best = takeA ? tA : best, bestGap = takeA ? gapA : bestGap;
  const double gapB = std::abs(tB - hint);
  const bool takeB = qNonZero & (std::abs(tB) < INFINITY) & (gapB < bestGap);
  best = takeB ? tB : best, bestGap = takeB ? gapB : bestGap;
  const double gapC = std::abs(tC - hint);
  const bool takeC = !qNonZero & aNonZero & (std::abs(tC) < INFINITY) & (gapC < bestGap);
  best = takeC ? tC : best;
  L.t[k] = best;
}

/// Second half: outwardNormal at origin + t dir (t from rootQuadricLane), signed to the front.
PIXSRP_LANE_INLINE void normalQuadricLane(QuadricHitLanes& L, int k, const QuadricSideLane& S) {
  const double ax = S.axisX, ay = S.axisY, az = S.axisZ;
  const double best = L.t[k];
  const double px = L.originX[k] + best * S.dirX, py = L.originY[k] + best * S.dirY, pz = L.originZ[k] + best * S.dirZ;
  const double sx = px - S.baseX, sy = py - S.baseY, sz = pz - S.baseZ;
  const double z = (sx * ax + sy * ay) + sz * az;
  const double slope = S.c1 + 2.0 * S.c2 * z;
  const double gx = 2.0 * (sx - z * ax) - slope * ax, gy = 2.0 * (sy - z * ay) - slope * ay, gz = 2.0 * (sz - z * az) - slope * az;
  const double len = std::sqrt((gx * gx + gy * gy) + gz * gz);
  const bool degenerate = !(len > 0.0);  // a cone's apex: the axis
  const double sign = S.frontSign;
  L.normalX[k] = sign * (degenerate ? ax : gx / len);
  L.normalY[k] = sign * (degenerate ? ay : gy / len);
  L.normalZ[k] = sign * (degenerate ? az : gz / len);
}

/// Refines lanes 0 .. n-1 (n <= 16) of L, lane k on side sideOf(k): the roots of every lane, then
/// the normals of every lane. Each lane's arithmetic is what one lane alone would do, to the bit; in
/// two passes, the lanes' square roots and divisions do not wait on one another (each pass's chain
/// is half a lane's). refineQuadricLanes, and the lane functions that refine and go on
/// (curved_strikes.h), refine by it.
template <class SideOf>
PIXSRP_LANE_INLINE void refineQuadricLanesIn(QuadricHitLanes& L, int n, SideOf&& sideOf) {
  for (int k = 0; k < n; ++k) rootQuadricLane(L, k, sideOf(k));
  for (int k = 0; k < n; ++k) normalQuadricLane(L, k, sideOf(k));
}


}  // namespace pixsrp::detail
