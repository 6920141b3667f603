#include "trace/edge_ties.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace pixsrp::detail {

EdgeTies::EdgeTies(const std::vector<OutlineMesh>& outlines) : meshes_(outlines.size()) {
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    const OutlineMesh& o = outlines[c];
    // (a curved shape's outline is a tessellation Embree does not trace: no facetOf)
    if (!o.closed || o.facetOf.empty()) continue;
    Mesh& m = meshes_[c];
    m.outwardSign = o.outwardSign;
    m.outline = &o;
    m.across.assign(o.triangles.size(), {-1, -1, -1});
    for (const OutlineMesh::Edge& e : o.edges)
      for (const auto& [self, other] : {std::pair(e.t0, e.t1), std::pair(e.t1, e.t0)}) {
        const auto& tri = o.triangles[static_cast<std::size_t>(self)];
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
          if ((a == e.a && b == e.b) || (a == e.b && b == e.a)) m.across[static_cast<std::size_t>(self)][k] = other;
        }
      }
    any_ = true;
  }
}

bool EdgeTies::crossing(const Mesh& m, std::uint32_t t, const Vec3& origin, const Vec3& dir, double& outside_m, double& t_m) {
  const OutlineMesh& o = *m.outline;
  const auto& tri = o.triangles[t];
  const Vec3 corner[3] = {o.vertices_m[tri[0]], o.vertices_m[tri[1]], o.vertices_m[tri[2]]};
  const Vec3 n = (corner[1] - corner[0]).cross(corner[2] - corner[0]).normalized();
  const double cosine = n.dot(dir);
  if (!(std::abs(cosine) > 0.0) || !n.allFinite()) return false;
  t_m = n.dot(corner[0] - origin) / cosine;
  const Vec3 q = origin + t_m * dir;
  outside_m = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 out = (corner[(k + 1) % 3] - corner[k]).cross(n).normalized();  // in the plane, away from the triangle
    outside_m = std::max(outside_m, out.dot(q - corner[k]));
  }
  return true;
}

std::uint32_t EdgeTies::settle(unsigned c, std::uint32_t prim, const Vec3& origin, const Vec3& dir, double slack_m) const {
  if (!closed(c)) return prim;
  const Mesh& m = meshes_[c];
  const OutlineMesh& o = *m.outline;
  const Vec3& normal = o.normals[prim];
  const double cosHit = m.outwardSign * normal.dot(dir);
  if (!(cosHit > 0.0)) return prim;  // met from the front (or edge on): it stands
  double outsideHit = 0.0, tHit = 0.0;
  if (!crossing(m, prim, origin, dir, outsideHit, tHit)) return prim;
  const Vec3 p = origin + tHit * dir;
  const auto& tri = o.triangles[prim];
  // Distances in a triangle's plane from where the ray crosses it: the ray's own distance over
  // the cosine (a ray that passes within slack of an edge crosses a plane through it within
  // slack / |cos| of it).
  const double reach_m = slack_m / cosHit;

  // The triangles sharing an edge or a corner that p lies within reach of.
  std::array<std::uint32_t, 64> candidates;
  std::size_t count = 0;
  const auto add = [&](std::int32_t t) {
    if (t >= 0 && static_cast<std::uint32_t>(t) != prim && count < candidates.size()) candidates[count++] = static_cast<std::uint32_t>(t);
  };
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = o.vertices_m[tri[k]];
    const Vec3 edge = o.vertices_m[tri[(k + 1) % 3]] - a;
    const double along = std::clamp(edge.dot(p - a) / edge.squaredNorm(), 0.0, 1.0);
    if ((a + along * edge - p).norm() <= reach_m) add(m.across[prim][k]);
    if ((a - p).norm() > reach_m) continue;
    // The fan about corner k: across the edges at it, never straight back.
    std::uint32_t t = prim;
    std::int32_t from = -1;
    for (int step = 0; step < 64; ++step) {
      const auto& at = o.triangles[t];
      const int j = at[0] == tri[k] ? 0 : at[1] == tri[k] ? 1 : 2;
      std::int32_t next = m.across[t][j];
      if (next == from) next = m.across[t][(j + 2) % 3];
      if (next < 0 || static_cast<std::uint32_t>(next) == prim) break;
      add(next);
      from = static_cast<std::int32_t>(t);
      t = static_cast<std::uint32_t>(next);
    }
  }

  std::uint32_t best = prim;
  double bestOutside = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t t = candidates[i];
    const double cosine = m.outwardSign * o.normals[t].dot(dir);
    if (!(cosine < 0.0)) continue;  // seen from behind too: not the face the ray enters by
    double outside = 0.0, tAt = 0.0;
    if (!crossing(m, t, origin, dir, outside, tAt)) continue;
    outside *= -cosine;  // (the ray's own distance from it)
    if (outside > slack_m) continue;
    // Both crossings lie within reach of the shared edge or corner: their ray parameters differ by
    // at most the slack over each cosine.
    if (std::abs(tAt - tHit) > slack_m * (1.0 / -cosine + 1.0 / cosHit)) continue;
    if (outside < bestOutside || (outside == bestOutside && t < best)) {
      best = t;
      bestOutside = outside;
    }
  }
  return best;
}

}  // namespace pixsrp::detail
