// The proof that a flat mirror's first reflections all leave the spacecraft
// (trace/mirror_escape.h), on which the tracer relies to book them as escaped without casting them.
//
// Each claim is checked against brute force: from points spread over the proven mirror, right up
// to its edges, its reflection is cast from the launch offset in the tracer's own scene, whose
// curved shapes are the true surfaces (Embree user geometry), and none may strike anything.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "pixsrp/geometry/spacecraft_loader.h"

#include "escape_checks.h"
#include "test_util.h"
#include "trace/embree_scene.h"
#include "trace/mirror_escape.h"
#include "trace/outline.h"

namespace pixsrp::test {
namespace {

/// The mirrors of `craft` (at rest) that firstReflectionsEscape proves for this Sun, each claim
/// checked by casting the reflections of a triangular grid of (steps + 1)(steps + 2) / 2 points over
/// each of its triangles, edges and corners included, where sunlight arrives.
std::size_t provenAndChecked(const Spacecraft& craft, const Vec3& sun_B, int steps = 40) {
  const auto outlines = outlinesOf(craft);
  const std::vector<Rigid3> pose(outlines.size(), Rigid3::Identity());
  const detail::RayScene scene(craft, 1, &outlines);
  const auto escapes = detail::firstReflectionsEscape(outlines, pose, detail::posedVertices(outlines, pose), sun_B, scene.launchOffset_m());
  std::size_t proven = 0;
  for (std::size_t c = 0; c < outlines.size(); ++c)
    for (std::size_t k = 0; k < outlines[c].mirrors.size(); ++k) {
      if (!escapes[c][k]) continue;
      ++proven;
      const auto& m = outlines[c].mirrors[k];
      const double facing = m.normal.dot(sun_B);
      const Vec3 lit = facing > 0.0 ? m.normal : Vec3(-m.normal);
      const Vec3 reflected = (-sun_B + 2.0 * facing * m.normal).normalized();
      for (std::size_t t = 0; t < outlines[c].triangles.size(); ++t) {
        if (outlines[c].mirrorOf[t] != static_cast<std::int32_t>(k)) continue;
        const auto& tri = outlines[c].triangles[t];
        const Vec3 a = outlines[c].vertices_m[tri[0]], b = outlines[c].vertices_m[tri[1]], d = outlines[c].vertices_m[tri[2]];
        for (int i = 0; i <= steps; ++i)
          for (int j = 0; i + j <= steps; ++j) {
            const double u = static_cast<double>(i) / steps, v = static_cast<double>(j) / steps;
            const Vec3 p = a + u * (b - a) + v * (d - a), start = p + scene.launchOffset_m() * lit;
            // No reflection where no sunlight arrives (in shadow, or on a closed mesh's inner
            // side), judged from a point nudged into the triangle, off its edges.
            if (strikesScene(scene, start + 1e-3 * ((a + b + d) / 3.0 - p), sun_B)) continue;
            EXPECT_FALSE(strikesScene(scene, start, reflected))
                << craft.name << ": component " << c << " mirror " << k << " at (" << p.transpose() << "), sun (" << sun_B.transpose() << ")";
          }
      }
    }
  return proven;
}

/// A square mirror of side 1 m facing +Z at the origin and a capped cylinder of radius `radius`
/// along X above it, 1.5 m along the light the mirror reflects of Sun `sun` (in the YZ plane) from
/// its +Y edge, its axis `reach` short of (radius) across the light: the true cylinder reaches
/// `reach` into the reflected light (out of it where negative).
Spacecraft mirrorAndCylinder(const Vec3& sun, double radius, double reach) {
  const Vec3 along(0.0, -sun.y(), sun.z()), across(0.0, sun.z(), sun.y());  // the reflected light, and across it
  const Vec3 centre = Vec3(0.0, 0.5, 0.0) + 1.5 * along + (radius - reach) * across;
  Cylinder cyl;
  cyl.base_m = centre - Vec3(0.6, 0.0, 0.0);
  cyl.top_m = centre + Vec3(0.6, 0.0, 0.0);
  cyl.radius_m = radius;
  cyl.caps = true;
  return craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0), cyl}, {Optics{0.9, 0.9}, Optics{0.5, 0.5}}, {{0, 0}, {1, 1}});
}

// The true cylinder reaches into the mirror's reflected light by a third of its tessellation's
// sagitta, where the outline's polygon may stop short of the light: the proof must take the
// outline's margin, and then claims nothing here (before it did, it claimed the mirror for some
// of these 81 Suns, and 1 302 of the reflections cast from it struck the cylinder). Moved 1 cm
// out of the light, the cylinder leaves the mirror proven for every Sun.
TEST(MirrorEscape, ACurvedShapeAtTheEdgeOfTheReflectedLightIsNotProvenAway) {
  constexpr double kPi = 3.14159265358979323846;
  const double radius = 0.3;
  const double sagitta = radius * (1.0 - std::cos(kPi / detail::kOutlineSegments));
  for (double a_deg = 20.0; a_deg <= 40.0; a_deg += 0.25) {
    const double a = a_deg * kPi / 180.0;
    const Vec3 sun(0.0, std::sin(a), std::cos(a));
    provenAndChecked(mirrorAndCylinder(sun, radius, sagitta / 3.0), sun);
    EXPECT_EQ(provenAndChecked(mirrorAndCylinder(sun, radius, -0.01), sun), 1u) << "sun at " << a_deg << " deg";
  }
}

// A plate facing the light a square mirror reflects, its near edge just beyond the light's edge:
// by less than the launch offset's sideways share, by which the reflections cast start off the
// mirror's plane; they strike the plate, and the mirror may not be proven. Moved further out by
// 1 mm, the plate leaves the mirror proven.
TEST(MirrorEscape, APlateJustBeyondTheReflectedLightIsNotProvenAway) {
  constexpr double kPi = 3.14159265358979323846;
  for (double a_deg = 30.0; a_deg <= 60.0; a_deg += 5.0) {
    const double a = a_deg * kPi / 180.0;
    const Vec3 sun(0.0, std::sin(a), std::cos(a));
    const Vec3 along(0.0, -sun.y(), sun.z()), across(0.0, sun.z(), sun.y());
    const auto craftWithGap = [&](double gap_m) {
      const Vec3 centre = Vec3(0.0, 0.5, 0.0) + 1.5 * along + (0.25 + gap_m) * across;
      return craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0), squarePlate(centre, -along, 0.5)}, {Optics{0.9, 0.9}, Optics{0.5, 0.0}},
                     {{0, 0}, {1, 1}});
    };
    // (the reflections start launchOffset sin a across the light from the mirror's edge)
    const double launchOffset_m = detail::RayScene(craftWithGap(0.0), 1).launchOffset_m();
    provenAndChecked(craftWithGap(0.5 * launchOffset_m * std::sin(a)), sun);
    EXPECT_EQ(provenAndChecked(craftWithGap(1e-3), sun), 1u) << "sun at " << a_deg << " deg";
  }
}

// Every mirror proven on the bundled models with flat facets, for 40 Suns spread over the sphere
// (a Fibonacci lattice), leaves by brute force.
TEST(MirrorEscape, TheMirrorsProvenOnTheBundledModelsLeave) {
  for (const char* name : {"gnss_boxwing", "minisat_box", "explorer12", "cad_orbiter"}) {
    const Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/" + name + ".yaml");
    std::size_t proven = 0;
    constexpr int kSuns = 40;
    for (const Vec3& sun : fibonacciSuns(kSuns)) proven += provenAndChecked(craft, sun, 12);
    std::printf("%s: %zu mirrors proven over %d Suns\n", name, proven, kSuns);
    EXPECT_GT(proven, 0u) << name;
  }
}

}  // namespace
}  // namespace pixsrp::test
