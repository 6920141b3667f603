#include "trace/primary_lanes.h"

#include <algorithm>

#include "support/lane_clones.h"
#include "trace/primary_packet.h"

namespace pixsrp::detail {

// Each lane is PixelArray::center_m's arithmetic, component by component in the order Eigen
// evaluates it ((first + (i p) u) + (j p) v), less the scene's origin, rounded to float: the same
// bits as setLane(origin - sceneOrigin_B); the other fields are finishLanes'. The invalid lanes
// are disableLane's ray. Written as loops over the 16 lanes so that each instruction-set build
// computes them 2, 4 at a time (PrimaryLanes.TheFillIsTheLaneByLaneFillBitForBit holds the bits).
PIXSRP_LANE_CLONES
void fillPrimaryPacket(const PixelArray& pa, int pu, int pv, int u1, int v1, const Vec3& sceneOrigin_B, int* valid, RTCRayHit16& rh,
                       Vec3* origin) {
  const double p = pa.pitch_m;
  const double fx = pa.firstCenter_m.x(), fy = pa.firstCenter_m.y(), fz = pa.firstCenter_m.z();
  const double ux = pa.u.x(), uy = pa.u.y(), uz = pa.u.z();
  const double vx = pa.v.x(), vy = pa.v.y(), vz = pa.v.z();
  const double sx = sceneOrigin_B.x(), sy = sceneOrigin_B.y(), sz = sceneOrigin_B.z();
  const float dx = static_cast<float>(pa.dir.x()), dy = static_cast<float>(pa.dir.y()), dz = static_cast<float>(pa.dir.z());
  alignas(64) double ox[16], oy[16], oz[16];
  alignas(64) int live[16];
  for (int lane = 0; lane < 16; ++lane) {
    const int i = pu + lane % 4, j = pv + lane / 4;
    live[lane] = (i < u1) & (j < v1);
    const double a = static_cast<double>(std::min(i, u1 - 1)) * p, b = static_cast<double>(std::min(j, v1 - 1)) * p;
    ox[lane] = (fx + a * ux) + b * vx;
    oy[lane] = (fy + a * uy) + b * vy;
    oz[lane] = (fz + a * uz) + b * vz;
  }
  for (int lane = 0; lane < 16; ++lane) {
    const bool in = live[lane] != 0;
    valid[lane] = in ? -1 : 0;
    rh.ray.org_x[lane] = in ? static_cast<float>(ox[lane] - sx) : 0.0f;
    rh.ray.org_y[lane] = in ? static_cast<float>(oy[lane] - sy) : 0.0f;
    rh.ray.org_z[lane] = in ? static_cast<float>(oz[lane] - sz) : 0.0f;
    rh.ray.dir_x[lane] = in ? dx : 0.0f;
    rh.ray.dir_y[lane] = in ? dy : 0.0f;
    rh.ray.dir_z[lane] = in ? dz : 1.0f;
  }
  finishLanes(valid, rh);
  for (int lane = 0; lane < 16; ++lane) origin[lane] = Vec3(ox[lane], oy[lane], oz[lane]);
}

}  // namespace pixsrp::detail
