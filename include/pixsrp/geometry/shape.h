#pragma once
#include <string_view>
#include <type_traits>
#include <variant>

#include "pixsrp/geometry/shapes/cone.h"
#include "pixsrp/geometry/shapes/cylinder.h"
#include "pixsrp/geometry/shapes/disc.h"
#include "pixsrp/geometry/shapes/paraboloid.h"
#include "pixsrp/geometry/shapes/sphere.h"
#include "pixsrp/geometry/shapes/triangle_mesh.h"

namespace pixsrp {

/// The closed set of surface kinds the tracer knows. Triangle meshes go to Embree's own
/// triangle geometry; every other kind is an Embree user geometry intersected in double in
/// its native form (see docs/spacecraft-file.md), one user primitive per part. A new kind is a new struct here plus
/// its file in shapes/ with: partCount, bounds, partBounds, area_m2, partArea_m2, frontNormal and
/// tessellate, and its surface parts (detail::surfaceParts, src/geometry/shapes/surface_part.h:
/// sides as quadrics of revolution, caps and discs, their bounds and front sign), which are what
/// the tracer intersects and refines and the outline measures tessellations against.
using Shape = std::variant<TriangleMesh, Disc, Cylinder, Cone, Paraboloid, Sphere>;

inline Bounds3 bounds(const Shape& shape) {
  return std::visit([](const auto& s) { return bounds(s); }, shape);
}
inline double area_m2(const Shape& shape) {
  return std::visit([](const auto& s) { return area_m2(s); }, shape);
}
/// Number of primitives Embree sees: triangles, or the parts of an analytic surface.
inline std::size_t primitiveCount(const Shape& shape) {
  if (const auto* mesh = std::get_if<TriangleMesh>(&shape)) return mesh->size();
  return static_cast<std::size_t>(std::visit(
      [](const auto& s) -> int {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, TriangleMesh>) return 0;
        else return partCount(s);
      },
      shape));
}
/// Area of primitive `prim` (a triangle or a part).
inline double primitiveArea_m2(const Shape& shape, std::size_t prim) {
  return std::visit(
      [prim](const auto& s) -> double {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, TriangleMesh>) return s.area_m2(prim);
        else return partArea_m2(s, static_cast<int>(prim));
      },
      shape);
}
/// The shape as triangles (itself if it is a mesh): `segments` facets around every circle.
inline TriangleMesh tessellate(const Shape& shape, int segments) {
  return std::visit(
      [segments](const auto& s) -> TriangleMesh {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, TriangleMesh>) return s;
        else return tessellate(s, segments);
      },
      shape);
}

}  // namespace pixsrp
