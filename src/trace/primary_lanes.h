#pragma once
// The tracer's fill of a 4 x 4-pixel packet (internal), computed lane against lane: the rays,
// bit for bit, of fillPrimaryPacketLaneByLane (primary_packet.h), which the benches' plain loop
// keeps as its yardstick. Filled as one 16-wide packet, or as the two 8-wide packets of its
// halves (lanes 0-7 and 8-15) for a machine whose Embree traverses 8 rays natively and not 16
// (primary_cast.h).
#include <embree3/rtcore.h>

#include "pixsrp/trace/pixel_array.h"

namespace pixsrp::detail {

/// Fills `rh` and `valid` with the rays of pixels (pu .. pu+3, pv .. pv+3), given to Embree in the
/// scene's recentred frame (origin less `sceneOrigin_B`); pixels at or beyond (u1, v1) are invalid
/// lanes (disableLane's ray). `origin` receives each lane's pixel centre in B (an invalid lane's is
/// that of the nearest pixel inside).
void fillPrimaryPacket(const PixelArray& pa, int pu, int pv, int u1, int v1, const Vec3& sceneOrigin_B, int* valid, RTCRayHit16& rh,
                       Vec3* origin);

/// fillPrimaryPacket's rays, lane 8 h + k of the packet written as lane k of halves[h].
void fillPrimaryHalves(const PixelArray& pa, int pu, int pv, int u1, int v1, const Vec3& sceneOrigin_B, int* valid, RTCRayHit8* halves,
                       Vec3* origin);

}  // namespace pixsrp::detail
