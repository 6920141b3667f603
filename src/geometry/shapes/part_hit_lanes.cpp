#include "geometry/shapes/part_hit_lanes.h"

#include <cmath>

#include "geometry/shapes/quadric_lanes.h"
#include "support/lane_clones.h"

namespace pixsrp::detail {

namespace {

/// The lanes' rays in double, in the part's frame (origin + shift): copied out of Embree's arrays
/// first, so that the compiler need not prove that they do not overlap what the lanes write.
struct Rays {
  alignas(32) double ox[PartRayLanes::kLanes], oy[PartRayLanes::kLanes], oz[PartRayLanes::kLanes];
  alignas(32) double dx[PartRayLanes::kLanes], dy[PartRayLanes::kLanes], dz[PartRayLanes::kLanes];
  alignas(32) double tMin[PartRayLanes::kLanes], tMax[PartRayLanes::kLanes];
};

PIXSRP_LANE_INLINE void load(const PartRayLanes& L, int n, Rays& r) {
  const double sx = L.shift_B.x(), sy = L.shift_B.y(), sz = L.shift_B.z();
  for (int k = 0; k < n; ++k) {
    r.ox[k] = static_cast<double>(L.originX[k]) + sx, r.oy[k] = static_cast<double>(L.originY[k]) + sy;
    r.oz[k] = static_cast<double>(L.originZ[k]) + sz;
    r.dx[k] = L.dirX[k], r.dy[k] = L.dirY[k], r.dz[k] = L.dirZ[k];
    r.tMin[k] = L.tMin[k], r.tMax[k] = L.tMax[k];
  }
}

}  // namespace

PIXSRP_LANE_CLONES
void intersectSideLanes(const AxialQuadric& side, int n, PartRayLanes& L) {
  const double bx = side.origin.x(), by = side.origin.y(), bz = side.origin.z();
  const double ax = side.axis.x(), ay = side.axis.y(), az = side.axis.z();
  const double c0 = side.c0, c1 = side.c1, c2 = side.c2, zMin = side.zMin, zMax = side.zMax;
  const double none = L.none;
  Rays r;
  load(L, n, r);
  for (int k = 0; k < n; ++k) {
    const double dx = r.dx[k], dy = r.dy[k], dz = r.dz[k];
    const double tMin = r.tMin[k], tMax = r.tMax[k];
    const auto [a, b, c, oa, da] = alongLane(r.ox[k] - bx, r.oy[k] - by, r.oz[k] - bz, dx, dy, dz, ax, ay, az, c0, c1, c2);
    // solveQuadratic, every candidate computed and kept only where it would have it, a NaN (which
    // no range takes) where not: no branch, the lanes go together. With q = 0 its one root is 0
    // (when a != 0 or c = 0); else q / a and c / q in ascending order, or c / q alone when a = 0.
    const double disc = b * b - 4.0 * a * c;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    const double tA = q / a, tB = c / q;
    const bool swap = tA > tB;
    const double pair0 = swap ? tB : tA, pair1 = swap ? tA : tB;
    const double zeroRoot = a != 0.0 ? 0.0 : (c == 0.0 ? 0.0 : none);
    const double first = a != 0.0 ? pair0 : tB, second = a != 0.0 ? pair1 : none;
    const double root0 = disc < 0.0 ? none : (q == 0.0 ? zeroRoot : first);
    const double root1 = disc < 0.0 ? none : (q == 0.0 ? none : second);
    // firstRoot: the first in (tMin, tMax) whose point lies in the axial range.
    const double z0 = oa + root0 * da, z1 = oa + root1 * da;
    const bool take0 = (root0 > tMin) & (root0 < tMax) & (z0 >= zMin) & (z0 <= zMax);
    const bool take1 = (root1 > tMin) & (root1 < tMax) & (z1 >= zMin) & (z1 <= zMax);
    const double later = take1 ? root1 : none;
    L.t[k] = take0 ? root0 : later;
  }
}

PIXSRP_LANE_CLONES
void intersectDiscLanes(const Disc& disc, int n, PartRayLanes& L) {
  const double nx = disc.normal.x(), ny = disc.normal.y(), nz = disc.normal.z();
  const double cx = disc.center_m.x(), cy = disc.center_m.y(), cz = disc.center_m.z();
  const double outer2 = disc.radius_m * disc.radius_m, inner2 = disc.innerRadius_m * disc.innerRadius_m;
  const double none = L.none;
  Rays r;
  load(L, n, r);
  for (int k = 0; k < n; ++k) {
    const double dx = r.dx[k], dy = r.dy[k], dz = r.dz[k];
    const double ox = r.ox[k], oy = r.oy[k], oz = r.oz[k];
    const double denom = (nx * dx + ny * dy) + nz * dz;
    const double t = ((nx * (cx - ox) + ny * (cy - oy)) + nz * (cz - oz)) / denom;
    const double px = (ox + t * dx) - cx, py = (oy + t * dy) - cy, pz = (oz + t * dz) - cz;
    const double r2 = (px * px + py * py) + pz * pz;
    const bool hit = (denom != 0.0) & (t > r.tMin[k]) & (t < r.tMax[k]) & !(r2 > outer2) & !(r2 < inner2);
    L.t[k] = hit ? t : none;
  }
}

}  // namespace pixsrp::detail
