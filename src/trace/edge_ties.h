#pragma once
// Ties at the edges and corners of a closed mesh (internal). A ray that runs exactly through an
// edge the mesh's outside sees two faces of meets both at one ray parameter: the face it enters
// the solid by, seen from the front, and a face it would leave by, seen from behind. Embree's
// watertight test keeps one hit and either may win, so that a pixel's light could be booked on
// the inner side of a face and reflected into the solid. Seen from outside a closed mesh no face
// is met from behind first except at such a tie, so where Embree reports one near an edge or a
// corner, the face across it that the ray meets from the front and crosses there (in double, up
// to Embree's float error) is the hit instead. A ray that does start inside a closed mesh (a
// component inside another) meets the faces about an edge from behind on both sides: its hits
// stand.
#include <array>
#include <cstdint>
#include <vector>

#include "pixsrp/vec.h"
#include "trace/outline.h"

namespace pixsrp::detail {

class EdgeTies {
 public:
  EdgeTies() = default;
  /// The closed meshes among `outlines` (one per component, outlineOf; others are left out).
  explicit EdgeTies(const std::vector<OutlineMesh>& outlines);

  bool any() const { return any_; }
  /// Whether component c is a closed mesh whose hits settle() may move.
  bool closed(unsigned c) const { return c < meshes_.size() && !meshes_[c].across.empty(); }

  /// The triangle of closed mesh component c that the ray (origin, unit dir; in the component's
  /// frame) enters by where Embree reported triangle `prim`: `prim` itself unless the ray meets it
  /// from behind, passing within `slack_m` of one of its edges or corners, and meets a triangle
  /// sharing that edge or corner from the front, passing within `slack_m` of it and at about the
  /// same ray parameter; of several, the one the ray passes deepest inside (then the lowest index).
  /// Distances are the ray's own from the triangle's edges, across the ray.
  std::uint32_t settle(unsigned c, std::uint32_t prim, const Vec3& origin, const Vec3& dir, double slack_m) const;

 private:
  struct Mesh {
    double outwardSign = 1.0;
    const OutlineMesh* outline = nullptr;
    /// Per triangle, per edge k (its corners k and k + 1): the triangle across it.
    std::vector<std::array<std::int32_t, 3>> across;
  };
  /// How far outside triangle t of m the ray's crossing of its plane lies, in metres: the largest
  /// signed distance past its three edges, in the plane (negative inside: then the distance to the
  /// nearest edge); and the ray parameter there. False where the ray runs in the plane.
  static bool crossing(const Mesh& m, std::uint32_t t, const Vec3& origin, const Vec3& dir, double& outside_m, double& t_m);
  std::vector<Mesh> meshes_;  // per component
  bool any_ = false;
};

}  // namespace pixsrp::detail
