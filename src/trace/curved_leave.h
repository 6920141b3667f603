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
// - every other component, or else each group of 64 of its triangles (SmoothLeaveProof::ballsOf),
//   is clear of them: its sphere lies outside their cone, seen from anywhere in the patch's
//   sphere; or it lies behind a plane they all climb away from (a dish above a cylinder's side
//   lit from above); or, off a cylinder's outer side, it lies inside the cylinder, or its sphere
//   beside the rays' one slope along the axis.
// A face is proven when every patch of it the Sun may light is, and only where its material
// reflects specularly. Only shapes fixed to the body.
#include <array>
#include <optional>
#include <vector>

#include "geometry/shapes/axial_quadric.h"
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
    const CurvedPatch* patch;  // its grid points: every start within near_m of one
    double near_m;
    /// The outer face of a cylinder's side: its reflections never enter the infinite cylinder
    /// (null for any other face).
    const AxialQuadric* cylinder;
    /// Off a cylinder's side with the sunlight's share along its axis above grazing (alongTheAxis;
    /// else zero): the axis, signed as every reflection climbs it; and, once slopeClear first asks
    /// (findStarts), where the starts are: within acrossRadius_m of acrossCentre_m across the
    /// axis, from alongLo_m to alongHi_m along it.
    Vec3 along = Vec3::Zero();
    mutable bool startsFound = false;
    mutable Vec3 acrossCentre_m = Vec3::Zero();
    mutable double acrossRadius_m = 0.0, alongLo_m = 0.0, alongHi_m = 0.0;
  };
  /// Sets a cylinder side's fan's `along`.
  static void alongTheAxis(Fan& fan);
  /// Sets the bounds of the fan's starts (its `along` set).
  static void findStarts(const Fan& fan);
  bool ballClear(const SmoothLeaveProof::Ball& b, const Fan& fan) const;
  /// Whether a plane separates the fan from a part of one component about centre_B: within `box`
  /// and each of `count` spheres `chunks`, every reflection climbing away from it.
  bool planeClear(const SmoothLeaveProof::Ball* chunks, std::size_t count, const Bounds3& box, const Vec3& centre_B, const Fan& fan) const;
  /// Whether ball b lies inside the infinite cylinder of the fan's face (a cylinder's outer face
  /// only), where no reflection of it goes.
  bool insideCylinder(const SmoothLeaveProof::Ball& b, const Fan& fan) const;
  /// Whether no reflection off a cylinder's side (the fan's face) meets ball b: each climbs along
  /// the axis at one slope (false for any other face).
  bool slopeClear(const SmoothLeaveProof::Ball& b, const Fan& fan) const;
  /// Whether the fan reaches none of a part of one component, held by `ball`, `box` and the
  /// `count` spheres `chunks`: any of the four tests above.
  bool partClear(const SmoothLeaveProof::Ball& ball, const SmoothLeaveProof::Ball* chunks, std::size_t count, const Bounds3& box,
                 const Fan& fan) const;
  /// Every component but c clear of the fan: the whole of it, else each of its groups of 64
  /// triangles (partClear).
  bool othersClear(std::size_t c, const Fan& fan) const;

  SmoothLeaveProof::PosedBalls balls_;
  double slack_m_ = 0.0;

  std::vector<std::vector<std::array<char, 2>>> leave_;  // [component][part][front, back]
};

}  // namespace pixsrp::detail
