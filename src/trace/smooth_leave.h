#pragma once
// Which reflections off the smooth surfaces of meshes leave the spacecraft (internal), for one Sun
// direction. Reflected directions off a patch of a smooth surface lie within twice the largest
// angle its shading normals make with their mean, around the mean's reflection (a reflection turns
// by at most twice the turn of the normal); where the kernel may use the triangle's own normal
// instead (near a contour), that normal is in the cone too. They leave when nothing lies along
// that cone: every other component's bounding sphere lies outside it, or its own faces' planes
// (closed convex ones) or its triangles, a few at a time, do; and the patch's own mesh is closed
// and convex, lies behind the lit side's plane (OutlineMesh::supports), is a height field the
// reflections climb away from faster than it rises, or is a bowl whose rim they pass above
// (OutlineMesh::HeightField). Proven per triangle once a direction, for the tracer (such
// reflections are booked as escaped without being cast), when the triangle is first asked about;
// and on demand for the part of a triangle under one adaptive square, whose narrower cone and
// nearer start prove more.
#include <array>
#include <atomic>
#include <cstdint>
#include <cstddef>
#include <optional>
#include <vector>

#include "trace/convex_faces.h"
#include "trace/mirror_escape.h"
#include "trace/outline.h"
#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp::detail {

class SmoothLeaveProof {
 public:
  /// A bounding sphere in B.
  struct Ball {
    Vec3 centre_B;
    double radius_m;
  };
  /// One component's spheres: the whole posed outline's, and those of its triangles kChunk at a
  /// time (chunk k: triangles k kChunk ..) and kChunk chunks at a time, for where the whole is
  /// too coarse.
  struct Balls {
    Ball whole;
    std::vector<Ball> chunks, groups;
    /// The boxes of the whole's and each group's vertices, widened by the outline's margin.
    Bounds3 wholeBox;
    std::vector<Bounds3> groupBoxes;
  };
  /// Triangles a chunk, and chunks a group (group g: chunks g kChunk ..).
  static constexpr std::size_t kChunk = 8;
  /// The spheres of outline `o` with its vertices at `posed_B` (B): an infinite `whole`, and no
  /// chunks, for an outline without vertices (nothing is proven near it).
  static Balls ballsOf(const OutlineMesh& o, const std::vector<Vec3>& posed_B);
  /// Whether proofs are made for these outlines at all: some smooth triangles, and (triangles of
  /// meshes with smooth surfaces x components) within kMirrorEscapeWork.
  static bool withinWork(const std::vector<OutlineMesh>& outlines);
  /// ballsOf for each component fixed to the body (articulation < 0; bodyFromComponent the
  /// identity, so its posed vertices are the same for every pose), once for a model (for these
  /// proofs and the curved shapes', curved_leave.h).
  static std::vector<std::optional<Balls>> fixedBalls(const std::vector<OutlineMesh>& outlines, const std::vector<Component>& components);
  /// Each component's spheres for one pose: a component's in `fixed` (fixedBalls, or null) where it
  /// has them, the others' found from `posed` (the outlines' vertices in B); and the model's size
  /// from them. Moved, not copied (it points into what it found).
  class PosedBalls {
   public:
    PosedBalls() = default;
    PosedBalls(const std::vector<OutlineMesh>& outlines, const std::vector<std::vector<Vec3>>& posed,
               const std::vector<std::optional<Balls>>* fixed);
    PosedBalls(const PosedBalls&) = delete;
    PosedBalls& operator=(const PosedBalls&) = delete;
    PosedBalls(PosedBalls&&) = default;
    PosedBalls& operator=(PosedBalls&&) = default;

    const Balls& operator[](std::size_t c) const { return *of_[c]; }
    std::size_t size() const { return of_.size(); }
    /// The farthest reach from B's origin of a sphere of a component with vertices, m.
    double size_m() const { return size_m_; }

   private:
    std::vector<Balls> own_;           // per component: the spheres found here (empty where `fixed` had them)
    std::vector<const Balls*> of_;     // per component: in `fixed` or own_
    double size_m_ = 0.0;
  };

  /// `posed`: the outlines' vertices in B (posedVertices); sunlight arrives along -sun_B. Proves
  /// each smooth triangle once, unless (smooth triangles x components) exceeds kMirrorEscapeWork
  /// or no reflection is followed (`reflectionsFollowed` false: no bounce), when nothing is proven:
  /// where the work limit cannot be reached, each when first asked for (leaves); else all now, in
  /// order. `onDemand` off (for its test): all now, in order, whatever the limit, with the same
  /// verdicts. `fixed` (fixedBalls, or null): the spheres of those components it has, taken
  /// instead of being found again from `posed` (the same numbers); it must outlive the proof.
  SmoothLeaveProof(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                   const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B, bool reflectionsFollowed = true, bool onDemand = true,
                   const std::vector<std::optional<Balls>>* fixed = nullptr);

  /// Whether the first reflections off smooth triangle t of component c all leave (false for a
  /// component without smooth surfaces, a triangle not on one, and all when nothing is proven).
  /// The tracer's threads call it at once.
  bool leaves(std::size_t c, std::size_t t) const {
    if (leave_[c].empty()) return false;
    const std::uint8_t v = leave_[c][t].load(std::memory_order_relaxed);
    return v == kUnknown ? prove(c, t) : v == kYes;
  }

  /// [component][triangle]: leaves(c, t) for every triangle (empty for a component without smooth
  /// surfaces, and for all when nothing is proven).
  std::vector<std::vector<char>> triangles() const;

  /// Whether the first reflections off the part of smooth triangle t of component c spanned by
  /// `count` (at most 8) barycentric weights of its corners 0, 1, 2 (the part's corners, a convex
  /// polygon) all leave. Reads only: the tracer's threads call it at once.
  bool patchLeaves(std::size_t c, std::size_t t, const std::array<double, 3>* weights, std::size_t count) const;

 private:
  /// A bowl's rim edge in B: outward normal, offset (normal . x on it), its ends' greatest height
  /// along the bowl's up, and its triangle's steepest rise as an angle (atan of its slope).
  struct Rim {
    Vec3 outward;
    double offset_m, height_m, rise;
  };
  struct Bowl {
    Vec3 up_B = Vec3::Zero();  // zero: not a bowl
    std::vector<Rim> rim;
  };
  /// The reflections off a patch: its corners (B) and their centre and radius, the lit side's
  /// own normal, and the cone of reflected directions.
  struct Reflections {
    std::array<Vec3, 8> points;
    std::size_t count = 0;
    Vec3 centre, litFlat, axis;
    double radius_m = 0.0, cone = 0.0, cosCone = 1.0, sinCone = 0.0;
    double side = 1.0;  // +1: the front side is lit
  };
  /// The reflections off triangle t of component c between the points at `weights`; false when
  /// the light arrives along its plane or its normals are degenerate.
  bool reflectionsOf(std::size_t c, std::size_t t, const std::array<double, 3>* weights, std::size_t count, Reflections& r) const;
  bool ownAside(std::size_t c, std::size_t t, const Reflections& r) const;
  bool bowlAside(std::size_t c, const Reflections& r) const;
  /// Whether smooth triangle t of component c is proven (ownAside and othersClear of its whole
  /// cone; `work` as othersClear's, against kChunkWork).
  bool verdict(std::size_t c, std::size_t t, std::size_t& work) const;
  /// verdict(c, t) of a proof made when asked for, kept.
  bool prove(std::size_t c, std::size_t t) const;
  /// Every other component clear of the cone; `work` counts the groups of chunks looked at and
  /// fails the proof beyond `workLimit`.
  bool othersClear(std::size_t c, const Reflections& r, std::size_t& work, std::size_t workLimit) const;
  bool ballClear(const Ball& b, const Reflections& r) const;
  /// Whether chunk `chunk` of component c2 lies below the reflections along a direction every one
  /// of them rises along.
  bool planeClear(std::size_t c2, std::size_t chunk, const Reflections& r) const;
  bool faceClear(std::size_t c2, const Reflections& r) const;

  const std::vector<OutlineMesh>& outlines_;
  const std::vector<Rigid3>& bodyFromComponent_;
  const std::vector<std::vector<Vec3>>& posed_;
  Vec3 dir_;  // of travel of the sunlight
  double slack_m_ = 0.0;
  PosedBalls balls_;
  std::vector<ConvexFaces> faces_;
  std::vector<Bowl> bowls_;
  static constexpr std::uint8_t kUnknown = 0, kNo = 1, kYes = 2;
  /// [component][triangle]: its verdict, kUnknown until proven (when asked for); empty for a
  /// component without smooth surfaces, and for all when nothing is proven.
  mutable std::vector<std::vector<std::atomic<std::uint8_t>>> leave_;
};

/// SmoothLeaveProof(...).triangles().
std::vector<std::vector<char>> smoothReflectionsLeave(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B);

}  // namespace pixsrp::detail
