#include "trace/primary_lanes.h"

#include <algorithm>

#include "support/lane_clones.h"
#include "trace/primary_packet.h"

namespace pixsrp::detail {

namespace {

/// Each lane's pixel centre in B (ox, oy, oz) and whether it is inside the array (live).
struct PrimaryOrigins {
  alignas(64) double ox[16], oy[16], oz[16];
  alignas(64) int live[16];
};

PIXSRP_LANE_INLINE void primaryOrigins(const PixelArray& pa, int pu, int pv, int u1, int v1, PrimaryOrigins& o) {
  const double p = pa.pitch_m;
  const double fx = pa.firstCenter_m.x(), fy = pa.firstCenter_m.y(), fz = pa.firstCenter_m.z();
  const double ux = pa.u.x(), uy = pa.u.y(), uz = pa.u.z();
  const double vx = pa.v.x(), vy = pa.v.y(), vz = pa.v.z();
  for (int lane = 0; lane < 16; ++lane) {
    const int i = pu + lane % 4, j = pv + lane / 4;
    o.live[lane] = (i < u1) & (j < v1);
    const double a = static_cast<double>(std::min(i, u1 - 1)) * p, b = static_cast<double>(std::min(j, v1 - 1)) * p;
    o.ox[lane] = (fx + a * ux) + b * vx;
    o.oy[lane] = (fy + a * uy) + b * vy;
    o.oz[lane] = (fz + a * uz) + b * vz;
  }
}

/// Lanes first .. first + width - 1 of the packet as lanes 0 .. width - 1 of `rh` (an RTCRayHit16
/// or RTCRayHit8): the ray from each pixel centre, less the scene's origin, rounded to float, and
/// the other fields finishLanes' (primary_packet.h).
template <int width, class RayHit>
PIXSRP_LANE_INLINE void writeLanes(const PrimaryOrigins& o, int first, const PixelArray& pa, const Vec3& sceneOrigin_B, int* valid,
                                   RayHit& rh) {
  const double sx = sceneOrigin_B.x(), sy = sceneOrigin_B.y(), sz = sceneOrigin_B.z();
  const float dx = static_cast<float>(pa.dir.x()), dy = static_cast<float>(pa.dir.y()), dz = static_cast<float>(pa.dir.z());
  for (int k = 0; k < width; ++k) {
    const int lane = first + k;
    const bool in = o.live[lane] != 0;
    valid[lane] = in ? -1 : 0;
    rh.ray.org_x[k] = in ? static_cast<float>(o.ox[lane] - sx) : 0.0f;
    rh.ray.org_y[k] = in ? static_cast<float>(o.oy[lane] - sy) : 0.0f;
    rh.ray.org_z[k] = in ? static_cast<float>(o.oz[lane] - sz) : 0.0f;
    rh.ray.dir_x[k] = in ? dx : 0.0f;
    rh.ray.dir_y[k] = in ? dy : 0.0f;
    rh.ray.dir_z[k] = in ? dz : 1.0f;
  }
  finishLanes<width>(valid + first, first, rh);
}

PIXSRP_LANE_INLINE void writeOrigins(const PrimaryOrigins& o, Vec3* origin) {
  for (int lane = 0; lane < 16; ++lane) origin[lane] = Vec3(o.ox[lane], o.oy[lane], o.oz[lane]);
}

}  // namespace

// Each lane is PixelArray::center_m's arithmetic, component by component in the order Eigen
// evaluates it ((first + (i p) u) + (j p) v), less the scene's origin, rounded to float: the same
// bits as setLane(origin - sceneOrigin_B); the other fields are finishLanes'. The invalid lanes
// are disableLane's ray. Written as loops over the lanes so that each instruction-set build
// computes them 2, 4 at a time (PrimaryLanes.TheFillIsTheLaneByLaneFillBitForBit and
// ...TheHalvesAreTheLaneByLaneFillBitForBit hold the bits).
PIXSRP_LANE_CLONES
void fillPrimaryPacket(const PixelArray& pa, int pu, int pv, int u1, int v1, const Vec3& sceneOrigin_B, int* valid, RTCRayHit16& rh,
                       Vec3* origin) {
  PrimaryOrigins o;
  primaryOrigins(pa, pu, pv, u1, v1, o);
  writeLanes<16>(o, 0, pa, sceneOrigin_B, valid, rh);
  writeOrigins(o, origin);
}

PIXSRP_LANE_CLONES
void fillPrimaryHalves(const PixelArray& pa, int pu, int pv, int u1, int v1, const Vec3& sceneOrigin_B, int* valid, RTCRayHit8* halves,
                       Vec3* origin) {
  PrimaryOrigins o;
  primaryOrigins(pa, pu, pv, u1, v1, o);
  writeLanes<8>(o, 0, pa, sceneOrigin_B, valid, halves[0]);
  writeLanes<8>(o, 8, pa, sceneOrigin_B, valid, halves[1]);
  writeOrigins(o, origin);
}

}  // namespace pixsrp::detail
