// The facet tally refines and strikes a packet's primary hits on curved sides lane against lane
// (src/trace/curved_strikes.h). Each lane must be, bit for bit, what one pixel gets on its own:
// RayScene::refine's root and front normal (axial_quadric.h's arithmetic: QuadricLanes.* hold the
// lanes to it), the hit point origin + t dir, PathTracer::strike's lit face and that face's
// optics, the kernel (interact) and the torque about the centre of mass. Whichever build of the
// lanes the processor runs (AVX2 or not), no product or sum may be fused or reordered. The same
// holds for a secondary ray's hit, struck with its own direction and power, on a side or on a
// disc or ring.
#include <cmath>
#include <cstdint>
#include <random>

#include "geometry/shapes/axial_quadric.h"
#include "pixsrp/trace/optics.h"
#include "lane_test_util.h"
#include "test_util.h"
#include "trace/curved_strikes.h"

namespace pixsrp::test {
namespace {

using detail::AxialQuadric;
using detail::CurvedStrikeLanes;
using detail::CurvedStrikeSetup;

struct OnePixel {
  double t;
  Vec3 point_B, normalLit_B, force_N, torque_Nm, reflected_B;
  bool front;
};

/// One ray (along dir_B with power_W) that RayScene::refine placed at `point` (t along it), where the
/// surface's front normal is frontNormal_B, struck as PathTracer::strike strikes it.
OnePixel strikeRefined(const Vec3& dir_B, double power_W, const Vec3& centerOfMass_m, double t, const Vec3& point, const Vec3& frontNormal,
                       const Optics& front, const Optics& back) {
  const bool lit = dir_B.dot(frontNormal) < 0.0;
  const Vec3 normalLit = lit ? frontNormal : Vec3(-frontNormal);
  const Interaction out = interact(lit ? front : back, normalLit, dir_B, power_W);
  return {t, point, normalLit, out.force_N, (point - centerOfMass_m).cross(out.force_N), out.reflectedDir.normalized(), lit};
}

/// One ray (along dir_B with power_W) refined as RayScene::refine refines a side and struck as
/// PathTracer::strike strikes it.
OnePixel strikeOne(const Vec3& dir_B, double power_W, const Vec3& centerOfMass_m, const AxialQuadric& q, double frontSign, const Vec3& origin,
                   double hint, const Optics& front, const Optics& back) {
  const double t = detail::refineHit(q, origin, dir_B, hint);
  const Vec3 point = origin + t * dir_B;
  return strikeRefined(dir_B, power_W, centerOfMass_m, t, point, frontSign * detail::outwardNormal(q, point), front, back);
}

/// One pixel: the set-up's direction and power.
OnePixel strikeOne(const CurvedStrikeSetup& s, const AxialQuadric& q, double frontSign, const Vec3& origin, double hint, const Optics& front,
                   const Optics& back) {
  return strikeOne(s.dir_B, s.power_W, s.centerOfMass_m, q, frontSign, origin, hint, front, back);
}

/// Lane k of `lanes` is `one` to the bit, its reflected power `reflectedPower_W` (and, when the
/// reflections are set up, its reflected direction `one`'s).
void expectLaneIs(const CurvedStrikeLanes& lanes, int k, const OnePixel& one, double reflectedPower_W, bool reflects) {
  EXPECT_EQ(lanes.hits.t[k], one.t);
  EXPECT_EQ(lanes.point(k), one.point_B);
  EXPECT_EQ(lanes.front[k] != 0.0, one.front);
  EXPECT_EQ(lanes.kernel(k), one.normalLit_B);
  EXPECT_EQ(lanes.force(k), one.force_N);
  EXPECT_EQ(lanes.torque(k), one.torque_Nm);
  EXPECT_EQ(lanes.reflectedPower_W[k], reflectedPower_W);
  if (reflects) {
    EXPECT_EQ(lanes.reflected(k), one.reflected_B);
  }
}

/// The random draws of a trial: its set-up and each lane's float hint.
struct Draws {
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> x{-2.0, 2.0}, unit{0.0, 1.0}, noise{-1e-4, 1e-4};
  explicit Draws(std::uint64_t seed) : rng(seed) {}

  /// A random direction, pixel power and centre of mass; reflections set up in two trials of three.
  CurvedStrikeSetup setup(int trial) {
    const Vec3 dir = randomUnit(rng);
    return {dir, 1361.0 * 4e-6 * (1.0 + unit(rng)), Vec3(x(rng), x(rng), x(rng)), trial % 3 != 0};
  }
  /// Embree's float t for lane k's ray from `origin` along `dir` to side q: a root in float,
  /// nudged (or nowhere near one, a ray that missed by a hair).
  double floatHint(const AxialQuadric& q, const Vec3& origin, const Vec3& dir, int k) {
    const auto k2 = q.along(origin, dir);
    const detail::Roots roots = detail::solveQuadratic(k2.a, k2.b, k2.c);
    return roots.count > 0 ? static_cast<double>(static_cast<float>(roots.t[k % roots.count] * (1.0 + noise(rng)))) : 3.9;
  }
};

TEST(CurvedStrikes, EveryLaneIsOnePixelsStrikeBitForBit) {
  Draws draws(20261222);
  auto& [rng, x, unit, noise] = draws;
  int lanesChecked = 0, backLit = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const CurvedStrikeSetup setup = draws.setup(trial);
    const Vec3& dir = setup.dir_B;
    const int n = 1 + trial % 16;
    CurvedStrikeLanes lanes;
    struct Lane {
      AxialQuadric q;
      double sign, hint;
      Vec3 origin;
      Optics front, back;
    };
    std::vector<Lane> in;
    for (int k = 0; k < n; ++k) {
      Lane l;
      l.q = randomSide(rng, (trial + k) % 4);
      l.sign = k % 2 == 0 ? 1.0 : -1.0;
      l.origin = Vec3(x(rng), x(rng), x(rng)) - 4.0 * dir;
      l.front.reflectivity = unit(rng), l.front.specularity = k % 5 == 0 ? 0.0 : unit(rng);
      l.back.reflectivity = unit(rng), l.back.specularity = unit(rng);
      l.hint = draws.floatHint(l.q, l.origin, dir, k);
      lanes.hits.set(k, l.q, l.sign, l.origin, dir, l.hint);
      lanes.setOptics(k, l.front.specular(), l.front.diffuse(), l.back.specular(), l.back.diffuse());
      in.push_back(l);
    }
    detail::strikeCurvedLanes(setup, n, lanes);
    for (int k = 0; k < n; ++k) {
      const Lane& l = in[static_cast<std::size_t>(k)];
      const OnePixel one = strikeOne(setup, l.q, l.sign, l.origin, l.hint, l.front, l.back);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " lane " << k);
      expectLaneIs(lanes, k, one, setup.power_W * (one.front ? l.front : l.back).specular(), setup.reflects);
      backLit += one.front ? 0 : 1;
      ++lanesChecked;
    }
  }
  EXPECT_GT(lanesChecked, 4000);
  EXPECT_GT(backLit, lanesChecked / 4);  // both faces were lit
}

// A packet whose hits are all on one side is struck with the side, direction and optics given
// once (strikeCurvedSideLanes, the facet tally's whole packets): each lane the same bits as
// strikeCurvedLanes with them set in every lane.
TEST(CurvedStrikes, OneSideForEveryLaneIsEachLanesOwnBitForBit) {
  Draws draws(20261224);
  auto& [rng, x, unit, noise] = draws;
  int lanesChecked = 0, backLit = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const CurvedStrikeSetup setup = draws.setup(trial);
    const Vec3& dir = setup.dir_B;
    const int n = 1 + trial % 16;
    const AxialQuadric q = randomSide(rng, trial % 4);
    Optics front, back;
    front.reflectivity = unit(rng), front.specularity = trial % 5 == 0 ? 0.0 : unit(rng);
    back.reflectivity = unit(rng), back.specularity = unit(rng);
    const detail::CurvedSide side{&q, trial % 2 == 0 ? 1.0 : -1.0, front.specular(), front.diffuse(), back.specular(), back.diffuse()};
    CurvedStrikeLanes each, one;
    for (int k = 0; k < n; ++k) {
      const Vec3 origin = Vec3(x(rng), x(rng), x(rng)) - 4.0 * dir;
      const double hint = draws.floatHint(q, origin, dir, k);
      each.hits.set(k, q, side.frontSign, origin, dir, hint);
      each.setOptics(k, side.specularFront, side.diffuseFront, side.specularBack, side.diffuseBack);
      one.hits.setRay(k, origin, hint);
    }
    detail::strikeCurvedLanes(setup, n, each);
    detail::strikeCurvedSideLanes(setup, side, n, one);
    for (int k = 0; k < n; ++k) {
      SCOPED_TRACE(testing::Message() << "trial " << trial << " lane " << k);
      EXPECT_EQ(one.hits.t[k], each.hits.t[k]);
      EXPECT_EQ(one.hits.normal(k), each.hits.normal(k));
      EXPECT_EQ(one.point(k), each.point(k));
      EXPECT_EQ(one.front[k], each.front[k]);
      EXPECT_EQ(one.kernel(k), each.kernel(k));
      EXPECT_EQ(one.force(k), each.force(k));
      EXPECT_EQ(one.torque(k), each.torque(k));
      EXPECT_EQ(one.reflectedPower_W[k], each.reflectedPower_W[k]);
      if (setup.reflects) {
        EXPECT_EQ(one.reflected(k), each.reflected(k));
      }
      backLit += each.front[k] != 0.0 ? 0 : 1;
      ++lanesChecked;
    }
  }
  EXPECT_GT(lanesChecked, 3000);
  EXPECT_GT(backLit, lanesChecked / 4);  // both faces were lit
}

// The secondary rays' hits on curved sides are struck lane against lane too, each lane with its
// own side, ray and power (strikeCurvedRayLanes, PathTracer::follow): each the same bits as that
// ray refined and struck on its own, the reflection always set up.
TEST(CurvedStrikes, EachLanesOwnRayIsThatRaysStrikeBitForBit) {
  Draws draws(20261225);
  auto& [rng, x, unit, noise] = draws;
  int lanesChecked = 0, backLit = 0;
  for (int trial = 0; trial < 500; ++trial) {
    CurvedStrikeSetup setup = draws.setup(trial);  // (its direction and power not read)
    setup.dir_B = Vec3(std::nan(""), 0.0, 0.0), setup.power_W = std::nan("");
    const int n = 1 + trial % 16;
    CurvedStrikeLanes lanes;
    struct Lane {
      AxialQuadric q;
      double sign, hint, power_W;
      Vec3 origin, dir;
      Optics front, back;
    };
    std::vector<Lane> in;
    for (int k = 0; k < n; ++k) {
      Lane l;
      l.q = randomSide(rng, (trial + k) % 4);
      l.sign = k % 2 == 0 ? 1.0 : -1.0;
      l.dir = randomUnit(rng);
      // A reflected ray's power: a pixel's times one or two specular reflectances (0 never cast).
      l.power_W = 1361.0 * 4e-6 * (0.01 + unit(rng)) * (k % 3 == 0 ? unit(rng) : 1.0);
      l.origin = Vec3(x(rng), x(rng), x(rng)) - 4.0 * l.dir;
      l.front.reflectivity = unit(rng), l.front.specularity = k % 5 == 0 ? 0.0 : unit(rng);
      l.back.reflectivity = unit(rng), l.back.specularity = unit(rng);
      l.hint = draws.floatHint(l.q, l.origin, l.dir, k);
      lanes.hits.set(k, l.q, l.sign, l.origin, l.dir, l.hint);
      lanes.setOptics(k, l.front.specular(), l.front.diffuse(), l.back.specular(), l.back.diffuse());
      lanes.rayPower_W[k] = l.power_W;
      in.push_back(l);
    }
    detail::strikeCurvedRayLanes(setup, n, lanes);
    for (int k = 0; k < n; ++k) {
      const Lane& l = in[static_cast<std::size_t>(k)];
      const OnePixel one = strikeOne(l.dir, l.power_W, setup.centerOfMass_m, l.q, l.sign, l.origin, l.hint, l.front, l.back);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " lane " << k);
      expectLaneIs(lanes, k, one, l.power_W * (one.front ? l.front : l.back).specular(), true);
      backLit += one.front ? 0 : 1;
      ++lanesChecked;
    }
  }
  EXPECT_GT(lanesChecked, 4000);
  EXPECT_GT(backLit, lanesChecked / 4);  // both faces were lit
}

// The secondary rays' hits on a curved shape's discs and rings (strikeDiscRayLanes,
// PathTracer::follow): each lane the same bits as that ray refined on its disc's plane
// (refineHit, Embree's t where the ray runs in the plane) and struck on its own.
TEST(CurvedStrikes, EachDiscLaneIsThatRaysStrikeBitForBit) {
  Draws draws(20261224);
  auto& [rng, x, unit, noise] = draws;
  int lanesChecked = 0, backLit = 0, inPlane = 0;
  for (int trial = 0; trial < 500; ++trial) {
    CurvedStrikeSetup setup = draws.setup(trial);  // (its direction and power not read)
    setup.dir_B = Vec3(std::nan(""), 0.0, 0.0), setup.power_W = std::nan("");
    const int n = 1 + trial % 16;
    CurvedStrikeLanes lanes;
    detail::DiscRayLanes discs;
    struct Lane {
      Disc disc;
      double hint, power_W;
      Vec3 origin, dir;
      Optics front, back;
    };
    std::vector<Lane> in;
    for (int k = 0; k < n; ++k) {
      Lane l;
      l.disc.center_m = Vec3(x(rng), x(rng), x(rng));
      l.disc.radius_m = 0.5 + unit(rng);
      l.disc.innerRadius_m = k % 4 == 0 ? 0.2 : 0.0;
      // One lane in nine along the disc's own plane (no plane crossing: Embree's t is kept).
      l.disc.normal = k % 9 == 8 ? Vec3::UnitZ() : randomUnit(rng);
      l.dir = k % 9 == 8 ? Vec3(0.6, -0.8, 0.0) : randomUnit(rng);
      l.power_W = 1361.0 * 4e-6 * (0.01 + unit(rng)) * (k % 3 == 0 ? unit(rng) : 1.0);
      l.origin = l.disc.center_m + 0.3 * Vec3(x(rng), x(rng), x(rng)) - 4.0 * l.dir;
      l.front.reflectivity = unit(rng), l.front.specularity = k % 5 == 0 ? 0.0 : unit(rng);
      l.back.reflectivity = unit(rng), l.back.specularity = unit(rng);
      const double t = l.disc.normal.dot(l.disc.center_m - l.origin) / l.disc.normal.dot(l.dir);
      l.hint = std::isfinite(t) ? static_cast<double>(static_cast<float>(t * (1.0 + noise(rng)))) : 3.9;
      discs.set(k, l.disc, l.origin, l.dir, l.hint);
      lanes.setOptics(k, l.front.specular(), l.front.diffuse(), l.back.specular(), l.back.diffuse());
      lanes.rayPower_W[k] = l.power_W;
      in.push_back(l);
    }
    detail::strikeDiscRayLanes(setup, n, discs, lanes);
    for (int k = 0; k < n; ++k) {
      const Lane& l = in[static_cast<std::size_t>(k)];
      const double t = pixsrp::refineHit(l.disc, 0, l.origin, l.dir, l.hint);
      const OnePixel one = strikeRefined(l.dir, l.power_W, setup.centerOfMass_m, t, l.origin + t * l.dir, l.disc.normal, l.front, l.back);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " lane " << k);
      expectLaneIs(lanes, k, one, l.power_W * (one.front ? l.front : l.back).specular(), true);
      backLit += one.front ? 0 : 1;
      inPlane += l.dir.dot(l.disc.normal) == 0.0 ? 1 : 0;
      ++lanesChecked;
    }
  }
  EXPECT_GT(lanesChecked, 4000);
  EXPECT_GT(backLit, lanesChecked / 4);  // both faces were lit
  EXPECT_GT(inPlane, 100);               // and the rays along a plane kept Embree's t
}

}  // namespace
}  // namespace pixsrp::test
