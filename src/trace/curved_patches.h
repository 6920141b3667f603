#pragma once
// The parts of curved shapes cut into patches (internal), each bounded for the escape proof of
// their first reflections (curved_leave.h): a side by angle about its axis and by height along
// it, a disc or ring by angle and radius. Each patch has a sphere holding every point of it and a
// cone holding every front normal of it, found once for a model from a grid of points on the
// true surface: the sphere's radius and the cone's half-angle take, beyond the farthest grid
// point and normal, the largest step between neighbouring grid points and normals, so that what
// lies between the grid's points is held too.
#include <array>
#include <vector>

#include "geometry/shapes/surface_part.h"
#include "pixsrp/vec.h"

namespace pixsrp::detail {

/// Grid points along each edge of a patch.
inline constexpr int kPatchGrid = 5;

struct CurvedPatch {
  Vec3 centre_m;      // of the sphere holding it
  double radius_m;
  Vec3 frontNormal;   // unit: the cone's axis
  double spread;      // the cone's half-angle, radians (a wider one is kept as a quarter turn, which no proof takes)
  double cosSpread, sinSpread;
  std::array<Vec3, kPatchGrid * kPatchGrid> points_m;  // its grid, on the true surface
  double step_m;      // the largest step between neighbouring grid points: every point of the patch is that near one
  Bounds3 box_m;      // of the grid's points
};

/// Angles and heights (or radii) a side (a disc) is cut into.
inline constexpr int kPatchTurns = 24, kPatchBands = 6;

/// The patches of `part` (in its own frame), kPatchTurns x kPatchBands of them: a side's bands
/// of equal length along its profile, over its range of heights cut to its bounds.
std::vector<CurvedPatch> patchesOf(const SurfacePart& part);

}  // namespace pixsrp::detail
