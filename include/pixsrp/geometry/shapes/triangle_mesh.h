#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp {

/// A set of triangles: the form of polygons, boxes and imported meshes.
/// Front side = counter-clockwise side (right-hand rule on the vertex order).
struct TriangleMesh {
  std::vector<Vec3> vertices_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Per-triangle material indices; empty = the component's material for every triangle.
  std::vector<int> frontMaterialOfTriangle;
  std::vector<int> backMaterialOfTriangle;

  std::size_t size() const { return triangles.size(); }
  const Vec3& vertex(std::size_t tri, int corner) const { return vertices_m[triangles[tri][corner]]; }
  /// Unnormalised front normal (twice the area).
  Vec3 areaNormal(std::size_t tri) const {
    return (vertex(tri, 1) - vertex(tri, 0)).cross(vertex(tri, 2) - vertex(tri, 0));
  }
  double area_m2(std::size_t tri) const { return 0.5 * areaNormal(tri).norm(); }
};

Bounds3 bounds(const TriangleMesh& mesh);
double area_m2(const TriangleMesh& mesh);

/// Unit front normal of triangle `tri`.
Vec3 frontNormal(const TriangleMesh& mesh, std::size_t tri);

/// The triangles of a box centred at `center_m` with edge lengths `size_m`, faces outward.
TriangleMesh makeBox(const Vec3& center_m, const Vec3& size_m);

}  // namespace pixsrp
