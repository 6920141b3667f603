// The tracer fills its 4 x 4-pixel packets lane against lane (src/trace/primary_lanes.h); the
// benches' plain loop fills them one lane after the other (primary_packet.h). Both must cast the
// same rays to the bit, and give the tracer the same pixel centres, whichever build of the lanes
// the processor runs (AVX2 or not): no product or sum fused or reordered.
#include <cstring>
#include <random>

#include "lane_test_util.h"
#include "test_util.h"
#include "trace/primary_lanes.h"
#include "trace/primary_packet.h"

namespace pixsrp::test {
namespace {

template <class T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

TEST(PrimaryLanes, TheFillIsTheLaneByLaneFillBitForBit) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> x(-3.0, 3.0), pitch(1e-4, 2e-2);
  std::uniform_int_distribution<int> count(1, 900);
  int packets = 0, invalidLanes = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 sun = randomUnit(rng);
    Bounds3 bounds;
    bounds.extend(Vec3(x(rng), x(rng), x(rng)));
    bounds.extend(Vec3(x(rng), x(rng), x(rng)));
    PixelArray pa = makePixelArray(bounds, sun, pitch(rng));
    pa.countU = count(rng), pa.countV = count(rng);
    const Vec3 sceneOrigin_B(x(rng), x(rng), x(rng));
    // A packet inside, one on each far edge and one on the far corner (lanes beyond u1 or v1).
    const int u1 = pa.countU, v1 = pa.countV;
    const int pus[] = {0, (u1 - 1) / 4 * 4, std::uniform_int_distribution<int>(0, u1 - 1)(rng)};
    const int pvs[] = {0, (v1 - 1) / 4 * 4, std::uniform_int_distribution<int>(0, v1 - 1)(rng)};
    for (int pu : pus)
      for (int pv : pvs) {
        alignas(64) int validLanes[16], validOne[16];
        alignas(64) RTCRayHit16 lanes, one;
        std::memset(&lanes, 0x5a, sizeof(lanes));
        std::memset(&one, 0x5a, sizeof(one));
        Vec3 originLanes[16], originOne[16];
        detail::fillPrimaryPacket(pa, pu, pv, u1, v1, sceneOrigin_B, validLanes, lanes, originLanes);
        detail::fillPrimaryPacketLaneByLane(pa, pu, pv, u1, v1, sceneOrigin_B, validOne, one, originOne);
        for (int lane = 0; lane < 16; ++lane) {
          ASSERT_EQ(validLanes[lane], validOne[lane]) << "trial " << trial << " lane " << lane;
          invalidLanes += validOne[lane] == 0;
          for (int k = 0; k < 3; ++k) ASSERT_TRUE(sameBits(originLanes[lane][k], originOne[lane][k])) << "trial " << trial << " lane " << lane;
        }
        ASSERT_TRUE(sameBits(lanes.ray, one.ray)) << "trial " << trial << " packet (" << pu << ", " << pv << ")";
        ASSERT_TRUE(sameBits(lanes.hit.geomID, one.hit.geomID));
        ASSERT_TRUE(sameBits(lanes.hit.instID[0], one.hit.instID[0]));
        ++packets;
      }
  }
  EXPECT_EQ(packets, 400 * 9);
  EXPECT_GT(invalidLanes, 1000);  // the edges were exercised
}

}  // namespace
}  // namespace pixsrp::test
