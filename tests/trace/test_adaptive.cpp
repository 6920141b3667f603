// Adaptive refinement of the pixel array: it reproduces the uniform array wherever anything
// changes inside a square and costs five samples where nothing does (one, where its centre ends at
// a flat facet). For flat surfaces the five-point rule is exact (force constant, torque affine
// over a square whose paths strike the same facets), so adaptive and uniform agree to rounding; on
// curved ones to the smoothness tolerance. Closed-form cases run both ways through errorsByPitch
// (test_util.h).
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sun.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

struct Pair {
  SrpResult adaptive, uniform;
};

Pair both(const SrpModel& model, const Vec3& sun, double pitch_m, int threads = 0) {
  TraceSettings s;
  s.pitch_m = pitch_m;
  TraceExecution run;
  run.threads = threads;
  Pair p;
  p.adaptive = model.compute(sun, s, run);
  s.adaptive = false;
  p.uniform = model.compute(sun, s, run);
  EXPECT_TRUE(p.adaptive.adaptive);
  EXPECT_FALSE(p.uniform.adaptive);
  return p;
}

double torqueGap(const Pair& p) {
  return (p.adaptive.torque_Nm - p.uniform.torque_Nm).norm() / (p.uniform.torque_Nm.norm() + 1e-3 * p.uniform.force_N.norm());
}

const std::vector<Vec3>& directions() {
  static const std::vector<Vec3> d{sunFromEps(37.0), sunFromLatLon(-20.0, 135.0), Vec3(0.3, -0.8, 0.2).normalized(),
                                   sunFromLatLon(65.0, -10.0), Vec3(-1.0, 0.02, 0.01).normalized()};
  return d;
}

/// Both arrays at 2 mm, with the gaps printed to the test log for the README.
Pair compared(const char* label, const SrpModel& model, const Vec3& sun) {
  const Pair p = both(model, sun, 2e-3);
  fmt::print("{} sun ({:+.3f} {:+.3f} {:+.3f}): force gap {:.2e}, torque gap {:.2e}, rays {} vs {} ({:.1f}x fewer)\n", label, sun.x(),
             sun.y(), sun.z(), relErr(p.adaptive.force_N, p.uniform.force_N), torqueGap(p), p.adaptive.rays, p.uniform.rays,
             static_cast<double>(p.uniform.rays) / static_cast<double>(p.adaptive.rays));
  return p;
}

TEST(Adaptive, MatchesUniformOnTheBoxWing) {
  const SrpModel model(loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"));
  for (const Vec3& sun : directions()) {
    const Pair p = compared("box-wing", model, sun);
    // Flat everywhere but the L-band antenna, whose squares meet the five-point rule's tolerance.
    EXPECT_LT(relErr(p.adaptive.force_N, p.uniform.force_N), 1e-6);
    EXPECT_LT(torqueGap(p), 1e-5);
    EXPECT_NEAR(p.adaptive.interceptedArea_m2, p.uniform.interceptedArea_m2, 1e-6 * p.uniform.interceptedArea_m2);
    EXPECT_LT(p.adaptive.rays * 10, p.uniform.rays);
  }
}

TEST(Adaptive, MatchesUniformOnTheCurvedProbe) {
  const SrpModel model(loadSpacecraft(std::string(PIXSRP_MODELS) + "/probe_curved.yaml"));
  for (const Vec3& sun : directions()) {
    const Pair p = compared("probe", model, sun);
    EXPECT_LT(relErr(p.adaptive.force_N, p.uniform.force_N), 2e-5);
    EXPECT_LT(torqueGap(p), 1e-4);
    EXPECT_LT(p.adaptive.rays * 4, p.uniform.rays);
  }
}

/// Two mirrors at right angles and a black plate, between which light bounces.
Spacecraft twoMirrorsAndAPlate() {
  const Optics mirror{0.9, 1.0}, black{0.0, 0.0};
  return craftOf({squarePlate({0.5, 0.0, 0.0}, {-1, 0, 0}, 1.0, Vec3::UnitY()), squarePlate({0.0, 0.5, 0.0}, {0, -1, 0}, 1.0),
                  squarePlate({-0.3, -0.3, -0.4}, {0, 0, 1}, 0.5, Vec3(1, 1, 0))},
                 {mirror, black}, {{0, 0}, {0, 0}, {1, 1}});
}

// Light bouncing between two mirrors at right angles and a black plate: the squares whose
// reflected rays cross an edge of another surface are found by their samples' paths.
TEST(Adaptive, MatchesUniformWhereReflectionsCrossEdges) {
  const SrpModel model(twoMirrorsAndAPlate());
  for (const Vec3& sun : {Vec3(-0.6, -0.5, 0.62).normalized(), Vec3(-0.2, -0.7, 0.68).normalized()}) {
    const Pair p = both(model, sun, 2e-3);
    ASSERT_GT(p.uniform.hitsPerBounce[1], 0u);
    EXPECT_LT(relErr(p.adaptive.force_N, p.uniform.force_N), 1e-6);
    EXPECT_LT(torqueGap(p), 1e-6);
    EXPECT_EQ(p.adaptive.hitsPerBounce[0], p.uniform.hitsPerBounce[0]);
  }
}

// Where a square's centre ends at a flat facet, absorbed, proven to leave or reflected and gone,
// that one sample stands for the square (BlockTracer::centreDecides): no edge in it means every
// pixel sees what the centre sees, and where a mirror's reflection was followed, the mirror images
// of the edges are marked. So every pixel's path is the centre's: the two arrays book the same
// hits, bounce by bounce, and the same force to rounding. The mirrors here are not proven to send
// their light away (part of it strikes the other mirror and the plate), so their reflections are
// followed, and the squares where they leave stand on one sample.
TEST(Adaptive, OneSampleStandsWhereTheCentreEndsAtAFlatFacet) {
  const SrpModel model(twoMirrorsAndAPlate());
  for (const Vec3& sun : {Vec3(-0.6, -0.5, 0.62).normalized(), Vec3(-0.2, -0.7, 0.68).normalized(), Vec3(-0.5, -0.1, 0.3).normalized()}) {
    const Pair p = both(model, sun, 2e-3);
    ASSERT_GT(p.uniform.hitsPerBounce[1], 0u);
    for (std::size_t b = 0; b < p.uniform.hitsPerBounce.size(); ++b) EXPECT_EQ(p.adaptive.hitsPerBounce[b], p.uniform.hitsPerBounce[b]) << "bounce " << b;
    EXPECT_LT(relErr(p.adaptive.force_N, p.uniform.force_N), 1e-9);
    EXPECT_LT(torqueGap(p), 1e-9);
  }
}

// Where one straight edge of a mesh crosses a 4 x 4 square and nothing else is marked there, the
// pixels on each side of it all take one path (the footprint marks every edge that could change
// it), so a sample at each side's mean pixel stands for that side when it ends as centreDecides
// asks (BlockTracer::traceSides); pixel centres within float rounding of the edge send the square
// back to pixel by pixel. So the two arrays book the same hits, bounce by bounce, and the same
// force and torque to rounding, while few pixels along the edges are traced one by one: a grey
// plate, tilted, and a smaller one in front of it whose edges cross it; and the two mirrors.
TEST(Adaptive, SquaresCrossedByOneEdgeStandOnASampleEachSide) {
  const Optics grey{0.4, 0.3}, white{0.8, 0.5};
  const SrpModel plates(craftOf({squarePlate({0, 0, 0}, Vec3(0.1, 0.2, 1).normalized(), 1.0, Vec3(1, 0.3, 0).normalized()),
                                 squarePlate({0.1, -0.1, 0.2}, {0, 0, 1}, 0.4, Vec3(1, 1, 0))},
                                {grey, white}, {{0, 0}, {1, 1}}));
  const SrpModel mirrors(twoMirrorsAndAPlate());
  for (const SrpModel* model : {&plates, &mirrors})
    for (const Vec3& sun : {Vec3(-0.6, -0.5, 0.62).normalized(), Vec3(0.2, -0.1, 0.9).normalized()}) {
      const Pair p = both(*model, sun, 2e-3);
      for (std::size_t b = 0; b < p.uniform.hitsPerBounce.size(); ++b) EXPECT_EQ(p.adaptive.hitsPerBounce[b], p.uniform.hitsPerBounce[b]) << "bounce " << b;
      EXPECT_LT(relErr(p.adaptive.force_N, p.uniform.force_N), 1e-9);
      EXPECT_LT(torqueGap(p), 1e-9);
      // Against the same squares traced pixel by pixel: the same hits, and far fewer such pixels
      // (at these Suns 21 % and 32 % of them on the plates, 47 % and 7.5 % with the mirrors).
      TraceSettings s;
      s.pitch_m = 2e-3;
      TraceExecution pixelByPixel;
      pixelByPixel.edgeSides = false;
      const SrpResult reference = model->compute(sun, s, pixelByPixel);
      EXPECT_EQ(p.adaptive.hitsPerBounce, reference.hitsPerBounce);
      EXPECT_LT(relErr(p.adaptive.force_N, reference.force_N), 1e-12);
      const auto pixelRays = [](const SrpResult& r) { return static_cast<double>(r.primaryRays - r.samples); };
      SCOPED_TRACE(fmt::format("pixel rays {} against {}", pixelRays(p.adaptive), pixelRays(reference)));
      EXPECT_LT(pixelRays(p.adaptive), 0.6 * pixelRays(reference));
      EXPECT_LT(p.adaptive.rays, reference.rays);
    }
}

// Parts far smaller than a block of the array, and a strip thinner than one, in front of a large
// plate: the outline edges mark them, so no sample lattice can step over them.
TEST(Adaptive, SeesPartsSmallerThanABlock) {
  const Optics grey{0.3, 0.4};
  std::vector<Shape> shapes{squarePlate({0, 0, 0}, {0, 0, 1}, 1.0)};
  std::vector<std::pair<int, int>> sides{{0, 0}};
  for (int k = 0; k < 5; ++k) {
    shapes.push_back(squarePlate({-0.3 + 0.13 * k, 0.1 * k - 0.2, 0.05}, {0, 0, 1}, 3e-3));
    sides.push_back({1, 1});
  }
  TriangleMesh strip = squarePlate({0, 0, 0.1}, {0, 0, 1}, 1.0);
  for (auto& v : strip.vertices_m) v = Vec3(v.x(), 2e-3 * v.y() + 0.4 * v.x(), v.z());  // 2 mm wide, slanted
  shapes.push_back(strip);
  sides.push_back({1, 1});
  const SrpModel model(craftOf(shapes, {grey, Optics{0.9, 0.1}}, sides));
  const Pair p = both(model, Vec3(0.1, -0.05, 1.0).normalized(), 1e-3);
  for (std::size_t c = 1; c < p.uniform.components.size(); ++c) {
    ASSERT_GT(p.uniform.components[c].hits, 0u);
    EXPECT_EQ(p.adaptive.components[c].hits, p.uniform.components[c].hits) << "component " << c;
  }
  EXPECT_LT(relErr(p.adaptive.force_N, p.uniform.force_N), 1e-9);
}

// The ray count of one model and direction is pinned: a change that quietly refines everything
// (or nothing) fails here. Update the figure only with a reason.
TEST(Adaptive, RayCountOfTheBoxWingIsPinned) {
  const SrpModel model(loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"));
  TraceSettings s;
  s.pitch_m = 2e-3;
  const SrpResult r = model.compute(Vec3(0.3, -0.8, 0.2).normalized(), s);
  fmt::print("box-wing rays at 2 mm: {} (primary {}, pixels {})\n", r.rays, r.primaryRays, r.pixels);
  constexpr double kPinned = 154830;  // of 5.3 million pixels; uniform casts 3,912,702 rays (232 793 before a 4 x 4
                                      // square crossed by one edge stood on a sample each side, 261 257 before one
                                      // sample stood for a square whose centre ends at a flat facet)
  EXPECT_NEAR(static_cast<double>(r.rays), kPinned, 0.02 * kPinned);
}

}  // namespace
}  // namespace pixsrp::test
