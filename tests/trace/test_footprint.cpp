// The footprint's mirror images (trace/footprint.h): the edges a flat mirror shows are marked
// where the mirror's own projected rectangle lies. A component whose box lies behind a mirror, or
// whose box's mirror image falls outside that rectangle, is passed over (Footprint::mayShowIn);
// the marks must be those that taking every component's every vertex into every mirror makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "lane_test_util.h"
#include "pixsrp/geometry/articulation.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "test_util.h"
#include "trace/embree_scene.h"
#include "trace/footprint.h"
#include "trace/outline.h"

namespace pixsrp::test {
namespace {

using detail::Footprint;

/// Every mark of `a` and `b`, pixel by pixel, and the sole edges of their 4 x 4 squares.
void expectSameMarks(const Footprint& a, const Footprint& b) {
  ASSERT_EQ(a.blocksU(), b.blocksU());
  ASSERT_EQ(a.blocksV(), b.blocksV());
  ASSERT_EQ(a.mirrorImagesMarked(), b.mirrorImagesMarked());
  ASSERT_EQ(a.edgePixels(), b.edgePixels());
  for (int bv = 0; bv < a.blocksV(); ++bv)
    for (int bu = 0; bu < a.blocksU(); ++bu) {
      ASSERT_EQ(a.occupied(bu, bv), b.occupied(bu, bv));
      for (int ov = 0; ov < Footprint::kBlock; ++ov)
        for (int ou = 0; ou < Footprint::kBlock; ++ou)
          ASSERT_EQ(a.edgeNear(bu, bv, ou, ov, 1), b.edgeNear(bu, bv, ou, ov, 1)) << "block (" << bu << ", " << bv << ") pixel (" << ou << ", " << ov << ")";
      for (int ov = 0; ov < Footprint::kBlock; ov += Footprint::kSquare)
        for (int ou = 0; ou < Footprint::kBlock; ou += Footprint::kSquare) {
          const Footprint::Segment *ea = a.soleEdge(bu, bv, ou, ov), *eb = b.soleEdge(bu, bv, ou, ov);
          ASSERT_EQ(ea == nullptr, eb == nullptr);
          if (ea) {
            EXPECT_EQ(ea->a, eb->a);
            EXPECT_EQ(ea->b, eb->b);
          }
        }
    }
}

TEST(Footprint, MirrorImagesCulledByBoxesAreThoseOfEveryVertex) {
  // The bundled models with flat mirrors (the CAD model's array panels and bus faces, the
  // box-wing's panels, the minisat's faces), lit from many directions, and the box-wing posed.
  std::mt19937_64 rng(41);
  int withImages = 0;
  for (const char* name : {"cad_orbiter.yaml", "gnss_boxwing.yaml", "minisat_box.yaml"}) {
    const Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/" + name);
    std::vector<Optics> optics;
    for (const auto& m : craft.materials) optics.push_back(m.optics);
    std::vector<detail::OutlineMesh> outlines;
    for (const auto& c : craft.components) outlines.push_back(detail::outlineOf(c, optics));
    detail::RayScene scene(craft, 1);
    for (int d = 0; d < 16; ++d) {
      const Vec3 sun = randomUnit(rng);
      scene.setPose(poseFor(craft, sun));
      const auto posed = detail::posedVertices(outlines, scene.bodyFromComponent());
      const PixelArray pa = makePixelArray(scene.posedBounds(), sun, 0.01);
      SCOPED_TRACE(testing::Message() << name << " direction " << d);
      const Footprint culled(outlines, scene.bodyFromComponent(), posed, pa, true);
      const Footprint everyVertex(outlines, scene.bodyFromComponent(), posed, pa, true, false);
      expectSameMarks(culled, everyVertex);
      withImages += culled.mirrorImagesMarked();
    }
  }
  EXPECT_GT(withImages, 30);
}

/// The footprints, culled and vertex by vertex, of a mirror plate with its top face in z = 0
/// (x, y in [-1, 1]) and a thin grey plate whose box is `plate` (centre, size), lit from `sun`.
void expectSameMirrorMarks(const Vec3& sun, const Vec3& plateCentre, const Vec3& plateSize) {
  const Optics mirror = Optics::fromSpecularDiffuse(1.0, 0.0), grey = Optics::fromSpecularDiffuse(0.3, 0.2);
  const Spacecraft craft = craftOf({makeBox(Vec3(0.0, 0.0, -0.005), Vec3(2.0, 2.0, 0.01)), makeBox(plateCentre, plateSize)}, {mirror, grey}, {{0, 0}, {1, 1}});
  std::vector<detail::OutlineMesh> outlines;
  for (const auto& c : craft.components) outlines.push_back(detail::outlineOf(c, {mirror, grey}));
  const std::vector<Rigid3> rest(craft.components.size(), Rigid3::Identity());
  const auto posed = detail::posedVertices(outlines, rest);
  const PixelArray pa = makePixelArray(craft.bounds(), sun, 0.01);
  const Footprint culled(outlines, rest, posed, pa, true);
  const Footprint everyVertex(outlines, rest, posed, pa, true, false);
  EXPECT_TRUE(culled.mirrorImagesMarked());
  expectSameMarks(culled, everyVertex);
}

TEST(Footprint, AMirrorShowsAPlateWhoseImageOnlyGrazesItsRectangle) {
  // The mirror's rectangle is its box seen along the Sun line, one pixel (0.01 m) wider each way,
  // in the array's own axes (turned about the Sun line). A plate 0.5 m above the mirror is slid
  // across, level, until its mirror image's box begins at the rectangle's far side along u moved
  // by `shift`: inside by a hair or by under the culling's own pixel, on it, outside by a hair,
  // by about a pixel, and far. Where the Sun is tilted, the plate's own edges, seen directly,
  // fall elsewhere.
  for (const Vec3& sun : {Vec3(0.0, 0.0, 1.0), Vec3(0.3, 0.0, 1.0).normalized(), Vec3(0.3, 0.1, 1.0).normalized()}) {
    const Vec3 u = makePixelArray(Bounds3{Vec3::Constant(-1.0), Vec3::Constant(1.0)}, sun, 0.01).u;  // (the axes depend on the Sun alone)
    const Vec3 level = Vec3(u.x(), u.y(), 0.0).normalized();  // sliding the plate along it moves its image as far
    double rectHi = -INFINITY;
    for (const double x : {-1.0, 1.0})
      for (const double y : {-1.0, 1.0}) rectHi = std::max(rectHi, Vec3(x, y, 0.0).dot(u) + 0.01);
    const Vec3 size(0.2, 0.2, 0.01), base(0.0, 0.0, 0.5);
    double imageLo = INFINITY;  // of the plate at `base`: its image (x, y, -z) along u
    for (int k = 0; k < 8; ++k) {
      const Vec3 p = base + 0.5 * Vec3((k & 1) ? size.x() : -size.x(), (k & 2) ? size.y() : -size.y(), (k & 4) ? size.z() : -size.z());
      imageLo = std::min(imageLo, Vec3(p.x(), p.y(), -p.z()).dot(u));
    }
    for (const double shift : {-0.009, -0.004, -1e-9, 0.0, 1e-9, 0.004, 0.0099, 0.0101, 0.02, 0.5}) {
      SCOPED_TRACE(testing::Message() << "shift " << shift << " sun " << sun.transpose());
      expectSameMirrorMarks(sun, base + (rectHi + shift - imageLo) / level.dot(u) * level, size);
    }
  }
}

TEST(Footprint, AMirrorShowsAPlateThatJustRisesAboveItsPlane) {
  // A plate whose top face lies at height h over the mirror's plane: only vertices more than the
  // slack (1e-9 m here) in front of it are seen in it, and the box test passes the plate over only
  // when its top lies under the plane. (So near the plane a vertex's image falls on its own direct
  // mark: this holds the test's sign and its margin's pixel scale, the model test above a plate
  // 2 cm up; a box test wrong by a few slacks would not show in the marks.)
  for (const Vec3& sun : {Vec3(0.0, 0.0, 1.0), Vec3(0.3, 0.1, 1.0).normalized()})
    for (const double h : {-1e-6, -1e-12, 0.0, 5e-10, 1e-9, 1.1e-9, 1.3e-9, 2e-9, 1e-6, 0.02}) {
      SCOPED_TRACE(testing::Message() << "h " << h << " sun " << sun.transpose());
      expectSameMirrorMarks(sun, Vec3(0.3, 0.2, h - 0.005), Vec3(0.2, 0.2, 0.01));
    }
}

}  // namespace
}  // namespace pixsrp::test
