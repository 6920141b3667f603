// The tracer fills its 4 x 4-pixel packets lane against lane (src/trace/primary_lanes.h); the
// benches' plain loop fills them one lane after the other (primary_packet.h). Both must cast the
// same rays to the bit, and give the tracer the same pixel centres, whichever build of the lanes
// the processor runs (AVX2 or not): no product or sum fused or reordered. Where Embree has no
// 16-wide traversal the tracer fills and casts a packet as its two 8-wide halves
// (primary_cast.h): the same rays, and the same hits as the 16-wide cast.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "lane_test_util.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "test_util.h"
#include "trace/embree_scene.h"
#include "trace/primary_cast.h"
#include "trace/primary_lanes.h"
#include "trace/primary_packet.h"

namespace pixsrp::test {
namespace {

template <class T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// Calls check(trial, pa, pu, pv, sceneOrigin_B) on 400 random pixel arrays (random bounds, Sun,
/// pitch and size) and scene origins drawn from `seed`, at nine packets of each: a packet inside,
/// one on each far edge and one on the far corner (lanes beyond the array's u1 or v1). Stops at a
/// fatal failure; returns the packets checked.
template <class Check>
int forEachFillCase(std::uint64_t seed, Check&& check) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-3.0, 3.0), pitch(1e-4, 2e-2);
  std::uniform_int_distribution<int> count(1, 900);
  int packets = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 sun = randomUnit(rng);
    Bounds3 bounds;
    bounds.extend(Vec3(x(rng), x(rng), x(rng)));
    bounds.extend(Vec3(x(rng), x(rng), x(rng)));
    PixelArray pa = makePixelArray(bounds, sun, pitch(rng));
    pa.countU = count(rng), pa.countV = count(rng);
    const Vec3 sceneOrigin_B(x(rng), x(rng), x(rng));
    const int u1 = pa.countU, v1 = pa.countV;
    const int pus[] = {0, (u1 - 1) / 4 * 4, std::uniform_int_distribution<int>(0, u1 - 1)(rng)};
    const int pvs[] = {0, (v1 - 1) / 4 * 4, std::uniform_int_distribution<int>(0, v1 - 1)(rng)};
    for (int pu : pus)
      for (int pv : pvs) {
        check(trial, pa, pu, pv, sceneOrigin_B);
        if (testing::Test::HasFatalFailure()) return packets;
        ++packets;
      }
  }
  return packets;
}

TEST(PrimaryLanes, TheFillIsTheLaneByLaneFillBitForBit) {
  int invalidLanes = 0;
  const int packets = forEachFillCase(20261222, [&](int trial, const PixelArray& pa, int pu, int pv, const Vec3& sceneOrigin_B) {
    alignas(64) int validLanes[16], validOne[16];
    alignas(64) RTCRayHit16 lanes, one;
    std::memset(&lanes, 0x5a, sizeof(lanes));
    std::memset(&one, 0x5a, sizeof(one));
    Vec3 originLanes[16], originOne[16];
    detail::fillPrimaryPacket(pa, pu, pv, pa.countU, pa.countV, sceneOrigin_B, validLanes, lanes, originLanes);
    detail::fillPrimaryPacketLaneByLane(pa, pu, pv, pa.countU, pa.countV, sceneOrigin_B, validOne, one, originOne);
    for (int lane = 0; lane < 16; ++lane) {
      ASSERT_EQ(validLanes[lane], validOne[lane]) << "trial " << trial << " lane " << lane;
      invalidLanes += validOne[lane] == 0;
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(sameBits(originLanes[lane][k], originOne[lane][k])) << "trial " << trial << " lane " << lane;
    }
    ASSERT_TRUE(sameBits(lanes.ray, one.ray)) << "trial " << trial << " packet (" << pu << ", " << pv << ")";
    ASSERT_TRUE(sameBits(lanes.hit.geomID, one.hit.geomID));
    ASSERT_TRUE(sameBits(lanes.hit.instID[0], one.hit.instID[0]));
  });
  EXPECT_EQ(packets, 400 * 9);
  EXPECT_GT(invalidLanes, 1000);  // the edges were exercised
}

// Word `field` (the structures' fields in order, one 32-bit word a lane) of lane `lane` of a
// packet of `width` lanes.
template <int width, class RayHit>
std::uint32_t wordOf(const RayHit& rh, int field, int lane) {
  std::uint32_t w;
  std::memcpy(&w, reinterpret_cast<const unsigned char*>(&rh) + 4 * (width * field + lane), 4);
  return w;
}

TEST(PrimaryLanes, TheHalvesAreTheLaneByLaneFillBitForBit) {
  static_assert(sizeof(RTCRayHit16) == 20 * 16 * 4 && sizeof(RTCRayHit8) == 20 * 8 * 4);
  int invalidLanes = 0;
  const int packets = forEachFillCase(20261223, [&](int trial, const PixelArray& pa, int pu, int pv, const Vec3& sceneOrigin_B) {
    alignas(64) int validHalves[16], validOne[16];
    alignas(64) RTCRayHit8 halves[2];
    alignas(64) RTCRayHit16 one;
    std::memset(halves, 0x5a, sizeof(halves));
    std::memset(&one, 0x5a, sizeof(one));
    Vec3 originHalves[16], originOne[16];
    detail::fillPrimaryHalves(pa, pu, pv, pa.countU, pa.countV, sceneOrigin_B, validHalves, halves, originHalves);
    detail::fillPrimaryPacketLaneByLane(pa, pu, pv, pa.countU, pa.countV, sceneOrigin_B, validOne, one, originOne);
    for (int lane = 0; lane < 16; ++lane) {
      SCOPED_TRACE(testing::Message() << "trial " << trial << " packet (" << pu << ", " << pv << ") lane " << lane);
      ASSERT_EQ(validHalves[lane], validOne[lane]);
      invalidLanes += validOne[lane] == 0;
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(sameBits(originHalves[lane][k], originOne[lane][k]));
      // The ray's 12 fields, and the hit's geomID and instID (the fields Embree reads).
      for (int field : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 18, 19})
        ASSERT_EQ((wordOf<8>(halves[lane / 8], field, lane % 8)), (wordOf<16>(one, field, lane))) << "field " << field;
    }
  });
  EXPECT_EQ(packets, 400 * 9);
  EXPECT_GT(invalidLanes, 1000);
}

TEST(PrimaryLanes, TheHalvesCastFindsTheHitsOfTheWholePacketsCast) {
  // Meshes (the CAD model), curved parts in callbacks (the probe) and articulated wings as
  // instances (the box-wing), lit from many directions; every packet of a coarse array.
  std::mt19937_64 rng(23);
  int hits = 0, halvesSkipped = 0;
  for (const char* name : {"cad_orbiter.yaml", "probe_curved.yaml", "gnss_boxwing.yaml"}) {
    const Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/" + name);
    const detail::RayScene scene(craft, 1);
    for (int d = 0; d < 6; ++d) {
      const PixelArray pa = makePixelArray(craft.bounds(), randomUnit(rng), 0.02);
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      for (int pv = 0; pv < pa.countV; pv += 4)
        for (int pu = 0; pu < pa.countU; pu += 4) {
          alignas(64) int valid[16], validHalves[16];
          alignas(64) RTCRayHit16 whole, fromHalves;
          alignas(64) RTCRayHit8 halves[2];
          Vec3 origin[16];
          detail::fillPrimaryPacket(pa, pu, pv, pa.countU, pa.countV, scene.sceneOrigin_B(), valid, whole, origin);
          rtcIntersect16(valid, scene.top(), &context, &whole);
          detail::fillPrimaryHalves(pa, pu, pv, pa.countU, pa.countV, scene.sceneOrigin_B(), validHalves, halves, origin);
          detail::castHalves(validHalves, scene.top(), &context, halves, fromHalves);
          halvesSkipped += (validHalves[8] == 0);
          for (int lane = 0; lane < 16; ++lane) {
            if (!valid[lane]) continue;
            SCOPED_TRACE(testing::Message() << name << " direction " << d << " packet (" << pu << ", " << pv << ") lane " << lane);
            ASSERT_EQ(fromHalves.hit.geomID[lane], whole.hit.geomID[lane]);
            if (whole.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
            ++hits;
            ASSERT_TRUE(sameBits(fromHalves.ray.tfar[lane], whole.ray.tfar[lane]));
            ASSERT_EQ(fromHalves.hit.primID[lane], whole.hit.primID[lane]);
            ASSERT_EQ(fromHalves.hit.instID[0][lane], whole.hit.instID[0][lane]);
          }
        }
    }
  }
  EXPECT_GT(hits, 300000);
  EXPECT_GT(halvesSkipped, 100);  // a packet on the array's far edge with only its first half valid
}

// The tracer reads a primary packet's cast, hit and same-surface lanes off masks (PathTracer::
// scanPacket): the lanes compared four at a time must give the mask of one comparison a lane, and
// the masks' bit counts must be std::popcount's.
TEST(PacketMasks, LanesEqualIsTheComparisonLaneByLane) {
  std::mt19937_64 rng(41);
  // Values a packet's fields hold (valid flags 0 and -1, the invalid ID, small IDs), and any
  // others, some equal to the value looked for.
  const unsigned special[] = {0u, 0xFFFFFFFFu, 1u, 2u, 0x7FFFFFFFu, 0x80000000u};
  for (int trial = 0; trial < 20000; ++trial) {
    alignas(16) unsigned lanes[16];
    const unsigned value = trial % 2 ? special[rng() % 6] : static_cast<unsigned>(rng());
    for (unsigned& l : lanes) l = rng() % 3 == 0 ? value : (rng() % 2 ? special[rng() % 6] : static_cast<unsigned>(rng()));
    ASSERT_EQ(detail::lanesEqual(lanes, value), detail::lanesEqualOneByOne(lanes, value)) << "trial " << trial;
  }
  for (unsigned mask = 0; mask <= 0xFFFFu; ++mask) ASSERT_EQ(detail::popcount16(mask), std::popcount(mask)) << mask;
}

// The hits on a triangle's back as cast (lanesFacingAlong, the edge ties' filter: PathTracer::
// settleTies): four lanes at a time as one lane after the other, for 16- and 8-wide hits, each
// lane's own direction or one for all, away from a dot product within rounding of zero.
TEST(PacketMasks, FacingAlongIsTheTestLaneByLane) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<float> span(-2.0f, 2.0f);
  int along = 0, checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    RTCHit16 hit16;
    RTCHit8 hit8;
    alignas(16) float dx[16], dy[16], dz[16];
    const float one[3] = {span(rng), span(rng), span(rng)};
    for (int k = 0; k < 16; ++k) {
      hit16.Ng_x[k] = span(rng), hit16.Ng_y[k] = span(rng), hit16.Ng_z[k] = trial % 7 == 0 ? 0.0f : span(rng);
      if (k < 8) hit8.Ng_x[k] = hit16.Ng_x[k], hit8.Ng_y[k] = hit16.Ng_y[k], hit8.Ng_z[k] = hit16.Ng_z[k];
      dx[k] = span(rng), dy[k] = span(rng), dz[k] = span(rng);
    }
    const unsigned lanes = detail::lanesFacingAlong<16>(hit16, dx, dy, dz), alone = detail::lanesFacingAlongOneByOne<16>(hit16, dx, dy, dz);
    const unsigned lanes8 = detail::lanesFacingAlong<8>(hit8, dx, dy, dz);
    const unsigned forOne = detail::lanesFacingAlong<16>(hit16, one);
    for (int k = 0; k < 16; ++k) {
      const double each = static_cast<double>(hit16.Ng_x[k]) * dx[k] + static_cast<double>(hit16.Ng_y[k]) * dy[k] + static_cast<double>(hit16.Ng_z[k]) * dz[k];
      const double shared = static_cast<double>(hit16.Ng_x[k]) * one[0] + static_cast<double>(hit16.Ng_y[k]) * one[1] + static_cast<double>(hit16.Ng_z[k]) * one[2];
      if (std::abs(each) > 1e-5) {
        ++checked;
        along += each > 0.0;
        ASSERT_EQ((lanes >> k) & 1u, static_cast<unsigned>(each > 0.0)) << "trial " << trial << ", lane " << k;
        ASSERT_EQ((alone >> k) & 1u, static_cast<unsigned>(each > 0.0)) << "trial " << trial << ", lane " << k;
        if (k < 8) {
          ASSERT_EQ((lanes8 >> k) & 1u, static_cast<unsigned>(each > 0.0)) << "trial " << trial << ", lane " << k;
        }
      }
      if (std::abs(shared) > 1e-5) {
        ASSERT_EQ((forOne >> k) & 1u, static_cast<unsigned>(shared > 0.0)) << "trial " << trial << ", lane " << k;
        ASSERT_EQ(detail::facesAlong(hit16, k, one), shared > 0.0) << "trial " << trial << ", lane " << k;
      }
    }
    ASSERT_EQ(lanes8 >> 8, 0u);
  }
  EXPECT_GT(checked, 300000);
  EXPECT_GT(along, checked / 3);
}

// The secondary loop's valid flags (PathTracer::follow), written from a mask of its lanes, for
// every mask of 16 lanes.
TEST(PacketMasks, ValidFlagsAreTheMaskLaneByLane) {
  for (unsigned mask = 0; mask <= 0xFFFFu; ++mask) {
    alignas(16) int valid[16];
    detail::validFromMask(mask, valid);
    for (int k = 0; k < 16; ++k) ASSERT_EQ(valid[k], (mask >> k) & 1u ? -1 : 0) << "mask " << mask << ", lane " << k;
  }
}

}  // namespace
}  // namespace pixsrp::test
