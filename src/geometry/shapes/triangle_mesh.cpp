#include "pixsrp/geometry/shapes/triangle_mesh.h"

namespace pixsrp {

Bounds3 bounds(const TriangleMesh& mesh) {
  Bounds3 b;
  for (const auto& tri : mesh.triangles)
    for (auto index : tri) b.extend(mesh.vertices_m[index]);
  return b;
}

double area_m2(const TriangleMesh& mesh) {
  double sum = 0.0;
  for (std::size_t i = 0; i < mesh.size(); ++i) sum += mesh.area_m2(i);
  return sum;
}

Vec3 frontNormal(const TriangleMesh& mesh, std::size_t tri) { return mesh.areaNormal(tri).normalized(); }

TriangleMesh makeBox(const Vec3& center_m, const Vec3& size_m) {
  TriangleMesh mesh;
  const Vec3 half = 0.5 * size_m;
  for (int i = 0; i < 8; ++i)
    mesh.vertices_m.push_back(center_m + Vec3((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                              (i & 4) ? half.z() : -half.z()));
  // Each face as two counter-clockwise triangles seen from outside (vertex bit i = +axis i).
  const std::uint32_t faces[6][4] = {
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
  };
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

}  // namespace pixsrp
