// Articulated wings: sun_tracking faces the Sun for every Sun in the X-Z plane; fixed_deg keeps its angle.
#include <fmt/format.h>

#include <numbers>

#include "pixsrp/geometry/articulation.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/sun.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

// A 2 m x 1 m wing (area 2 m^2) on a Y-axis yoke, front normal +X at angle 0, away from the pivot.
std::string wingYaml(const std::string& mode) {
  return fmt::format(R"(
mass: 500
center_of_mass: [0, 0, 0]
materials:
  cells: {{reflectivity: 0.28, specularity: 0.85}}
  back: {{specular: 0.0, diffuse: 0.1}}
components:
  - name: wing
    polygon: [[0, 1.0, -0.5], [0, 3.0, -0.5], [0, 3.0, 0.5], [0, 1.0, 0.5]]
    material: cells
    back_material: back
articulations:
  - name: array
    components: [wing]
    axis: [0, 1, 0]
    pivot: [0, 0.2, 0]
    normal: [1, 0, 0]
    mode: {}
)",
                     mode);
}

TEST(Articulation, SunTrackingFacesTheSunInTheXZPlane) {
  const Spacecraft craft = loadTestYaml(wingYaml("sun_tracking"));
  const Optics cells = craft.materials[0].optics;
  const SrpModel model{Spacecraft(craft)};
  TraceSettings s;
  s.pitch_m = 2e-3;
  for (double angle = -180.0; angle < 180.0; angle += 22.5) {
    const double a = angle * std::numbers::pi / 180.0;
    const Vec3 sun(std::sin(a), 0.0, std::cos(a));
    EXPECT_NEAR(articulationAngle_rad(craft.articulations[0], sun), std::remainder(a - std::numbers::pi / 2, 2 * std::numbers::pi), 1e-12);
    const SrpResult r = model.compute(sun, s);
    // Facing the Sun: F = -P A (1 + rho_s + 2/3 rho_d) s, intercepting its whole area.
    const Vec3 want = flatPlateForce(2.0, sun, sun, cells);
    EXPECT_LT(relErr(r.force_N, want), 1e-6) << "sun angle " << angle;
    EXPECT_NEAR(r.interceptedArea_m2, 2.0, 1e-6) << "sun angle " << angle;
    // The resultant acts at the wing centre, on the axis at y = 2: T = (0, 2, 0) x F.
    EXPECT_LT(relErr(r.torque_Nm, Vec3(0, 2.0, 0).cross(want)), 1e-6);
  }
}

TEST(Articulation, SunTrackingForASunOffTheXZPlane) {
  // The axis allows only a rotation about Y: the wing turns to the Sun's X-Z projection.
  const Spacecraft craft = loadTestYaml(wingYaml("sun_tracking"));
  const Vec3 sun = Vec3(0.5, 0.4, -0.6).normalized();
  const Rigid3 xf = poseFor(craft, sun)[0];
  const Vec3 normal = xf.linear() * Vec3::UnitX();
  const Vec3 projected = Vec3(sun.x(), 0, sun.z()).normalized();
  EXPECT_LT((normal - projected).norm(), 1e-12);
}

TEST(Articulation, FixedAngleKeepsItsAngle) {
  const Spacecraft craft = loadTestYaml(wingYaml("{fixed_deg: 30}"));
  const SrpModel model{Spacecraft(craft)};
  // Rotation of +30 deg about +Y takes the +X normal to (cos 30, 0, -sin 30).
  const double t = 30.0 * std::numbers::pi / 180.0;
  const Vec3 n(std::cos(t), 0.0, -std::sin(t));
  TraceSettings s;
  s.pitch_m = 1e-3;
  for (const Vec3& sun : {Vec3(1, 0, 0), Vec3(0.6, 0, 0.8), Vec3(-0.3, 0.2, -0.9).normalized(), sunFromEps(120.0)}) {
    const SrpResult r = model.compute(sun, s);
    const bool front = sun.dot(n) > 0;
    const Vec3 want = flatPlateForce(2.0, front ? n : Vec3(-n), sun, craft.materials[front ? 0 : 1].optics);
    EXPECT_LT(relErr(r.force_N, want), 1e-3) << sun.transpose();
  }
}

TEST(Articulation, NonNominalAttitudeKeepsArraysOnTheNominalSun) {
  // Arrays set for the nominal Sun at eps = 60, light from the Sun perturbed by 10 deg:
  // the wing keeps the nominal normal s0 and is lit at 10 deg incidence.
  const Spacecraft craft = loadTestYaml(wingYaml("sun_tracking"));
  const SrpModel model{Spacecraft(craft)};
  TraceSettings s;
  s.pitch_m = 1e-3;
  const Vec3 s0 = sunFromEps(60.0), sun = sunFromEpsPerturbed(60.0, 10.0);
  EXPECT_NEAR(s0.dot(sun), std::cos(10.0 * std::numbers::pi / 180.0), 1e-12);
  const SrpResult r = model.compute(sun, s0, s);
  EXPECT_LT(relErr(r.force_N, flatPlateForce(2.0, s0, sun, craft.materials[0].optics)), 1e-3);
}

}  // namespace
}  // namespace pixsrp::test
