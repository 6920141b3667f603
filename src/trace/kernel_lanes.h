#pragma once
// The force kernel of one lane of the facet tally's strikes (internal), shared by the smooth
// triangles' (smooth_strikes.cpp) and the curved sides' (curved_strikes.cpp): interact() at the
// lane's hit point with its kernel normal, the torque about the centre of mass and the mirror
// direction, written out component by component in the order Eigen evaluates them (no FMA, the
// same sums in the same order) so that the compiler can do several lanes at once and every lane
// is one pixel's strike to the bit. A change to interact() is a change here too: the lanes' tests
// (SmoothStrikes.*, CurvedStrikes.*) hold them together.
#include <cmath>

#include "pixsrp/constants.h"
#include "pixsrp/vec.h"
#include "support/lane_clones.h"

namespace pixsrp::detail {

/// Lane k of `lanes` (point*, force*, torque*, kernel* and, kReflects, reflected* arrays): the
/// kernel at hit point p with kernel normal n (unit, on the lit side), for light along d, one
/// pixel's momentum [N], the lit side's 1 - rho_s, 2 rho_s and (2/3) rho_d, and the centre of mass c.
template <bool kReflects, class Lanes>
PIXSRP_LANE_INLINE void strikeLane(int k, double px, double py, double pz, double kx, double ky, double kz, double dx, double dy, double dz,
                                   double momentum, double keep, double twoRhoS, double diffuseTerm, double cx, double cy, double cz,
                                   Lanes& lanes) {
  // interact().
  const double cosTheta = -((dx * kx + dy * ky) + dz * kz);
  const double coef = twoRhoS * cosTheta + diffuseTerm;
  const double fx = momentum * (keep * dx - coef * kx), fy = momentum * (keep * dy - coef * ky), fz = momentum * (keep * dz - coef * kz);
  // The torque about the centre of mass (Eigen's cross product, term by term).
  const double ax = px - cx, ay = py - cy, az = pz - cz;
  lanes.pointX_B[k] = px, lanes.pointY_B[k] = py, lanes.pointZ_B[k] = pz;
  lanes.forceX_N[k] = fx, lanes.forceY_N[k] = fy, lanes.forceZ_N[k] = fz;
  lanes.torqueX_Nm[k] = ay * fz - az * fy;
  lanes.torqueY_Nm[k] = az * fx - ax * fz;
  lanes.torqueZ_Nm[k] = ax * fy - ay * fx;
  lanes.kernelX_B[k] = kx, lanes.kernelY_B[k] = ky, lanes.kernelZ_B[k] = kz;
  if constexpr (kReflects) {
    const double twoCos = 2.0 * cosTheta;
    const double rx = dx + twoCos * kx, ry = dy + twoCos * ky, rz = dz + twoCos * kz;
    const double r2 = (rx * rx + ry * ry) + rz * rz;
    const double rNorm = std::sqrt(r2 > 0.0 ? r2 : 1.0);  // (Eigen leaves a zero vector as it is)
    lanes.reflectedX_B[k] = rx / rNorm, lanes.reflectedY_B[k] = ry / rNorm, lanes.reflectedZ_B[k] = rz / rNorm;
  }
}

/// What a group of lanes on one side's face shares: the light's direction, that face's optics,
/// one pixel's power and the centre of mass.
struct LaneKernel {
  double dx, dy, dz;
  double momentum;  // [N] of one pixel
  double keep, twoRhoS, diffuseTerm;
  double cx, cy, cz;

  LaneKernel(const Vec3& dir_B, double specular, double diffuse, double power_W, const Vec3& centerOfMass_m)
      : dx(dir_B.x()), dy(dir_B.y()), dz(dir_B.z()), momentum(power_W / kSpeedOfLight_mps), keep(1.0 - specular),
        twoRhoS(2.0 * specular), diffuseTerm((2.0 / 3.0) * diffuse), cx(centerOfMass_m.x()), cy(centerOfMass_m.y()),
        cz(centerOfMass_m.z()) {}

  /// strikeLane with what the group shares.
  template <bool kReflects, class Lanes>
  PIXSRP_LANE_INLINE void strike(int k, double px, double py, double pz, double kx, double ky, double kz, Lanes& lanes) const {
    strikeLane<kReflects>(k, px, py, pz, kx, ky, kz, dx, dy, dz, momentum, keep, twoRhoS, diffuseTerm, cx, cy, cz, lanes);
  }
};

}  // namespace pixsrp::detail
