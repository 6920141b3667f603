// Curved primitives inside a scene: light a dish reflects onto another component, a dish on a
// sun-tracking articulation, and the exact areas of `check`.
#include <fmt/format.h>

#include <numbers>

#include "curved_closed_forms.h"
#include "pixsrp/geometry/model_check.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

TEST(CurvedScene, MirrorDishSendsItsLightIntoAnAbsorberAtItsFocus) {
  // A mirror dish lit along its axis sends every ray through its focus; a small black disc there
  // takes it all. Nothing escapes, so the total force is the momentum of the light the dish and
  // the disc intercept: P pi R^2 along d, whatever the dish does in between.
  Paraboloid dish;
  dish.vertex_m = Vec3(0.0, 0.0, 0.0);
  dish.rimCenter_m = Vec3(0.0, 0.0, 0.2);
  dish.radius_m = 1.0;
  const double focal = 1.0 / (4.0 * 0.2);
  Disc absorber;
  absorber.center_m = Vec3(0.0, 0.0, focal);
  absorber.normal = Vec3::UnitZ();
  absorber.radius_m = 0.05;
  const SrpModel model(craftOf({dish, absorber}, {Optics{1.0, 1.0}, Optics{0.0, 0.0}}, {{0, 0}, {1, 1}}));
  TraceSettings s;
  s.pitch_m = 2e-3;
  const SrpResult r = model.compute(Vec3::UnitZ(), s);
  EXPECT_LT(relErr(r.force_N, -kP * std::numbers::pi * Vec3::UnitZ()), 2e-4);
  EXPECT_LT(r.escapedPower_W, 1e-9 * r.incidentPower_W);
  EXPECT_EQ(r.hitsPerBounce[1], r.components[0].hits);  // every dish reflection strikes the absorber
  EXPECT_EQ(r.hitsPerBounce[2], 0u);
}

TEST(CurvedScene, SunTrackingDishLooksAtTheSun) {
  // A dish whose axis is the group's normal: tracking turns it to face the Sun, which then lights
  // it along its axis for every Sun in the X-Z plane.
  Paraboloid dish;
  dish.vertex_m = Vec3(0.0, 2.0, 0.0);
  dish.rimCenter_m = Vec3(0.15, 2.0, 0.0);
  dish.radius_m = 0.6;
  Spacecraft craft = craftOf({dish}, {Optics{0.6, 0.3}}, {{0, 0}});
  craft.components[0].articulation = 0;
  Articulation art;
  art.components = {0};
  art.axis = Vec3::UnitY();
  art.normal = Vec3::UnitX();
  art.pivot_m = Vec3(0.0, 2.0, 0.0);
  craft.articulations.push_back(art);
  const SrpModel model(std::move(craft));
  TraceSettings s;
  s.pitch_m = 1e-3;
  for (double eps : {10.0, 90.0, 150.0}) {
    const Vec3 sun(std::sin(eps * std::numbers::pi / 180), 0, std::cos(eps * std::numbers::pi / 180));
    const SrpResult r = model.compute(sun, s);
    EXPECT_LT(relErr(r.force_N, dishAxialForce(0.6, 0.15, sun, Optics{0.6, 0.3})), 2e-4) << eps;
  }
}

TEST(CurvedScene, CheckReportsExactAreas) {
  const std::string yaml = R"(mass: 10
materials:
  a: {reflectivity: 0.5, specularity: 0.5}
  b: {reflectivity: 0.2, specularity: 0.0}
components:
  - cylinder: {base: [0, 0, -1], top: [0, 0, 1], radius: 0.5, caps: true}
    material: a
    back_material: b
  - cone: {base: [0, 0, 1], apex: [0, 0, 1.4], radius: 0.3, cap: false}
    material: a
  - paraboloid: {rim_center: [0, 0, -1.3], vertex: [0, 0, -1.1], radius: 0.6, facing: outward}
    material: b
  - sphere: {center: [2, 0, 0], radius: 0.25}
    material: b
)";
  const ModelSummary s = checkSpacecraft(loadTestYaml(yaml));
  const double pi = std::numbers::pi;
  const double cylinder = 2 * pi * 0.5 * 2 + 2 * pi * 0.25;
  const double cone = pi * 0.3 * std::hypot(0.3, 0.4);
  const double dish = pi * 0.6 / (6 * 0.04) * (std::pow(0.36 + 0.16, 1.5) - 0.216);
  const double sphere = 4 * pi * 0.0625;
  ASSERT_EQ(s.components.size(), 4u);
  EXPECT_NEAR(s.components[0].area_m2, cylinder, 1e-12);
  EXPECT_EQ(s.components[0].primitives, 3u);
  EXPECT_NEAR(s.components[1].area_m2, cone, 1e-12);
  EXPECT_NEAR(s.components[2].area_m2, dish, 1e-12);
  EXPECT_NEAR(s.components[3].area_m2, sphere, 1e-12);
  EXPECT_NEAR(s.materials[0].front_m2, cylinder + cone, 1e-12);
  EXPECT_NEAR(s.materials[0].back_m2, cone, 1e-12);
  EXPECT_NEAR(s.materials[1].back_m2, cylinder + dish + sphere, 1e-12);
  EXPECT_NEAR(s.area_m2, cylinder + cone + dish + sphere, 1e-12);
  // Exact bounds: the cone's apex on top, the dish's rim below.
  EXPECT_NEAR(s.bounds.hi.z(), 1.4, 1e-12);
  EXPECT_NEAR(s.bounds.lo.z(), -1.3, 1e-12);
  EXPECT_NEAR(s.bounds.hi.x(), 2.25, 1e-12);
}

TEST(CurvedScene, DeepDishBoundsIncludeItsBulge) {
  // Seen across its axis a dish deeper than its focal length bulges past its rim circle.
  Paraboloid dish;
  dish.vertex_m = Vec3::Zero();
  dish.rimCenter_m = Vec3(1.0, 0.0, 1.0);  // axis at 45 deg in X-Z
  dish.radius_m = 0.5;
  const Bounds3 b = bounds(dish);
  const TriangleMesh fine = tessellate(dish, 512);
  const Bounds3 t = bounds(fine);
  EXPECT_LT((b.lo - t.lo).maxCoeff(), 1e-12);
  EXPECT_LT((t.hi - b.hi).maxCoeff(), 1e-12);
  EXPECT_LT((t.lo - b.lo).cwiseAbs().maxCoeff(), 1e-4);  // and tight
  EXPECT_LT((t.hi - b.hi).cwiseAbs().maxCoeff(), 1e-4);
}

}  // namespace
}  // namespace pixsrp::test
