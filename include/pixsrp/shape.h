#pragma once
#include <string_view>
#include <variant>

#include "pixsrp/shapes/disc.h"
#include "pixsrp/shapes/triangle_mesh.h"

namespace pixsrp {

/// The closed set of surface kinds the tracer knows. Triangle meshes go to Embree's own
/// triangle geometry; every other kind is an Embree user geometry intersected in double in
/// its native form (SPEC 2). A new kind is a new struct here plus its file in shapes/.
using Shape = std::variant<TriangleMesh, Disc>;

inline Bounds3 bounds(const Shape& shape) {
  return std::visit([](const auto& s) { return bounds(s); }, shape);
}
inline double area_m2(const Shape& shape) {
  return std::visit([](const auto& s) { return area_m2(s); }, shape);
}
/// Number of primitives Embree sees (triangles, or 1 for an analytic surface).
inline std::size_t primitiveCount(const Shape& shape) {
  if (const auto* mesh = std::get_if<TriangleMesh>(&shape)) return mesh->size();
  return 1;
}

}  // namespace pixsrp
