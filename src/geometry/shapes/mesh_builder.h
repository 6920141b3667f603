#pragma once
// Building the tessellation of a curved primitive (internal).
#include <cmath>
#include <numbers>

#include "pixsrp/geometry/shapes/triangle_mesh.h"

namespace pixsrp::detail {

/// Collects vertices and triangles; each triangle is wound so that its right-hand normal agrees
/// with the shape's front normal there, whatever order the caller lists its corners in.
class MeshBuilder {
 public:
  std::uint32_t vertex(const Vec3& p) {
    mesh_.vertices_m.push_back(p);
    return static_cast<std::uint32_t>(mesh_.vertices_m.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec3& front) {
    const auto& v = mesh_.vertices_m;
    const Vec3 n = (v[b] - v[a]).cross(v[c] - v[a]);
    if (n.squaredNorm() == 0.0) return;  // a degenerate sliver at a pole or an apex
    if (n.dot(front) >= 0.0) mesh_.triangles.push_back({a, b, c});
    else mesh_.triangles.push_back({a, c, b});
  }
  /// Two triangles over the quad a-b-c-d (in order around it).
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, const Vec3& front) {
    triangle(a, b, c, front);
    triangle(a, c, d, front);
  }
  /// Adds a mesh that is already wound front-counter-clockwise (a cap).
  void append(const TriangleMesh& m) {
    const auto first = static_cast<std::uint32_t>(mesh_.vertices_m.size());
    mesh_.vertices_m.insert(mesh_.vertices_m.end(), m.vertices_m.begin(), m.vertices_m.end());
    for (const auto& t : m.triangles) mesh_.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
  }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  TriangleMesh mesh_;
};

/// Orthonormal e1, e2 completing the unit axis a to a right-handed frame.
inline void perpendicularFrame(const Vec3& a, Vec3& e1, Vec3& e2) {
  e1 = a.unitOrthogonal();
  e2 = a.cross(e1);
}

inline double turn(int k, int segments) { return 2.0 * std::numbers::pi * k / segments; }

}  // namespace pixsrp::detail
