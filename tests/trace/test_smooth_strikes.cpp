// The facet tally strikes a packet's pixels on one smooth triangle lane against lane
// (src/trace/smooth_strikes.h). Each lane must be what one pixel's strike gives, bit for bit:
// SmoothTriangle::strike (as RayScene::refine strikes a smooth triangle), the kernel normal, the
// kernel (interact) and the torque about the centre of mass. Whichever build of the lanes the
// processor runs (AVX2 or not), no product or sum may be fused or reordered.
#include <random>

#include "pixsrp/constants.h"
#include "pixsrp/trace/optics.h"
#include "lane_test_util.h"
#include "test_util.h"
#include "trace/embree_scene.h"
#include "trace/smooth_strikes.h"

namespace pixsrp::test {
namespace {

using detail::SmoothStrikeLanes;
using detail::SmoothStrikeSetup;
using detail::SmoothTriangle;

/// A triangle (a, b, c) with corner normals within about 40 deg of its own, some of them turned
/// past the grazing direction so that both kernel normals occur.
SmoothTriangle randomTriangle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-1.0, 1.0);
  const Vec3 a(x(rng), x(rng), x(rng)), b(x(rng), x(rng), x(rng)), c(x(rng), x(rng), x(rng));
  const Vec3 e1 = b - a, e2 = c - a, n = e1.cross(e2).normalized();
  // The dual basis of (e1, e2) in the plane: toCorner_i . e_j = delta_ij.
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), det = g11 * g22 - g12 * g12;
  SmoothTriangle t;
  t.plane = {n, n.dot(a)};
  t.barycentric = {a, (g22 * e1 - g12 * e2) / det, (g11 * e2 - g12 * e1) / det};
  for (Vec3& corner : t.cornerNormal) corner = (n + 0.8 * randomUnit(rng)).normalized();
  return t;
}

struct OnePixel {
  Vec3 point_B, force_N, torque_Nm, reflected_B, kernel_B;
};

/// One pixel struck the way PathTracer::strike does it.
OnePixel strikeOne(const SmoothStrikeSetup& s, const Optics& optics, const Vec3& origin_B) {
  const detail::SurfaceHit h = s.triangle->strike(origin_B, s.dir_B);
  Vec3 kernel = s.normalLit_B;
  if (h.smooth) {
    const Vec3 shading = s.front ? h.shadingNormal_B : Vec3(-h.shadingNormal_B);
    const double c = s.dir_B.dot(shading);
    if (c < 0.0 && (s.dir_B - 2.0 * c * shading).dot(s.normalLit_B) > 0.0) kernel = shading;
  }
  const Interaction out = interact(optics, kernel, s.dir_B, s.power_W);
  return {h.point_B, out.force_N, (h.point_B - s.centerOfMass_m).cross(out.force_N), out.reflectedDir.normalized(), kernel};
}

TEST(SmoothStrikes, EveryLaneIsOnePixelsStrikeBitForBit) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> x(-1.5, 1.5), unit(0.0, 1.0);
  int shaded = 0, own = 0, lanesChecked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const SmoothTriangle tri = randomTriangle(rng);
    const Vec3 dir = randomUnit(rng);
    const bool front = dir.dot(tri.plane.normal) < 0.0;
    Optics optics;
    optics.reflectivity = unit(rng);
    optics.specularity = unit(rng);
    const SmoothStrikeSetup setup{&tri, dir, front ? tri.plane.normal : Vec3(-tri.plane.normal), front, optics.specular(), optics.diffuse(),
                                  1367.0 * 1e-6 * (1.0 + unit(rng)), Vec3(x(rng), x(rng), x(rng)), trial % 3 != 0};
    const int n = 1 + trial % 16;
    SmoothStrikeLanes lanes;
    std::vector<Vec3> origins;
    for (int k = 0; k < n; ++k) {
      // Rays from 4 m back along dir through points about the triangle, some outside it (the
      // barycentric weights are then clamped).
      const Vec3 p = tri.barycentric.corner0 + 1.4 * (x(rng) * tri.barycentric.toCorner1.normalized() + x(rng) * tri.barycentric.toCorner2.normalized());
      origins.push_back(p - 4.0 * dir);
      lanes.originX_B[k] = origins.back().x(), lanes.originY_B[k] = origins.back().y(), lanes.originZ_B[k] = origins.back().z();
    }
    detail::strikeSmoothLanes(setup, n, lanes);
    EXPECT_EQ(lanes.reflectedPower_W, setup.power_W * optics.specular());
    for (int k = 0; k < n; ++k) {
      const OnePixel one = strikeOne(setup, optics, origins[static_cast<std::size_t>(k)]);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " lane " << k);
      EXPECT_EQ(Vec3(lanes.pointX_B[k], lanes.pointY_B[k], lanes.pointZ_B[k]), one.point_B);
      EXPECT_EQ(Vec3(lanes.forceX_N[k], lanes.forceY_N[k], lanes.forceZ_N[k]), one.force_N);
      EXPECT_EQ(Vec3(lanes.torqueX_Nm[k], lanes.torqueY_Nm[k], lanes.torqueZ_Nm[k]), one.torque_Nm);
      EXPECT_EQ(Vec3(lanes.kernelX_B[k], lanes.kernelY_B[k], lanes.kernelZ_B[k]), one.kernel_B);
      if (setup.reflects) {
        EXPECT_EQ(Vec3(lanes.reflectedX_B[k], lanes.reflectedY_B[k], lanes.reflectedZ_B[k]), one.reflected_B);
      }
      (one.kernel_B == setup.normalLit_B ? own : shaded) += 1;
      ++lanesChecked;
    }
  }
  // Both kernel normals were exercised.
  EXPECT_GT(shaded, lanesChecked / 10);
  EXPECT_GT(own, lanesChecked / 20);
}

}  // namespace
}  // namespace pixsrp::test
