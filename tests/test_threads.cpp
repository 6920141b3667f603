// Results do not depend on the thread count: partial sums are reduced in a fixed order.
#include "pixsrp/spacecraft_loader.h"
#include "pixsrp/srp_model.h"
#include "pixsrp/sun.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

/// The same direction with 1 and 2 threads; a hit cloud (which makes the array uniform) or not
/// (adaptive).
void expectIdentical(const std::string& modelFile, bool withHits) {
  const Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/" + modelFile);
  const SrpModel one{Spacecraft(craft), 1}, two{Spacecraft(craft), 2};
  for (const Vec3& sun : {sunFromEps(37.0), sunFromLatLon(-20.0, 135.0), Vec3(0.3, -0.8, 0.2).normalized()}) {
    TraceSettings s;
    s.pitch_m = 4e-3;
    s.recordHits = withHits;
    s.threads = 1;
    const SrpResult a = one.compute(sun, s);
    s.threads = 2;
    const SrpResult b = two.compute(sun, s);
    EXPECT_EQ(a.adaptive, !withHits);
    // Bit-identical is the requirement here, so exact comparison of doubles is intended.
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a.force_N[k], b.force_N[k]);
      EXPECT_EQ(a.torque_Nm[k], b.torque_Nm[k]);
    }
    EXPECT_EQ(a.hitsPerBounce, b.hitsPerBounce);
    EXPECT_EQ(a.rays, b.rays);
    ASSERT_EQ(a.hits.size(), b.hits.size());
    for (std::size_t i = 0; i < a.hits.size(); i += 997) EXPECT_EQ(a.hits[i].point_B, b.hits[i].point_B);
    for (std::size_t c = 0; c < a.components.size(); ++c) EXPECT_EQ(a.components[c].force_N, b.components[c].force_N);
  }
}

TEST(Threads, OneAndTwoThreadsAgreeToTheLastBit) { expectIdentical("gnss_boxwing.yaml", true); }

TEST(Threads, AdaptiveOneAndTwoThreadsAgreeToTheLastBit) {
  expectIdentical("gnss_boxwing.yaml", false);
  expectIdentical("probe_curved.yaml", false);
}

}  // namespace
}  // namespace pixsrp::test
