#pragma once
// One 64 x 64-pixel block of the pixel array (internal), traced either uniformly (every pixel, in
// 4 x 4 packets: Ziebart's array) or adaptively. The adaptive block is a quadtree: a square is
// sampled at its four corners and its centre, and it stands as one piece when no outline edge
// passes through it (Footprint), the five paths strike the same surfaces in the same order, and,
// on curved surfaces, the force varies smoothly across it. Its force and torque are then the
// five-point rule (2 f_centre + mean f_corners) / 3 times its pixel count, exact for a flat path
// (force constant, torque affine) and to third order on a curved one. Otherwise it splits into
// four; a 4 x 4 square that does not stand is traced pixel by pixel, exactly as the uniform array
// traces it. Refinement thus reproduces the uniform array wherever anything changes inside a
// square, and costs five samples where nothing does. The centre is sampled first: where its light
// misses or ends at a flat facet (centreDecides), it alone stands for the square, which is then
// every pixel's path exactly, and the corners are not cast. A 4 x 4 square that one straight edge
// of a mesh crosses, and nothing else, stands on a sample at the mean pixel of each side where
// each ends so (traceSides). Where the samples strike two triangles of a smooth surface across
// one edge, the rule's weights are those of kink_rule.h instead. Curved mirrors' images of edges
// are not in the footprint: a square larger than 4 x 4 whose samples reflect off a smooth surface
// of a mesh stands only where those reflections are proven to leave.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "trace/footprint.h"
#include "trace/kink_rule.h"
#include "trace/path_tracer.h"
#include "trace/sample_path.h"
#include "trace/smooth_leave.h"

namespace pixsrp::detail {

/// What the adaptive array needs of one direction's smooth surfaces: the outlines' triangles and
/// their vertices in B (posedVertices), for the kink-corrected rule, and which first reflections
/// off them leave the spacecraft (smooth_leave.h), for reflectionsMayHide.
struct SmoothSurfaces {
  const std::vector<OutlineMesh>& outlines;
  const std::vector<std::vector<Vec3>>& posed;
  const SmoothLeaveProof& leave;
};

class BlockTracer {
 public:
  /// `torqueScale_m`: the diagonal of the posed model's bounds, to compare torque variation with
  /// force, and the size of the coordinates Embree traverses in (edgeGuard_px_);
  /// `smooth`: for the kink-corrected rule and reflectionsMayHide (none: the plain rule everywhere,
  /// and no square larger than 4 x 4 stands where a smooth surface's reflection is followed).
  /// `edgeSides`: squares crossed by one edge may stand on a sample each side (traceSides;
  /// TraceExecution::edgeSides).
  BlockTracer(const PathTracer& tracer, const Footprint& footprint, double torqueScale_m, const SmoothSurfaces* smooth = nullptr,
              bool edgeSides = true)
      : tracer_(tracer), footprint_(footprint), torqueScale_m_(torqueScale_m), smooth_(smooth),
        edgeGuard_px_(Footprint::floatGuard_px(torqueScale_m, tracer.pixelArray().pitch_m)), edgeSides_(edgeSides) {}

  void traceUniform(int bu, int bv, Accumulator& acc);
  void traceAdaptive(int bu, int bv, Accumulator& acc);

  /// Relative variation of force (and torque) between a square's centre and its corners' mean
  /// above which a square of curved surface is split.
  static constexpr double kSmoothness = 1e-3;
  static constexpr int kFinest = 4;  // squares of 4 x 4 pixels are traced pixel by pixel

 private:
  static constexpr int kSlots = Footprint::kBlock / 2 + 1;  // sample lattice: every 2 pixels

  struct Square {
    int ou, ov, s;       // pixels from the block's corner, side
    bool edge = false;   // an outline edge passes near it
    bool alone = false;  // its centre's path decides it (centreDecides)
  };
  /// Queues the sample at lattice point (x, y) of the block unless it is traced or queued.
  void request(int x, int y);
  /// Traces the queued samples, 16 at a time, and counts their rays.
  void traceRequested(Accumulator& acc);
  /// A 4 x 4 square crossed by one exact edge (Footprint::soleEdge): how many of its pixels lie on
  /// each side, and the sample at their mean (an index in sideSamples_, -1 where none lie there).
  struct Sided {
    int ou, ov;
    std::array<std::uint64_t, 2> pixels;
    std::array<std::int32_t, 2> sample;
  };
  /// For a 4 x 4 square that one exact edge crosses from side to side, none of its pixel centres
  /// within float rounding of it (edgeGuard_px_): queues a sample at the mean of its pixels on
  /// each side and true. Else false: it is traced pixel by pixel.
  bool requestSides(const Square& q);
  /// Traces the queued side samples. A square whose side samples each end as centreDecides asks
  /// stands on them, each at its side's pixel count: every pixel on one side of the edge takes
  /// that side's path (nothing else is marked in the square), and the sample is their mean, so this
  /// is their sum to rounding. Any other square is traced pixel by pixel.
  void traceSides(Accumulator& acc, FacetTally* tally);
  /// Whether a square that no edge passes near is, at every pixel, what its centre is: the
  /// centre's light misses, or ends at the first surface it strikes, a flat facet, its reflection
  /// not followed or followed and gone where the footprint marks the edges seen in flat mirrors.
  /// No edge in the square means that every pixel of it sees that facet (Footprint), so the
  /// centre's path times the pixel count is the square's force and torque (the torque is affine
  /// and the centre is the pixels' mean), as the five-point rule would give it.
  bool centreDecides(const SamplePath& centre) const;
  static std::size_t slotIndex(int x, int y) { return static_cast<std::size_t>((y / 2) * kSlots + x / 2); }
  std::size_t slotAt(int x, int y) const { return static_cast<std::size_t>(slot_[slotIndex(x, y)]); }
  /// Whether the square stands; `kink` is set when it stands on the kink-corrected rule.
  bool stands(const Square& q, const SamplePath& centre, const std::array<const SamplePath*, 4>& corners, std::optional<KinkRule>& kink) const;
  /// Whether a part seen in a curved mirror could hide between the samples' reflected rays: some
  /// step on a smooth surface of a mesh has its reflection followed, and it is not a first
  /// reflection proven to leave, by its triangle (SmoothLeaveProof::triangles) or by the part of
  /// the surface under the square (squareReflectionsLeave).
  bool reflectionsMayHide(const Square& q, const std::array<const SamplePath*, 5>& paths) const;
  /// Whether every first reflection off the smooth surface under square q leaves, proven for the
  /// parts of at most three triangles that the five one-step paths strike and that cover it.
  bool squareReflectionsLeave(const Square& q, const std::array<const SamplePath*, 5>& paths) const;
  /// A point of B seen along the Sun line, in the coordinates of square q: [-1/2, 1/2]^2 is q.
  Eigen::Vector2d inSquare(const Square& q, const Vec3& p_B) const;
  /// The kink-corrected rule for a square whose five one-step paths strike two triangles of a smooth
  /// surface that share an edge and together cover the square; else nothing.
  std::optional<KinkRule> kinkCorrection(const Square& q, const SamplePath& centre, const std::array<const SamplePath*, 4>& corners) const;
  void tracePixels(int ou, int ov, int s, Accumulator& acc, FacetTally* tally = nullptr) const;

  const PathTracer& tracer_;
  const Footprint& footprint_;
  double torqueScale_m_;
  const SmoothSurfaces* smooth_;
  int bu_ = 0, bv_ = 0;
  std::vector<PathStep> pool_;
  std::vector<PathStep> slots_;  // traceSamples' scratch room for a packet's paths
  std::vector<PartialTerm> terms_;                   // the samples' derivative terms (partials on)
  std::array<std::vector<PartialTerm>, 16> laneTerms_;  // a packet's, lane by lane, while it is traced
  std::vector<InfraredHit> infrared_;                 // the samples' infrared responses (TraceSettings::infraredResponse)
  std::vector<SamplePath> samples_;
  FacetTally tally_;  // primary hits on triangles of the pixels traced one by one (facet_tally.h)
  std::array<int, kSlots * kSlots> slot_{};
  std::vector<Square> squares_, next_;
  std::vector<double> pendingX_, pendingY_;
  std::vector<Sided> sided_;             // squares waiting for their side samples (traceSides)
  std::vector<double> sideX_, sideY_;    // where those samples are
  std::vector<SamplePath> sideSamples_;
  /// How far from an exact edge, in pixels, a pixel centre must be for the footprint's side of it
  /// to be Embree's: the rounding of the float coordinates Embree tests in (Footprint::floatGuard_px).
  double edgeGuard_px_;
  bool edgeSides_;
};

}  // namespace pixsrp::detail
