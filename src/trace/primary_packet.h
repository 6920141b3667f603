#pragma once
// Packets of 16 rays (internal): the lanes of any packet, the 4 x 4-pixel packet filled lane by lane
// (the benches' plain loop; the tracer's own fill, primary_lanes.h, casts the same rays to the
// bit), and the packets of sample points of the adaptive array.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>

#include "pixsrp/trace/pixel_array.h"
#include "support/lane_clones.h"

namespace pixsrp::detail {

inline constexpr int kPacketSide = 4;  // 4 x 4 pixels = one rtcIntersect16 packet

/// The origin and direction of lane `lane` of `rh`, rounded to float.
inline void setLaneRay(RTCRayHit16& rh, int lane, const Vec3& origin, const Vec3& dir) {
  rh.ray.org_x[lane] = static_cast<float>(origin.x());
  rh.ray.org_y[lane] = static_cast<float>(origin.y());
  rh.ray.org_z[lane] = static_cast<float>(origin.z());
  rh.ray.dir_x[lane] = static_cast<float>(dir.x());
  rh.ray.dir_y[lane] = static_cast<float>(dir.y());
  rh.ray.dir_z[lane] = static_cast<float>(dir.z());
}

/// Lane `lane` of `rh`: a ray from `origin` along `dir`, nothing hit yet.
inline void setLane(RTCRayHit16& rh, int lane, const Vec3& origin, const Vec3& dir) {
  setLaneRay(rh, lane, origin, dir);
  rh.ray.tnear[lane] = 0.0f;
  rh.ray.tfar[lane] = INFINITY;
  rh.ray.time[lane] = 0.0f;
  rh.ray.mask[lane] = 0xFFFFFFFFu;
  rh.ray.id[lane] = static_cast<unsigned>(lane);
  rh.ray.flags[lane] = 0;
  rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
}

/// Lane `lane` of `rh` left out of the cast: a well-formed ray with tnear > tfar. The lane's valid
/// flag must be 0 too; the ray itself must still be valid because Embree's AVX2 build emulates
/// rtcIntersect16 with 8-wide packets that check every lane's ray (its assertions abort on a lane
/// with a NaN or a negative tnear), and a ray with tnear > tfar is one it skips.
inline void disableLane(RTCRayHit16& rh, int lane) {
  setLane(rh, lane, Vec3::Zero(), Vec3::UnitZ());
  rh.ray.tnear[lane] = 1.0f;
  rh.ray.tfar[lane] = 0.0f;
  rh.ray.mask[lane] = 0u;
}

/// The fields of every lane of `rh` but its origin and direction, by its valid flag: setLane's
/// for a valid lane, disableLane's for another (whose origin and direction the caller sets, with
/// setLaneRay, to zero and +Z). Field after field over the lanes, which the compiler does
/// several at a time (inlined into each build of a caller with lane clones). `rh` is an
/// RTCRayHit16 or, as lanes firstId .. firstId + 7 of a packet, an RTCRayHit8 (valid: its lanes'
/// flags; a lane's ray ID is its lane in the packet).
template <int width, class RayHit>
PIXSRP_LANE_INLINE void finishLanes(const int* valid, int firstId, RayHit& rh) {
  for (int lane = 0; lane < width; ++lane) {
    const bool in = valid[lane] != 0;
    rh.ray.tnear[lane] = in ? 0.0f : 1.0f;
    rh.ray.tfar[lane] = in ? INFINITY : 0.0f;
    rh.ray.time[lane] = 0.0f;
    rh.ray.mask[lane] = in ? 0xFFFFFFFFu : 0u;
    rh.ray.id[lane] = static_cast<unsigned>(firstId + lane);
    rh.ray.flags[lane] = 0;
    rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
}

PIXSRP_LANE_INLINE void finishLanes(const int* valid, RTCRayHit16& rh) { finishLanes<16>(valid, 0, rh); }

/// Fills `rh` with rays along the array's direction from origin[0 .. 15] (in B), given to Embree
/// in the scene's recentred frame (RayScene::sceneOrigin_B).
inline void fillParallelPacket(const PixelArray& pa, const Vec3* origin, const Vec3& sceneOrigin_B, RTCRayHit16& rh) {
  for (int lane = 0; lane < 16; ++lane) setLane(rh, lane, origin[lane] - sceneOrigin_B, pa.dir);
}

/// Fills `rh` and `valid` with the rays of pixels (pu .. pu+3, pv .. pv+3), one lane after the
/// other; pixels at or beyond (u1, v1) are invalid lanes. `origin` receives the lanes' origins in B.
inline void fillPrimaryPacketLaneByLane(const PixelArray& pa, int pu, int pv, int u1, int v1, const Vec3& sceneOrigin_B, int* valid,
                                        RTCRayHit16& rh, Vec3* origin) {
  for (int lane = 0; lane < 16; ++lane) {
    const int i = pu + lane % kPacketSide, j = pv + lane / kPacketSide;
    valid[lane] = (i < u1 && j < v1) ? -1 : 0;
    origin[lane] = pa.center_m(std::min(i, u1 - 1), std::min(j, v1 - 1));
  }
  fillParallelPacket(pa, origin, sceneOrigin_B, rh);
  for (int lane = 0; lane < 16; ++lane)
    if (!valid[lane]) disableLane(rh, lane);
}

inline void fillPrimaryPacketLaneByLane(const PixelArray& pa, int pu, int pv, int u1, int v1, const Vec3& sceneOrigin_B, int* valid,
                                        RTCRayHit16& rh) {
  Vec3 origin[16];
  fillPrimaryPacketLaneByLane(pa, pu, pv, u1, v1, sceneOrigin_B, valid, rh, origin);
}

}  // namespace pixsrp::detail
