// Power bookkeeping: every watt that strikes the spacecraft is absorbed, escapes along a traced
// ray, or is left untraced at the bounce limit (its momentum counted as leaving where it was
// reflected). Inside an open mirror cylinder and a deep mirror dish light bounces many times.
#include <fmt/format.h>

#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

void expectLedgerCloses(const Spacecraft& craft, const Vec3& sun, int diffuseRays, const char* what) {
  const SrpModel model{Spacecraft(craft)};
  for (int bounces : {0, 1, 2, 5, 20}) {
    TraceSettings s;
    s.pitch_m = 4e-3;
    s.bounces = bounces;
    s.diffuseRays = diffuseRays;
    const SrpResult r = model.compute(sun, s);
    const double sum = r.absorbedPower_W + r.escapedPower_W + r.untracedPower_W;
    SCOPED_TRACE(fmt::format("{}, bounces {}, diffuse rays {}: hits per bounce {}", what, bounces, diffuseRays,
                             fmt::join(r.hitsPerBounce, " ")));
    ASSERT_GT(r.incidentPower_W, 0.0);
    EXPECT_LT(std::abs(sum - r.incidentPower_W), 1e-9 * r.incidentPower_W);
    double perComponent = 0.0;
    for (const auto& c : r.components) perComponent += c.absorbedPower_W;
    EXPECT_LT(std::abs(perComponent - r.absorbedPower_W), 1e-9 * r.incidentPower_W);
    if (bounces == 0) {
      EXPECT_EQ(r.escapedPower_W, 0.0);
    }
    if (bounces == 20) {
      EXPECT_GT(r.hitsPerBounce[5], 0u) << "light must bounce many times inside";
      EXPECT_LT(r.untracedPower_W, 1e-3 * r.incidentPower_W + (diffuseRays == 0 ? r.incidentPower_W : 0.0));
    }
  }
}

TEST(Energy, InwardSpecularCylinder) {
  Cylinder cyl;  // open, deep and narrow: light entering at 25 deg off the axis bounces down it
  cyl.base_m = Vec3(0.0, 0.0, -1.0);
  cyl.top_m = Vec3(0.0, 0.0, 1.0);
  cyl.radius_m = 0.3;
  cyl.facing = Facing::Inward;
  const Optics mirror{0.95, 1.0}, outside{0.5, 0.4};
  const Spacecraft craft = craftOf({cyl}, {mirror, outside}, {{0, 1}});
  const Vec3 sun = Vec3(std::sin(0.44), 0.1, std::cos(0.44)).normalized();
  expectLedgerCloses(craft, sun, 0, "cylinder");
}

TEST(Energy, InwardSpecularDeepDish) {
  Paraboloid dish;  // focal length 0.125 m inside a 1 m deep bowl
  dish.vertex_m = Vec3::Zero();
  dish.rimCenter_m = Vec3(0.0, 0.0, 1.0);
  dish.radius_m = 0.7;
  dish.facing = Facing::Inward;
  const Optics mirror{0.97, 1.0}, outside{0.3, 0.0};
  const Spacecraft craft = craftOf({dish}, {mirror, outside}, {{0, 1}});
  expectLedgerCloses(craft, Vec3(0.3, 0.0, 1.0).normalized(), 0, "dish");
}

TEST(Energy, DiffuseSecondariesCloseTheLedgerToo) {
  Cylinder cyl;
  cyl.base_m = Vec3(0.0, 0.0, -0.5);
  cyl.top_m = Vec3(0.0, 0.0, 0.5);
  cyl.radius_m = 0.3;
  cyl.facing = Facing::Inward;
  const Optics inside{0.9, 0.5}, outside{0.5, 0.4};
  const Spacecraft craft = craftOf({cyl}, {inside, outside}, {{0, 1}});
  const Vec3 sun = Vec3(0.4, 0.1, 1.0).normalized();
  expectLedgerCloses(craft, sun, 2, "cylinder with diffuse rays");
}

}  // namespace
}  // namespace pixsrp::test
