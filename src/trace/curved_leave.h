#pragma once
// Which faces of the parts of curved shapes send every first reflection straight out to space
// (internal), for one Sun direction: the tracer then books those reflections as escaped without
// casting them, as it does a proven flat mirror's (mirror_escape.h) or smooth triangle's
// (smooth_leave.h). Proven patch by patch (curved_patches.h): a patch's reflections start in its
// sphere (a launch offset off it) and run within twice its normals' spread of the mean normal's
// reflection. They leave when
// - they cannot strike their own shape: the outer face of a cylinder, cone, sphere or
//   paraboloid, or a cap's outer face, is on the boundary of a convex solid that every ray
//   leaving it stays outside; a lone disc cannot strike itself; the inner face of a paraboloid
//   (a dish) sends out what crosses the plane of its rim inside the rim, where the ray is still
//   in the convex solid the dish bounds, and so never met the dish on the way; and
// - every other component's bounding sphere, or else every sphere of 64 of its triangles at a
//   time (SmoothLeaveProof::ballsOf), lies outside their cone, seen from anywhere in the patch's
//   sphere.
// A face is proven when every patch of it the Sun may light is. Only shapes fixed to the body.
#include <array>
#include <optional>
#include <vector>

#include "trace/curved_patches.h"
#include "trace/embree_scene.h"
#include "trace/outline.h"
#include "trace/smooth_leave.h"

namespace pixsrp::detail {

class CurvedLeaveProof {
 public:
  /// Per component, per part: its patches (patchesOf), for the curved shapes fixed to the body
  /// (none for the rest), once for a model.
  using Patches = std::vector<std::vector<std::vector<CurvedPatch>>>;
  static Patches patchesFor(const RayScene& scene);

  /// For the scene's present pose and sunlight arriving along -sun_B: `posed`, the outlines'
  /// vertices in B (posedVertices); `fixed`, the spheres of the components fixed to the body
  /// (SmoothLeaveProof::fixedBalls; the others' are found from `posed`). Nothing is proven when
  /// no reflection is followed (`reflectionsFollowed` false).
  CurvedLeaveProof(const RayScene& scene, const std::vector<OutlineMesh>& outlines, const std::vector<std::vector<Vec3>>& posed,
                   const std::vector<std::optional<SmoothLeaveProof::Balls>>& fixed, const Patches& patches, const Vec3& sun_B,
                   bool reflectionsFollowed = true);

  /// Whether every first reflection off face `front` (true: the front face lit) of part `part` of
  /// component c leaves (false for what is not proven, and for meshes).
  bool leaves(std::size_t c, std::size_t part, bool front) const {
    return c < leave_.size() && part < leave_[c].size() && leave_[c][part][front ? 0 : 1] != 0;
  }

 private:
  /// The reflections off one patch's lit face.
  struct Fan {
    Vec3 centre_m;
    double radius_m;  // the patch's sphere, the launch offset and slack in
    Vec3 axis;        // unit
    double spread;    // half-angle, below a quarter turn
    double cosSpread, sinSpread;
  };
  bool ballClear(const SmoothLeaveProof::Ball& b, const Fan& fan) const;
  /// Every component but c clear of the fan.
  bool othersClear(std::size_t c, const Fan& fan) const;

  std::vector<const SmoothLeaveProof::Balls*> balls_;  // per component
  std::vector<SmoothLeaveProof::Balls> own_;           // those found here
  double slack_m_ = 0.0;

  std::vector<std::vector<std::array<char, 2>>> leave_;  // [component][part][front, back]
};

}  // namespace pixsrp::detail
