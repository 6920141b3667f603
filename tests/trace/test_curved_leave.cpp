// The proof that every first reflection off a face of a curved shape leaves the spacecraft
// (trace/curved_leave.h), on which the tracer relies to book them as escaped without casting them.
//
// Each claim is checked against brute force: from a grid of points on the true surface of the
// proven face, edges included, where sunlight arrives, the reflection is cast from the launch
// offset in the tracer's own scene, and none may strike anything.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/shapes/axial_quadric.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sun.h"

#include "escape_checks.h"
#include "test_util.h"
#include "trace/curved_leave.h"
#include "trace/embree_scene.h"
#include "trace/outline.h"

namespace pixsrp::test {
namespace {

struct Model {
  Spacecraft craft;
  std::vector<detail::OutlineMesh> outlines;
};

Model modelOf(Spacecraft craft) {
  Model m{std::move(craft), {}};
  m.outlines = outlinesOf(m.craft);
  return m;
}

struct Claims {
  std::size_t faces = 0, proven = 0, rays = 0;  // faces, those proven, and their reflections cast
};

/// The proof for one Sun, made as the tracer makes it, with what it is made from.
struct Proof {
  Proof(const Model& m, const detail::RayScene& scene, const Vec3& sun_B)
      : posed(detail::posedVertices(m.outlines, scene.bodyFromComponent())),
        fixed(detail::SmoothLeaveProof::fixedBalls(m.outlines, m.craft.components)),
        patches(detail::CurvedLeaveProof::patchesFor(scene)),
        proof(scene, m.outlines, posed, fixed, patches, sun_B) {}
  std::vector<std::vector<Vec3>> posed;
  std::vector<std::optional<detail::SmoothLeaveProof::Balls>> fixed;
  detail::CurvedLeaveProof::Patches patches;
  detail::CurvedLeaveProof proof;
};

/// The faces CurvedLeaveProof proves for this Sun, each claim checked by casting the reflections
/// of an (n + 1) x (n + 1) grid of points over each proven face, edges included, where sunlight
/// arrives.
Claims provenAndChecked(const Model& m, const detail::RayScene& scene, const Vec3& sun_B, int n = 60) {
  const Proof made(m, scene, sun_B);
  const auto& patches = made.patches;
  const auto& proof = made.proof;
  const Vec3 d = -sun_B;
  Claims claims;
  for (std::size_t c = 0; c < patches.size(); ++c) {
    const auto& parts = scene.parts(static_cast<unsigned>(c));
    for (std::size_t k = 0; k < patches[c].size(); ++k)
      for (const bool front : {true, false}) {
        ++claims.faces;
        if (!proof.leaves(c, k, front)) continue;
        ++claims.proven;
        const auto cast = [&](const Vec3& p, const Vec3& frontNormal) {
          const Vec3 lit = front ? frontNormal : Vec3(-frontNormal);
          if (lit.dot(sun_B) <= 0.0) return;  // (this face is not lit here)
          const Vec3 start = p + scene.launchOffset_m() * lit;
          if (strikesScene(scene, start, sun_B)) return;  // (in shadow)
          const Vec3 reflected = (d - 2.0 * d.dot(lit) * lit).normalized();
          ++claims.rays;
          EXPECT_FALSE(strikesScene(scene, start, reflected))
              << m.craft.name << ": component " << c << " part " << k << (front ? " front" : " back") << " at (" << p.transpose()
              << "), sun (" << sun_B.transpose() << ")";
        };
        for (int i = 0; i <= n; ++i)
          for (int j = 0; j <= n; ++j) {
            const double phi = 2.0 * std::numbers::pi * i / n, s = static_cast<double>(j) / n;
            if (const auto* disc = std::get_if<Disc>(&parts[k].surface)) {
              const Vec3 e1 = disc->normal.unitOrthogonal(), e2 = disc->normal.cross(e1);
              const double rho = disc->innerRadius_m + s * (disc->radius_m - disc->innerRadius_m);
              cast(disc->center_m + rho * (std::cos(phi) * e1 + std::sin(phi) * e2), disc->normal);
              continue;
            }
            const auto& q = std::get<detail::AxialQuadric>(parts[k].surface);
            const double zLo = std::isfinite(q.zMin) ? q.zMin : -std::sqrt(q.c0), zHi = std::isfinite(q.zMax) ? q.zMax : std::sqrt(q.c0);
            const double z = zLo + s * (zHi - zLo), rho = std::sqrt(std::max(0.0, q.c0 + q.c1 * z + q.c2 * z * z));
            const Vec3 e1 = q.axis.unitOrthogonal(), e2 = q.axis.cross(e1);
            const Vec3 p = q.origin + z * q.axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
            cast(p, parts[k].frontSign * detail::outwardNormal(q, p));
          }
      }
  }
  return claims;
}

/// Whether the proof for this Sun proves face `front` of part `part` of component c.
bool proves(const Model& m, const detail::RayScene& scene, const Vec3& sun_B, std::size_t c, std::size_t part, bool front) {
  return Proof(m, scene, sun_B).proof.leaves(c, part, front);
}

// Every face proven on the bundled models with curved shapes, over 40 Suns, leaves by brute force.
TEST(CurvedLeave, TheFacesProvenOnTheBundledModelsLeave) {
  for (const char* name : {"probe_curved", "gnss_boxwing", "explorer12", "contour_cylinder"}) {
    const Model m = modelOf(loadSpacecraft(std::string(PIXSRP_MODELS) + "/" + name + ".yaml"));
    const detail::RayScene scene(m.craft, 1, &m.outlines);
    Claims all;
    for (const Vec3& sun : fibonacciSuns(40)) {
      const Claims c = provenAndChecked(m, scene, sun, 40);
      all.faces += c.faces, all.proven += c.proven, all.rays += c.rays;
    }
    std::printf("%s: %zu of %zu faces proven over 40 Suns, %zu of their reflections cast\n", name, all.proven, all.faces, all.rays);
    // (Lit faces are proven on each but the box-wing, whose one curved shape, the L-band antenna,
    // reflects nothing specularly: there is nothing to spare. On the probe, the bus's side for
    // some Suns above it.)
    if (std::string(name) != "gnss_boxwing") {
      EXPECT_GT(all.rays, 0u) << name;
    }
  }
}

// The outer face of a cylinder's side, lit from above, past three things its fans' cones reach but
// its reflections cannot: a wide plate just above it (beyond a plane that every reflection, going
// down along the axis at the sunlight's own rate, leaves), a ball below it within its radius (no
// reflection off the outside of a cylinder comes nearer its axis), and a ball beside it (every
// reflection falls at one slope, and is below it by the time it gets there). Each proven, and each
// claim holding by brute force; lit from below, the side under the plate is not proven, and brute
// force finds reflections that strike the plate.
TEST(CurvedLeave, ACylindersSideIsProvenPastWhatItsReflectionsCannotReach) {
  Cylinder side;
  side.base_m = Vec3(0.0, 0.0, -0.5);
  side.top_m = Vec3(0.0, 0.0, 0.5);
  side.radius_m = 0.5;
  Disc plate;
  plate.center_m = Vec3(0.0, 0.0, 0.6);
  plate.radius_m = 1.5;
  Sphere below, beside;
  below.center_m = Vec3(0.0, 0.0, -0.95);
  below.radius_m = 0.45;
  beside.center_m = Vec3(2.0, 0.0, 0.0);
  beside.radius_m = 0.3;
  const auto sunAt = [](double elevationDeg) {
    const double e = elevationDeg * std::numbers::pi / 180.0;
    return Vec3(std::cos(e), 0.01, std::sin(e)).normalized();
  };
  const std::vector<std::pair<Shape, double>> cases{{plate, 45.0}, {below, 70.0}, {beside, 45.0}};
  for (const auto& [other, elevation] : cases) {
    const Model m = modelOf(craftOf({side, other}, {Optics{0.9, 0.9}}, {{0, 0}, {0, 0}}));
    const detail::RayScene scene(m.craft, 1, &m.outlines);
    const Vec3 sun = sunAt(elevation);
    EXPECT_TRUE(proves(m, scene, sun, 0, 0, true)) << "blocker " << other.index() << ", elevation " << elevation;
    const Claims c = provenAndChecked(m, scene, sun);
    EXPECT_GT(c.rays, 1000u);
  }
  const Model m = modelOf(craftOf({side, plate}, {Optics{0.9, 0.9}}, {{0, 0}, {0, 0}}));
  const detail::RayScene scene(m.craft, 1, &m.outlines);
  const Vec3 sun = sunAt(-45.0), d = -sun;
  EXPECT_FALSE(proves(m, scene, sun, 0, 0, true));
  std::size_t struck = 0;
  for (int i = 0; i <= 40; ++i) {
    const Vec3 p(0.5, 0.0, -0.5 + i / 40.0);  // (the side's line facing the Sun)
    const Vec3 n = Vec3::UnitX();
    struck += strikesScene(scene, p + scene.launchOffset_m() * n, (d - 2.0 * d.dot(n) * n).normalized()) ? 1 : 0;
  }
  EXPECT_GT(struck, 0u) << "lit from below, the side sends none onto the plate";
}

// A lone dish lit nearly along its axis sends each reflection off its inside close by its focus.
// A shallow one (the focus above the rim's plane) sends them all out: its inner face is proven
// by the rim test, and each reflection leaves by brute force. A deep one (the focus below the
// rim's plane) sends some back onto itself: it is not proven, and brute force finds them.
TEST(CurvedLeave, AShallowDishIsProvenByItsRimADeepOneIsNot) {
  for (const double depth : {0.25, 1.2}) {  // radius 1 m: focal lengths 1 and 0.21 m
    Paraboloid dish;
    dish.vertex_m = Vec3::Zero();
    dish.rimCenter_m = Vec3(0.0, 0.0, depth);
    dish.radius_m = 1.0;
    dish.facing = Facing::Inward;
    const Model m = modelOf(craftOf({dish}, {Optics{0.9, 0.9}}, {{0, 0}}));
    const detail::RayScene scene(m.craft, 1, &m.outlines);
    const Vec3 sun = Vec3(0.03, 0.02, 1.0).normalized();
    const Claims c = provenAndChecked(m, scene, sun);
    const bool shallow = depth < 0.5;
    // (Its outer face, unlit, is proven either way; the inner one only when shallow.)
    EXPECT_EQ(c.proven, shallow ? 2u : 1u) << "depth " << depth;
    if (shallow) {
      EXPECT_GT(c.rays, 1000u);
      continue;
    }
    std::size_t back = 0;
    const auto& q = std::get<detail::AxialQuadric>(scene.parts(0)[0].surface);
    for (int i = 0; i < 40; ++i) {
      const double rho = 0.2 + 0.02 * i;
      const Vec3 p(rho, 0.0, q.c0 + rho * rho / q.c1);
      const Vec3 inward = -detail::outwardNormal(q, p), d = -sun;
      back += strikesScene(scene, p + scene.launchOffset_m() * inward, (d - 2.0 * d.dot(inward) * inward).normalized()) ? 1 : 0;
    }
    EXPECT_GT(back, 0u) << "the deep dish sends none back onto itself";
  }
}

}  // namespace
}  // namespace pixsrp::test
