#pragma once
// Which flat mirrors send the sunlight they reflect straight out to space (internal): for one Sun
// direction, a mirror's first reflections all leave the spacecraft when no component in
// front of the mirror overlaps the mirror's shadow along the reflected direction (the two point
// sets' rectangles across that direction; a curved shape's outline vertices widened by the
// outline's margin, within which its true surface lies), its own closed convex mesh aside. The
// tracer then books those reflections as escaped without casting them: the same result, fewer
// rays.
#include <vector>

#include "trace/outline.h"

namespace pixsrp::detail {

/// Most (mirrors x outline vertices) tested for one direction, and most (smooth triangles x
/// components) for smooth_leave.h; beyond it every reflection is cast.
inline constexpr double kMirrorEscapeWork = 4e6;

/// [component][mirror]: the first reflections of sunlight arriving along -sun_B escape. `posed`:
/// the outlines' vertices in B (posedVertices); `launchOffset_m`: how far off a mirror's plane the
/// tracer starts its reflections (RayScene::launchOffset_m), which moves them as far across
/// their direction.
std::vector<std::vector<char>> firstReflectionsEscape(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B, double launchOffset_m);

}  // namespace pixsrp::detail
