#include "trace/curved_strikes.h"

#include "pixsrp/constants.h"
#include "support/lane_clones.h"
#include "trace/kernel_lanes.h"

namespace pixsrp::detail {

namespace {

template <bool kReflects>
PIXSRP_LANE_INLINE void strike(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes) {
  const double dx = setup.dir_B.x(), dy = setup.dir_B.y(), dz = setup.dir_B.z();
  const double momentum = setup.power_W / kSpeedOfLight_mps;  // [N]
  const double cx = setup.centerOfMass_m.x(), cy = setup.centerOfMass_m.y(), cz = setup.centerOfMass_m.z();
  QuadricHitLanes& h = lanes.hits;
  for (int k = 0; k < n; ++k) {
    refineQuadricLane(h, k);
    // RayScene::refineAll's hit point, and PathTracer::strike's lit face (exact: a sign).
    const double t = h.t[k];
    const double px = h.originX[k] + t * h.dirX[k], py = h.originY[k] + t * h.dirY[k], pz = h.originZ[k] + t * h.dirZ[k];
    const double nx = h.normalX[k], ny = h.normalY[k], nz = h.normalZ[k];
    const bool front = ((dx * nx + dy * ny) + dz * nz) < 0.0;
    const double sign = front ? 1.0 : -1.0;
    const double specular = front ? lanes.specularFront[k] : lanes.specularBack[k];
    const double diffuse = front ? lanes.diffuseFront[k] : lanes.diffuseBack[k];
    lanes.front[k] = front ? 1.0 : 0.0;
    lanes.reflectedPower_W[k] = setup.power_W * specular;
    strikeLane<kReflects>(k, px, py, pz, sign * nx, sign * ny, sign * nz, dx, dy, dz, momentum, 1.0 - specular, 2.0 * specular,
                          (2.0 / 3.0) * diffuse, cx, cy, cz, lanes);
  }
}

}  // namespace

PIXSRP_LANE_CLONES
void strikeCurvedLanes(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes) {
  if (setup.reflects)
    strike<true>(setup, n, lanes);
  else
    strike<false>(setup, n, lanes);
}

}  // namespace pixsrp::detail
