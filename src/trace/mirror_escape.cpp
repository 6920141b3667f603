#include "trace/mirror_escape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace pixsrp::detail {

namespace {

/// The rectangle of points projected on the axes e1, e2.
template <class Points>
std::array<double, 4> rectangleOf(const Points& points, const Vec3& e1, const Vec3& e2) {
  std::array<double, 4> r{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Vec3& p : points) {
    r[0] = std::min(r[0], p.dot(e1)), r[1] = std::max(r[1], p.dot(e1));
    r[2] = std::min(r[2], p.dot(e2)), r[3] = std::max(r[3], p.dot(e2));
  }
  return r;
}

}  // namespace

std::vector<std::vector<char>> firstReflectionsEscape(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B) {
  std::vector<std::vector<char>> escapes(outlines.size());
  std::size_t mirrors = 0, vertices = 0;
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    escapes[c].assign(outlines[c].mirrors.size(), 0);
    mirrors += outlines[c].mirrors.size(), vertices += outlines[c].vertices_m.size();
  }
  if (mirrors == 0 || static_cast<double>(mirrors) * static_cast<double>(vertices) > kMirrorEscapeWork) return escapes;  // cast them all
  double scale = 1e-9;
  for (const auto& points : posed)
    for (const auto& p : points) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double pad = 1e-6 * scale;
  std::vector<Vec3> facet;
  for (std::size_t cm = 0; cm < outlines.size(); ++cm)
    for (std::size_t k = 0; k < outlines[cm].mirrors.size(); ++k) {
      const auto& m = outlines[cm].mirrors[k];
      const Vec3 n = bodyFromComponent[cm].linear() * m.normal;
      const double facing = n.dot(sun_B);
      if (facing == 0.0) continue;
      const Vec3 lit = facing > 0.0 ? n : Vec3(-n);
      facet.clear();
      for (auto v : m.vertices) facet.push_back(posed[cm][v]);
      const double litOffset = lit.dot(facet.front());
      const Vec3 reflected = (-sun_B + 2.0 * facing * n).normalized();  // d - 2 (d . n) n with d = -sun_B
      const Vec3 e1 = reflected.unitOrthogonal(), e2 = reflected.cross(e1);
      const auto shadow = rectangleOf(facet, e1, e2);
      bool clear = true;
      for (std::size_t c = 0; c < outlines.size() && clear; ++c) {
        if (c == cm && outlines[c].convex) continue;
        const bool inFront = std::any_of(posed[c].begin(), posed[c].end(), [&](const Vec3& p) { return lit.dot(p) - litOffset > pad; });
        if (!inFront) continue;
        const auto r = rectangleOf(posed[c], e1, e2);
        clear = r[1] < shadow[0] - pad || r[0] > shadow[1] + pad || r[3] < shadow[2] - pad || r[2] > shadow[3] + pad;
      }
      escapes[cm][k] = clear ? 1 : 0;
    }
  return escapes;
}

std::vector<std::vector<char>> smoothReflectionsLeave(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B) {
  std::vector<std::vector<char>> leave(outlines.size());
  std::size_t smooth = 0;
  for (const auto& o : outlines) smooth += o.smoothOf.size();
  if (static_cast<double>(smooth) * static_cast<double>(outlines.size()) > kMirrorEscapeWork) return leave;  // none proven: all cast
  // Each component's bounding sphere, and those of its triangles kChunk at a time (with their
  // vertices), for where the whole component's is too coarse.
  constexpr std::size_t kChunk = 8;
  // Most groups of chunks looked at in one direction; beyond, the triangles left are not proven.
  constexpr std::size_t kChunkWork = 1'000'000;
  struct Ball {
    Vec3 centre_B;
    double radius_m;
    std::vector<std::uint32_t> vertices;  // of a chunk
  };
  const auto ballOf = [&](std::size_t c, const std::vector<std::uint32_t>& vertices) {
    Bounds3 box;
    for (std::uint32_t i : vertices) box.extend(posed[c][i]);
    // The outline of a curved shape lies within margin_m of its surface.
    Ball b{box.center(), outlines[c].margin_m, vertices};
    for (std::uint32_t i : vertices) b.radius_m = std::max(b.radius_m, (posed[c][i] - b.centre_B).norm() + outlines[c].margin_m);
    return b;
  };
  std::vector<Ball> balls(outlines.size());
  std::vector<std::vector<Ball>> chunks(outlines.size()), groups(outlines.size());  // groups: of kChunk chunks
  double size_m = 0.0;
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    if (posed[c].empty()) {
      balls[c] = {Vec3::Zero(), INFINITY, {}};  // (nothing to bound: nothing is proven)
      continue;
    }
    std::vector<std::uint32_t> all(posed[c].size());
    std::iota(all.begin(), all.end(), 0u);
    balls[c] = ballOf(c, all);
    balls[c].vertices.clear();
    size_m = std::max(size_m, balls[c].centre_B.norm() + balls[c].radius_m);
    const auto& tris = outlines[c].triangles;
    for (std::size_t t0 = 0; t0 < tris.size(); t0 += kChunk) {
      std::vector<std::uint32_t> vertices;
      for (std::size_t t = t0; t < std::min(tris.size(), t0 + kChunk); ++t) vertices.insert(vertices.end(), tris[t].begin(), tris[t].end());
      chunks[c].push_back(ballOf(c, vertices));
    }
    for (std::size_t t0 = 0; t0 < tris.size(); t0 += kChunk * kChunk) {
      std::vector<std::uint32_t> vertices;
      for (std::size_t t = t0; t < std::min(tris.size(), t0 + kChunk * kChunk); ++t) vertices.insert(vertices.end(), tris[t].begin(), tris[t].end());
      groups[c].push_back(ballOf(c, vertices));
      groups[c].back().vertices.clear();
    }
  }
  // Slack on the plane test: above the offset a reflected ray is launched at, and rounding.
  const double slack_m = 1e-5 * (size_m + 1e-9);
  constexpr double kRight = 0.5 * 3.14159265358979323846;
  // How far above grazing its own surface every reflected direction must leave, in radians: the
  // ray then clears the float mesh Embree traces (1e-7 of the model's size off the double one)
  // within 1e-4 of the model's size, and the launch offset covers the start.
  constexpr double kGraze = 1e-3;
  // The outward face planes of each closed convex component, in B: normal and offset (slack in).
  struct Plane {
    Vec3 normal;
    double offset_m;
  };
  std::vector<std::vector<Plane>> faces(outlines.size());
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    const OutlineMesh& o = outlines[c];
    if (!o.convex) continue;
    const Eigen::Matrix3d R = bodyFromComponent[c].linear();
    for (std::size_t f = 0; f < o.triangles.size(); ++f) {
      const Vec3 n = R * (o.outwardSign * o.normals[f]);
      faces[c].push_back({n, n.dot(posed[c][o.triangles[f][0]]) + o.margin_m + slack_m});
    }
  }
  std::size_t work = 0;  // groups of chunks looked at
  const Vec3 dir = -sun_B;
  const auto angle = [](const Vec3& x, const Vec3& y) { return std::acos(std::clamp(x.dot(y), -1.0, 1.0)); };
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    const OutlineMesh& o = outlines[c];
    if (o.smoothOf.empty()) continue;
    leave[c].assign(o.triangles.size(), 0);
    const Eigen::Matrix3d R = bodyFromComponent[c].linear();
    for (std::size_t t = 0; t < o.triangles.size(); ++t) {
      if (o.smoothOf[t] < 0) continue;
      const Vec3 flat = R * o.normals[t];
      const double facing = dir.dot(flat);
      if (facing == 0.0) continue;
      const double side = facing < 0.0 ? 1.0 : -1.0;  // the lit side's normals
      std::array<Vec3, 3> corner, shading;
      for (std::size_t k = 0; k < 3; ++k) {
        corner[k] = posed[c][o.triangles[t][k]];
        shading[k] = side * (R * o.shadingNormals[o.cornerNormalOf[t][k]]);
      }
      Vec3 mean = shading[0] + shading[1] + shading[2];
      if (!(mean.norm() > 1e-6)) continue;
      mean.normalize();
      // (the kernel turns to the triangle's own normal near a contour: its reflections count too)
      double spread = angle(side * flat, mean);
      for (const Vec3& n : shading) spread = std::max(spread, angle(n, mean));
      const double cone = 2.0 * spread;
      const Vec3 axis = (dir - 2.0 * dir.dot(mean) * mean).normalized();
      const Vec3 centre = (corner[0] + corner[1] + corner[2]) / 3.0;
      double radius = 0.0;
      for (const Vec3& p : corner) radius = std::max(radius, (p - centre).norm());
      // A ray from within `radius` of the centre, within `cone` of the axis, reaches a ball only if
      // the ball's centre is within cone + the ball's angular radius from where the ray starts + the
      // start's parallax, of the axis.
      const auto ballClear = [&](const Ball& b) {
        const Vec3 toBall = b.centre_B - centre;
        const double distance = toBall.norm();
        if (distance <= b.radius_m + radius) return false;
        const double reach = cone + std::asin(std::min(1.0, b.radius_m / (distance - radius))) + std::asin(std::min(1.0, radius / distance));
        return angle(toBall / distance, axis) > reach * (1.0 + 1e-9) + 1e-12;
      };
      // Or a plane separates them: every reflected direction d has d . m > 0, and every vertex of
      // the chunk lies below the triangle's lowest corner along m. m leans from the axis away from
      // the chunk as far as the cone allows.
      const auto planeClear = [&](std::size_t c2, const Ball& b) {
        const double lean = kRight - cone - kGraze;
        if (!(lean > 0.0)) return false;
        Vec3 away = centre - b.centre_B;
        away -= away.dot(axis) * axis;
        const Vec3 leaned = away.norm() > 0.0 ? Vec3(std::cos(lean) * axis + std::sin(lean) * away.normalized()) : axis;
        for (const Vec3& m : {leaned, axis}) {
          double lowest = INFINITY, highest = -INFINITY;
          for (const Vec3& p : corner) lowest = std::min(lowest, p.dot(m));
          for (std::uint32_t i : b.vertices) highest = std::max(highest, posed[c2][i].dot(m));
          if (highest + outlines[c2].margin_m + slack_m < lowest) return true;
        }
        return false;
      };
      // Its own mesh cannot be struck when it is a closed convex one; when it lies wholly behind the
      // lit side's plane and every reflected direction points strictly away from that plane (the
      // outside of a dish or an open tube); or when it is a height field and every reflected
      // direction climbs away from it on the lit side more steeply than it does (inside a dish).
      const std::uint8_t litSide = side > 0.0 ? OutlineMesh::kSupportsFront : OutlineMesh::kSupportsBack;
      bool ownAside = o.convex || (!o.supports.empty() && (o.supports[t] & litSide) && angle(axis, side * flat) + cone < kRight - kGraze);
      if (!ownAside && o.heightField.valid) {
        Vec3 up = R * o.heightField.axis;
        if (up.dot(side * flat) < 0.0) up = -up;
        ownAside = angle(axis, up) + cone < kRight - std::atan(o.heightField.slope) - kGraze;
      }
      // Or, for a closed convex component, one of its own faces' planes has it wholly behind and the
      // triangle ahead, and every reflected direction points away from it.
      const auto faceClear = [&](std::size_t c2) {
        for (const Plane& f : faces[c2]) {
          if (!(angle(axis, f.normal) + cone < kRight - kGraze)) continue;
          if (f.normal.dot(corner[0]) > f.offset_m && f.normal.dot(corner[1]) > f.offset_m && f.normal.dot(corner[2]) > f.offset_m) return true;
        }
        return false;
      };
      bool clear = true;  // of every other component
      for (std::size_t c2 = 0; c2 < outlines.size() && clear; ++c2) {
        if (c2 == c || ballClear(balls[c2])) continue;
        if (faceClear(c2)) continue;
        work += groups[c2].size();
        if (work > kChunkWork) {
          clear = false;
          break;
        }
        for (std::size_t g = 0; g < groups[c2].size() && clear; ++g) {
          if (ballClear(groups[c2][g])) continue;
          for (std::size_t k = g * kChunk; k < std::min(chunks[c2].size(), (g + 1) * kChunk); ++k)
            if (!ballClear(chunks[c2][k]) && !planeClear(c2, chunks[c2][k])) {
              clear = false;
              break;
            }
        }
      }
      leave[c][t] = clear && ownAside ? 1 : 0;
    }
  }
  return leave;
}

}  // namespace pixsrp::detail
