// Smooth surfaces of triangle meshes (docs/geometry.md, "Smooth creases"): which creases are
// smooth, that the tracer interpolates their normals, and that the adaptive array refines them
// by the force tolerance as it does native curved shapes, not along every crease.
#include <fmt/format.h>

#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sun.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"
#include "trace/outline.h"

namespace pixsrp::test {
namespace {

Sphere testSphere() {
  Sphere s;
  s.center_m = Vec3(0.1, 0.2, 0.3);
  s.radius_m = 0.5;
  return s;
}

std::size_t count(const detail::OutlineMesh& o, bool smooth) {
  return static_cast<std::size_t>(std::count_if(o.edges.begin(), o.edges.end(), [&](const auto& e) { return smooth ? e.smooth : e.always; }));
}

TEST(SmoothMesh, CreasesUpToTheAngleAreSmoothAndTheRestSharp) {
  Cylinder cyl;
  cyl.base_m = Vec3(0, 0, -0.5);
  cyl.top_m = Vec3(0, 0, 0.5);
  cyl.radius_m = 0.4;
  cyl.caps = true;
  const std::vector<Optics> optics{{0.5, 0.5}, {0.2, 0.1}};
  Spacecraft craft = craftOf({tessellate(cyl, 64)}, {optics[0]}, {{0, 0}});
  const detail::OutlineMesh smooth = detail::outlineOf(craft.components[0], optics);
  // The side's seams (5.6 deg) are smooth, the two rims (90 deg) sharp: 64 edges each.
  EXPECT_EQ(count(smooth, false), 128u);
  EXPECT_GE(count(smooth, true), 64u);
  ASSERT_EQ(smooth.smoothOf.size(), smooth.triangles.size());
  // Corner normals of the side are radial: the side's own normal at that vertex.
  for (std::size_t t = 0; t < smooth.triangles.size(); ++t) {
    if (smooth.smoothOf[t] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = smooth.vertices_m[smooth.triangles[t][k]];
      const Vec3 radial = Vec3(p.x(), p.y(), 0.0).normalized();
      EXPECT_NEAR(smooth.shadingNormals[smooth.cornerNormalOf[t][k]].dot(radial), 1.0, 1e-12);
    }
  }
  // Smooth angle 0: flat facets, every seam sharp.
  craft.components[0].smoothAngle_deg = 0.0;
  const detail::OutlineMesh flat = detail::outlineOf(craft.components[0], optics);
  EXPECT_EQ(count(flat, true), 0u);
  EXPECT_TRUE(flat.smoothOf.empty());
  // Coarse facets (N = 8: 45 deg) stay sharp at the default 30 deg; so does a material change.
  const detail::OutlineMesh coarse = detail::outlineOf(craftOf({tessellate(cyl, 8)}, {optics[0]}, {{0, 0}}).components[0], optics);
  EXPECT_EQ(count(coarse, true), 0u);
  Spacecraft twoTone = craftOf({tessellate(cyl, 64)}, optics, {{0, 0}});
  auto& mesh = std::get<TriangleMesh>(twoTone.components[0].shape);
  mesh.frontMaterialOfTriangle.assign(mesh.size(), 0);
  mesh.backMaterialOfTriangle.assign(mesh.size(), 0);
  for (std::size_t t = 0; t < mesh.size(); ++t)
    if (mesh.vertex(t, 0).x() + mesh.vertex(t, 1).x() + mesh.vertex(t, 2).x() > 0.0) mesh.frontMaterialOfTriangle[t] = 1;
  const detail::OutlineMesh split = detail::outlineOf(twoTone.components[0], optics);
  EXPECT_GT(count(split, false), 128u);  // the two seams where the material changes are sharp
}

TEST(SmoothMesh, TessellatedSphereRefinesLikeTheNativeOne) {
  // The native sphere and its N = 64 tessellation, smooth: each refines to its own uniform
  // array's accuracy (against a uniform array at a quarter of the pitch), at several pitches, and
  // the tessellation costs no more primary rays than the native sphere. Issue 19 asked for at most
  // 2x. History (docs/speed.md): with a tighter tolerance across triangle edges it was 2.6x at
  // 4 mm and 3.9x at 2 mm in all rays; the kink-corrected rule (kink_rule.h) brought the primary
  // rays to 2.03x and 2.09x; with the native tolerance everywhere, now that a square's reflections
  // must be proven to leave before it grows past 4 x 4 (BlockTracer::reflectionsMayHide), they are
  // 0.99x and 0.94x. In all rays it is about 0.5x, because the tessellated sphere's reflections are
  // proven to leave (smoothReflectionsLeave) and not cast, while the native sphere's are cast.
  const Optics o{0.7, 0.5};
  const Vec3 sun = Vec3(0.5, -0.3, 0.8).normalized();
  const SrpModel native(craftOf({testSphere()}, {o}, {{0, 0}}));
  const SrpModel tessellated(craftOf({tessellate(testSphere(), 64)}, {o}, {{0, 0}}));
  for (double pitch : {4e-3, 2e-3}) {
    struct Figures {
      double adaptiveError, uniformError;
      std::uint64_t rays, primaryRays;
    };
    auto run = [&](const SrpModel& m) {
      TraceSettings s;
      s.pitch_m = pitch / 4;
      s.adaptive = false;
      const Vec3 reference = m.compute(sun, s).force_N;
      s.pitch_m = pitch;
      const Vec3 uniform = m.compute(sun, s).force_N;
      s.adaptive = true;
      const SrpResult adaptive = m.compute(sun, s);
      return Figures{relErr(adaptive.force_N, reference), relErr(uniform, reference), adaptive.rays, adaptive.primaryRays};
    };
    const Figures n = run(native), t = run(tessellated);
    SCOPED_TRACE(fmt::format("pitch {}: native rays {} error {:.2e} (uniform {:.2e}); tessellated rays {} error {:.2e} (uniform {:.2e})", pitch,
                             n.rays, n.adaptiveError, n.uniformError, t.rays, t.adaptiveError, t.uniformError));
    printErrors(fmt::format("sphere at {} m (tessellated / native rays: primary {:.2f}, all {:.2f}): native adaptive / uniform, tessellated adaptive / uniform",
                            pitch, static_cast<double>(t.primaryRays) / static_cast<double>(n.primaryRays),
                            static_cast<double>(t.rays) / static_cast<double>(n.rays)),
                {n.adaptiveError, n.uniformError, t.adaptiveError, t.uniformError});
    EXPECT_LE(t.primaryRays, 6 * n.primaryRays / 5);
    EXPECT_LE(t.rays, n.rays);
    EXPECT_LT(t.adaptiveError, 1.5 * t.uniformError + 1e-6);
    EXPECT_LT(n.adaptiveError, 1.5 * n.uniformError + 1e-6);
  }
}

TEST(SmoothMesh, CadOrbiterRayCountIsPinned) {
  // One direction of the CAD-like orbiter at 5 mm: its smooth parts refine by the force, not
  // along each of their creases. (When every crease was marked, before smooth surfaces, adaptive
  // cast 4.2x fewer rays than uniform at 1 mm; 11.5x now (docs/speed.md), 7.9x at this pitch.)
  const SrpModel model(loadSpacecraft(PIXSRP_MODELS "/cad_orbiter.yaml"));
  TraceSettings s;
  const Vec3 sun = sunFromLatLon(20.0, -35.0);
  const SrpResult adaptive = model.compute(sun, s);
  s.adaptive = false;
  const SrpResult uniform = model.compute(sun, s);
  SCOPED_TRACE(fmt::format("adaptive {} rays, uniform {}", adaptive.rays, uniform.rays));
  constexpr double kPinned = 82076;  // 2026-12-18 (94 809 before a square crossed by one edge stood on a sample each side,
                                     // 100 843 before one sample stood where the centre ends at a flat facet,
                                     // 143 258 before smooth reflections were proven to leave, 140 551 before the dish and the
                                     // plane tests, 129 421 before the native tolerance across triangle edges)
  EXPECT_GT(static_cast<double>(adaptive.rays), 0.9 * kPinned);
  EXPECT_LT(static_cast<double>(adaptive.rays), 1.1 * kPinned);
  EXPECT_GT(uniform.rays, 4 * adaptive.rays);
  EXPECT_LT(relErr(adaptive.force_N, uniform.force_N), 1e-4);
}

TEST(SmoothMesh, ReflectionsOffASmoothSurfaceLeaveIt) {
  // A specular tessellated sphere, smooth: no reflected ray may strike the sphere again (it is
  // convex, and a reflection that the interpolated normal would send into the triangle is taken
  // off the triangle's own normal), so there are no second hits.
  const SrpModel mirror(craftOf({tessellate(testSphere(), 48)}, {Optics{1.0, 1.0}}, {{0, 0}}));
  TraceSettings s;
  s.pitch_m = 5e-3;
  s.adaptive = false;
  const SrpResult r = mirror.compute(Vec3(0.3, 0.2, 0.9).normalized(), s);
  EXPECT_GT(r.hitsPerBounce[0], 0u);
  EXPECT_EQ(r.hitsPerBounce[1], 0u);
  // A specular sphere pushes straight away from the Sun with its cross-section: 2 P cos^2 over
  // the lit hemisphere gives -P pi r^2 s. Interpolated normals keep that on the tessellation, with
  // its own cross-section (flat facets would too, to the same order).
  const Vec3 sunDir = Vec3(0.3, 0.2, 0.9).normalized();
  const Vec3 expected = -kP * r.interceptedArea_m2 * sunDir;
  EXPECT_LT(relErr(r.force_N, expected), 5e-3);
}

}  // namespace
}  // namespace pixsrp::test
