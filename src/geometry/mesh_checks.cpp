#include "geometry/mesh_checks.h"

#include <CGAL/Box_intersection_d/Box_with_handle_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>

namespace pixsrp::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

Point point(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

MeshFindings checkMesh(const TriangleMesh& mesh, bool thorough) {
  MeshFindings f;
  std::vector<Point> points;
  points.reserve(mesh.vertices_m.size());
  for (const Vec3& v : mesh.vertices_m) points.push_back(point(v));
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) faces.push_back({t[0], t[1], t[2]});
  // Weld vertices at the same position, as a file written without shared vertices needs.
  PMP::merge_duplicate_points_in_polygon_soup(points, faces);

  std::vector<std::array<std::size_t, 3>> kept;
  std::set<std::array<std::size_t, 3>> seen;
  for (const auto& t : faces) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || CGAL::collinear(points[t[0]], points[t[1]], points[t[2]])) {
      ++f.degenerateFaces;
      continue;
    }
    std::array<std::size_t, 3> key = t;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) {
      ++f.duplicatedFaces;
      continue;
    }
    kept.push_back(t);
  }
  // Every edge of a closed, consistently wound mesh is used twice, once each way.
  std::map<std::pair<std::size_t, std::size_t>, std::pair<int, int>> uses;  // (lo, hi) -> (lo->hi, hi->lo)
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = t[k], b = t[(k + 1) % 3];
      auto& u = uses[{std::min(a, b), std::max(a, b)}];
      (a < b ? u.first : u.second)++;
    }
  for (const auto& [edge, u] : uses) {
    const int total = u.first + u.second;
    if (total == 1) ++f.boundaryEdges;
    else if (total > 2) ++f.nonManifoldEdges;
    else if (u.first != 1) ++f.misWoundEdges;
  }
  f.polygonMesh = !kept.empty() && PMP::is_polygon_soup_a_polygon_mesh(kept);
  if (!f.polygonMesh) return f;
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, kept, m);
  f.closed = CGAL::is_closed(m);
  f.inward = f.closed && !PMP::is_outward_oriented(m);
  if (thorough) {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(m, std::back_inserter(pairs));
    f.selfIntersections = pairs.size();
  }
  return f;
}

std::size_t crossingFacePairs(const std::vector<Vec3>& aVertices, const std::vector<std::array<std::uint32_t, 3>>& aTriangles,
                              const std::vector<Vec3>& bVertices, const std::vector<std::array<std::uint32_t, 3>>& bTriangles) {
  using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, const Triangle*>;
  std::vector<Triangle> ta, tb;
  for (const auto& t : aTriangles) ta.emplace_back(point(aVertices[t[0]]), point(aVertices[t[1]]), point(aVertices[t[2]]));
  for (const auto& t : bTriangles) tb.emplace_back(point(bVertices[t[0]]), point(bVertices[t[1]]), point(bVertices[t[2]]));
  std::vector<Box> ba, bb;
  for (const Triangle& t : ta)
    if (!t.is_degenerate()) ba.emplace_back(t.bbox(), &t);
  for (const Triangle& t : tb)
    if (!t.is_degenerate()) bb.emplace_back(t.bbox(), &t);
  // Strictly on both sides of the other's plane.
  const auto straddles = [](const Triangle& t, const Triangle& plane) {
    bool above = false, below = false;
    for (int i = 0; i < 3; ++i) {
      const CGAL::Orientation o = CGAL::orientation(plane[0], plane[1], plane[2], t[i]);
      above = above || o == CGAL::POSITIVE;
      below = below || o == CGAL::NEGATIVE;
    }
    return above && below;
  };
  std::size_t crossing = 0;
  CGAL::box_intersection_d(ba.begin(), ba.end(), bb.begin(), bb.end(), [&](const Box& x, const Box& y) {
    const Triangle& s = *x.handle();
    const Triangle& t = *y.handle();
    if (straddles(s, t) && straddles(t, s) && CGAL::do_intersect(s, t)) ++crossing;
  });
  return crossing;
}

}  // namespace pixsrp::detail
