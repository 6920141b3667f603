#include "trace/curved_strikes.h"

#include "support/lane_clones.h"
#include "trace/kernel_lanes.h"

namespace pixsrp::detail {

namespace {

template <bool kReflects>
PIXSRP_LANE_INLINE void strike(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes) {
  const double sign = setup.front ? 1.0 : -1.0;  // the lit face's normal: exact
  const LaneKernel kernel(setup.dir_B, setup.specular, setup.diffuse, setup.power_W, setup.centerOfMass_m);
  lanes.reflectedPower_W = setup.power_W * setup.specular;
  for (int k = 0; k < n; ++k) {
    const double kx = sign * lanes.normalX_B[k], ky = sign * lanes.normalY_B[k], kz = sign * lanes.normalZ_B[k];
    kernel.strike<kReflects>(k, lanes.pointX_B[k], lanes.pointY_B[k], lanes.pointZ_B[k], kx, ky, kz, lanes);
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
