#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp {

/// Newell's normal of a closed polygon: direction of the counter-clockwise side, length twice the area.
Vec3 newellNormal(const std::vector<Vec3>& vertices);

/// Triangles (indices into `vertices`) covering a planar, simple polygon, convex or concave, each
/// wound like the polygon. Throws std::invalid_argument naming the problem when the polygon has
/// fewer than 3 vertices, repeated vertices, zero area, vertices off its plane (relative
/// tolerance `planarityTolerance` of its size) or crossing edges.
std::vector<std::array<std::uint32_t, 3>> triangulatePolygon(const std::vector<Vec3>& vertices,
                                                             double planarityTolerance = 1e-6);

}  // namespace pixsrp
