// Embree's callbacks test the rays that reach a curved part lane against lane
// (src/geometry/shapes/part_hit_lanes.h): each lane must be what the scalar intersect() of
// axial_quadric.h or disc.cpp gives that ray (hit or miss, and the parameter to the bit), whichever
// build of the lanes the processor runs (AVX2 or not): no product or sum may be fused or reordered.
#include <cmath>
#include <cstring>
#include <random>

#include "geometry/shapes/axial_quadric.h"
#include "geometry/shapes/part_hit_lanes.h"
#include "lane_test_util.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

using detail::AxialQuadric;
using detail::PartRayLanes;

/// Up to 16 rays as Embree holds them: float origins (in a frame `shift` away) and directions.
struct FloatRays {
  float ox[16], oy[16], oz[16], dx[16], dy[16], dz[16], tMin[16], tMax[16];
  void set(int k, const Vec3& origin, const Vec3& shift, const Vec3& dir, float near, float far) {
    const Vec3 o = origin - shift;
    ox[k] = static_cast<float>(o.x()), oy[k] = static_cast<float>(o.y()), oz[k] = static_cast<float>(o.z());
    dx[k] = static_cast<float>(dir.x()), dy[k] = static_cast<float>(dir.y()), dz[k] = static_cast<float>(dir.z());
    tMin[k] = near, tMax[k] = far;
  }
  PartRayLanes lanes(const Vec3& shift) const {
    PartRayLanes L;
    L.originX = ox, L.originY = oy, L.originZ = oz, L.dirX = dx, L.dirY = dy, L.dirZ = dz, L.tMin = tMin, L.tMax = tMax;
    L.shift_B = shift;
    return L;
  }
  // The ray as the scalar callback saw it: the float ray in double, moved back by the shift.
  Vec3 origin(int k, const Vec3& shift) const { return Vec3(ox[k], oy[k], oz[k]) + shift; }
  Vec3 dir(int k) const { return Vec3(dx[k], dy[k], dz[k]); }
};

bool sameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

/// Checks lanes 0 .. n-1 against `scalar` (the ray's optional hit); counts hits and misses.
template <class Scalar>
void expectScalar(const FloatRays& rays, const PartRayLanes& L, const Vec3& shift, int n, Scalar&& scalar, int& hits, int& misses) {
  for (int k = 0; k < n; ++k) {
    const std::optional<double> t = scalar(rays.origin(k, shift), rays.dir(k), static_cast<double>(rays.tMin[k]), static_cast<double>(rays.tMax[k]));
    SCOPED_TRACE(testing::Message() << "lane " << k);
    ASSERT_EQ(L.hit(k), t.has_value());
    if (t) {
      EXPECT_TRUE(sameBits(L.t[k], *t)) << L.t[k] << " against " << *t;
      ++hits;
    } else {
      ++misses;
    }
  }
}

TEST(PartHitLanes, EveryLaneIsTheScalarIntersectionBitForBit) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> x(-2.0, 2.0), far(0.5, 8.0);
  int hits = 0, misses = 0, parallel = 0, parallelHits = 0, apex = 0, ranged = 0;
  for (int trial = 0; trial < 800; ++trial) {
    const int n = 1 + trial % 16;
    const AxialQuadric side = randomSide(rng, trial % 4);
    const Vec3 shift(x(rng), x(rng), x(rng));  // the scene's origin: the rays are float about it
    FloatRays rays;
    for (int k = 0; k < n; ++k) {
      // Aimed near the side's origin, so that many hit; a few run along a cylinder's axis (a = 0)
      // or through a cone's apex.
      Vec3 dir = randomUnit(rng);
      Vec3 origin = side.origin + 0.5 * Vec3(x(rng), x(rng), x(rng)) - 4.0 * dir;
      if (side.axis == Vec3::UnitZ() && k % 2 == 0) {
        dir = Vec3::UnitZ(), origin = side.origin + Vec3(0.1 * x(rng), 0.1 * x(rng), -3.0);
        ++parallel;
      }
      if (side.c2 > 0.0 && k % 3 == 0) {
        origin = side.origin + (-side.c1 / (2.0 * side.c2)) * side.axis - 3.0 * dir;
        ++apex;
      }
      const bool limited = k % 4 == 3;  // a nearer hit found already, or a ray started late
      ranged += limited ? 1 : 0;
      rays.set(k, origin, shift, dir, limited ? static_cast<float>(0.5 * far(rng)) : 0.0f,
               limited ? static_cast<float>(far(rng)) : INFINITY);
    }
    PartRayLanes L = rays.lanes(shift);
    detail::intersectSideLanes(side, n, L);
    const int before = hits;
    expectScalar(rays, L, shift, n, [&](const Vec3& o, const Vec3& d, double t0, double t1) { return detail::intersect(side, o, d, t0, t1); },
                 hits, misses);
    if (side.axis == Vec3::UnitZ()) parallelHits += hits - before;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
  EXPECT_GT(parallel, 20);
  EXPECT_GT(parallelHits, 5);
  EXPECT_GT(apex, 20);
  EXPECT_GT(ranged, 200);
}

TEST(PartHitLanes, EveryLaneIsTheScalarDiscIntersectionBitForBit) {
  std::mt19937_64 rng(22122026);
  std::uniform_real_distribution<double> x(-2.0, 2.0), size(0.2, 2.0), far(0.5, 8.0);
  int hits = 0, misses = 0, inPlane = 0, inHole = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 16;
    Disc disc;
    disc.center_m = Vec3(x(rng), x(rng), x(rng));
    disc.normal = trial % 5 == 0 ? Vec3::UnitX() : randomUnit(rng);
    disc.radius_m = size(rng);
    disc.innerRadius_m = trial % 2 == 0 ? 0.4 * disc.radius_m : 0.0;  // a ring, or a disc
    const Vec3 shift(x(rng), x(rng), x(rng));
    FloatRays rays;
    for (int k = 0; k < n; ++k) {
      Vec3 dir = randomUnit(rng);
      Vec3 origin = disc.center_m + disc.radius_m * Vec3(x(rng), x(rng), x(rng)) * 0.7 - 4.0 * dir;
      if (disc.normal == Vec3::UnitX() && k % 3 == 0) {  // in the disc's plane: the denominator is 0
        dir = Vec3(0.0, 0.6, 0.8), origin = disc.center_m + Vec3(0.0, -2.0, -2.0);
        ++inPlane;
      }
      if (disc.innerRadius_m > 0.0 && k % 3 == 1) {  // through the ring's hole
        origin = disc.center_m + 0.1 * disc.innerRadius_m * Vec3(x(rng), x(rng), x(rng)) - 4.0 * disc.normal;
        dir = disc.normal;
        ++inHole;
      }
      const bool limited = k % 4 == 3;
      rays.set(k, origin, shift, dir, limited ? static_cast<float>(0.5 * far(rng)) : 0.0f,
               limited ? static_cast<float>(far(rng)) : INFINITY);
    }
    PartRayLanes L = rays.lanes(shift);
    detail::intersectDiscLanes(disc, n, L);
    expectScalar(rays, L, shift, n, [&](const Vec3& o, const Vec3& d, double t0, double t1) { return intersect(disc, 0, o, d, t0, t1); }, hits,
                 misses);
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(misses, 1000);
  EXPECT_GT(inPlane, 20);
  EXPECT_GT(inHole, 50);
}

}  // namespace
}  // namespace pixsrp::test
