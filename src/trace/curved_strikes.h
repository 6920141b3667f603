#pragma once
// The strikes of a packet's pixels on one side of a curved primitive (a cylinder's, cone's,
// paraboloid's or sphere's, fixed to the body) for the facet tally, computed lane against lane
// (internal). Each lane is what PathTracer::strike does for one pixel whose hit RayScene has
// refined (refineQuadricLanes), to the bit: the lit side's normal, interact() and the torque arm
// (kernel_lanes.h). What the side's pixels lit on one face share (the direction, that face's
// optics, a pixel's power) is in the set-up; the hit point and the front normal are per lane.
// CurvedStrikes.EveryLaneIsOnePixelsStrikeBitForBit holds it to PathTracer::strike.
#include "pixsrp/vec.h"

namespace pixsrp::detail {

/// What the pixels lighting one face of a curved side share.
struct CurvedStrikeSetup {
  Vec3 dir_B;            // the array's direction
  bool front;            // the front face is lit
  double specular;       // rho_s of the lit face
  double diffuse;        // rho_d
  double power_W;        // of one pixel
  Vec3 centerOfMass_m;
  bool reflects;         // the reflections are cast (else reflected*_B are left unset)
};

/// Up to 16 lanes: the refined hits in, their strikes out.
struct CurvedStrikeLanes {
  static constexpr int kLanes = 16;
  alignas(32) double pointX_B[kLanes], pointY_B[kLanes], pointZ_B[kLanes];     // the hit (in; left as it is)
  alignas(32) double normalX_B[kLanes], normalY_B[kLanes], normalZ_B[kLanes];  // unit front normal there (in)
  alignas(32) double forceX_N[kLanes], forceY_N[kLanes], forceZ_N[kLanes];
  alignas(32) double torqueX_Nm[kLanes], torqueY_Nm[kLanes], torqueZ_Nm[kLanes];  // about the centre of mass
  alignas(32) double reflectedX_B[kLanes], reflectedY_B[kLanes], reflectedZ_B[kLanes];  // unit
  alignas(32) double kernelX_B[kLanes], kernelY_B[kLanes], kernelZ_B[kLanes];  // the lit face's normal: the kernel's
  double reflectedPower_W;  // the same for every lane

  void set(int k, const Vec3& point_B, const Vec3& frontNormal_B) {
    pointX_B[k] = point_B.x(), pointY_B[k] = point_B.y(), pointZ_B[k] = point_B.z();
    normalX_B[k] = frontNormal_B.x(), normalY_B[k] = frontNormal_B.y(), normalZ_B[k] = frontNormal_B.z();
  }
};

/// Strikes lanes 0 .. n-1 (n <= 16).
void strikeCurvedLanes(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes);

}  // namespace pixsrp::detail
