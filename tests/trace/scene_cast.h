#pragma once
// One ray cast in the tracer's own scene, for the tests that check escape proofs by brute force
// against the true surfaces (a curved shape is Embree user geometry there, not its outline).
#include <embree3/rtcore.h>

#include <cmath>

#include "trace/embree_scene.h"

namespace pixsrp::test {

/// Whether the ray from origin_B along dir_B strikes anything of `scene` (beyond tnear 0).
inline bool strikesScene(const detail::RayScene& scene, const Vec3& origin_B, const Vec3& dir_B) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  const Vec3 o = origin_B - scene.sceneOrigin_B();
  rh.ray.org_x = static_cast<float>(o.x()), rh.ray.org_y = static_cast<float>(o.y()), rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(dir_B.x()), rh.ray.dir_y = static_cast<float>(dir_B.y()), rh.ray.dir_z = static_cast<float>(dir_B.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = INFINITY;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene.top(), &context, &rh);
  return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

}  // namespace pixsrp::test
