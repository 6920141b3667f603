#include "pixsrp/geometry/polygon.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace pixsrp {
namespace {

using Vec2 = Eigen::Vector2d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Proper or touching intersection of segments ab and cd.
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  auto onSegment = [eps](const Vec2& p, const Vec2& q, const Vec2& r, double side) {
    return std::abs(side) <= eps && (r - p).dot(r - q) <= 0.0;  // r on segment pq
  };
  return onSegment(a, b, c, d1) || onSegment(a, b, d, d2) || onSegment(c, d, a, d3) || onSegment(c, d, b, d4);
}

bool insideOrOnTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, double eps) {
  return cross2(b - a, p - a) >= -eps && cross2(c - b, p - b) >= -eps && cross2(a - c, p - c) >= -eps;
}

}  // namespace

Vec3 newellNormal(const std::vector<Vec3>& v) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) n += v[i].cross(v[(i + 1) % v.size()]);
  return n;
}

std::vector<std::array<std::uint32_t, 3>> triangulatePolygon(const std::vector<Vec3>& vertices,
                                                             double planarityTolerance) {
  const std::size_t n = vertices.size();
  if (n < 3) throw std::invalid_argument(fmt::format("a polygon needs at least 3 vertices, this one has {}", n));
  Bounds3 box;
  for (const auto& p : vertices) box.extend(p);
  const double size = box.diagonal().norm();
  for (std::size_t i = 0; i < n; ++i)
    if ((vertices[i] - vertices[(i + 1) % n]).norm() <= 1e-12 * size)
      throw std::invalid_argument(fmt::format("polygon vertices {} and {} coincide", i + 1, (i + 1) % n + 1));
  const Vec3 areaNormal = newellNormal(vertices);
  if (areaNormal.norm() <= 1e-12 * size * size) throw std::invalid_argument("degenerate polygon: zero area");
  const Vec3 normal = areaNormal.normalized();

  Vec3 centroid = Vec3::Zero();
  for (const auto& p : vertices) centroid += p;
  centroid /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double off = std::abs((vertices[i] - centroid).dot(normal));
    if (off > planarityTolerance * size)
      throw std::invalid_argument(
          fmt::format("non-planar polygon: vertex {} is {:.3g} m off the polygon's plane", i + 1, off));
  }

  // 2D frame (e1, e2, normal) right-handed, so the polygon is counter-clockwise in 2D.
  const Vec3 e1 = normal.unitOrthogonal();
  const Vec3 e2 = normal.cross(e1);
  std::vector<Vec2> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = {(vertices[i] - centroid).dot(e1), (vertices[i] - centroid).dot(e2)};
  const double eps = 1e-12 * size * size;

  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
      if (segmentsIntersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n], eps))
        throw std::invalid_argument(fmt::format("self-intersecting polygon: edge {}-{} meets edge {}-{}", i + 1,
                                                (i + 1) % n + 1, j + 1, (j + 1) % n + 1));
    }

  // Ear clipping, O(n^2): fine for the hand-written polygons of a spacecraft file.
  std::vector<std::uint32_t> ring(n);
  for (std::size_t i = 0; i < n; ++i) ring[i] = static_cast<std::uint32_t>(i);
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t guard = 0;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      const std::uint32_t ia = ring[(k + m - 1) % m], ib = ring[k], ic = ring[(k + 1) % m];
      const double turn = cross2(p[ib] - p[ia], p[ic] - p[ib]);
      if (std::abs(turn) <= eps) {  // collinear vertex: drop it, no triangle
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
        clipped = true;
        break;
      }
      if (turn < 0.0) continue;  // reflex
      bool empty = true;
      for (std::uint32_t other : ring)
        if (other != ia && other != ib && other != ic && insideOrOnTriangle(p[other], p[ia], p[ib], p[ic], eps)) {
          empty = false;
          break;
        }
      if (!empty) continue;
      triangles.push_back({ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped || ++guard > 4 * n) throw std::invalid_argument("polygon could not be triangulated");
  }
  if (std::abs(cross2(p[ring[1]] - p[ring[0]], p[ring[2]] - p[ring[1]])) > eps)
    triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

}  // namespace pixsrp
