#include "trace/smooth_strikes.h"

#include <cmath>

#include "support/lane_clones.h"
#include "trace/kernel_lanes.h"

namespace pixsrp::detail {

namespace {

template <bool kReflects>
PIXSRP_LANE_INLINE void strike(const SmoothStrikeSetup& setup, int n, SmoothStrikeLanes& lanes) {
  const SmoothTriangle& tri = *setup.triangle;
  const double dx = setup.dir_B.x(), dy = setup.dir_B.y(), dz = setup.dir_B.z();
  const double nx = tri.plane.normal.x(), ny = tri.plane.normal.y(), nz = tri.plane.normal.z();
  const double offset = tri.plane.offset;
  const double normalDotDir = (nx * dx + ny * dy) + nz * dz;
  const double c0x = tri.barycentric.corner0.x(), c0y = tri.barycentric.corner0.y(), c0z = tri.barycentric.corner0.z();
  const double a1x = tri.barycentric.toCorner1.x(), a1y = tri.barycentric.toCorner1.y(), a1z = tri.barycentric.toCorner1.z();
  const double a2x = tri.barycentric.toCorner2.x(), a2y = tri.barycentric.toCorner2.y(), a2z = tri.barycentric.toCorner2.z();
  const double n0x = tri.cornerNormal[0].x(), n0y = tri.cornerNormal[0].y(), n0z = tri.cornerNormal[0].z();
  const double n1x = tri.cornerNormal[1].x(), n1y = tri.cornerNormal[1].y(), n1z = tri.cornerNormal[1].z();
  const double n2x = tri.cornerNormal[2].x(), n2y = tri.cornerNormal[2].y(), n2z = tri.cornerNormal[2].z();
  const double sign = setup.front ? 1.0 : -1.0;  // the shading normal on the lit side: exact
  const double lx = setup.normalLit_B.x(), ly = setup.normalLit_B.y(), lz = setup.normalLit_B.z();
  const LaneKernel kernel(setup.dir_B, setup.specular, setup.diffuse, setup.power_W, setup.centerOfMass_m);
  lanes.reflectedPower_W = setup.power_W * setup.specular;
  // Three passes over the lanes: the hit points and interpolated normals of every lane, then their
  // kernel normals (a square root and divisions), then the strikes (and the reflections' square
  // roots and divisions): each pass's chain is short, and the lanes' chains run side by side (the
  // same bits as lane by lane).
  alignas(32) double mxs[SmoothStrikeLanes::kLanes], mys[SmoothStrikeLanes::kLanes], mzs[SmoothStrikeLanes::kLanes];
  for (int k = 0; k < n; ++k) {
    const double ox = lanes.originX_B[k], oy = lanes.originY_B[k], oz = lanes.originZ_B[k];
    // SmoothTriangle::strike.
    const double t = (offset - ((nx * ox + ny * oy) + nz * oz)) / normalDotDir;
    const double px = ox + t * dx, py = oy + t * dy, pz = oz + t * dz;
    const double qx = px - c0x, qy = py - c0y, qz = pz - c0z;
    const double w1Raw = (a1x * qx + a1y * qy) + a1z * qz;
    // std::clamp(v, lo, hi), with both comparisons made (no branch).
    const double w1Top = 1.0 < w1Raw ? 1.0 : w1Raw;
    const double w1 = w1Raw < 0.0 ? 0.0 : w1Top;
    const double w2Raw = (a2x * qx + a2y * qy) + a2z * qz;
    const double w2Top = 1.0 - w1;
    const double w2Capped = w2Top < w2Raw ? w2Top : w2Raw;
    const double w2 = w2Raw < 0.0 ? 0.0 : w2Capped;
    const double w0 = (1.0 - w1) - w2;
    lanes.pointX_B[k] = px, lanes.pointY_B[k] = py, lanes.pointZ_B[k] = pz;
    mxs[k] = (w0 * n0x + w1 * n1x) + w2 * n2x;
    mys[k] = (w0 * n0y + w1 * n1y) + w2 * n2y;
    mzs[k] = (w0 * n0z + w1 * n1z) + w2 * n2z;
  }
  for (int k = 0; k < n; ++k) {
    const double mx = mxs[k], my = mys[k], mz = mzs[k];
    const double m2 = (mx * mx + my * my) + mz * mz;
    const bool smooth = m2 > 0.0;
    const double root = std::sqrt(smooth ? m2 : 1.0);
    const double sx = sign * (mx / root), sy = sign * (my / root), sz = sign * (mz / root);
    // The kernel normal, as PathTracer::strike chooses it: the shading normal where the light
    // arrives on its lit side and its mirror reflection leaves the triangle.
    const double c = (dx * sx + dy * sy) + dz * sz;
    const double twoC = 2.0 * c;
    const double leaves = ((dx - twoC * sx) * lx + (dy - twoC * sy) * ly) + (dz - twoC * sz) * lz;
    const bool shade = smooth & (c < 0.0) & (leaves > 0.0);  // (no branch: the lanes go together)
    lanes.kernelX_B[k] = shade ? sx : lx, lanes.kernelY_B[k] = shade ? sy : ly, lanes.kernelZ_B[k] = shade ? sz : lz;
  }
  for (int k = 0; k < n; ++k)
    kernel.strike<kReflects>(k, lanes.pointX_B[k], lanes.pointY_B[k], lanes.pointZ_B[k], lanes.kernelX_B[k], lanes.kernelY_B[k],
                             lanes.kernelZ_B[k], lanes);
}

}  // namespace

PIXSRP_LANE_CLONES
void strikeSmoothLanes(const SmoothStrikeSetup& setup, int n, SmoothStrikeLanes& lanes) {
  if (setup.reflects)
    strike<true>(setup, n, lanes);
  else
    strike<false>(setup, n, lanes);
}

}  // namespace pixsrp::detail
