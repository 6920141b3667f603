// A cone and a paraboloid dish against the closed forms and quadratures of curved_closed_forms.h.
// Each quadrature is first shown converged (64 against 128 nodes), then the tracer is compared
// with it at several pitches and its error must shrink.
#include <fmt/format.h>

#include <numbers>

#include "curved_closed_forms.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

Vec3 sunAt(const Vec3& axis, double theta_deg) {
  const Vec3 a = axis.normalized(), across = a.unitOrthogonal();
  const double t = theta_deg * std::numbers::pi / 180.0;
  return (std::cos(t) * a + std::sin(t) * across).normalized();
}

TEST(Cone, QuadratureConvergedAndEqualsAxialClosedForm) {
  const Optics o{0.6, 0.3};
  const Vec3 axis = Vec3(0.1, 0.3, 1.0).normalized();
  for (double theta : {0.0, 40.0, 90.0, 120.0}) {
    const Vec3 sun = sunAt(axis, theta);
    EXPECT_LT(relErr(coneSideForce(0.5, 1.0, axis, sun, o, 64), coneSideForce(0.5, 1.0, axis, sun, o, 128)), 1e-13) << theta;
  }
  EXPECT_LT(relErr(coneSideForce(0.5, 1.0, axis, axis, o), coneAxialForce(0.5, 1.0, axis, o)), 1e-13);
}

TEST(Cone, CappedConeErrorShrinksWithPitch) {
  Cone cone;
  cone.base_m = Vec3(0.2, 0.0, -0.5);
  cone.apex_m = Vec3(0.3, 0.3, 0.5);
  cone.radius_m = 0.5;
  cone.cap = true;
  const Vec3 a = cone.axis();
  const double h = cone.height_m();
  for (const Optics& o : {Optics{0.6, 0.3}, Optics{1.0, 1.0}}) {
    const SrpModel model(craftOf({cone}, {o}, {{0, 0}}));
    // 0: apex on the Sun; 40 and 90: side only; 120: side and base; 170: the base alone.
    for (double theta : {0.0, 40.0, 90.0, 120.0, 170.0}) {
      const Vec3 sun = sunAt(a, theta);
      Vec3 want = coneSideForce(cone.radius_m, h, a, sun, o);
      if (sun.dot(a) < 0.0) want += flatPlateForce(std::numbers::pi * cone.radius_m * cone.radius_m, -a, sun, o);
      const auto e = errorsByPitch(model, sun, want);
      printErrors(fmt::format("capped cone, nu {} mu {}, theta {}, 8/4/1 mm", o.reflectivity, o.specularity, theta), e);
      SCOPED_TRACE(fmt::format("nu {} mu {} theta {}: {:.2e} {:.2e} {:.2e}", o.reflectivity, o.specularity, theta, e[0], e[1], e[2]));
      EXPECT_LT(e[2], 2e-4);
      EXPECT_LT(e[2], 0.5 * e[0]);
    }
  }
}

TEST(Dish, BackQuadratureConverged) {
  const Optics o{0.6, 0.3};
  const Vec3 axis = Vec3(-0.2, 0.1, 1.0).normalized();
  for (double theta : {180.0, 140.0, 110.0}) {
    const Vec3 sun = sunAt(axis, theta);
    EXPECT_LT(relErr(dishBackForce(1.0, 0.3, axis, sun, o, 64), dishBackForce(1.0, 0.3, axis, sun, o, 128)), 1e-12) << theta;
  }
  // Straight from behind, the back is a projected disc: compare the axial part with a direct sum.
  const Vec3 f = dishBackForce(1.0, 0.3, axis, -axis, Optics{0.0, 0.0});
  EXPECT_LT(relErr(f, kP * std::numbers::pi * axis), 1e-13);  // black: P x projected area along d
}

TEST(Dish, FrontLitAlongItsAxisErrorShrinksWithPitch) {
  Paraboloid dish;  // shallow: focal length 1.25 m beyond a 0.2 m depth
  dish.vertex_m = Vec3(0.1, 0.2, 0.0);
  dish.rimCenter_m = dish.vertex_m + 0.2 * Vec3(0.3, 0.0, 1.0).normalized();
  dish.radius_m = 1.0;
  dish.facing = Facing::Inward;
  const Vec3 a = dish.axis();
  for (const Optics& o : {Optics{0.0, 0.0}, Optics{1.0, 1.0}, Optics{1.0, 0.0}, Optics{0.6, 0.3}}) {
    const SrpModel model(craftOf({dish}, {o}, {{0, 0}}));
    const auto e = errorsByPitch(model, a, dishAxialForce(1.0, 0.2, a, o));
    printErrors(fmt::format("dish front, on axis, nu {} mu {}, 8/4/1 mm", o.reflectivity, o.specularity), e);
    SCOPED_TRACE(fmt::format("nu {} mu {}: {:.2e} {:.2e} {:.2e}", o.reflectivity, o.specularity, e[0], e[1], e[2]));
    EXPECT_LT(e[2], 2e-4);
    EXPECT_LT(e[2], 0.5 * e[0]);
  }
}

TEST(Dish, BackLitObliquelyErrorShrinksWithPitch) {
  Paraboloid dish;
  dish.vertex_m = Vec3(0.0, 0.0, 0.1);
  dish.rimCenter_m = dish.vertex_m + 0.3 * Vec3(-0.2, 0.1, 1.0).normalized();
  dish.radius_m = 1.0;
  dish.facing = Facing::Inward;  // the convex back is the back side: give it its own material
  const Vec3 a = dish.axis();
  const Optics black{0.0, 0.0}, back{0.6, 0.3};
  const SrpModel model(craftOf({dish}, {black, back}, {{0, 1}}));
  for (double theta : {140.0, 110.0}) {  // fully lit back; lit on part of it
    const Vec3 sun = sunAt(a, theta);
    const auto e = errorsByPitch(model, sun, dishBackForce(1.0, 0.3, a, sun, back), 0);
    printErrors(fmt::format("dish back, theta {}, 8/4/1 mm", theta), e);
    SCOPED_TRACE(fmt::format("theta {}: {:.2e} {:.2e} {:.2e}", theta, e[0], e[1], e[2]));
    EXPECT_LT(e[2], 2e-4);
    EXPECT_LT(e[2], 0.5 * e[0]);
  }
}

}  // namespace
}  // namespace pixsrp::test
