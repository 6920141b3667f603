#pragma once
// What the tests that check escape proofs by brute force share: a model's outlines, Sun
// directions spread over the sphere, and one ray cast in the tracer's own scene, against the true
// surfaces (a curved shape is Embree user geometry there, not its outline).
#include <embree3/rtcore.h>

#include <cmath>
#include <vector>

#include "pixsrp/geometry/spacecraft.h"
#include "trace/embree_scene.h"
#include "trace/outline.h"

namespace pixsrp::test {

/// The outlines of a spacecraft, at rest.
inline std::vector<detail::OutlineMesh> outlinesOf(const Spacecraft& craft) {
  std::vector<Optics> optics;
  for (const auto& m : craft.materials) optics.push_back(m.optics);
  std::vector<detail::OutlineMesh> outlines;
  for (const auto& c : craft.components) outlines.push_back(detail::outlineOf(c, optics));
  return outlines;
}

/// `count` Sun directions spread over the sphere (a Fibonacci lattice).
inline std::vector<Vec3> fibonacciSuns(int count) {
  std::vector<Vec3> out;
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count, r = std::sqrt(1.0 - z * z), phi = 2.39996322972865332 * i;
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return out;
}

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
