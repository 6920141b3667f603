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
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B, double launchOffset_m) {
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
        // A curved shape's true surface lies within its outline's margin of the outline's
        // vertices' hull: it may reach that much further forward and across the light.
        const double margin = outlines[c].margin_m;
        const bool inFront =
            std::any_of(posed[c].begin(), posed[c].end(), [&](const Vec3& p) { return lit.dot(p) - litOffset + margin > pad; });
        if (!inFront) continue;
        // Across the light, the reflections cast start up to a launch offset from the mirror's
        // points (off its plane; an offset's float rounding is in pad).
        const auto r = rectangleOf(posed[c], e1, e2);
        const double gap = pad + margin + launchOffset_m;
        clear = r[1] < shadow[0] - gap || r[0] > shadow[1] + gap || r[3] < shadow[2] - gap || r[2] > shadow[3] + gap;
      }
      escapes[cm][k] = clear ? 1 : 0;
    }
  return escapes;
}

}  // namespace pixsrp::detail
