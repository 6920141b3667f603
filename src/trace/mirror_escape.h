#pragma once
// Which flat mirrors send the sunlight they reflect straight out to space (internal): for one Sun
// direction, a mirror's first reflections all leave the spacecraft when no component in
// front of the mirror overlaps the mirror's shadow along the reflected direction (the two point
// sets' rectangles across that direction), its own closed convex mesh aside. The tracer then books
// those reflections as escaped without casting them: the same result, fewer rays.
#include <vector>

#include "trace/outline.h"

namespace pixsrp::detail {

/// Most (mirrors x outline vertices) tested for one direction; beyond it every reflection is cast.
inline constexpr double kMirrorEscapeWork = 4e6;

/// [component][mirror]: the first reflections of sunlight arriving along -sun_B escape. `posed`:
/// the outlines' vertices in B (posedVertices).
std::vector<std::vector<char>> firstReflectionsEscape(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B);

/// [component][triangle]: a triangle of a smooth surface of a mesh (OutlineMesh::smoothOf) whose
/// first reflections of sunlight arriving along -sun_B all leave the spacecraft. Its reflected
/// directions lie within twice the largest angle its corner normals and its own normal make with
/// their mean, around the mean's reflection (a reflection turns by at most twice the turn of the
/// normal); they leave when nothing lies along that cone: every other component's bounding
/// sphere lies outside it (widened by the two spheres' angular radii), or else each of its
/// triangles, a few at a time, does or lies behind a plane the cone points away from; and its own
/// mesh is closed and convex, lies behind the lit side's plane (OutlineMesh::supports), or is a
/// height field the reflections climb away from (OutlineMesh::heightField). Empty for a component
/// without smooth surfaces, and for all when (smooth triangles x components) exceeds
/// kMirrorEscapeWork. The tracer books such reflections as escaped without casting them, as
/// for flat mirrors, and the adaptive array lets squares larger than 4 x 4 stand on them.
std::vector<std::vector<char>> smoothReflectionsLeave(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B);

}  // namespace pixsrp::detail
