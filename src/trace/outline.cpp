#include "trace/outline.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "geometry/shapes/surface_part.h"

namespace pixsrp::detail {

namespace {

/// Vertices at the same place (to 1e-9 of the model's size) become one, so that triangles built
/// with vertices of their own (caps, seams) share their edges.
void weld(const TriangleMesh& mesh, OutlineMesh& out) {
  const Bounds3 b = bounds(mesh);
  const double quantum = 1e-9 * std::max({b.diagonal().norm(), b.hi.cwiseAbs().maxCoeff(), b.lo.cwiseAbs().maxCoeff(), 1e-9});
  struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
      return std::hash<long long>()(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::uint32_t, KeyHash> index;
  std::vector<std::uint32_t> remap(mesh.vertices_m.size());
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Vec3& p = mesh.vertices_m[i];
    const std::array<long long, 3> key{std::llround(p.x() / quantum), std::llround(p.y() / quantum), std::llround(p.z() / quantum)};
    const auto [it, added] = index.emplace(key, static_cast<std::uint32_t>(out.vertices_m.size()));
    if (added) out.vertices_m.push_back(p);
    remap[i] = it->second;
  }
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    out.triangles.push_back({remap[mesh.triangles[t][0]], remap[mesh.triangles[t][1]], remap[mesh.triangles[t][2]]});
    const Vec3 n = mesh.areaNormal(t);
    out.normals.push_back(n.squaredNorm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero());
  }
}

/// Every edge once, with the triangles on either side. An edge of more than two triangles, or of
/// a degenerate one, is kept as a boundary: it always counts.
void buildEdges(OutlineMesh& out) {
  struct Side {
    std::uint64_t key;
    std::uint32_t a, b;
    std::int32_t tri;
  };
  std::vector<Side> sides;
  sides.reserve(3 * out.triangles.size());
  for (std::size_t t = 0; t < out.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = out.triangles[t][k], b = out.triangles[t][(k + 1) % 3];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      sides.push_back({(static_cast<std::uint64_t>(a) << 32) | b, a, b, static_cast<std::int32_t>(t)});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.key != y.key ? x.key < y.key : x.tri < y.tri; });
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const bool manifold = j - i == 2 && out.normals[sides[i].tri].squaredNorm() > 0.0 && out.normals[sides[i + 1].tri].squaredNorm() > 0.0;
    out.edges.push_back({sides[i].a, sides[i].b, sides[i].tri, manifold ? sides[i + 1].tri : -1, !manifold});
    i = j;
  }
}

bool sameMaterials(const Component& component, std::size_t t0, std::size_t t1) {
  return component.materialOf(t0, true) == component.materialOf(t1, true) && component.materialOf(t0, false) == component.materialOf(t1, false);
}

/// Cosine of the component's smooth angle: normals at least this aligned are smoothly joined.
double smoothCosine(const Component& component) { return std::cos(component.smoothAngle_deg * 3.14159265358979323846 / 180.0); }

/// Smooth creases of a mesh: an edge between two triangles of one material, front sides the same
/// way, whose normals differ by more than the flat test's 1e-12 and at most the component's
/// smooth angle.
void findSmoothCreases(const Component& component, OutlineMesh& out) {
  if (!(component.smoothAngle_deg > 0.0)) return;
  const double cosLimit = smoothCosine(component);
  for (auto& e : out.edges) {
    if (e.always) continue;
    const auto t0 = static_cast<std::size_t>(e.t0), t1 = static_cast<std::size_t>(e.t1);
    const double c = out.normals[t0].dot(out.normals[t1]);
    e.smooth = c >= cosLimit && c <= 1.0 - 1e-12 && sameMaterials(component, t0, t1);
  }
}

/// The smooth surfaces: triangles joined across smooth creases and across flat one-material edges,
/// where at least one crease is smooth. Each corner of their triangles gets the normal of the
/// smooth fan around its vertex (the triangles joined to it there across smooth or flat edges),
/// weighted by the triangles' angles at the vertex: the exact radial normal on a tessellated
/// cylinder or sphere.
void findSmoothSurfaces(const Component& component, OutlineMesh& out) {
  const double cosLimit = smoothCosine(component);
  if (std::none_of(out.edges.begin(), out.edges.end(), [](const OutlineMesh::Edge& e) { return e.smooth; })) return;
  const std::size_t n = out.triangles.size();
  std::vector<std::uint32_t> parent(n), corner(3 * n);
  std::iota(parent.begin(), parent.end(), 0u);
  std::iota(corner.begin(), corner.end(), 0u);
  auto root = [](std::vector<std::uint32_t>& p, std::uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  };
  auto join = [&](std::vector<std::uint32_t>& p, std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ra = root(p, a), rb = root(p, b);
    if (ra != rb) p[std::max(ra, rb)] = std::min(ra, rb);
  };
  auto cornerOf = [&](std::size_t t, std::uint32_t v) {
    const auto& tri = out.triangles[t];
    return static_cast<std::uint32_t>(3 * t + (tri[0] == v ? 0 : tri[1] == v ? 1 : 2));
  };
  std::vector<char> smoothPatch(n, 0);
  for (const auto& e : out.edges) {
    if (e.always) continue;
    const auto t0 = static_cast<std::size_t>(e.t0), t1 = static_cast<std::size_t>(e.t1);
    join(parent, static_cast<std::uint32_t>(t0), static_cast<std::uint32_t>(t1));
    join(corner, cornerOf(t0, e.a), cornerOf(t1, e.a));
    join(corner, cornerOf(t0, e.b), cornerOf(t1, e.b));
  }
  for (const auto& e : out.edges)
    if (e.smooth) smoothPatch[root(parent, static_cast<std::uint32_t>(e.t0))] = 1;
  out.smoothOf.assign(n, -1);
  for (std::size_t t = 0; t < n; ++t) {
    const std::uint32_t r = root(parent, static_cast<std::uint32_t>(t));
    if (smoothPatch[r]) out.smoothOf[t] = static_cast<std::int32_t>(r);
  }
  // The corners of each fan (corner group), then each corner's normal: the angle-weighted mean of
  // the fan's triangles within the smooth angle of its own triangle. Around a cone's apex or where
  // a fan turns further than that, a corner takes only its near neighbours; elsewhere the whole
  // fan, one normal shared by its corners.
  std::vector<std::uint32_t> fanFirst(3 * n + 1, 0), fanMembers(3 * n);
  for (std::uint32_t c = 0; c < 3 * n; ++c)
    if (out.smoothOf[c / 3] >= 0) ++fanFirst[root(corner, c) + 1];
  for (std::size_t g = 0; g < 3 * n; ++g) fanFirst[g + 1] += fanFirst[g];
  std::vector<std::uint32_t> fill(fanFirst.begin(), fanFirst.end() - 1);
  for (std::uint32_t c = 0; c < 3 * n; ++c)
    if (out.smoothOf[c / 3] >= 0) fanMembers[fill[root(corner, c)]++] = c;
  auto weighted = [&](std::uint32_t c) {  // the corner's angle times its triangle's normal
    const std::size_t t = c / 3, k = c % 3;
    const Vec3& p = out.vertices_m[out.triangles[t][k]];
    const Vec3 a = out.vertices_m[out.triangles[t][(k + 1) % 3]] - p, b = out.vertices_m[out.triangles[t][(k + 2) % 3]] - p;
    return Vec3(std::atan2(a.cross(b).norm(), a.dot(b)) * out.normals[t]);
  };
  std::vector<std::uint32_t> sharedNormal(3 * n, UINT32_MAX);
  out.cornerNormalOf.assign(n, {0u, 0u, 0u});
  for (std::uint32_t c = 0; c < 3 * n; ++c) {
    const std::size_t t = c / 3;
    if (out.smoothOf[t] < 0) continue;
    const std::uint32_t g = root(corner, c);
    Vec3 sum = Vec3::Zero();
    bool whole = true;
    for (std::uint32_t m = fanFirst[g]; m < fanFirst[g + 1]; ++m) {
      const std::uint32_t other = fanMembers[m];
      if (out.normals[other / 3].dot(out.normals[t]) >= cosLimit) sum += weighted(other);
      else whole = false;
    }
    std::uint32_t& index = out.cornerNormalOf[t][c % 3];
    if (whole && sharedNormal[g] != UINT32_MAX) {
      index = sharedNormal[g];
      continue;
    }
    index = static_cast<std::uint32_t>(out.shadingNormals.size());
    out.shadingNormals.push_back(sum.squaredNorm() > 0.0 ? Vec3(sum.normalized()) : out.normals[t]);
    if (whole) sharedNormal[g] = index;
  }
  // With e1, e2 the edges from corner 0 and q = p - corner0, the weights solve
  // [e1.e1 e1.e2; e1.e2 e2.e2] (w1, w2) = (q.e1, q.e2): w1 = q . (d22 e1 - d12 e2) / det, and so on.
  out.barycentric.assign(n, {});
  for (std::size_t t = 0; t < n; ++t) {
    if (out.smoothOf[t] < 0) continue;
    const Vec3& a = out.vertices_m[out.triangles[t][0]];
    const Vec3 e1 = out.vertices_m[out.triangles[t][1]] - a, e2 = out.vertices_m[out.triangles[t][2]] - a;
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), det = d11 * d22 - d12 * d12;
    if (!(det > 0.0)) continue;  // degenerate: weights 0, corner 0's normal
    out.barycentric[t] = {a, (d22 * e1 - d12 * e2) / det, (d11 * e2 - d12 * e1) / det};
  }
}

/// Flat one-material facets of a mesh: triangles joined across edges where nothing changes.
void findFacets(const TriangleMesh& mesh, const Component& component, OutlineMesh& out) {
  std::vector<std::uint32_t> parent(out.triangles.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto root = [&](std::uint32_t t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  const double scale = std::max(bounds(mesh).diagonal().norm(), 1e-9);
  for (auto& e : out.edges) {
    if (e.always || e.smooth) continue;
    const auto t0 = static_cast<std::size_t>(e.t0), t1 = static_cast<std::size_t>(e.t1);
    const Vec3& n0 = out.normals[t0];
    const Vec3& n1 = out.normals[t1];
    const Vec3& p0 = out.vertices_m[out.triangles[t0][0]];
    const Vec3& p1 = out.vertices_m[out.triangles[t1][0]];
    const bool flat = n0.dot(n1) > 1.0 - 1e-12 && std::abs(n0.dot(p1 - p0)) <= 1e-12 * scale;
    e.always = !(flat && sameMaterials(component, t0, t1));
    if (!e.always) {
      const std::uint32_t r0 = root(static_cast<std::uint32_t>(t0)), r1 = root(static_cast<std::uint32_t>(t1));
      if (r0 != r1) parent[std::max(r0, r1)] = std::min(r0, r1);
    }
  }
  out.facetOf.resize(out.triangles.size());
  for (std::size_t t = 0; t < out.triangles.size(); ++t) out.facetOf[t] = root(static_cast<std::uint32_t>(t));
}

// ---- How far a curved shape's tessellation lies from the shape ----

struct TrueSurface {
  std::vector<AxialQuadric> sides;
  std::vector<Disc> discs;
};

TrueSurface trueSurfaceOf(const Shape& shape) {
  TrueSurface s;
  for (const SurfacePart& part : surfacePartsOf(shape)) {
    if (const auto* side = std::get_if<AxialQuadric>(&part.surface)) s.sides.push_back(*side);
    else s.discs.push_back(std::get<Disc>(part.surface));
  }
  return s;
}

/// First-order distance |F| / |grad F| from a point to the quadric F = rho^2 - c0 - c1 z - c2 z^2 = 0.
double distanceToSide(const AxialQuadric& q, const Vec3& p) {
  const Vec3 r = p - q.origin;
  const double z = r.dot(q.axis);
  const Vec3 perp = r - z * q.axis;
  const double f = perp.squaredNorm() - q.c0 - q.c1 * z - q.c2 * z * z;
  const double g = std::hypot(2.0 * perp.norm(), q.c1 + 2.0 * q.c2 * z);
  return g > 0.0 ? std::abs(f) / g : INFINITY;
}

/// Distance from a point to the rim circles of a side (where its axial range ends).
double distanceToRims(const AxialQuadric& q, const Vec3& p) {
  const Vec3 r = p - q.origin;
  const double z = r.dot(q.axis);
  const double rho = (r - z * q.axis).norm();
  double best = INFINITY;
  for (double zr : {q.zMin, q.zMax}) {
    if (!std::isfinite(zr)) continue;
    const double rho2 = q.c0 + q.c1 * zr + q.c2 * zr * zr;
    if (rho2 <= 0.0) continue;
    best = std::min(best, std::hypot(rho - std::sqrt(rho2), z - zr));
  }
  return best;
}

/// Distance from a point to a disc's plane, and to its edge circles.
double distanceToDiscPlane(const Disc& d, const Vec3& p) { return std::abs(d.normal.dot(p - d.center_m)); }
double distanceToDiscEdges(const Disc& d, const Vec3& p) {
  const Vec3 r = p - d.center_m;
  const double h = d.normal.dot(r);
  const double rho = (r - h * d.normal).norm();
  double best = std::hypot(rho - d.radius_m, h);
  if (d.innerRadius_m > 0.0) best = std::min(best, std::hypot(rho - d.innerRadius_m, h));
  return best;
}

/// Twice the largest distance from an edge's midpoint to the true surface (from an interior edge)
/// or to the true rims (from a boundary edge): the chords of a tessellation deviate most at their
/// middles, and the factor covers the deviation inside the triangles.
double tessellationMargin(const OutlineMesh& out, const TrueSurface& s) {
  double worst = 0.0;
  for (const auto& e : out.edges) {
    const Vec3 mid = 0.5 * (out.vertices_m[e.a] + out.vertices_m[e.b]);
    double d = INFINITY;
    if (e.t1 < 0) {
      for (const auto& q : s.sides) d = std::min(d, distanceToRims(q, mid));
      for (const auto& disc : s.discs) d = std::min(d, distanceToDiscEdges(disc, mid));
    } else {
      for (const auto& q : s.sides) d = std::min(d, distanceToSide(q, mid));
      for (const auto& disc : s.discs) d = std::min(d, distanceToDiscPlane(disc, mid));
    }
    if (std::isfinite(d)) worst = std::max(worst, d);
  }
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    const Vec3 c = (out.vertices_m[out.triangles[t][0]] + out.vertices_m[out.triangles[t][1]] + out.vertices_m[out.triangles[t][2]]) / 3.0;
    double d = INFINITY;
    for (const auto& q : s.sides) d = std::min(d, distanceToSide(q, c));
    for (const auto& disc : s.discs) d = std::min(d, distanceToDiscPlane(disc, c));
    if (std::isfinite(d)) worst = std::max(worst, d);
  }
  return 2.0 * worst;
}

/// Whether the surface is closed, and which way its triangles' normals point: by the sign of the
/// enclosed volume, sum over triangles of a . (b x c) / 6.
void findClosure(OutlineMesh& out) {
  out.closed = !out.edges.empty() && std::all_of(out.edges.begin(), out.edges.end(), [](const OutlineMesh::Edge& e) { return e.t1 >= 0; });
  if (!out.closed) return;
  double volume6 = 0.0;
  for (const auto& t : out.triangles)
    volume6 += out.vertices_m[t[0]].dot(out.vertices_m[t[1]].cross(out.vertices_m[t[2]]));
  if (volume6 == 0.0) out.closed = false;
  out.outwardSign = volume6 < 0.0 ? -1.0 : 1.0;
}

/// The mesh's flat facets with a specular side.
void findMirrors(const Component& component, const std::vector<Optics>& optics, OutlineMesh& out) {
  std::unordered_map<std::uint32_t, std::size_t> byFacet;
  out.mirrorOf.assign(out.triangles.size(), -1);
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    // A smooth surface is no mirror: what it shows is left to the samples, as on a curved shape.
    if (out.normals[t].squaredNorm() == 0.0 || (!out.smoothOf.empty() && out.smoothOf[t] >= 0)) continue;
    const bool front = optics[static_cast<std::size_t>(component.materialOf(t, true))].specular() > 0.0;
    const bool back = optics[static_cast<std::size_t>(component.materialOf(t, false))].specular() > 0.0;
    if (!front && !back) continue;
    const auto [it, added] = byFacet.emplace(out.facetOf[t], out.mirrors.size());
    if (added) {
      const Vec3& n = out.normals[t];
      out.mirrors.push_back({n, n.dot(out.vertices_m[out.triangles[t][0]]), front, back, Bounds3{}, {}});
    }
    for (int k = 0; k < 3; ++k) {
      out.mirrors[it->second].bounds.extend(out.vertices_m[out.triangles[t][k]]);
      out.mirrors[it->second].vertices.push_back(out.triangles[t][k]);
    }
    out.mirrorOf[t] = static_cast<std::int32_t>(it->second);
  }
  for (auto& m : out.mirrors) {
    std::sort(m.vertices.begin(), m.vertices.end());
    m.vertices.erase(std::unique(m.vertices.begin(), m.vertices.end()), m.vertices.end());
  }
}

/// How far a vertex may lie off a plane of the mesh and count as on it: rounding, at the mesh's size.
double planeTolerance(const OutlineMesh& out) {
  double scale = 0.0;
  for (const auto& v : out.vertices_m) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  return 1e-9 * (scale + 1e-9);
}

/// Which sides of triangle t's plane have no vertex of the mesh in front of them
/// (OutlineMesh::kSupportsFront, kSupportsBack).
std::uint8_t supportingSides(const OutlineMesh& out, std::size_t t, double tolerance) {
  const Vec3& n = out.normals[t];
  const Vec3& p = out.vertices_m[out.triangles[t][0]];
  bool inFront = false, behind = false;
  for (const auto& v : out.vertices_m) {
    const double h = n.dot(v - p);
    inFront = inFront || h > tolerance;
    behind = behind || h < -tolerance;
    if (inFront && behind) break;
  }
  return static_cast<std::uint8_t>((inFront ? 0 : OutlineMesh::kSupportsFront) | (behind ? 0 : OutlineMesh::kSupportsBack));
}

/// Every vertex on or behind every triangle's outward plane.
void findConvexity(OutlineMesh& out) {
  if (!out.closed || out.triangles.size() > kConvexCheckTriangles) return;
  const double tolerance = planeTolerance(out);
  const std::uint8_t outward = out.outwardSign > 0.0 ? OutlineMesh::kSupportsFront : OutlineMesh::kSupportsBack;
  for (std::size_t t = 0; t < out.triangles.size(); ++t)
    if (!(supportingSides(out, t, tolerance) & outward)) return;
  out.convex = true;
}

/// Which sides of each smooth triangle's plane have the whole mesh on or behind them.
void findSupportingSides(OutlineMesh& out) {
  if (out.smoothOf.empty() || out.triangles.size() > kConvexCheckTriangles) return;
  const double tolerance = planeTolerance(out);
  out.supports.assign(out.triangles.size(), 0);
  for (std::size_t t = 0; t < out.triangles.size(); ++t)
    if (out.smoothOf[t] >= 0) out.supports[t] = supportingSides(out, t, tolerance);
}

/// Whether the mesh is a graph over a plane, on a convex domain, and how steep it is. If every
/// triangle projects onto the plane with the same orientation and the mesh's one boundary loop
/// projects to a convex polygon, each point inside that polygon is the image of exactly one point
/// of the surface (the degree of the projection is the loop's winding number, 1, and every
/// triangle counts +1), and none outside it; between two of its points the surface then rises by
/// at most `slope` times their distance in the plane, the polygon being convex.
void findHeightField(OutlineMesh& out) {
  if (out.smoothOf.empty() || out.triangles.empty()) return;
  Vec3 axis = Vec3::Zero();
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    const auto& tri = out.triangles[t];
    axis += (out.vertices_m[tri[1]] - out.vertices_m[tri[0]]).cross(out.vertices_m[tri[2]] - out.vertices_m[tri[0]]);
  }
  if (!(axis.norm() > 0.0)) return;
  axis.normalize();
  double slope = 0.0;
  for (const Vec3& n : out.normals) {
    const double along = n.dot(axis);
    if (!(along > 1e-3)) return;  // a triangle facing across or against the axis
    slope = std::max(slope, (n - along * axis).norm() / along);
  }
  // The boundary: one closed loop, each of its vertices on two of its edges.
  std::unordered_map<std::uint32_t, std::array<std::uint32_t, 2>> next;
  std::unordered_map<std::uint32_t, int> degree;
  for (const auto& e : out.edges) {
    if (e.t1 >= 0) continue;
    for (auto [v, w] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}}) {
      const int d = degree[v]++;
      if (d >= 2) return;
      next[v][static_cast<std::size_t>(d)] = w;
    }
  }
  if (degree.size() < 3) return;
  for (const auto& [v, d] : degree)
    if (d != 2) return;
  std::vector<std::uint32_t> loop{degree.begin()->first};
  std::uint32_t previous = loop.front(), current = next[loop.front()][0];
  while (current != loop.front()) {
    if (loop.size() > degree.size()) return;
    loop.push_back(current);
    const auto& n = next[current];
    const std::uint32_t following = n[0] == previous ? n[1] : n[0];
    previous = current, current = following;
  }
  if (loop.size() != degree.size()) return;  // more than one loop
  // Convex: every turn the same way, and one turn in all.
  const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const auto at = [&](std::size_t k) {
    const Vec3& p = out.vertices_m[loop[k % loop.size()]];
    return Eigen::Vector2d(p.dot(e1), p.dot(e2));
  };
  double turning = 0.0, sign = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Eigen::Vector2d a = at(k + 1) - at(k), b = at(k + 2) - at(k + 1);
    const double cross = a.x() * b.y() - a.y() * b.x();
    const double turn = std::atan2(cross, a.dot(b));
    if (std::abs(turn) > 1e-9) {
      if (sign == 0.0) sign = turn > 0.0 ? 1.0 : -1.0;
      if (turn * sign < 0.0) return;
    }
    turning += turn;
  }
  if (std::abs(std::abs(turning) - 2.0 * 3.14159265358979323846) > 1e-6) return;
  OutlineMesh::HeightField field{true, axis, slope, 0, {}};
  // A bowl: every triangle's plane has the whole mesh on one side, the same side for all.
  if (out.triangles.size() <= kConvexCheckTriangles && !out.supports.empty()) {
    // (the smooth triangles' sides are in out.supports already: findSupportingSides)
    const double tolerance = planeTolerance(out);
    std::uint8_t common = OutlineMesh::kSupportsFront | OutlineMesh::kSupportsBack;
    for (std::size_t t = 0; t < out.triangles.size() && common; ++t)
      common &= out.smoothOf[t] >= 0 ? out.supports[t] : supportingSides(out, t, tolerance);
    // (front normals face along the axis: nothing behind them is a bowl opening along it)
    field.bowl = common == OutlineMesh::kSupportsBack ? 1 : common == OutlineMesh::kSupportsFront ? -1 : 0;
  }
  // The rim's edges, each with the outward normal of its projection and its triangle's slope.
  Vec3 middle = Vec3::Zero();
  for (std::uint32_t v : loop) middle += out.vertices_m[v];
  middle /= static_cast<double>(loop.size());
  std::unordered_map<std::uint64_t, std::int32_t> boundaryTriangle;
  for (const auto& e : out.edges)
    if (e.t1 < 0) boundaryTriangle[(std::uint64_t{std::min(e.a, e.b)} << 32) | std::max(e.a, e.b)] = e.t0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
    Vec3 along = out.vertices_m[b] - out.vertices_m[a];
    along -= along.dot(axis) * axis;
    Vec3 outward = along.cross(axis);
    if (!(outward.norm() > 0.0)) {  // (a rim edge along the axis: no bowl test)
      field.bowl = 0, field.rim.clear();
      break;
    }
    outward.normalize();
    if (outward.dot(middle - out.vertices_m[a]) > 0.0) outward = -outward;
    const Vec3& n = out.normals[static_cast<std::size_t>(boundaryTriangle.at((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b)))];
    const double up = n.dot(axis);
    field.rim.push_back({a, b, outward, (n - up * axis).norm() / up});
  }
  out.heightField = std::move(field);
}

}  // namespace

std::vector<std::vector<Vec3>> posedVertices(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent) {
  std::vector<std::vector<Vec3>> posed(outlines.size());
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    posed[c].reserve(outlines[c].vertices_m.size());
    for (const auto& v : outlines[c].vertices_m) posed[c].push_back(bodyFromComponent[c] * v);
  }
  return posed;
}

OutlineMesh outlineOf(const Component& component, const std::vector<Optics>& optics) {
  OutlineMesh out;
  if (const auto* mesh = std::get_if<TriangleMesh>(&component.shape)) {
    weld(*mesh, out);
    buildEdges(out);
    findSmoothCreases(component, out);
    findFacets(*mesh, component, out);
    findSmoothSurfaces(component, out);
    findClosure(out);
    findConvexity(out);
    findSupportingSides(out);
    findHeightField(out);
    findMirrors(component, optics, out);
    return out;
  }
  out.curved = true;
  weld(tessellate(component.shape, kOutlineSegments), out);
  buildEdges(out);
  // A crease between parts (a cap's rim on its side) always counts; the tessellation's own facets
  // meet at about 360 / kOutlineSegments degrees.
  const double creaseCos = std::cos(4.0 * 2.0 * 3.14159265358979323846 / kOutlineSegments);
  for (auto& e : out.edges)
    if (!e.always && out.normals[static_cast<std::size_t>(e.t0)].dot(out.normals[static_cast<std::size_t>(e.t1)]) < creaseCos) e.always = true;
  out.margin_m = tessellationMargin(out, trueSurfaceOf(component.shape));
  findClosure(out);
  return out;
}

OutlineMesh withMirrorsFor(OutlineMesh outline, const Component& component, const std::vector<Optics>& optics) {
  if (outline.curved) return outline;  // a curved shape's outline has no mirrors
  outline.mirrors.clear();
  findMirrors(component, optics, outline);
  return outline;
}

}  // namespace pixsrp::detail
