// A sphere against F = P pi r^2 (1 + 4/9 nu (1 - mu)) along -s (closed form in
// curved_closed_forms.h): the error must shrink with the pitch and be below 2e-4 at 1 mm, r = 1 m.
#include <fmt/format.h>

#include "curved_closed_forms.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

TEST(Sphere, ErrorShrinksWithPitchForEveryOptics) {
  Sphere sphere;
  sphere.center_m = Vec3(0.2, -0.1, 0.3);
  sphere.radius_m = 1.0;
  const Vec3 sun = Vec3(0.3, -0.5, 0.8).normalized();
  for (const Optics& o : {Optics{0.0, 0.0}, Optics{1.0, 1.0}, Optics{1.0, 0.0}, Optics{0.6, 0.3}}) {
    const SrpModel model(craftOf({sphere}, {o}, {{0, 0}}));
    const std::vector<double> errors = errorsByPitch(model, sun, sphereForce(1.0, sun, o));
    printErrors(fmt::format("sphere r 1 m, nu {} mu {}, 8/4/1 mm", o.reflectivity, o.specularity), errors);
    SCOPED_TRACE(fmt::format("nu {} mu {}: {:.2e} {:.2e} {:.2e}", o.reflectivity, o.specularity, errors[0], errors[1], errors[2]));
    EXPECT_LT(errors[2], 2e-4);
    EXPECT_LT(errors[2], 0.5 * errors[0]);
  }
}

TEST(Sphere, TorqueAboutCentreOfMassIsLeverArmCrossForce) {
  // Every element's force on a uniform sphere passes through its centre only for the absorbed
  // and specular parts; the diffuse part is along the normal too, so the total acts at the centre.
  Sphere sphere;
  sphere.center_m = Vec3(0.0, 2.0, 0.0);
  sphere.radius_m = 0.5;
  const Optics o{0.7, 0.4};
  const SrpModel model(craftOf({sphere}, {o}, {{0, 0}}));
  TraceSettings s;
  s.pitch_m = 2e-3;
  const Vec3 sun = Vec3(1.0, 0.2, 0.3).normalized();
  const SrpResult r = model.compute(sun, s);
  // Not exact: the pixels sample the disc of the silhouette a little unevenly.
  EXPECT_LT(relErr(r.torque_Nm, sphere.center_m.cross(r.force_N)), 5e-5);
}

TEST(Sphere, InwardFacingSphereShowsItsBackMaterialOutside) {
  // facing inward: the outside is the back; a black front and a white back behave as a white sphere.
  Sphere sphere;
  sphere.radius_m = 1.0;
  sphere.facing = Facing::Inward;
  const Optics black{0.0, 0.0}, white{1.0, 0.0};
  const SrpModel model(craftOf({sphere}, {black, white}, {{0, 1}}));
  TraceSettings s;
  s.pitch_m = 4e-3;
  EXPECT_LT(relErr(model.compute(Vec3::UnitZ(), s).force_N, sphereForce(1.0, Vec3::UnitZ(), white)), 1e-3);
}

}  // namespace
}  // namespace pixsrp::test

namespace pixsrp::test {
namespace {

TEST(Sphere, RecordedHitsLieOnTheSurfaceWithRadialNormals) {
  // The hit Embree finds in float is solved again in double along the double ray.
  Sphere sphere;
  sphere.center_m = Vec3(3.0, -2.0, 1.0);
  sphere.radius_m = 0.75;
  const SrpModel model(craftOf({sphere}, {Optics{0.9, 1.0}}, {{0, 0}}));
  TraceSettings s;
  s.pitch_m = 1e-2;
  TraceExecution run;
  run.recordHits = true;
  const SrpResult r = model.compute(Vec3(0.2, 0.9, -0.4).normalized(), s, run);
  ASSERT_GT(r.hits.size(), 10000u);
  double worstRadius = 0.0, worstNormal = 0.0;
  for (const HitRecord& h : r.hits) {
    worstRadius = std::max(worstRadius, std::abs((h.point_B - sphere.center_m).norm() - sphere.radius_m));
    worstNormal = std::max(worstNormal, (h.normal_B - (h.point_B - sphere.center_m).normalized()).norm());
  }
  EXPECT_LT(worstRadius, 1e-12);
  EXPECT_LT(worstNormal, 1e-12);
}

}  // namespace
}  // namespace pixsrp::test
