#pragma once
// The surface parts of an analytic shape (internal), as the tracer intersects and refines them and
// the outline measures its tessellation against them: each shape's own file says what they are (a
// side as a quadric of revolution, its caps or itself as discs, their bounds, which side of a side
// is the front), so that a new primitive adds its parts there, not in the tracer.
#include <variant>
#include <vector>

#include "geometry/shapes/axial_quadric.h"
#include "pixsrp/geometry/shape.h"

namespace pixsrp::detail {

/// One Embree user primitive: part `k` of its shape is element `k` of surfaceParts().
struct SurfacePart {
  std::variant<AxialQuadric, Disc> surface;
  Bounds3 bounds;
  double frontSign = 1.0;  // front normal = frontSign x outwardNormal on a side; a disc's own normal
};

std::vector<SurfacePart> surfaceParts(const Disc& d);
std::vector<SurfacePart> surfaceParts(const Cylinder& c);
std::vector<SurfacePart> surfaceParts(const Cone& c);
std::vector<SurfacePart> surfaceParts(const Paraboloid& p);
std::vector<SurfacePart> surfaceParts(const Sphere& s);

/// The parts of any shape: none for a triangle mesh, whose triangles Embree holds itself.
inline std::vector<SurfacePart> surfacePartsOf(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> std::vector<SurfacePart> {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, TriangleMesh>) return {};
        else return surfaceParts(s);
      },
      shape);
}

}  // namespace pixsrp::detail
