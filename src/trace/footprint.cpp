#include "trace/footprint.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace pixsrp::detail {

Footprint::Footprint(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                     const std::vector<std::vector<Vec3>>& posed, const PixelArray& pa, bool withEdges, bool cullMirrorImages)
    : blocksU_((pa.countU + kBlock - 1) / kBlock), blocksV_((pa.countV + kBlock - 1) / kBlock), occupied_(blockCount(), 0),
      corner_(pa.at_m(0.0, 0.0)), u_(pa.u / pa.pitch_m), v_(pa.v / pa.pitch_m) {
  if (withEdges) edgeRows_.assign(blockCount(), {}), squareEdges_.assign(blockCount(), -1);
  const Vec3 sun = -pa.dir;
  std::vector<Vec3> projected;  // per vertex: x, y in pixels from the array's corner
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    const OutlineMesh& o = outlines[c];
    const Rigid3& xf = bodyFromComponent[c];
    projected.resize(o.vertices_m.size());
    for (std::size_t i = 0; i < o.vertices_m.size(); ++i) projected[i] = project(posed[c][i]);
    const double margin = marginOf(o, pa);
    for (const auto& t : o.triangles) markTriangle(projected[t[0]], projected[t[1]], projected[t[2]], margin);
    if (withEdges) markEdges(o, xf, projected, sun, margin, nullptr, nullptr, o.margin_m == 0.0);
  }
  if (withEdges) markMirrorImages(outlines, bodyFromComponent, posed, pa, cullMirrorImages);
}

Vec3 Footprint::project(const Vec3& p_B) const {
  const Vec3 r = p_B - corner_;
  return {r.dot(u_), r.dot(v_), 0.0};
}

/// The outline edges of `o` as seen by light travelling against `toward` (the Sun, or the Sun seen
/// in a mirror), given its vertices in pixels. `clip` limits the marks to a rectangle.
void Footprint::markEdges(const OutlineMesh& o, const Rigid3& xf, const std::vector<Vec3>& projected, const Vec3& toward,
                          double margin, const std::array<double, 4>* clip, const std::vector<char>* inFront, bool exact) {
  // How much of each triangle's outward side faces the light.
  const Vec3 towardLocal = xf.linear().transpose() * toward;
  for (const auto& e : o.edges) {
    bool mark = e.always;
    if (e.t1 >= 0 && (o.curved || o.closed || e.smooth)) {
      const double f0 = o.outwardSign * o.normals[static_cast<std::size_t>(e.t0)].dot(towardLocal);
      const double f1 = o.outwardSign * o.normals[static_cast<std::size_t>(e.t1)].dot(towardLocal);
      if ((o.curved || e.smooth) && f0 * f1 <= 0.0) mark = true;  // on the contour: the sides face opposite ways
      // An edge of a closed surface between two sides facing away is behind the surface itself.
      if (o.closed && f0 < 0.0 && f1 < 0.0) mark = false;
    }
    if (!mark || (inFront && !(*inFront)[e.a] && !(*inFront)[e.b])) continue;
    Vec3 a = projected[e.a], b = projected[e.b];
    if (clip && !clipSegment(a, b, *clip)) continue;
    std::int32_t segment = kManyEdges;
    if (exact) {
      segment = static_cast<std::int32_t>(segments_.size());
      segments_.push_back({a, b});
    }
    markSegment(a, b, margin, segment);
  }
}

/// Liang-Barsky: the part of segment a-b inside the rectangle {xLo, xHi, yLo, yHi}; false if none.
bool Footprint::clipSegment(Vec3& a, Vec3& b, const std::array<double, 4>& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x() - r[0], r[1] - a.x(), a.y() - r[2], r[3] - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Vec3 a0 = a;
  a = a0 + t0 * (b - a0);
  b = a0 + t1 * (b - a0);
  return true;
}

/// Where a specular facet shows another surface's edge, the reflected rays change what they strike:
/// the edge's mirror image in the facet's plane, seen along the Sun line and kept to the facet's
/// own projected rectangle, is marked too. This covers first reflections in flat mirrors exactly;
/// later reflections and curved mirrors rest on the samples' paths. Skipped when mirrors x edges
/// would exceed kMirrorWork (a dense mesh of mirrors), where the samples alone decide.
void Footprint::markMirrorImages(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                 const std::vector<std::vector<Vec3>>& posed, const PixelArray& pa, bool cull) {
  std::size_t mirrors = 0, edges = 0;
  for (const auto& o : outlines) mirrors += o.mirrors.size(), edges += o.edges.size();
  if (static_cast<double>(mirrors) * static_cast<double>(edges) > kMirrorWork) return;
  mirrorImagesMarked_ = true;
  const Vec3 sun = -pa.dir;
  std::vector<Vec3> projected;
  std::vector<char> inFront;  // per vertex: on the lit side of the mirror's plane
  // Each component's posed vertices' box in B, found when a mirror first asks: a component whose
  // box lies behind a mirror, or whose box's mirror image falls outside the mirror's rectangle,
  // shows no edge there (mayShowIn).
  std::vector<Bounds3> boxes(outlines.size());
  std::vector<char> boxed(outlines.size(), 0);
  const auto boxOf = [&](std::size_t c) -> const Bounds3& {
    if (!boxed[c]) {
      for (const Vec3& p : posed[c]) boxes[c].extend(p);
      boxed[c] = 1;
    }
    return boxes[c];
  };
  for (std::size_t cm = 0; cm < outlines.size(); ++cm)
    for (const auto& m : outlines[cm].mirrors) {
      const Rigid3& xfm = bodyFromComponent[cm];
      const Vec3 n = xfm.linear() * m.normal;
      const double offset = m.offset + n.dot(xfm.translation());
      const double facing = n.dot(sun);
      if (facing == 0.0 || !(facing > 0.0 ? m.frontSpecular : m.backSpecular)) continue;
      std::array<double, 4> rect{INFINITY, -INFINITY, INFINITY, -INFINITY};
      for (int k = 0; k < 8; ++k) {
        const Vec3 p = project(xfm * m.bounds.corner(k));
        rect[0] = std::min(rect[0], p.x() - 1.0), rect[1] = std::max(rect[1], p.x() + 1.0);
        rect[2] = std::min(rect[2], p.y() - 1.0), rect[3] = std::max(rect[3], p.y() + 1.0);
      }
      if (rect[1] < 0.0 || rect[3] < 0.0 || rect[0] > blocksU_ * kBlock || rect[2] > blocksV_ * kBlock) continue;
      const Vec3 litNormal = facing > 0.0 ? n : Vec3(-n);
      const Vec3 reflected = pa.dir - 2.0 * pa.dir.dot(litNormal) * litNormal;
      for (std::size_t c = 0; c < outlines.size(); ++c) {
        const OutlineMesh& o = outlines[c];
        const Rigid3& xf = bodyFromComponent[c];
        const double slack = 1e-9 * (std::abs(offset) + 1.0);
        if (cull && !mayShowIn(boxOf(c), n, offset, facing, o.margin_m, rect)) continue;  // (markEdges would mark nothing)
        projected.resize(o.vertices_m.size());
        inFront.resize(o.vertices_m.size());
        for (std::size_t i = 0; i < o.vertices_m.size(); ++i) {
          const Vec3& p = posed[c][i];
          const double height = n.dot(p) - offset;
          inFront[i] = (facing > 0.0 ? height : -height) > slack + o.margin_m;
          projected[i] = project(p - 2.0 * height * n);  // the mirror image, seen along the Sun line
        }
        // Edges wholly behind the mirror, or in its plane, are not seen in it.
        markEdges(o, xf, projected, -reflected, marginOf(o, pa), &rect, &inFront, false);
      }
    }
}

/// Whether a component whose posed vertices lie in `box` (B) may show an edge in the mirror of
/// plane n . x = offset (`facing`: n . the Sun line) within `rect` (pixels): false when every
/// point of the box lies at a height on the mirror's lit side under `frontBelow_m` (the
/// vertices' own test, less its slack), or when the box's mirror image, seen along the Sun line,
/// lies more than a pixel outside `rect`. Both maps are affine, so the box's corners bound every
/// vertex's height and image; the slack and the pixel cover the roundings, so that no edge
/// markEdges would mark is passed over.
bool Footprint::mayShowIn(const Bounds3& box, const Vec3& n, double offset, double facing, double frontBelow_m,
                          const std::array<double, 4>& rect) const {
  if (box.empty()) return false;
  double front = -INFINITY, xLo = INFINITY, xHi = -INFINITY, yLo = INFINITY, yHi = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p = box.corner(k);
    const double height = n.dot(p) - offset;
    front = std::max(front, facing > 0.0 ? height : -height);
    const Vec3 image = project(p - 2.0 * height * n);
    xLo = std::min(xLo, image.x()), xHi = std::max(xHi, image.x());
    yLo = std::min(yLo, image.y()), yHi = std::max(yHi, image.y());
  }
  if (!(front >= frontBelow_m)) return false;
  return xHi + 1.0 >= rect[0] && xLo - 1.0 <= rect[1] && yHi + 1.0 >= rect[2] && yLo - 1.0 <= rect[3];
}

/// Marks the blocks the projected triangle (a, b, d), grown by `margin`, overlaps: those of its box
/// that no edge of the triangle separates from it (the separating-axis test of a triangle and a
/// square; the square's own axes are the box).
void Footprint::markTriangle(const Vec3& a, const Vec3& b, const Vec3& d, double margin) {
  const double xLo = std::min({a.x(), b.x(), d.x()}) - margin, xHi = std::max({a.x(), b.x(), d.x()}) + margin;
  const double yLo = std::min({a.y(), b.y(), d.y()}) - margin, yHi = std::max({a.y(), b.y(), d.y()}) + margin;
  if (xHi < 0.0 || yHi < 0.0 || xLo >= blocksU_ * kBlock || yLo >= blocksV_ * kBlock) return;
  const int i0 = std::max(0, static_cast<int>(std::floor(xLo / kBlock))), i1 = std::min(blocksU_ - 1, static_cast<int>(std::floor(xHi / kBlock)));
  const int j0 = std::max(0, static_cast<int>(std::floor(yLo / kBlock))), j1 = std::min(blocksV_ - 1, static_cast<int>(std::floor(yHi / kBlock)));
  if (i0 == i1 && j0 == j1) {
    occupied_[index(i0, j0)] = 1;
    return;
  }
  const Vec3* corner[3] = {&a, &b, &d};
  const double area2 = (b.x() - a.x()) * (d.y() - a.y()) - (b.y() - a.y()) * (d.x() - a.x());
  // Each edge p-q's outward normal (the triangle lies where n . (x - p) <= 0), and the margin
  // along it: the same for every block.
  std::array<double, 3> nx{}, ny{}, reach{};
  for (int e = 0; e < 3; ++e) {
    const Vec3& p = *corner[e];
    const Vec3& q = *corner[(e + 1) % 3];
    nx[e] = (q.y() - p.y()) * (area2 > 0 ? 1.0 : -1.0), ny[e] = -(q.x() - p.x()) * (area2 > 0 ? 1.0 : -1.0);
    reach[e] = margin * std::hypot(nx[e], ny[e]);
  }
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      bool separated = false;
      for (int e = 0; e < 3 && !separated && area2 != 0.0; ++e) {
        const Vec3& p = *corner[e];
        // The square's corner least far along n.
        const double cx = nx[e] > 0 ? i * kBlock : (i + 1) * kBlock, cy = ny[e] > 0 ? j * kBlock : (j + 1) * kBlock;
        separated = nx[e] * (cx - p.x()) + ny[e] * (cy - p.y()) > reach[e];
      }
      if (!separated) occupied_[index(i, j)] = 1;
    }
}

/// Marks every pixel within `margin` (in x and in y) of the segment a-b: row by row, the pixels
/// the part of the segment in that row's band, grown by the margin, spans.
void Footprint::markSegment(const Vec3& a, const Vec3& b, double margin, std::int32_t segment) {
  const int width = blocksU_ * kBlock, height = blocksV_ * kBlock;
  const double yMin = std::min(a.y(), b.y()), yMax = std::max(a.y(), b.y());
  const int j0 = std::max(0, static_cast<int>(std::floor(yMin - margin))), j1 = std::min(height - 1, static_cast<int>(std::floor(yMax + margin)));
  for (int j = j0; j <= j1; ++j) {
    const double y0 = std::max(j - margin, yMin), y1 = std::min(j + 1 + margin, yMax);
    double x0, x1;
    if (b.y() == a.y()) {
      x0 = std::min(a.x(), b.x()), x1 = std::max(a.x(), b.x());
    } else {
      const double xa = a.x() + (b.x() - a.x()) * ((y0 - a.y()) / (b.y() - a.y()));
      const double xb = a.x() + (b.x() - a.x()) * ((y1 - a.y()) / (b.y() - a.y()));
      x0 = std::min(xa, xb), x1 = std::max(xa, xb);
    }
    const int i0 = std::max(0, static_cast<int>(std::floor(x0 - margin))), i1 = std::min(width - 1, static_cast<int>(std::floor(x1 + margin)));
    auto& rows = edgeRows_;
    for (int i = i0; i <= i1; ++i) rows[index(i / kBlock, j / kBlock)][static_cast<std::size_t>(j % kBlock)] |= Row(1) << (i % kBlock);
    for (int i = i0 - i0 % kSquare; i <= i1; i += kSquare) noteSquareEdge(i, j, segment);
  }
}

void Footprint::noteSquareEdge(int i, int j, std::int32_t segment) {
  std::int32_t& k = squareEdges_[index(i / kBlock, j / kBlock)];
  if (k < 0) {
    k = static_cast<std::int32_t>(edgeOfSquare_.size());
    edgeOfSquare_.emplace_back();
    edgeOfSquare_.back().fill(kNoEdge);
  }
  std::int32_t& e = edgeOfSquare_[static_cast<std::size_t>(k)][static_cast<std::size_t>(((j % kBlock) / kSquare) * kSquares + (i % kBlock) / kSquare)];
  e = e == kNoEdge || e == segment ? segment : kManyEdges;
}

std::size_t Footprint::edgePixels() const {
  std::size_t n = 0;
  for (const auto& rows : edgeRows_)
    for (auto r : rows) n += static_cast<std::size_t>(std::popcount(r));
  return n;
}

}  // namespace pixsrp::detail
