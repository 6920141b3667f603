#pragma once
// The primary hits of a packet's pixels on the sides of curved primitives fixed to the body (a
// cylinder's, cone's, paraboloid's or sphere's), refined and struck lane against lane for the
// facet tally (internal). Each lane is what RayScene::refine and PathTracer::strike do for one
// pixel, to the bit: the root nearest Embree's t and the front normal there (refineQuadricLanesIn,
// quadric_lanes.h), the hit point, the face the light arrives on and that face's optics,
// interact() and the torque arm (kernel_lanes.h). Each lane has its own side and both faces'
// optics, or (strikeCurvedSideLanes) every lane the same ones; what the packet shares (the
// direction, a pixel's power, the centre of mass) is in the set-up; or (strikeCurvedRayLanes, the
// secondary rays' hits) each lane has its own ray and power too; and (strikeDiscRayLanes) the
// secondary rays' hits on a curved shape's discs and rings, each lane on its own plane.
// CurvedStrikes.EveryLaneIsOnePixelsStrikeBitForBit holds it to the scalar path,
// CurvedStrikes.OneSideForEveryLaneIsEachLanesOwnBitForBit the one-side form to it,
// CurvedStrikes.EachLanesOwnRayIsThatRaysStrikeBitForBit the secondary rays' form to the scalar path,
// CurvedStrikes.EachDiscLaneIsThatRaysStrikeBitForBit the discs' form to it.
#include "geometry/shapes/quadric_lanes.h"
#include "pixsrp/geometry/shapes/disc.h"
#include "pixsrp/vec.h"

namespace pixsrp::detail {

/// What a packet's lanes share.
struct CurvedStrikeSetup {
  Vec3 dir_B;      // the array's direction
  double power_W;  // of one pixel
  Vec3 centerOfMass_m;
  bool reflects;   // the reflections are cast (else reflected*_B are left unset)
};

/// Up to 16 lanes: each its side, ray (the array's direction) and Embree's t (`hits`) and both
/// faces' optics in; the refined hit and its strike out.
struct CurvedStrikeLanes {
  static constexpr int kLanes = 16;
  QuadricHitLanes hits;  // (its t and front normal are written too)
  alignas(32) double specularFront[kLanes], diffuseFront[kLanes], specularBack[kLanes], diffuseBack[kLanes];
  alignas(32) double front[kLanes];  // 1 where the front face is lit, else 0
  alignas(32) double pointX_B[kLanes], pointY_B[kLanes], pointZ_B[kLanes];  // the hit
  alignas(32) double forceX_N[kLanes], forceY_N[kLanes], forceZ_N[kLanes];
  alignas(32) double torqueX_Nm[kLanes], torqueY_Nm[kLanes], torqueZ_Nm[kLanes];  // about the centre of mass
  alignas(32) double reflectedX_B[kLanes], reflectedY_B[kLanes], reflectedZ_B[kLanes];  // unit
  alignas(32) double kernelX_B[kLanes], kernelY_B[kLanes], kernelZ_B[kLanes];  // the lit face's normal: the kernel's
  alignas(32) double reflectedPower_W[kLanes];
  alignas(32) double rayPower_W[kLanes];  // in, each lane's own power (strikeCurvedRayLanes)

  /// Lane k's optics: rho_s and rho_d of the front face and of the back.
  void setOptics(int k, double specularF, double diffuseF, double specularB, double diffuseB) {
    specularFront[k] = specularF, diffuseFront[k] = diffuseF, specularBack[k] = specularB, diffuseBack[k] = diffuseB;
  }
  Vec3 point(int k) const { return {pointX_B[k], pointY_B[k], pointZ_B[k]}; }
  Vec3 force(int k) const { return {forceX_N[k], forceY_N[k], forceZ_N[k]}; }
  Vec3 torque(int k) const { return {torqueX_Nm[k], torqueY_Nm[k], torqueZ_Nm[k]}; }
  Vec3 reflected(int k) const { return {reflectedX_B[k], reflectedY_B[k], reflectedZ_B[k]}; }
  Vec3 kernel(int k) const { return {kernelX_B[k], kernelY_B[k], kernelZ_B[k]}; }
};

/// Refines and strikes lanes 0 .. n-1 (n <= 16).
void strikeCurvedLanes(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes);

/// A curved side: its quadric, which way its front faces, and both faces' optics (rho_s, rho_d).
struct CurvedSide {
  const AxialQuadric* side = nullptr;
  double frontSign = 1.0;
  double specularFront = 0.0, diffuseFront = 0.0, specularBack = 0.0, diffuseBack = 0.0;
};

/// strikeCurvedLanes for lanes 0 .. n-1 all on `side` along the set-up's direction: only their
/// origins and Embree's t are read (QuadricHitLanes::setRay); the same bits as strikeCurvedLanes
/// with the side, direction and optics set in every lane.
void strikeCurvedSideLanes(const CurvedStrikeSetup& setup, const CurvedSide& side, int n, CurvedStrikeLanes& lanes);

/// strikeCurvedLanes for lanes 0 .. n-1 each on its own ray, as a secondary ray of a pixel's path
/// strikes a side (PathTracer::follow): the direction in its side's lane (hits.set) and its power
/// in rayPower_W; the set-up's direction and power are not read, its reflections always set up.
/// Each lane is what RayScene::refine and PathTracer::strike do for that ray, to the bit.
void strikeCurvedRayLanes(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes);

/// Up to 16 secondary rays' hits on discs and rings of curved shapes (PathTracer::follow): each
/// lane's disc (its centre and unit front normal), ray and Embree's t.
struct DiscRayLanes {
  static constexpr int kLanes = 16;
  alignas(32) double centerX[kLanes], centerY[kLanes], centerZ[kLanes];
  alignas(32) double normalX[kLanes], normalY[kLanes], normalZ[kLanes];
  alignas(32) double originX[kLanes], originY[kLanes], originZ[kLanes];
  alignas(32) double dirX[kLanes], dirY[kLanes], dirZ[kLanes];
  alignas(32) double tHint[kLanes];

  void set(int k, const Disc& disc, const Vec3& origin, const Vec3& dir, double hint) {
    centerX[k] = disc.center_m.x(), centerY[k] = disc.center_m.y(), centerZ[k] = disc.center_m.z();
    normalX[k] = disc.normal.x(), normalY[k] = disc.normal.y(), normalZ[k] = disc.normal.z();
    originX[k] = origin.x(), originY[k] = origin.y(), originZ[k] = origin.z();
    dirX[k] = dir.x(), dirY[k] = dir.y(), dirZ[k] = dir.z();
    tHint[k] = hint;
  }
};

/// strikeCurvedRayLanes for lanes 0 .. n-1 of `discs`, each on its disc: its t as refineHit(Disc)
/// finds it (into lanes.hits.t), the hit point, lit face, kernel, torque and reflection into
/// `lanes`, whose optics and rayPower_W are read. Each lane is what RayScene::refine and
/// PathTracer::strike do for that ray, to the bit.
void strikeDiscRayLanes(const CurvedStrikeSetup& setup, int n, const DiscRayLanes& discs, CurvedStrikeLanes& lanes);

}  // namespace pixsrp::detail
