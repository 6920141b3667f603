// Ties at a closed mesh's edges and corners (trace/edge_ties.h): a ray through an edge meets the
// face it enters by and a face it would leave by at one ray parameter, and Embree may keep either.
// Seen from outside, the tie goes to the face met from the front; a ray from inside, or a hit
// away from every edge, keeps its face; an open mesh is left alone.
#include <gtest/gtest.h>

#include <numbers>

#include "pixsrp/sun.h"
#include "test_util.h"
#include "trace/edge_ties.h"
#include "trace/embree_scene.h"
#include "trace/outline.h"

namespace pixsrp::test {
namespace {

const Optics kGrey = Optics::fromSpecularDiffuse(0.3, 0.2);

/// The unit cube about the origin as the tracer sees it: its outline (welded, with its edges).
struct Cube {
  Spacecraft craft = craftOf({makeBox(Vec3::Zero(), Vec3::Ones())}, {kGrey}, {{0, 0}});
  std::vector<detail::OutlineMesh> outlines{detail::outlineOf(craft.components[0], {kGrey})};
  detail::EdgeTies ties{outlines};

  const TriangleMesh& mesh() const { return std::get<TriangleMesh>(craft.components[0].shape); }
  Vec3 normal(std::uint32_t t) const { return frontNormal(mesh(), t); }
  /// A triangle of the face with outward normal n that has `point` on its boundary or inside.
  std::uint32_t triangleAt(const Vec3& n, const Vec3& point) const {
    for (std::uint32_t t = 0; t < mesh().size(); ++t) {
      if (normal(t).dot(n) < 0.99) continue;
      const auto& tri = mesh().triangles[t];
      const Vec3 a = mesh().vertices_m[tri[0]], b = mesh().vertices_m[tri[1]], c = mesh().vertices_m[tri[2]];
      const Vec3 area = (b - a).cross(c - a);
      const double wa = (b - point).cross(c - point).dot(area), wb = (c - point).cross(a - point).dot(area),
                   wc = (a - point).cross(b - point).dot(area);
      if (wa >= -1e-12 && wb >= -1e-12 && wc >= -1e-12) return t;
    }
    ADD_FAILURE() << "no triangle of face " << n.transpose() << " at " << point.transpose();
    return 0;
  }
};

constexpr double kSlack_m = 1e-6;

TEST(EdgeTies, AnEdgeSeenFromOutsideGoesToTheFaceMetFromTheFront) {
  const Cube cube;
  ASSERT_TRUE(cube.ties.any());
  ASSERT_TRUE(cube.ties.closed(0));
  // Down across the top edge of the +X face: the ray touches the cube at the edge point only,
  // where it meets the top face from the front and the +X face from behind.
  const Vec3 edge(0.5, 0.1, 0.5), dir = Vec3(1.0, 0.0, -0.2).normalized();
  for (double off : {0.0, 3e-7, -3e-7}) {  // on the edge, and within the float error either side
    const Vec3 origin = edge + Vec3(0.0, 0.0, off) - 3.0 * dir;
    const std::uint32_t side = cube.triangleAt(Vec3::UnitX(), Vec3(0.5, 0.1, 0.5));
    const std::uint32_t got = cube.ties.settle(0, side, origin, dir, kSlack_m);
    EXPECT_GT(cube.normal(got).dot(Vec3::UnitZ()), 0.99) << "offset " << off;
    EXPECT_LT(cube.normal(got).dot(dir), 0.0);
    // The face met from the front stands.
    EXPECT_EQ(cube.ties.settle(0, got, origin, dir, kSlack_m), got);
  }
}

TEST(EdgeTies, ACornerSeenFromOutsideGoesToAFaceMetFromTheFront) {
  const Cube cube;
  const Vec3 corner(0.5, 0.5, 0.5), dir = Vec3(1.0, -0.3, -0.2).normalized();  // +X from behind, +Y and +Z from the front
  const Vec3 origin = corner - 3.0 * dir;
  const std::uint32_t side = cube.triangleAt(Vec3::UnitX(), corner);
  const std::uint32_t got = cube.ties.settle(0, side, origin, dir, kSlack_m);
  EXPECT_LT(cube.normal(got).dot(dir), 0.0);
  EXPECT_TRUE(cube.normal(got).dot(Vec3::UnitY()) > 0.99 || cube.normal(got).dot(Vec3::UnitZ()) > 0.99);
}

// RayScene::settleTie takes a ray in B into the frame of an articulated cube, posed a quarter
// turn about Y: flattened into the top scene (the cube alone in its group) and instanced (a
// sphere beside it in the group).
TEST(EdgeTies, AnArticulatedCubeIsSettledInItsOwnFrame) {
  const Cube cube;
  const std::uint32_t side = cube.triangleAt(Vec3::UnitX(), Vec3(0.5, 0.1, 0.5));
  const Vec3 edge(0.5, 0.1, 0.5), dir = Vec3(1.0, 0.0, -0.2).normalized();  // in the cube's frame
  for (bool instanced : {false, true}) {
    std::vector<Shape> shapes{makeBox(Vec3::Zero(), Vec3::Ones())};
    if (instanced) {
      Sphere ball;
      ball.center_m = Vec3(0.0, 3.0, 0.0);
      ball.radius_m = 0.2;
      shapes.push_back(ball);
    }
    Spacecraft craft = craftOf(shapes, {kGrey}, std::vector<std::pair<int, int>>(shapes.size(), {0, 0}));
    Articulation art;
    for (std::size_t c = 0; c < shapes.size(); ++c) {
      craft.components[c].articulation = 0;
      art.components.push_back(static_cast<int>(c));
    }
    craft.articulations.push_back(art);
    std::vector<detail::OutlineMesh> outlines;
    for (const Component& c : craft.components) outlines.push_back(detail::outlineOf(c, {kGrey}));
    detail::RayScene scene(craft, 1, &outlines);
    ASSERT_EQ(scene.instances(), instanced);
    Rigid3 bodyFromGroup = Rigid3::Identity();
    bodyFromGroup.linear() = Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitY()).toRotationMatrix();
    bodyFromGroup.translation() = Vec3(0.2, -0.1, 0.3);
    scene.setPose({bodyFromGroup});
    const Vec3 origin_B = bodyFromGroup * (edge - 3.0 * dir), dir_B = bodyFromGroup.linear() * dir;
    const unsigned inst = static_cast<unsigned>(craft.components.size());
    const unsigned got = scene.settleTie(inst, 0, side, origin_B, dir_B);
    EXPECT_GT(cube.normal(got).dot(Vec3::UnitZ()), 0.99) << (instanced ? "instanced" : "flattened");
    // From inside the posed cube through the same edge: it stands.
    EXPECT_EQ(scene.settleTie(inst, 0, side, bodyFromGroup * Vec3::Zero(), bodyFromGroup.linear() * Vec3(1.0, 0.0, 1.0).normalized()), side);
  }
}

TEST(EdgeTies, HitsFromInsideOrAwayFromTheEdgesStand) {
  const Cube cube;
  // From the centre through the top edge of the +X face: both faces there are met from behind.
  const Vec3 dir = Vec3(1.0, 0.0, 1.0).normalized();
  const std::uint32_t side = cube.triangleAt(Vec3::UnitX(), Vec3(0.5, 0.0, 0.5));
  EXPECT_EQ(cube.ties.settle(0, side, Vec3::Zero(), dir, kSlack_m), side);
  // From inside, through the +X face well inside it.
  const std::uint32_t mid = cube.triangleAt(Vec3::UnitX(), Vec3(0.5, 0.3, -0.2));
  EXPECT_EQ(cube.ties.settle(0, mid, Vec3(0.0, 0.3, -0.2), Vec3::UnitX(), kSlack_m), mid);
  // Past the edge by more than the slack: no tie, whichever face Embree reported.
  const Vec3 down = Vec3(1.0, 0.0, -0.2).normalized();
  const Vec3 origin = Vec3(0.5, 0.1, 0.5 - 1e-4) - 3.0 * down;
  EXPECT_EQ(cube.ties.settle(0, side, origin, down, kSlack_m), side);
}

TEST(EdgeTies, AnOpenMeshIsLeftAlone) {
  const Spacecraft plate = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)}, {kGrey}, {{0, 0}});
  const std::vector<detail::OutlineMesh> outlines{detail::outlineOf(plate.components[0], {kGrey})};
  const detail::EdgeTies ties(outlines);
  EXPECT_FALSE(ties.any());
  EXPECT_FALSE(ties.closed(0));
  // Up through the plate's diagonal, from behind.
  EXPECT_EQ(ties.settle(0, 1, Vec3(0.1, 0.1, -1.0), Vec3::UnitZ(), kSlack_m), 1u);
}

// The tracer, where a pixel's ray runs through an edge in float: the minisat box of
// models/minisat_box.yaml at lat -40, lon -130, uniform 5 mm, where Embree reported one primary
// hit on the top face seen from below, at its edge with the -X face (before the ties were
// settled; its light went into the box). Every hit now lies on a face it lights from outside.
TEST(EdgeTies, NoPixelLightsAClosedMeshFromInside) {
  const Vec3 center(0.0, 0.0, 0.03), half(0.55, 0.55, 0.4);
  const SrpModel model(craftOf({makeBox(center, 2.0 * half)}, {Optics::fromSpecularDiffuse(1.0, 0.0)}, {{0, 0}}));
  TraceSettings s;
  s.pitch_m = 5e-3;
  s.adaptive = false;
  s.bounces = 0;
  TraceExecution run;
  run.recordHits = true;
  const SrpResult r = model.compute(sunFromLatLon(-40.0, -130.0), s, run);
  ASSERT_GT(r.hits.size(), 60000u);
  std::size_t onEdges = 0;
  for (const HitRecord& h : r.hits) {
    // The faces the hit lies on (two at an edge): its lit normal is the outward one of one of them.
    bool outward = false;
    int faces = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {-1.0, 1.0}) {
        if (std::abs(h.point_B[axis] - center[axis] - side * half[axis]) > 1e-6) continue;
        ++faces;
        outward = outward || h.normal_B.dot(side * Vec3::Unit(axis)) > 0.99;
      }
    onEdges += faces > 1;
    ASSERT_GE(faces, 1) << h.point_B.transpose();
    EXPECT_TRUE(outward) << "lit from inside at " << h.point_B.transpose() << ", lit normal " << h.normal_B.transpose();
  }
  EXPECT_GE(onEdges, 1u);
}

}  // namespace
}  // namespace pixsrp::test
