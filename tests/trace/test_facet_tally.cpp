// The pixels traced one by one (the uniform array, the adaptive array's 4 x 4 squares) tally their
// primary hits on triangles and on the parts of curved primitives (src/trace/facet_tally.h): each
// flat triangle, disc or ring booked once at its pixels' mean, with their summed power; each
// smooth triangle, and each face of a curved side, with its pixels' summed force and torque. That
// is the per-pixel sum re-associated: the same rays, hits and ledger, and force, torque and power
// equal to rounding. A run that records the hit cloud, or one with TraceExecution::tallyFacets
// off, books every pixel itself: the reference.
#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sun.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

void expectClose(const Vec3& a, const Vec3& b, double scale, const std::string& what) {
  EXPECT_LE((a - b).norm(), 1e-12 * scale) << what << ": " << a.transpose() << " vs " << b.transpose();
}

void expectSameTrace(const SrpResult& tallied, const SrpResult& reference) {
  EXPECT_EQ(tallied.rays, reference.rays);
  EXPECT_EQ(tallied.primaryRays, reference.primaryRays);
  EXPECT_EQ(tallied.hitsPerBounce, reference.hitsPerBounce);
  const double f = reference.force_N.norm(), t = reference.torque_Nm.norm() + f;
  expectClose(tallied.force_N, reference.force_N, f, "force");
  expectClose(tallied.torque_Nm, reference.torque_Nm, t, "torque");
  for (std::size_t c = 0; c < reference.components.size(); ++c) {
    EXPECT_EQ(tallied.components[c].hits, reference.components[c].hits);
    expectClose(tallied.components[c].force_N, reference.components[c].force_N, f, reference.components[c].name);
    expectClose(tallied.components[c].torque_Nm, reference.components[c].torque_Nm, t, reference.components[c].name);
  }
  const double p = reference.incidentPower_W;
  EXPECT_NEAR(tallied.absorbedPower_W, reference.absorbedPower_W, 1e-12 * p);
  EXPECT_NEAR(tallied.escapedPower_W, reference.escapedPower_W, 1e-12 * p);
  EXPECT_NEAR(tallied.untracedPower_W, reference.untracedPower_W, 1e-12 * p);
  EXPECT_NEAR(tallied.emittedPower_W, reference.emittedPower_W, 1e-12 * p);
}

void expectSamePartials(const SrpResult& tallied, const SrpResult& reference) {
  ASSERT_EQ(tallied.partials.size(), reference.partials.size());
  for (std::size_t i = 0; i < reference.partials.size(); ++i) {
    const double scale = reference.force_N.norm() + reference.partials[i].force_N.norm();
    expectClose(tallied.partials[i].force_N, reference.partials[i].force_N, scale, reference.partials[i].parameter);
    expectClose(tallied.partials[i].torque_Nm, reference.partials[i].torque_Nm, scale + reference.torque_Nm.norm(),
                reference.partials[i].parameter);
  }
}

/// Curved parts the tally leaves to per-pixel booking beside ones it takes: a sun-tracking dish
/// with a ring at its rim (an articulated group: the ring is counted, the dish booked pixel by
/// pixel), a cylinder with a thermal model (its sides booked pixel by pixel, its caps counted),
/// and a nozzle whose both faces the Sun lights (two entries of one side).
constexpr const char* kCurvedMix = R"(
name: curved parts, tallied and not
units: m
mass: 100.0
center_of_mass: [0.1, -0.2, 0.05]
materials:
  white: {specular: 0.3, diffuse: 0.4, emissivity: 0.8}
  grey:  {specular: 0.6, diffuse: 0.1}
components:
  - name: dish
    paraboloid: {rim_center: [0, 2.0, 0.4], vertex: [0, 2.0, 0.0], radius: 0.7, facing: inward}
    material: grey
    back_material: white
  - name: rim
    disc: {center: [0, 2.0, 0.4], normal: [0, 0, 1], radius: 0.9, inner_radius: 0.7}
    material: white
  - name: drum
    cylinder: {base: [0, 0, -0.5], top: [0, 0, 0.5], radius: 0.6, facing: outward, caps: true}
    material: white
    thermal: insulated
  - name: nozzle
    cone: {base: [0, -1.6, -0.6], apex: [0, -1.6, 0.2], radius: 0.4, facing: outward}
    material: grey
    back_material: white
articulations:
  - name: antenna
    components: [dish, rim]
    axis: [1, 0, 0]
    pivot: [0, 2.0, 0]
    normal: [0, 0, 1]
    mode: sun_tracking
)";

/// Calls check(model, sun) for the bundled models with triangles and curved parts, and
/// kCurvedMix, at three Suns.
template <class Check>
void forEachModelAndSun(Check check) {
  std::vector<std::pair<std::string, Spacecraft>> crafts;
  for (const char* name : {"gnss_boxwing", "cad_orbiter", "minisat_box", "probe_curved", "contour_cylinder"})
    crafts.emplace_back(name, loadSpacecraft(fmt::format("{}/{}.yaml", PIXSRP_MODELS, name)));
  crafts.emplace_back("curved mix", parseSpacecraft(kCurvedMix, "curved_mix.yaml", "."));
  for (auto& [name, craft] : crafts) {
    const SrpModel model(std::move(craft));
    for (const Vec3& sun : {sunFromEps(30.0), sunFromLatLon(-40.0, 125.0), Vec3(Vec3::UnitX())}) {
      SCOPED_TRACE(fmt::format("{} sun {:.3f} {:.3f} {:.3f}", name, sun.x(), sun.y(), sun.z()));
      check(model, sun);
    }
  }
}

TEST(FacetTally, UniformArrayEqualsPixelByPixelBooking) {
  forEachModelAndSun([](const SrpModel& model, const Vec3& sun) {
    TraceSettings s;
    s.pitch_m = 1e-2;
    s.adaptive = false;
    TraceExecution perPixel;
    perPixel.recordHits = true;
    const SrpResult tallied = model.compute(sun, s), reference = model.compute(sun, s, perPixel);
    expectSameTrace(tallied, reference);
  });
}

TEST(FacetTally, AdaptiveArrayEqualsPixelByPixelBooking) {
  // The adaptive array's 4 x 4 squares along outline edges tally too: the same samples, squares and
  // rays as booking each pixel, the sums equal to rounding. (At 5 mm three quarters of these
  // models' primary rays are pixels of such squares, the rest samples.)
  forEachModelAndSun([](const SrpModel& model, const Vec3& sun) {
    for (const bool partials : {false, true}) {
      TraceSettings s;
      s.pitch_m = 5e-3;
      s.partials = partials;
      TraceExecution perPixel;
      perPixel.tallyFacets = false;
      const SrpResult tallied = model.compute(sun, s), reference = model.compute(sun, s, perPixel);
      ASSERT_TRUE(tallied.adaptive && reference.adaptive);
      EXPECT_GT(tallied.samples, 0u);
      EXPECT_EQ(tallied.samples, reference.samples);
      expectSameTrace(tallied, reference);
      expectSamePartials(tallied, reference);
    }
  });
}

TEST(FacetTally, PartialsEqualPixelByPixelBooking) {
  // The derivatives too: a tallied flat triangle books its terms once with its pixels' power, a
  // tallied smooth one or curved side each pixel's own (the CAD model, the probe), and each
  // pixel's reflection carries its own power derivative, as before (zero-power ones included).
  // Carrying them changes no bit of the tallied force.
  for (const char* name : {"gnss_boxwing", "cad_orbiter", "probe_curved"}) {
    const SrpModel model(loadSpacecraft(fmt::format("{}/{}.yaml", PIXSRP_MODELS, name)));
    for (const Vec3& sun : {sunFromEps(30.0), sunFromLatLon(-40.0, 125.0)}) {
      SCOPED_TRACE(fmt::format("{} sun {:.3f} {:.3f} {:.3f}", name, sun.x(), sun.y(), sun.z()));
      TraceSettings s;
      s.pitch_m = 1e-2;
      s.adaptive = false;
      s.partials = true;
      TraceExecution perPixel;
      perPixel.recordHits = true;
      const SrpResult tallied = model.compute(sun, s), reference = model.compute(sun, s, perPixel);
      EXPECT_EQ(tallied.rays, reference.rays);
      expectSamePartials(tallied, reference);
      s.partials = false;
      const SrpResult without = model.compute(sun, s);
      EXPECT_EQ(tallied.force_N, without.force_N);
      EXPECT_EQ(tallied.torque_Nm, without.torque_Nm);
    }
  }
}

}  // namespace
}  // namespace pixsrp::test
