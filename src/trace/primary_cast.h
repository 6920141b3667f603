#pragma once
// The cast of the tracer's 4 x 4-pixel packets (internal) on a machine whose Embree traverses 8
// rays natively and not 16 (no AVX-512: RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED is 0). There
// Embree serves rtcIntersect16 by gathering the packet into 8-wide packets, casting those and
// scattering the hits back; the tracer fills the two 8-wide packets itself (fillPrimaryHalves:
// lanes 0-7 and 8-15, the very rays and the same packets) and casts them with rtcIntersect8,
// which skips that gather and scatter. The hits are the same: the tracer's outputs do not change
// (docs/speed.md, sixteenth release). The incoherent reflections and the adaptive array's
// sample packets are still cast whole: there the halves measured no faster.
#include <embree3/rtcore.h>

#include <cstring>

#include "trace/primary_lanes.h"
#include "trace/primary_packet.h"

namespace pixsrp::detail {

/// Casts halves[0] and halves[1] (valid: the packet's 16 flags, 8 a half), each as one
/// rtcIntersect8, a half without a valid lane not at all, and writes into `rh` what the tracer
/// reads of each lane's hit: tfar, primID, geomID and instID (geomID invalid in a half not cast).
inline void castHalves(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit8* halves, RTCRayHit16& rh) {
  for (int h = 0; h < 2; ++h) {
    const int* v = valid + 8 * h;
    if (!(v[0] | v[1] | v[2] | v[3] | v[4] | v[5] | v[6] | v[7])) {
      for (int k = 0; k < 8; ++k) rh.hit.geomID[8 * h + k] = RTC_INVALID_GEOMETRY_ID;
      continue;
    }
    rtcIntersect8(v, scene, context, &halves[h]);
    std::memcpy(rh.ray.tfar + 8 * h, halves[h].ray.tfar, sizeof halves[h].ray.tfar);
    std::memcpy(rh.hit.primID + 8 * h, halves[h].hit.primID, sizeof halves[h].hit.primID);
    std::memcpy(rh.hit.geomID + 8 * h, halves[h].hit.geomID, sizeof halves[h].hit.geomID);
    std::memcpy(rh.hit.instID[0] + 8 * h, halves[h].hit.instID[0], sizeof halves[h].hit.instID[0]);
  }
}

/// A packet of primary rays as cast: `rh`, and where it was cast as two 8-wide halves, those
/// (whose other fields, such as the geometry normals, castHalves does not copy).
struct PrimaryHits {
  alignas(64) RTCRayHit16 rh;
  alignas(64) RTCRayHit8 halves[2];
  bool inHalves = false;
};

/// Pixels (pu .. pu+3, pv .. pv+3) of `pa` filled lane against lane and cast in `scene` as the
/// tracer casts them: as two 8-wide halves where `halves` (RayScene::castsHalves), else as one
/// rtcIntersect16. `valid`, `origin` and the hits in `rh` as fillPrimaryPacket and castHalves leave them.
inline void fillAndCastPrimary(bool halves, RTCScene scene, RTCIntersectContext* context, const PixelArray& pa, int pu, int pv, int u1,
                               int v1, const Vec3& sceneOrigin_B, int* valid, PrimaryHits& hits, Vec3* origin) {
  hits.inHalves = halves;
  if (halves) {
    fillPrimaryHalves(pa, pu, pv, u1, v1, sceneOrigin_B, valid, hits.halves, origin);
    castHalves(valid, scene, context, hits.halves, hits.rh);
  } else {
    fillPrimaryPacket(pa, pu, pv, u1, v1, sceneOrigin_B, valid, hits.rh, origin);
    rtcIntersect16(valid, scene, context, &hits.rh);
  }
}

/// Whether lane k of a cast primary packet hit the back of its triangle as Embree sees it (its
/// geometry normal along `dir`, the packet's direction (x, y, z): facesAlong), read where it was cast.
inline bool facesAlong(const PrimaryHits& hits, int k, const float* dir) {
  return hits.inHalves ? facesAlong(hits.halves[k / 8].hit, k % 8, dir) : facesAlong(hits.rh.hit, k, dir);
}

/// facesAlong() of every lane, as a mask (bit k: lane k; lanes that hit nothing read what their
/// fields hold: the caller masks them).
inline unsigned lanesFacingAlong(const PrimaryHits& hits, const float* dir) {
  if (!hits.inHalves) return lanesFacingAlong<16>(hits.rh.hit, dir);
  return lanesFacingAlong<8>(hits.halves[0].hit, dir) | lanesFacingAlong<8>(hits.halves[1].hit, dir) << 8;
}

}  // namespace pixsrp::detail
