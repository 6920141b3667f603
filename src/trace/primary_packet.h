#pragma once
// Packets of 16 rays (internal): the lanes of any packet, the 4 x 4-pixel packet filled lane by lane
// (the benches' plain loop; the tracer's own fill, primary_lanes.h, casts the same rays to the
// bit), and the packets of sample points of the adaptive array.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "pixsrp/trace/pixel_array.h"
#include "support/lane_clones.h"

namespace pixsrp::detail {

inline constexpr int kPacketSide = 4;  // 4 x 4 pixels = one rtcIntersect16 packet

/// The number of bits set in a mask of a packet's lanes (bits 0-15), in a few shifts and adds:
/// std::popcount is a library call where the build targets processors without POPCNT.
constexpr int popcount16(unsigned mask) {
  unsigned x = mask & 0xFFFFu;
  x = x - ((x >> 1) & 0x5555u);
  x = (x & 0x3333u) + ((x >> 2) & 0x3333u);
  x = (x + (x >> 4)) & 0x0F0Fu;
  return static_cast<int>((x + (x >> 8)) & 0x1Fu);
}
static_assert(popcount16(0) == 0 && popcount16(0xFFFFu) == 16 && popcount16(0x8421u) == 4 && popcount16(0x7FFEu) == 14);

/// A mask of the lanes (bit k: lane k) among the 16 values `lanes` (a packet's field: valid flags,
/// geomID, primID) that equal `value`, compared one lane after the other.
inline unsigned lanesEqualOneByOne(const unsigned* lanes, unsigned value) {
  unsigned mask = 0;
  for (int k = 0; k < 16; ++k) mask |= static_cast<unsigned>(lanes[k] == value) << k;
  return mask;
}

/// lanesEqualOneByOne's mask, compared four lanes at a time where the processor has SSE2 (every
/// x86-64): four comparisons, two packs and one movemask.
inline unsigned lanesEqual(const unsigned* lanes, unsigned value) {
#if defined(__SSE2__)
  const __m128i v = _mm_set1_epi32(static_cast<int>(value));
  const auto eq = [&](int k) { return _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(lanes + k)), v); };
  // Each lane's all-ones or all-zeros survives the signed saturating packs as -1 or 0.
  const __m128i bytes = _mm_packs_epi16(_mm_packs_epi32(eq(0), eq(4)), _mm_packs_epi32(eq(8), eq(12)));
  return static_cast<unsigned>(_mm_movemask_epi8(bytes));
#else
  return lanesEqualOneByOne(lanes, value);
#endif
}

/// A mask of the lanes (bit k: lane k) of `hit` (an RTCHit16, or an RTCHit8 with width 8) whose
/// geometry normal faces along the rays, Ng . d > 0: Embree's Ng, (v1 - v0) x (v2 - v0) of a
/// triangle, is its front side's, so these are the hits Embree reports on a triangle's back
/// (edge_ties.h). d: each lane's (dx, dy, dz), or one direction `dir` for all, in Ng's frame
/// (`step` 0 takes d[0] for every lane). Lanes that hit nothing read what their fields hold; the
/// caller masks them.
template <int width, class Hit>
unsigned lanesFacingAlongOneByOne(const Hit& hit, const float* dx, const float* dy, const float* dz, int step = 1) {
  unsigned mask = 0;
  for (int k = 0; k < width; ++k)
    mask |= static_cast<unsigned>(hit.Ng_x[k] * dx[k * step] + hit.Ng_y[k] * dy[k * step] + hit.Ng_z[k] * dz[k * step] > 0.0f) << k;
  return mask;
}

/// lanesFacingAlongOneByOne's mask, four lanes at a time where the processor has SSE2 (the same
/// products and sums in the same order; a compiler that fuses the scalar loop's multiply-adds may
/// differ where the dot product rounds to about zero, which only the filter sees). `step` 0 takes
/// d[0] for every lane.
template <int width, class Hit>
unsigned lanesFacingAlong(const Hit& hit, const float* dx, const float* dy, const float* dz, int step = 1) {
  unsigned mask = 0;
#if defined(__SSE2__)
  for (int k = 0; k < width; k += 4) {
    const auto d = [&](const float* x) { return step ? _mm_loadu_ps(x + k) : _mm_set1_ps(*x); };
    const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(hit.Ng_x + k), d(dx)), _mm_mul_ps(_mm_loadu_ps(hit.Ng_y + k), d(dy))),
                                  _mm_mul_ps(_mm_loadu_ps(hit.Ng_z + k), d(dz)));
    mask |= static_cast<unsigned>(_mm_movemask_ps(_mm_cmpgt_ps(dot, _mm_setzero_ps()))) << k;
  }
#else
  mask = lanesFacingAlongOneByOne<width>(hit, dx, dy, dz, step);
#endif
  return mask;
}

/// lanesFacingAlong for one direction `dir` (x, y, z) for every lane.
template <int width, class Hit>
unsigned lanesFacingAlong(const Hit& hit, const float* dir) {
  return lanesFacingAlong<width>(hit, dir, dir + 1, dir + 2, 0);
}

/// Whether lane k of `hit` faces along `dir` (x, y, z; lanesFacingAlong's test, one lane).
template <class Hit>
bool facesAlong(const Hit& hit, int k, const float* dir) {
  return hit.Ng_x[k] * dir[0] + hit.Ng_y[k] * dir[1] + hit.Ng_z[k] * dir[2] > 0.0f;
}

/// The valid flags of the 16 lanes (-1: cast, 0: not) from a mask of those cast (bit k: lane k):
/// four lanes at a time where the processor has SSE2.
inline void validFromMask(unsigned mask, int* valid) {
#if defined(__SSE2__)
  const __m128i m = _mm_set1_epi32(static_cast<int>(mask));
  for (int k = 0; k < 16; k += 4) {
    const __m128i bits = _mm_setr_epi32(1 << k, 2 << k, 4 << k, 8 << k);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(valid + k), _mm_cmpeq_epi32(_mm_and_si128(m, bits), bits));
  }
#else
  for (int k = 0; k < 16; ++k) valid[k] = -static_cast<int>((mask >> k) & 1u);
#endif
}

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
