// Diffuse secondaries against Hottel's view factor of two perpendicular rectangles sharing an
// edge, and their Monte Carlo error against 1/sqrt(K).
//
// Plate A (W x L, in z = 0, x in [0, W], front +z) is white and Lambertian (nu = 1, mu = 0) and
// lit head-on; plate B (H x L, in x = 0, z in [0, H], front +x) is black and edge-on to the Sun,
// so the only light it gets is A's diffuse light: its incident power over A's diffusely
// reflected power estimates F_AB. With w = W / L and h = H / L (Hottel; Howell's catalogue, C-14):
//   F_AB = 1/(pi w) [ w atan(1/w) + h atan(1/h) - sqrt(h^2 + w^2) atan(1/sqrt(h^2 + w^2))
//          + 1/4 ln{ (1 + w^2)(1 + h^2)/(1 + w^2 + h^2)
//                    [w^2 (1 + w^2 + h^2)/((1 + w^2)(w^2 + h^2))]^(w^2)
//                    [h^2 (1 + h^2 + w^2)/((1 + h^2)(h^2 + w^2))]^(h^2) } ].
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

double hottelPerpendicular(double W, double H, double L) {
  const double w = W / L, h = H / L, w2 = w * w, h2 = h * h, r = std::sqrt(w2 + h2);
  const double logTerm = std::log((1 + w2) * (1 + h2) / (1 + w2 + h2)) +
                         w2 * std::log(w2 * (1 + w2 + h2) / ((1 + w2) * (w2 + h2))) +
                         h2 * std::log(h2 * (1 + h2 + w2) / ((1 + h2) * (h2 + w2)));
  return (w * std::atan(1 / w) + h * std::atan(1 / h) - r * std::atan(1 / r) + 0.25 * logTerm) / (std::numbers::pi * w);
}

TEST(Diffuse, HottelFormulaKnownValue) {
  EXPECT_NEAR(hottelPerpendicular(1, 1, 1), 0.2000438, 1e-7);  // two faces of a cube
}

struct PlatePair {
  double W = 1.0, H = 0.6, L = 0.8;
  Spacecraft craft() const {
    TriangleMesh a, b;
    a.vertices_m = {{0, 0, 0}, {W, 0, 0}, {W, L, 0}, {0, L, 0}};
    a.triangles = {{0, 1, 2}, {0, 2, 3}};
    b.vertices_m = {{0, 0, 0}, {0, L, 0}, {0, L, H}, {0, 0, H}};
    b.triangles = {{0, 1, 2}, {0, 2, 3}};
    return craftOf({a, b}, {Optics{1.0, 0.0}, Optics{0.0, 0.0}}, {{0, 0}, {1, 1}});
  }
};

double viewFactorEstimate(const SrpModel& model, int rays, std::uint64_t seed, double pitch_m) {
  TraceSettings s;
  s.pitch_m = pitch_m;
  s.bounces = 1;
  s.diffuseRays = rays;
  s.seed = seed;
  const SrpResult r = model.compute(Vec3::UnitZ(), s);
  EXPECT_EQ(r.components[1].hits, r.hitsPerBounce[1]) << "plate B is edge-on and must see only diffuse light";
  return r.components[1].incidentPower_W / r.components[0].incidentPower_W;  // A reflects all of it diffusely
}

TEST(Diffuse, PlateToPlateMatchesHottelAndErrorFallsAsOneOverRootK) {
  const PlatePair pair;
  const double want = hottelPerpendicular(pair.W, pair.H, pair.L);
  const SrpModel model(pair.craft());
  const double pitch = 1e-2;
  const std::size_t pixelsOnA = static_cast<std::size_t>(pair.W * pair.L / (pitch * pitch));
  constexpr int kSeeds = 16;
  std::vector<double> logK, logRms;
  for (int K : {1, 4, 16, 64}) {
    double sumSq = 0.0;
    // Binomial standard error of one estimate: F (1 - F) / (pixels x K).
    const double sigma = std::sqrt(want * (1 - want) / (static_cast<double>(pixelsOnA) * K));
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const double e = viewFactorEstimate(model, K, static_cast<std::uint64_t>(seed), pitch) - want;
      EXPECT_LT(std::abs(e), 4.5 * sigma) << "K " << K << " seed " << seed;
      sumSq += e * e;
    }
    const double rms = std::sqrt(sumSq / kSeeds);
    std::printf("[ diffuse  ] K %3d: rms error %.3e, binomial sigma %.3e\n", K, rms, sigma);
    logK.push_back(std::log(K));
    logRms.push_back(std::log(rms));
  }
  // Least-squares slope of log(rms) against log(K): -1/2 for a Monte Carlo error.
  const double n = static_cast<double>(logK.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < logK.size(); ++i) mx += logK[i] / n, my += logRms[i] / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < logK.size(); ++i) sxy += (logK[i] - mx) * (logRms[i] - my), sxx += (logK[i] - mx) * (logK[i] - mx);
  const double slope = sxy / sxx;
  std::printf("[ diffuse  ] slope of log rms error against log K: %.3f\n", slope);
  EXPECT_GT(slope, -0.7);
  EXPECT_LT(slope, -0.3);
}

TEST(Diffuse, ManyRaysConvergeOnHottel) {
  const PlatePair pair;
  const SrpModel model(pair.craft());
  const double want = hottelPerpendicular(pair.W, pair.H, pair.L);
  const double got = viewFactorEstimate(model, 256, 7, 5e-3);
  const double sigma = std::sqrt(want * (1 - want) / (pair.W * pair.L / 25e-6 * 256));
  std::printf("[ diffuse  ] K 256 at 5 mm: F %.6f, Hottel %.6f, sigma %.1e\n", got, want, sigma);
  EXPECT_LT(std::abs(got - want), 4.5 * sigma);
}

TEST(Diffuse, SameSeedSameResultAnyThreadCount) {
  const PlatePair pair;
  const SrpModel model(pair.craft());
  TraceSettings s;
  s.pitch_m = 1e-2;
  s.diffuseRays = 8;
  s.bounces = 3;
  TraceExecution run;
  run.threads = 1;
  const SrpResult one = model.compute(Vec3(0.3, 0.2, 1.0).normalized(), s, run);
  run.threads = 2;
  const SrpResult two = model.compute(Vec3(0.3, 0.2, 1.0).normalized(), s, run);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(one.force_N[k], two.force_N[k]);  // bit-identical by design
  EXPECT_EQ(one.hitsPerBounce, two.hitsPerBounce);
  s.seed = 99;
  EXPECT_NE(model.compute(Vec3(0.3, 0.2, 1.0).normalized(), s).force_N, one.force_N);
}

}  // namespace
}  // namespace pixsrp::test
