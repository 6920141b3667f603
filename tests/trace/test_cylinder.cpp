// A closed cylinder at several Sun angles against its side's closed form plus its lit cap
// (derivation in curved_closed_forms.h), and the side's closed form against van der Ha and
// Lappas 2007, Table 1: a spin-averaged plate equals a cylinder side of the same area (their VII.A).
#include <fmt/format.h>

#include <numbers>

#include "curved_closed_forms.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

const std::vector<Optics> kOptics = {{0.0, 0.0}, {1.0, 1.0}, {1.0, 0.0}, {0.6, 0.3}};

TEST(Cylinder, SideClosedFormEqualsVanDerHaLappasTable1) {
  const double r = 0.7, h = 1.3;
  const Vec3 axis = Vec3(0.2, -0.4, 1.0).normalized();
  for (const Optics& o : kOptics)
    for (double gamma_deg : {5.0, 30.0, 60.0, 90.0, 120.0, 175.0}) {
      // A Sun at aspect angle gamma from the axis, in an arbitrary plane through it.
      const Vec3 across = axis.unitOrthogonal();
      const double g = gamma_deg * std::numbers::pi / 180.0;
      const Vec3 sun = std::cos(g) * axis + std::sin(g) * across;
      const Vec3 ours = cylinderSideForce(r, h, axis, sun, o);
      const Vec3 theirs = vanDerHaLappasSideForce(2.0 * std::numbers::pi * r * h, axis, sun, o);
      EXPECT_LT(relErr(ours, theirs), 1e-14) << gamma_deg;
    }
}

Vec3 closedCylinderForce(const Cylinder& c, const Vec3& sun, const Optics& o) {
  const Vec3 a = c.axis();
  Vec3 f = cylinderSideForce(c.radius_m, c.height_m(), a, sun, o);
  const double cosTheta = sun.dot(a);
  if (cosTheta != 0.0) f += flatPlateForce(std::numbers::pi * c.radius_m * c.radius_m, cosTheta > 0 ? a : Vec3(-a), sun, o);
  return f;
}

TEST(Cylinder, ClosedCylinderErrorShrinksWithPitch) {
  Cylinder cyl;
  cyl.base_m = Vec3(0.1, 0.2, -0.5);
  cyl.top_m = Vec3(0.3, -0.1, 0.6);
  cyl.radius_m = 0.5;
  cyl.caps = true;
  const Vec3 a = cyl.axis(), across = a.unitOrthogonal().cross(a);
  for (const Optics& o : {Optics{0.6, 0.3}, Optics{1.0, 1.0}}) {
    const SrpModel model(craftOf({cyl}, {o}, {{0, 0}}));
    for (double gamma_deg : {0.0, 20.0, 90.0, 135.0}) {
      const double g = gamma_deg * std::numbers::pi / 180.0;
      const Vec3 sun = (std::cos(g) * a + std::sin(g) * across).normalized();
      const Vec3 want = closedCylinderForce(cyl, sun, o);
      const std::vector<double> errors = errorsByPitch(model, sun, want);
      printErrors(fmt::format("closed cylinder, nu {} mu {}, gamma {}, 8/4/1 mm", o.reflectivity, o.specularity, gamma_deg), errors);
      SCOPED_TRACE(fmt::format("nu {} mu {} gamma {}: {:.2e} {:.2e} {:.2e}", o.reflectivity, o.specularity, gamma_deg, errors[0],
                               errors[1], errors[2]));
      EXPECT_LT(errors[2], 2e-4);
      EXPECT_LT(errors[2], 0.5 * errors[0]);
    }
  }
}

TEST(Cylinder, InwardOpenCylinderSeenFromOutsideShowsItsBack) {
  // Open and facing inward, lit across its axis: the outside (back) takes the light, the inside
  // cannot be reached. With the back white and the front black the force is the outward side's.
  Cylinder cyl;
  cyl.base_m = Vec3(0, 0, -1);
  cyl.top_m = Vec3(0, 0, 1);
  cyl.radius_m = 0.4;
  cyl.facing = Facing::Inward;
  const Optics black{0.0, 0.0}, white{0.8, 0.5};
  const SrpModel model(craftOf({cyl}, {black, white}, {{0, 1}}));
  TraceSettings s;
  s.pitch_m = 2e-3;
  s.bounces = 0;
  const Vec3 sun = Vec3::UnitX();
  EXPECT_LT(relErr(model.compute(sun, s).force_N, cylinderSideForce(0.4, 2.0, Vec3::UnitZ(), sun, white)), 1e-3);
}

}  // namespace
}  // namespace pixsrp::test
