#pragma once
// What the pixel array covers for one Sun direction (internal): which 64 x 64-pixel blocks of it
// can hit anything at all, and which pixels lie on or near an outline edge of the spacecraft as
// projected along the Sun line (see outline.h). Blocks that cannot hit are never cast; the
// adaptive array refines down to single pixels wherever an edge passes.
#include <array>
#include <cstdint>
#include <vector>

#include "trace/outline.h"
#include "pixsrp/trace/pixel_array.h"

namespace pixsrp::detail {

class Footprint {
 public:
  static constexpr int kBlock = 64;
  static constexpr int kSquare = 4;  // the side of the squares soleEdge is kept for
  using Row = std::uint64_t;  // one bit a pixel of a block row

  /// `bodyFromComponent[c]` places component c's outline in B, and `posed[c]` are its vertices
  /// there (posedVertices); `withEdges` builds the edge mask. `cullMirrorImages` false: every
  /// component's vertices are taken into each mirror (the reference the tests hold the culling
  /// of mayShowIn to; the marks are the same).
  Footprint(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
            const std::vector<std::vector<Vec3>>& posed, const PixelArray& pa, bool withEdges, bool cullMirrorImages = true);

  int blocksU() const { return blocksU_; }
  int blocksV() const { return blocksV_; }
  std::size_t blockCount() const { return static_cast<std::size_t>(blocksU_) * static_cast<std::size_t>(blocksV_); }
  bool occupied(int bu, int bv) const { return occupied_[index(bu, bv)] != 0; }
  /// Whether any pixel of the s x s square at (ou, ov) inside block (bu, bv) is near an edge.
  bool edgeNear(int bu, int bv, int ou, int ov, int s) const {
    const auto& rows = edgeRows_[index(bu, bv)];
    const Row mask = (s >= kBlock ? ~Row(0) : ((Row(1) << s) - 1u)) << ou;
    for (int r = ov; r < ov + s; ++r)
      if (rows[static_cast<std::size_t>(r)] & mask) return true;
    return false;
  }
  /// Whether the mirror images of the edges were marked (they are skipped for a dense mesh of
  /// mirrors, kMirrorWork): then a first reflection off a flat mirror changes what it strikes only
  /// on marked pixels.
  bool mirrorImagesMarked() const { return mirrorImagesMarked_; }
  /// A projected outline edge, in the coordinates of project().
  struct Segment {
    Vec3 a, b;
  };
  /// The one edge that every mark on the 4 x 4 square at (ou, ov) of block (bu, bv) comes from,
  /// when it is an exact one: an outline edge of a mesh (no margin: the outline is the surface
  /// itself), seen directly, not in a mirror. Null where nothing is marked there, where two or more
  /// edges are, or a mirror image of one, or an edge of a curved shape's tessellation (kept only
  /// to within its margin).
  const Segment* soleEdge(int bu, int bv, int ou, int ov) const {
    const std::int32_t k = squareEdges_.empty() ? -1 : squareEdges_[index(bu, bv)];
    if (k < 0) return nullptr;
    const std::int32_t e = edgeOfSquare_[static_cast<std::size_t>(k)][static_cast<std::size_t>((ov / kSquare) * kSquares + ou / kSquare)];
    return e >= 0 ? &segments_[static_cast<std::size_t>(e)] : nullptr;
  }
  /// How far a point must be from an exact edge, in pixels, to be on the same side of it for
  /// Embree, for a model whose bounds' diagonal is `size_m` (the coordinates Embree traverses in are
  /// recentred, so none exceeds it). Embree tests a ray against a triangle in float: the vertices,
  /// the ray's origin and direction, their differences and the edge tests each round by at most
  /// 2^-24 of a coordinate, and with robust mode the test is exact on those rounded values; so
  /// Embree's side of an edge is the exact one wherever the point is farther than a few such
  /// roundings of `size_m` from it. The guard takes 16 of them.
  static double floatGuard_px(double size_m, double pitch_m) { return 16.0 * 0x1p-24 * size_m / pitch_m; }
  /// Pixels marked near an edge, for the bench and tests.
  std::size_t edgePixels() const;
  /// A point of B seen along the Sun line: x, y in pixels from the array's corner (PixelArray::at_m's
  /// coordinates), z = 0.
  Vec3 project(const Vec3& p_B) const;

 private:
  std::size_t index(int bu, int bv) const { return static_cast<std::size_t>(bv) * static_cast<std::size_t>(blocksU_) + static_cast<std::size_t>(bu); }
  /// Most (mirror facets x outline edges) whose mirror images are marked for one direction.
  static constexpr double kMirrorWork = 4e6;

  void markTriangle(const Vec3& a, const Vec3& b, const Vec3& d, double margin);
  /// `exact`: the edges are seen directly and the outline has no margin (soleEdge).
  void markEdges(const OutlineMesh& o, const Rigid3& xf, const std::vector<Vec3>& projected, const Vec3& toward, double margin,
                 const std::array<double, 4>* clip, const std::vector<char>* inFront, bool exact);
  static bool clipSegment(Vec3& a, Vec3& b, const std::array<double, 4>& rect);
  void markMirrorImages(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                        const std::vector<std::vector<Vec3>>& posed, const PixelArray& pa, bool cull);
  /// Whether a component whose posed vertices lie in `box` may show an edge in a mirror's
  /// rectangle (markMirrorImages passes the others over; footprint.cpp).
  bool mayShowIn(const Bounds3& box, const Vec3& n, double offset, double facing, double frontBelow_m, const std::array<double, 4>& rect) const;
  /// An outline's margin in pixels, slack included.
  static double marginOf(const OutlineMesh& o, const PixelArray& pa) { return o.margin_m / pa.pitch_m + kSlack_px; }
  /// Slack on every mark, in pixels: rounding in the projection must never unmark a pixel.
  static constexpr double kSlack_px = 1e-6;
  /// `segment`: its index in segments_, or kManyEdges for a mark soleEdge cannot use.
  void markSegment(const Vec3& a, const Vec3& b, double margin, std::int32_t segment);
  /// Notes that the pixel (i, j) of the array was marked for `segment` (soleEdge).
  void noteSquareEdge(int i, int j, std::int32_t segment);
  static constexpr int kSquares = kBlock / kSquare;  // squares a block row
  static constexpr std::int32_t kNoEdge = -1, kManyEdges = -2;

  int blocksU_ = 0, blocksV_ = 0;
  std::vector<std::uint8_t> occupied_;
  Vec3 corner_, u_, v_;  // the array's corner, and its axes over the pitch
  std::vector<std::array<Row, kBlock>> edgeRows_;
  // Per block with marks: its row of edgeOfSquare_ (-1 where none); per square of it, the segment
  // every mark on it comes from, kNoEdge or kManyEdges.
  std::vector<std::int32_t> squareEdges_;
  std::vector<std::array<std::int32_t, kSquares * kSquares>> edgeOfSquare_;
  std::vector<Segment> segments_;
  bool mirrorImagesMarked_ = false;
};

}  // namespace pixsrp::detail
