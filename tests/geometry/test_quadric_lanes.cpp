// The sides of curved primitives are refined lane against lane (src/geometry/shapes/quadric_lanes.h):
// each lane must be what the scalar arithmetic of axial_quadric.h gives (nearestRoot through
// refineHit, then outwardNormal), bit for bit, whichever build of the lanes the processor runs
// (AVX2 or not): no product or sum may be fused or reordered. And RayScene::refineAll, which
// refines a packet's hits with them, must give what refine() gives each hit.
#include <embree3/rtcore.h>

#include <cstdlib>
#include <random>

#include "geometry/shapes/axial_quadric.h"
#include "geometry/shapes/quadric_lanes.h"
#include "pixsrp/geometry/articulation.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "lane_test_util.h"
#include "test_util.h"
#include "trace/embree_scene.h"

namespace pixsrp::test {
namespace {

using detail::AxialQuadric;
using detail::QuadricHitLanes;

TEST(QuadricLanes, EveryLaneIsTheScalarRefinementBitForBit) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> x(-2.0, 2.0), noise(-1e-4, 1e-4);
  int lanesChecked = 0, parallel = 0, apex = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 16;
    QuadricHitLanes lanes;
    std::vector<AxialQuadric> sides;
    std::vector<Vec3> origins, dirs;
    std::vector<double> signs, hints;
    for (int k = 0; k < n; ++k) {
      const AxialQuadric q = randomSide(rng, (trial + k) % 4);
      Vec3 dir = randomUnit(rng), origin = Vec3(x(rng), x(rng), x(rng)) - 4.0 * dir;
      if (q.axis == Vec3::UnitZ() && k % 2 == 0) {  // along a cylinder's axis: a = 0
        dir = Vec3::UnitZ(), origin = q.origin + Vec3(0.1, -0.2, -3.0);
        ++parallel;
      }
      if (q.c2 > 0.0 && k % 3 == 0) {  // through a cone's apex, where the gradient vanishes
        const Vec3 tip = q.origin + (-q.c1 / (2.0 * q.c2)) * q.axis;
        origin = tip - 3.0 * dir;
        ++apex;
      }
      // Embree's float t: a root in float, nudged (or nowhere near one, a ray that missed by a hair).
      const auto k2 = q.along(origin, dir);
      const detail::Roots roots = detail::solveQuadratic(k2.a, k2.b, k2.c);
      const double hint = roots.count > 0 ? static_cast<double>(static_cast<float>(roots.t[k % roots.count] * (1.0 + noise(rng)))) : 3.9;
      const double sign = k % 2 == 0 ? 1.0 : -1.0;
      lanes.set(k, q, sign, origin, dir, hint);
      sides.push_back(q), origins.push_back(origin), dirs.push_back(dir), signs.push_back(sign), hints.push_back(hint);
    }
    detail::refineQuadricLanes(n, lanes);
    for (int k = 0; k < n; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      const double t = detail::refineHit(sides[i], origins[i], dirs[i], hints[i]);
      const Vec3 normal = signs[i] * detail::outwardNormal(sides[i], origins[i] + t * dirs[i]);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " lane " << k);
      EXPECT_EQ(lanes.t[k], t);
      EXPECT_EQ(lanes.normal(k), normal);
      ++lanesChecked;
    }
  }
  EXPECT_EQ(lanesChecked, 25 * 136);  // 25 rounds of 1 + 2 + ... + 16 lanes
  EXPECT_GT(parallel, 10);
  EXPECT_GT(apex, 10);
}

/// One ray from `origin` along `dir` (in B) cast into `scene` with rtcIntersect1.
RTCRayHit castOne(const detail::RayScene& scene, const Vec3& origin, const Vec3& dir) {
  RTCRayHit rh{};
  const Vec3 o = origin - scene.sceneOrigin_B();
  rh.ray.org_x = static_cast<float>(o.x()), rh.ray.org_y = static_cast<float>(o.y()), rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(dir.x()), rh.ray.dir_y = static_cast<float>(dir.y()), rh.ray.dir_z = static_cast<float>(dir.z());
  rh.ray.tnear = 0.0f, rh.ray.tfar = INFINITY, rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(scene.top(), &context, &rh);
  return rh;
}

/// The bundled curved probe with a flat plate added as its last component (a square of 0.8 m
/// centred at (0, -2, 0) facing `normal`, the bus's materials).
Spacecraft probeWithPlate(const Vec3& normal) {
  Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/probe_curved.yaml");
  craft.components.push_back(craft.components.front());
  craft.components.back().name = "plate";
  craft.components.back().kind = "polygon";
  craft.components.back().shape = squarePlate(Vec3(0.0, -2.0, 0.0), normal, 0.8);
  return craft;
}

TEST(QuadricLanes, RefineAllIsRefineOfEachHit) {
  // The probe's curved parts and a flat plate, hit by rays from every side; 16 hits at a time.
  const Spacecraft craft = probeWithPlate(Vec3::UnitY());
  const detail::RayScene scene(craft, 1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-1.6, 1.6);
  std::vector<detail::RayScene::HitQuery> queries;
  int curved = 0;
  for (int ray = 0; ray < 4000 && queries.size() < 16 * 40; ++ray) {
    const Vec3 dir = randomUnit(rng), aim(x(rng), 1.5 * x(rng), x(rng)), origin = aim - 6.0 * dir;
    const RTCRayHit rh = castOne(scene, origin, dir);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    queries.push_back({RTC_INVALID_GEOMETRY_ID, rh.hit.geomID, rh.hit.primID, static_cast<double>(rh.ray.tfar), origin, dir});
    curved += rh.hit.geomID + 1 < craft.components.size() ? 1 : 0;
  }
  ASSERT_EQ(queries.size(), 16u * 40u);
  EXPECT_GT(curved, 400);
  EXPECT_LT(curved, 16 * 40);  // the plate too
  for (std::size_t first = 0; first < queries.size(); first += 16) {
    const int n = 1 + static_cast<int>(first / 16) % 16;
    detail::SurfaceHit all[16];
    scene.refineAll(&queries[first], n, all);
    for (int k = 0; k < n; ++k) {
      const auto& q = queries[first + static_cast<std::size_t>(k)];
      const detail::SurfaceHit one = scene.refine(q.instID, q.geomID, q.primID, q.tHint, q.origin_B, q.dir_B);
      SCOPED_TRACE(testing::Message() << "hit " << first + static_cast<std::size_t>(k));
      EXPECT_EQ(all[k].t, one.t);
      EXPECT_EQ(all[k].point_B, one.point_B);
      EXPECT_EQ(all[k].frontNormal_B, one.frontNormal_B);
      EXPECT_EQ(all[k].shadingNormal_B, one.shadingNormal_B);
      EXPECT_EQ(all[k].smooth, one.smooth);
    }
  }
}

// A flat entry of the tally refines its pixels' hits with a FlatRefinement set up once for the
// surface and the array's direction (PathTracer::tallyLane): every point must be refine()'s, bit
// for bit, on the probe's discs (the caps of its bus) and on a triangle of a plate fixed to the
// body, and on the box-wing's sun-tracking arrays (an articulation: the ray taken into its
// group's frame first).
struct FlatCounts {
  int discs = 0, triangles = 0, inGroup = 0;
};
FlatCounts checkFlatRefinement(const Spacecraft& craft, std::uint64_t seed, double reach_m) {
  detail::RayScene scene(craft, 1);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-reach_m, reach_m);
  FlatCounts counts;
  for (int direction = 0; direction < 40; ++direction) {
    const Vec3 dir = randomUnit(rng);
    scene.setPose(poseFor(craft, -dir));
    for (int ray = 0; ray < 400; ++ray) {
      const Vec3 aim(x(rng), x(rng), x(rng)), origin = aim - 3.0 * reach_m * dir;
      const RTCRayHit rh = castOne(scene, origin, dir);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      const unsigned instID = scene.hitInstance(rh.hit.instID[0], rh.hit.geomID);
      const detail::RayScene::FlatRefinement flat = scene.flatRefinement(instID, rh.hit.geomID, rh.hit.primID, dir);
      if (flat.form == detail::RayScene::FlatRefinement::Form::None) continue;  // a curved side
      (flat.form == detail::RayScene::FlatRefinement::Form::Disc ? counts.discs : counts.triangles) += 1;
      counts.inGroup += flat.inGroup ? 1 : 0;
      const double tHint = static_cast<double>(rh.ray.tfar);
      const detail::SurfaceHit one = scene.refine(instID, rh.hit.geomID, rh.hit.primID, tHint, origin, dir);
      EXPECT_EQ(flat.point_B(origin, dir, tHint), one.point_B) << "direction " << direction << " ray " << ray;
    }
  }
  return counts;
}

TEST(QuadricLanes, FlatRefinementIsRefineOfEachHit) {
  const FlatCounts onProbe = checkFlatRefinement(probeWithPlate(Vec3(0.3, 1.0, -0.2).normalized()), 11, 1.6);
  EXPECT_GT(onProbe.discs, 200);
  EXPECT_GT(onProbe.triangles, 200);
  const FlatCounts onBoxWing = checkFlatRefinement(loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"), 12, 4.0);
  EXPECT_GT(onBoxWing.triangles, 1000);
  EXPECT_GT(onBoxWing.inGroup, 500);  // the arrays'
  EXPECT_LT(onBoxWing.inGroup, onBoxWing.triangles);  // and the bus's
}

TEST(LaneClones, TheEmulatedMachineHasNoAVX2) {
  // ctest's portable.without_avx2 runs the lane tests under qemu-x86_64 emulating a CPU without
  // AVX2 (tests/run_without_avx2.sh), with PIXSRP_EXPECT_NO_AVX2 set: there the loader must pick
  // the lane functions' baseline builds, which it does by this same CPU query.
  if (!std::getenv("PIXSRP_EXPECT_NO_AVX2")) GTEST_SKIP() << "only under run_without_avx2.sh";
  __builtin_cpu_init();
  EXPECT_FALSE(__builtin_cpu_supports("avx2"));
}

}  // namespace
}  // namespace pixsrp::test
