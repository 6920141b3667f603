// Results do not depend on the thread count (partial sums are reduced in a fixed order), nor on
// how many threads call one model at once.
#include <barrier>
#include <cmath>
#include <thread>
#include <vector>

#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/trace/srp_model.h"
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
    TraceExecution run;
    run.recordHits = withHits;
    run.threads = 1;
    const SrpResult a = one.compute(sun, s, run);
    run.threads = 2;
    const SrpResult b = two.compute(sun, s, run);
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

namespace pixsrp::test {
namespace {

/// compute() is reentrant: 4 threads, each tracing 50 directions on one shared SrpModel (the
/// first at once, so that calls overlap), give the results of serial calls, bit for bit.
TEST(Threads, ConcurrentCallsOnOneModelGiveTheSerialResults) {
  const SrpModel model(loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"), 1);
  constexpr int kThreads = 4, kPerThread = 50;
  std::vector<Vec3> suns;
  for (int k = 0; k < kThreads * kPerThread; ++k)
    suns.push_back(sunFromLatLon(-80.0 + 160.0 * ((k * 37) % 200) / 199.0, -180.0 + 1.8 * k));
  TraceSettings s;
  s.pitch_m = 0.05;
  TraceExecution one;
  one.threads = 1;
  std::vector<SrpResult> serial;
  for (const Vec3& sun : suns) serial.push_back(model.compute(sun, s, one));

  std::vector<SrpResult> concurrent(suns.size());
  std::barrier start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      for (int k = 0; k < kPerThread; ++k) {
        const std::size_t i = static_cast<std::size_t>(t * kPerThread + k);
        concurrent[i] = model.compute(suns[i], s, one);
      }
    });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < suns.size(); ++i) {
    // Bit-identical is the requirement, so exact comparison of doubles is intended.
    EXPECT_EQ(concurrent[i].force_N, serial[i].force_N) << "direction " << i;
    EXPECT_EQ(concurrent[i].torque_Nm, serial[i].torque_Nm) << "direction " << i;
    EXPECT_EQ(concurrent[i].rays, serial[i].rays) << "direction " << i;
    EXPECT_EQ(concurrent[i].hitsPerBounce, serial[i].hitsPerBounce) << "direction " << i;
  }
  EXPECT_GE(model.sceneCount(), 2u);                         // the calls did overlap
  EXPECT_LE(model.sceneCount(), static_cast<std::size_t>(kThreads));  // one scene per caller at most
}

/// A bad Sun vector is refused without posing a scene; the model still works after.
TEST(Threads, BadSunIsRefusedAndTheModelStillWorks) {
  const SrpModel model(loadSpacecraft(std::string(PIXSRP_MODELS) + "/minisat_box.yaml"), 1);
  TraceSettings s;
  s.pitch_m = 0.05;
  for (const Vec3& bad : {Vec3(NAN, 0, 0), Vec3(0, 0, 0), Vec3(INFINITY, 0, 0), Vec3(2, 0, 0)})
    EXPECT_THROW(model.compute(bad, s), std::invalid_argument);
  EXPECT_THROW(model.compute(Vec3::UnitX(), Vec3(NAN, 0, 0), s), std::invalid_argument);
  EXPECT_GT(model.compute(Vec3::UnitX(), s).force_N.norm(), 0.0);
}

}  // namespace
}  // namespace pixsrp::test
