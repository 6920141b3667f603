#include "geometry/shapes/quadric_lanes.h"

#include "support/lane_clones.h"

namespace pixsrp::detail {

PIXSRP_LANE_CLONES
void refineQuadricLanes(int n, QuadricHitLanes& L) {
  refineQuadricLanesIn(L, n, [&](int k) { return sideLane(L, k); });
}

}  // namespace pixsrp::detail
