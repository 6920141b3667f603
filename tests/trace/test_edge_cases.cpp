// Numeric edge cases: the Sun exactly along an axis or a face, grazing incidence, rays
// through the shared edges and vertices of a mesh, a tiny part at a fine pitch, a 100 m truss at a
// coarse one, and a model far from the origin. Each against its closed form (or the silhouette
// oracle) for a fully absorbing model: F = -P A_sil s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "pixsrp/geometry/articulation.h"
#include "pixsrp/geometry/silhouette.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

const Optics kBlack = Optics::fromSpecularDiffuse(0.0, 0.0);

TriangleMesh translated(TriangleMesh m, const Vec3& by) {
  for (Vec3& v : m.vertices_m) v += by;
  return m;
}

/// A square plate of side 1 m in z = 0 made of an n x n grid of squares, each split along a
/// diagonal, plus a fan of triangles about its centre vertex: many shared edges and vertices.
TriangleMesh finelyCutPlate(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices_m.emplace_back(-0.5 + static_cast<double>(i) / n, -0.5 + static_cast<double>(j) / n, 0.0);
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        m.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        m.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  return m;
}

Vec3 traced(const Spacecraft& craft, const Vec3& sun, double pitch_m, bool adaptive = true) {
  const SrpModel model(craft);
  TraceSettings s;
  s.pitch_m = pitch_m;
  s.adaptive = adaptive;
  return model.compute(sun, s).force_N;
}

TEST(EdgeCases, SunExactlyAlongAnAxisOrAFace) {
  const Spacecraft cube = craftOf({makeBox(Vec3::Zero(), Vec3(1.0, 1.0, 1.0))}, {kBlack}, {{0, 0}});
  for (const Vec3& s : {Vec3(Vec3::UnitX()), Vec3(-Vec3::UnitZ()), Vec3(Vec3(1.0, 1.0, 0.0).normalized())}) {
    const double area = std::abs(s.x()) + std::abs(s.y()) + std::abs(s.z());  // edge-on faces add nothing
    const Vec3 f = traced(cube, s, 5e-3);
    ASSERT_TRUE(f.allFinite());
    EXPECT_LT(relErr(f, -kP * area * s), 1e-3) << s.transpose();
  }
  // A lone plate with the Sun in its plane: no light, no force, nothing undefined.
  const Spacecraft plate = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)}, {kBlack}, {{0, 0}});
  const SrpModel model(plate);
  TraceSettings st;
  st.pitch_m = 5e-3;
  const SrpResult r = model.compute(Vec3::UnitX(), st);
  EXPECT_EQ(r.hitsPerBounce[0], 0u);
  EXPECT_EQ(r.force_N, Vec3::Zero());
}

TEST(EdgeCases, GrazingIncidenceConverges) {
  // 89.5 deg from the normal: the plate is a 1 m x 8.7 mm strip seen from the Sun.
  const double theta = 89.5 * M_PI / 180.0;
  const Vec3 s(std::sin(theta), 0.0, std::cos(theta));
  const Spacecraft plate = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)}, {Optics::fromSpecularDiffuse(0.3, 0.2)}, {{0, 0}});
  const Vec3 exact = flatPlateForce(1.0, Vec3::UnitZ(), s, Optics::fromSpecularDiffuse(0.3, 0.2));
  std::vector<double> errors;
  for (double pitch : {1e-3, 5e-4, 2.5e-4}) errors.push_back(relErr(traced(plate, s, pitch), exact));
  SCOPED_TRACE(fmt::format("errors {:.2e} {:.2e} {:.2e}", errors[0], errors[1], errors[2]));
  EXPECT_LT(errors[2], 1e-3);
  EXPECT_LT(errors[2], errors[0]);
}

TEST(EdgeCases, RaysThroughSharedEdgesAndVerticesNeitherLeakNorDoubleCount) {
  // Every pixel that meets the plate meets exactly one of its triangles, whichever way it is cut:
  // the same hits as the two-triangle plate, with pixel rays passing exactly through vertices
  // and along edges (the grid spacing is a whole number of pitches, head-on).
  const Spacecraft coarse = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)}, {kBlack}, {{0, 0}});
  const Spacecraft fine = craftOf({finelyCutPlate(40)}, {kBlack}, {{0, 0}});
  for (const Vec3& s : {Vec3(Vec3::UnitZ()), Vec3(Vec3(0.3, 0.4, 1.0).normalized()), Vec3(-Vec3::UnitZ())}) {
    TraceSettings st;
    st.pitch_m = 2.5e-3;  // 10 pixels to a grid square
    st.adaptive = false;
    const SrpResult a = SrpModel(coarse).compute(s, st), b = SrpModel(fine).compute(s, st);
    EXPECT_EQ(a.hitsPerBounce[0], b.hitsPerBounce[0]) << s.transpose();
    EXPECT_LT(relErr(b.force_N, -kP * std::abs(s.z()) * s), 2e-3);
  }
  // A closed cube cut the same way on every face: no ray slips through an edge into it.
  TriangleMesh cube;
  for (int face = 0; face < 6; ++face) {
    TriangleMesh side = finelyCutPlate(8);
    const int axis = face / 2;
    const double sign = face % 2 ? -1.0 : 1.0;
    Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
    if (axis == 0) rot = Eigen::AngleAxisd(sign * M_PI / 2, Vec3::UnitY()).toRotationMatrix();
    if (axis == 1) rot = Eigen::AngleAxisd(-sign * M_PI / 2, Vec3::UnitX()).toRotationMatrix();
    if (axis == 2 && sign < 0) rot = Eigen::AngleAxisd(M_PI, Vec3::UnitX()).toRotationMatrix();
    const auto base = static_cast<std::uint32_t>(cube.vertices_m.size());
    for (const Vec3& v : side.vertices_m) cube.vertices_m.push_back(rot * (v + Vec3(0, 0, 0.5)));
    for (const auto& t : side.triangles) cube.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  const Spacecraft closed = craftOf({cube}, {kBlack}, {{0, 0}});
  const Vec3 s = Vec3(0.2, -0.5, 0.7).normalized();
  EXPECT_LT(relErr(traced(closed, s, 2.5e-3, false), -kP * (0.2 + 0.5 + 0.7) / Vec3(0.2, -0.5, 0.7).norm() * s), 1e-3);
}

TEST(EdgeCases, ArticulatedMeshFlattenedIntoTheSceneNeitherLeaksNorDoubleCounts) {
  // A sun-tracking plate is a mesh the scene flattens into its top level, posed in double for
  // each direction (embree_scene.h). Its pixels are those of the same plate baked in the body
  // where the Sun turns it, one for one; cut finely or in two, its pixels meet exactly one
  // triangle each; and it faces the Sun, F = -P A cos(beta) s with cos(beta) the Sun's length
  // in the plane the plate turns in (X-Z).
  //
  // Turned out of the axes, the fine plate's rim is its edge vertices each rounded to float on
  // its own: no longer one straight line, it takes up to a few pixels of 156 000 more or fewer
  // than the coarse plate's four corners do (the baked plate the same, so no ray leaks
  // through an edge; shared edges are watertight in Embree's robust mode).
  const auto tracking = [](TriangleMesh plate) {
    Spacecraft craft = craftOf({std::move(plate)}, {kBlack}, {{0, 0}});
    Articulation a;
    a.name = "wing";
    a.components = {0};
    a.axis = Vec3::UnitY();
    a.normal = Vec3::UnitZ();
    craft.articulations.push_back(a);
    craft.components[0].articulation = 0;
    return craft;
  };
  const Spacecraft coarse = tracking(squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)), fine = tracking(finelyCutPlate(40));
  for (const Vec3& s : {Vec3(Vec3(0.3, 0.0, 1.0).normalized()), Vec3(Vec3(0.3, 0.4, 1.0).normalized()), Vec3(Vec3(-0.6, 0.2, -0.7).normalized()),
                        Vec3(Vec3(0.5, -0.3, -0.8).normalized())}) {
    TraceSettings st;
    st.pitch_m = 2.5e-3;
    st.adaptive = false;
    TriangleMesh baked = finelyCutPlate(40);
    const Rigid3 wingPose = poseFor(fine, s)[0];
    for (Vec3& v : baked.vertices_m) v = wingPose * v;
    const SrpResult a = SrpModel(coarse).compute(s, st), b = SrpModel(fine).compute(s, st),
                    c = SrpModel(craftOf({baked}, {kBlack}, {{0, 0}})).compute(s, st);
    EXPECT_EQ(b.hitsPerBounce[0], c.hitsPerBounce[0]) << s.transpose();
    EXPECT_LT(relErr(b.force_N, c.force_N), 1e-12) << s.transpose();
    EXPECT_LE(std::llabs(static_cast<long long>(a.hitsPerBounce[0]) - static_cast<long long>(b.hitsPerBounce[0])), 4) << s.transpose();
    const double cosBeta = std::hypot(s.x(), s.z());
    EXPECT_LT(relErr(b.force_N, -kP * cosBeta * s), 2e-3) << s.transpose();
  }
}

TEST(EdgeCases, TinyPartAtATenthOfAMillimetre) {
  const Spacecraft part = craftOf({makeBox(Vec3(0.003, -0.002, 0.001), Vec3(0.01, 0.01, 0.01))}, {kBlack}, {{0, 0}});
  const Vec3 s = Vec3(0.6, -0.3, 0.74).normalized();
  const Vec3 exact = -kP * 1e-4 * (std::abs(s.x()) + std::abs(s.y()) + std::abs(s.z())) * s;
  const double coarse = relErr(traced(part, s, 4e-4), exact), fine = relErr(traced(part, s, 1e-4), exact);
  SCOPED_TRACE(fmt::format("errors {:.2e} (0.4 mm), {:.2e} (0.1 mm)", coarse, fine));
  EXPECT_LT(fine, 1e-3);
  EXPECT_LT(fine, coarse);
}

TEST(EdgeCases, HundredMetreTrussAtOneCentimetre) {
  // Four 100 m longerons 1 m apart with cross-bars every 10 m, 10 cm square sections.
  std::vector<Shape> bars;
  for (double y : {-0.5, 0.5})
    for (double z : {-0.5, 0.5}) bars.push_back(makeBox(Vec3(0.0, y, z), Vec3(100.0, 0.1, 0.1)));
  for (int k = 0; k <= 10; ++k) bars.push_back(makeBox(Vec3(-50.0 + 10.0 * k, 0.0, 0.5), Vec3(0.1, 0.9, 0.1)));
  const Spacecraft truss = craftOf(bars, {kBlack}, std::vector<std::pair<int, int>>(bars.size(), {0, 0}), 5000.0);
  const Vec3 s = Vec3(0.15, 0.4, 0.9).normalized();
  const double area = silhouetteArea_m2(truss, s);
  const Vec3 f = traced(truss, s, 1e-2);
  SCOPED_TRACE(fmt::format("silhouette {:.4f} m^2", area));
  EXPECT_LT(relErr(f, -kP * area * s), 2e-3);
}

TEST(EdgeCases, ModelFarFromTheOrigin) {
  // The same part 20 km from the body frame's origin (a model written in some outer frame): the
  // same force as at the origin, to the pixel array's own error.
  const Vec3 far(1.2e4, -2.0e4, 5.0e3);
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1.0, 0.6, 0.3));
  const Vec3 s = Vec3(0.3, 0.5, -0.8).normalized();
  const Vec3 exact = -kP * (0.18 * std::abs(s.x()) + 0.3 * std::abs(s.y()) + 0.6 * std::abs(s.z())) * s;
  const Vec3 atOrigin = traced(craftOf({box}, {kBlack}, {{0, 0}}), s, 2e-3);
  const Vec3 atFar = traced(craftOf({translated(box, far)}, {kBlack}, {{0, 0}}, 100.0, far), s, 2e-3);
  SCOPED_TRACE(fmt::format("errors {:.2e} at the origin, {:.2e} far away", relErr(atOrigin, exact), relErr(atFar, exact)));
  EXPECT_LT(relErr(atOrigin, exact), 1e-3);
  EXPECT_LT(relErr(atFar, exact), 1e-3);
}

TEST(EdgeCases, MeshOfTwoMillionTriangles) {
  // An octahedron subdivided nine times onto a 0.5 m sphere: 2 097 152 triangles, whose silhouette
  // is the circle's area less the polygon's shortfall (below 2e-5 here).
  TriangleMesh m = subdividedOctahedron(9);
  for (Vec3& v : m.vertices_m) v *= 0.5;
  ASSERT_EQ(m.triangles.size(), 2097152u);
  const Vec3 s = Vec3(0.3, 0.2, 0.93).normalized();
  const Vec3 f = traced(craftOf({std::move(m)}, {kBlack}, {{0, 0}}), s, 2e-3);
  EXPECT_LT(relErr(f, -kP * M_PI * 0.25 * s), 5e-4);
}

TEST(EdgeCases, BoxWingFarFromTheOriginKeepsItsForceAndTorque) {
  // The bundled box-wing (boxes, polygons, a native cylinder, sun-tracking wings) moved 20 km:
  // force and torque about its (moved) centre of mass as at home, to a part in 10^5.
  Spacecraft home = loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml");
  Spacecraft far = home;
  const Vec3 by(1.2e4, -2.0e4, 5.0e3);
  for (Component& c : far.components) {
    if (auto* mesh = std::get_if<TriangleMesh>(&c.shape)) *mesh = translated(*mesh, by);
    if (auto* cyl = std::get_if<Cylinder>(&c.shape)) cyl->base_m += by, cyl->top_m += by;
  }
  for (Articulation& a : far.articulations) a.pivot_m += by;
  for (Emitter& e : far.emitters)  // the antenna beam's point of departure moves with the rest
    if (e.position_m) *e.position_m += by;
  far.centerOfMass_m += by;
  const Vec3 s = Vec3(0.4, -0.3, 0.85).normalized();
  TraceSettings st;
  st.pitch_m = 5e-3;
  const SrpResult a = SrpModel(home).compute(s, st), b = SrpModel(far).compute(s, st);
  EXPECT_LT(relErr(b.force_N, a.force_N), 1e-5);
  EXPECT_LT(relErr(b.torque_Nm, a.torque_Nm), 1e-4);
  EXPECT_NEAR(static_cast<double>(b.hitsPerBounce[0]), static_cast<double>(a.hitsPerBounce[0]), 1e-5 * static_cast<double>(a.hitsPerBounce[0]));
}

}  // namespace
}  // namespace pixsrp::test
