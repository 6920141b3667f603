#include "trace/mirror_escape.h"

#include <algorithm>
#include <array>
#include <cmath>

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
  struct Ball {
    Vec3 centre_B;
    double radius_m;
  };
  std::vector<Ball> balls(outlines.size());
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    Bounds3 box;
    for (const Vec3& p : posed[c]) box.extend(p);
    if (box.empty()) {
      balls[c] = {Vec3::Zero(), INFINITY};  // (nothing to bound: nothing is proven)
      continue;
    }
    // The outline of a curved shape lies within margin_m of its surface.
    balls[c] = {box.center(), outlines[c].margin_m};
    for (const Vec3& p : posed[c]) balls[c].radius_m = std::max(balls[c].radius_m, (p - balls[c].centre_B).norm() + outlines[c].margin_m);
  }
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
      bool clear = true;
      for (std::size_t c2 = 0; c2 < outlines.size() && clear; ++c2) {
        if (c2 == c && o.convex) continue;
        const Vec3 toBall = balls[c2].centre_B - centre;
        const double distance = toBall.norm();
        if (distance <= balls[c2].radius_m + radius) {
          clear = false;
          break;
        }
        // A ray from within `radius` of the centre, within `cone` of the axis, reaches the ball only
        // if the ball's centre is within cone + the ball's angular radius from where the ray starts
        // + the start's parallax, of the axis.
        const double reach = cone + std::asin(std::min(1.0, balls[c2].radius_m / (distance - radius))) + std::asin(std::min(1.0, radius / distance));
        clear = angle(toBall / distance, axis) > reach * (1.0 + 1e-9) + 1e-12;
      }
      leave[c][t] = clear ? 1 : 0;
    }
  }
  return leave;
}

}  // namespace pixsrp::detail
