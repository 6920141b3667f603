#pragma once
// The strikes of a packet's pixels on one smooth triangle of the facet tally, computed lane
// against lane (internal). Each lane is what PathTracer::strike does for one pixel, to the bit:
// SmoothTriangle::strike (the plane's hit, the barycentric weights, the interpolated normal), the
// kernel normal, interact() and the torque arm, written out component by component in the order
// Eigen evaluates them (no FMA, the same sums in the same order), so that the compiler can do
// several lanes at once. Only what is per pixel varies by lane (the origin); what the triangle's
// pixels share is in the set-up. A change to any of those three is a change here too:
// SmoothStrikes.EveryLaneIsOnePixelsStrikeBitForBit holds them together.
#include "pixsrp/vec.h"
#include "trace/embree_scene.h"

namespace pixsrp::detail {

/// What a smooth triangle's pixels share.
struct SmoothStrikeSetup {
  const SmoothTriangle* triangle;
  Vec3 dir_B;            // the array's direction
  Vec3 normalLit_B;      // the triangle's own normal on its lit side
  bool front;            // the front side is lit
  double specular;       // rho_s of the lit side
  double diffuse;        // rho_d
  double power_W;        // of one pixel
  Vec3 centerOfMass_m;
  bool reflects;         // the reflections are cast (else reflected*_B are left unset)
};

/// Up to 16 lanes: the pixels' origins in, their strikes out.
struct SmoothStrikeLanes {
  static constexpr int kLanes = 16;
  alignas(32) double originX_B[kLanes], originY_B[kLanes], originZ_B[kLanes];
  alignas(32) double pointX_B[kLanes], pointY_B[kLanes], pointZ_B[kLanes];      // the hit
  alignas(32) double forceX_N[kLanes], forceY_N[kLanes], forceZ_N[kLanes];
  alignas(32) double torqueX_Nm[kLanes], torqueY_Nm[kLanes], torqueZ_Nm[kLanes];  // about the centre of mass
  alignas(32) double reflectedX_B[kLanes], reflectedY_B[kLanes], reflectedZ_B[kLanes];  // unit
  alignas(32) double kernelX_B[kLanes], kernelY_B[kLanes], kernelZ_B[kLanes];  // the kernel's normal (partials)
  double reflectedPower_W;  // the same for every lane
};

/// Strikes lanes 0 .. n-1 (n <= 16).
void strikeSmoothLanes(const SmoothStrikeSetup& setup, int n, SmoothStrikeLanes& lanes);

}  // namespace pixsrp::detail
