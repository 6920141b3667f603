// The facet tally strikes a packet's pixels on one face of a curved side lane against lane
// (src/trace/curved_strikes.h). Each lane must be what PathTracer::strike gives one pixel whose
// hit RayScene refined, bit for bit: the lit face's normal, the kernel (interact) and the torque
// about the centre of mass. Whichever build of the lanes the processor runs (AVX2 or not), no
// product or sum may be fused or reordered.
#include <random>

#include "pixsrp/trace/optics.h"
#include "test_util.h"
#include "trace/curved_strikes.h"

namespace pixsrp::test {
namespace {

using detail::CurvedStrikeLanes;
using detail::CurvedStrikeSetup;

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

struct OnePixel {
  Vec3 force_N, torque_Nm, reflected_B, normalLit_B;
};

/// One pixel struck the way PathTracer::strike strikes a hit on a curved side.
OnePixel strikeOne(const CurvedStrikeSetup& s, const Optics& optics, const Vec3& point_B, const Vec3& frontNormal_B) {
  const bool front = s.dir_B.dot(frontNormal_B) < 0.0;
  const Vec3 normalLit = front ? frontNormal_B : Vec3(-frontNormal_B);
  const Interaction out = interact(optics, normalLit, s.dir_B, s.power_W);
  return {out.force_N, (point_B - s.centerOfMass_m).cross(out.force_N), out.reflectedDir.normalized(), normalLit};
}

TEST(CurvedStrikes, EveryLaneIsOnePixelsStrikeBitForBit) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> x(-2.0, 2.0), unit(0.0, 1.0);
  int lanesChecked = 0, grazing = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Vec3 dir = randomUnit(rng);
    const bool front = trial % 2 == 0;
    Optics optics;
    optics.reflectivity = unit(rng);
    optics.specularity = trial % 7 == 0 ? 0.0 : unit(rng);
    const CurvedStrikeSetup setup{dir, front, optics.specular(), optics.diffuse(), 1361.0 * 4e-6 * (1.0 + unit(rng)),
                                  Vec3(x(rng), x(rng), x(rng)), trial % 3 != 0};
    const int n = 1 + trial % 16;
    CurvedStrikeLanes lanes;
    std::vector<Vec3> points, normals;
    for (int k = 0; k < n; ++k) {
      // A front normal on the side of the face this entry is of; every fifth trial's lanes
      // nearly grazing (the cosine of incidence a few bits from zero).
      Vec3 normal = randomUnit(rng);
      if (trial % 5 == 0) normal = (normal - normal.dot(dir) * dir + 1e-15 * unit(rng) * (front ? -dir : dir)).normalized();
      if ((dir.dot(normal) < 0.0) != front) normal = -normal;
      if (std::abs(dir.dot(normal)) < 1e-12) ++grazing;
      points.push_back(Vec3(x(rng), x(rng), x(rng)));
      normals.push_back(normal);
      lanes.set(k, points.back(), normal);
    }
    detail::strikeCurvedLanes(setup, n, lanes);
    EXPECT_EQ(lanes.reflectedPower_W, setup.power_W * optics.specular());
    for (int k = 0; k < n; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      if ((dir.dot(normals[i]) < 0.0) != front) continue;  // (a grazing normal rounded to the other face)
      const OnePixel one = strikeOne(setup, optics, points[i], normals[i]);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " lane " << k);
      EXPECT_EQ(Vec3(lanes.pointX_B[k], lanes.pointY_B[k], lanes.pointZ_B[k]), points[i]);
      EXPECT_EQ(Vec3(lanes.forceX_N[k], lanes.forceY_N[k], lanes.forceZ_N[k]), one.force_N);
      EXPECT_EQ(Vec3(lanes.torqueX_Nm[k], lanes.torqueY_Nm[k], lanes.torqueZ_Nm[k]), one.torque_Nm);
      EXPECT_EQ(Vec3(lanes.kernelX_B[k], lanes.kernelY_B[k], lanes.kernelZ_B[k]), one.normalLit_B);
      if (setup.reflects) {
        EXPECT_EQ(Vec3(lanes.reflectedX_B[k], lanes.reflectedY_B[k], lanes.reflectedZ_B[k]), one.reflected_B);
      }
      ++lanesChecked;
    }
  }
  EXPECT_GT(lanesChecked, 4000);
  EXPECT_GT(grazing, 100);
}

}  // namespace
}  // namespace pixsrp::test
