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
  using Row = std::uint64_t;  // one bit a pixel of a block row

  /// `bodyFromComponent[c]` places component c's outline in B, and `posed[c]` are its vertices
  /// there (posedVertices); `withEdges` builds the edge mask.
  Footprint(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
            const std::vector<std::vector<Vec3>>& posed, const PixelArray& pa, bool withEdges);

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
  void markEdges(const OutlineMesh& o, const Rigid3& xf, const std::vector<Vec3>& projected, const Vec3& toward, double margin,
                 const std::array<double, 4>* clip, const std::vector<char>* inFront);
  static bool clipSegment(Vec3& a, Vec3& b, const std::array<double, 4>& rect);
  void markMirrorImages(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                        const std::vector<std::vector<Vec3>>& posed, const PixelArray& pa);
  /// An outline's margin in pixels, slack included.
  static double marginOf(const OutlineMesh& o, const PixelArray& pa) { return o.margin_m / pa.pitch_m + kSlack_px; }
  /// Slack on every mark, in pixels: rounding in the projection must never unmark a pixel.
  static constexpr double kSlack_px = 1e-6;
  void markSegment(const Vec3& a, const Vec3& b, double margin);

  int blocksU_ = 0, blocksV_ = 0;
  std::vector<std::uint8_t> occupied_;
  Vec3 corner_, u_, v_;  // the array's corner, and its axes over the pitch
  std::vector<std::array<Row, kBlock>> edgeRows_;
  bool mirrorImagesMarked_ = false;
};

}  // namespace pixsrp::detail
