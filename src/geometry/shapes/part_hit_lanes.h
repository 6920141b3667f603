#pragma once
// The curved parts' intersection for Embree's callbacks, lane against lane (internal): the rays
// Embree hands one callback (one part, up to 16 rays at a time) tested together against that part,
// with the scalar arithmetic of axial_quadric.h and disc.cpp restated component by component in
// the order Eigen evaluates it (no FMA, the same sums in the same order), so that the compiler
// does several rays at once. The split along a side's axis is quadric_lanes.h's alongLane, which
// the refinement of a side's hits takes too. Each lane's answer is the scalar intersect()'s, to
// the bit (PartHitLanes.EveryLaneIsTheScalarIntersectionBitForBit): a change to intersect() for a
// side or a disc is a change here too.
#include <limits>

#include "geometry/shapes/axial_quadric.h"
#include "pixsrp/geometry/shapes/disc.h"

namespace pixsrp::detail {

/// Up to 16 rays as Embree hands them to a callback, in float and in the recentred frame it
/// traverses (origin + `shift_B` is where the part is), each with its (tMin, tMax); out, for each
/// lane, the parameter of the hit in that range, or a NaN where the part is not hit there.
struct PartRayLanes {
  static constexpr int kLanes = 16;
  const float *originX, *originY, *originZ;
  const float *dirX, *dirY, *dirZ;
  const float *tMin, *tMax;
  Vec3 shift_B = Vec3::Zero();
  alignas(32) double t[kLanes];
  // What a lane that misses holds. Read from here, not a constant: a compiler that knows it is a
  // NaN (which every comparison rejects) folds the lanes' selects into forms it cannot vectorise.
  double none = std::numeric_limits<double>::quiet_NaN();
  bool hit(int k) const { return t[k] == t[k]; }
};

/// Lanes 0 .. n-1 (n <= 16) against a curved side: intersect(side, origin, dir, tMin, tMax).
void intersectSideLanes(const AxialQuadric& side, int n, PartRayLanes& lanes);

/// Lanes 0 .. n-1 (n <= 16) against a disc or ring: intersect(disc, 0, origin, dir, tMin, tMax).
void intersectDiscLanes(const Disc& disc, int n, PartRayLanes& lanes);

}  // namespace pixsrp::detail
