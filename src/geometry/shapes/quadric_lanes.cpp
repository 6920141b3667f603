#include "geometry/shapes/quadric_lanes.h"

#include "support/lane_clones.h"

namespace pixsrp::detail {

PIXSRP_LANE_CLONES
void refineQuadricLanes(int n, QuadricHitLanes& L) {
  for (int k = 0; k < n; ++k) refineQuadricLane(L, k);
}

}  // namespace pixsrp::detail
