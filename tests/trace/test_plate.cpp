// A flat plate against the closed form of docs/conventions.md at several incidences, orientations, optics and
// pitches: the pixel array's error must shrink with the pitch and be below 1e-3 at 1 mm (1 m^2).
#include <fmt/format.h>

#include "pixsrp/trace/srp_model.h"
#include "pixsrp/sun.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

struct PlateCase {
  Vec3 normal;
  Vec3 edge;
  Vec3 sun;
};

const std::vector<Optics> kOptics = {
    {0.0, 0.0},                                // black
    {1.0, 1.0},                                // perfect mirror
    {1.0, 0.0},                                // Lambertian white
    Optics::fromSpecularDiffuse(0.3, 0.2),     // mixed, rho notation
    {0.28, 0.85},                              // solar cells, nu/mu notation
};

double plateError(const PlateCase& pc, const Optics& optics, double pitch_m) {
  Spacecraft craft = craftOf({squarePlate(Vec3(0.1, -0.2, 0.3), pc.normal, 1.0, pc.edge)}, {optics}, {{0, 0}});
  const SrpModel model(std::move(craft));
  TraceSettings s;
  s.pitch_m = pitch_m;
  const Vec3 sun = pc.sun.normalized();
  const SrpResult r = model.compute(sun, s);
  const Vec3 n = pc.normal.normalized();
  const Vec3 want = flatPlateForce(1.0, sun.dot(n) > 0 ? n : Vec3(-n), sun, optics);
  return relErr(r.force_N, want);
}

const std::vector<PlateCase> kCases = {
    {Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitZ()},                                // normal incidence, grid-aligned
    {Vec3::UnitZ(), Vec3(1, 0.3, 0), sunFromLatLon(60.0, 20.0)},                  // 30 deg incidence
    {Vec3(1, 2, 3), Vec3(0.2, 1, -0.4), Vec3(-0.3, 0.5, 1.0)},                    // oblique everything
    {Vec3(0, 1, 0), Vec3(1, 0, 1), sunFromLatLon(10.0, 15.0)},                    // grazing: 75 deg incidence
};

TEST(FlatPlate, LitFromBehindGetsItsBackMaterial) {
  const Optics front{0.0, 0.0}, back{0.9, 0.7};
  const Vec3 n = Vec3(0.2, -0.1, 1.0).normalized();
  Spacecraft craft = craftOf({squarePlate(Vec3::Zero(), n, 1.0)}, {front, back}, {{0, 1}});
  const SrpModel model(std::move(craft));
  TraceSettings s;
  s.pitch_m = 1e-3;
  const Vec3 sunBehind = Vec3(0.3, 0.2, -1.0).normalized();
  const Vec3 sunFront = Vec3(0.3, 0.2, 1.0).normalized();
  EXPECT_LT(relErr(model.compute(sunBehind, s).force_N, flatPlateForce(1.0, -n, sunBehind, back)), 1e-3);
  EXPECT_LT(relErr(model.compute(sunFront, s).force_N, flatPlateForce(1.0, n, sunFront, front)), 1e-3);
}

TEST(FlatPlate, ErrorShrinksWithPitchForEveryOptics) {
  for (std::size_t k = 0; k < kCases.size(); ++k)
    for (const Optics& optics : kOptics) {
      const double e4 = plateError(kCases[k], optics, 4e-3);
      const double e2 = plateError(kCases[k], optics, 2e-3);
      const double e1 = plateError(kCases[k], optics, 1e-3);
      SCOPED_TRACE(fmt::format("case {}, nu {}, mu {}: errors {:.2e} {:.2e} {:.2e}", k, optics.reflectivity,
                               optics.specularity, e4, e2, e1));
      EXPECT_LT(e1, 1e-3);
      // Case 0 is grid-aligned and exact at every pitch; elsewhere a 4x finer grid must at least halve the error.
      if (e4 > 1e-12) EXPECT_LT(e1, 0.5 * e4);
      else EXPECT_LT(e1, 1e-12);
    }
}

}  // namespace
}  // namespace pixsrp::test

namespace pixsrp::test {
namespace {

// Discs and rings are Embree user geometry intersected in double; a lit one is a flat plate of
// area pi (r^2 - r_i^2). The ring is also put in an articulation (an instanced user geometry).
TEST(FlatDisc, DiscAndRingErrorShrinksWithPitch) {
  const Optics o = Optics::fromSpecularDiffuse(0.4, 0.3);
  const Vec3 n = Vec3(0.2, -0.5, 1.0).normalized();
  const Vec3 sun = Vec3(0.6, 0.1, 0.8).normalized();
  for (double inner : {0.0, 0.3}) {
    Disc disc;
    disc.center_m = Vec3(0.5, 0.2, -0.1);
    disc.normal = n;
    disc.radius_m = 0.6;
    disc.innerRadius_m = inner;
    const Vec3 want = flatPlateForce(area_m2(disc), n, sun, o);
    std::vector<double> errors;
    for (double pitch : {8e-3, 2e-3, 1e-3}) {
      TraceSettings s;
      s.pitch_m = pitch;
      errors.push_back(relErr(SrpModel(craftOf({disc}, {o}, {{0, 0}})).compute(sun, s).force_N, want));
    }
    SCOPED_TRACE(fmt::format("inner {}: {:.2e} {:.2e} {:.2e}", inner, errors[0], errors[1], errors[2]));
    EXPECT_LT(errors[2], 1e-3);
    EXPECT_LT(errors[2], 0.5 * errors[0]);
  }
}

TEST(FlatDisc, ArticulatedRingTurnsWithItsGroup) {
  Disc ring;
  ring.center_m = Vec3(0, 1.5, 0);
  ring.normal = Vec3::UnitX();
  ring.radius_m = 0.5;
  ring.innerRadius_m = 0.2;
  Spacecraft craft = craftOf({ring}, {Optics{0.5, 0.5}}, {{0, 0}});
  craft.components[0].articulation = 0;
  Articulation art;
  art.components = {0};
  art.axis = Vec3::UnitY();
  art.normal = Vec3::UnitX();
  craft.articulations.push_back(art);
  const SrpModel model(std::move(craft));
  TraceSettings s;
  s.pitch_m = 1e-3;
  for (double eps : {0.0, 45.0, 120.0}) {
    const Vec3 sun(std::sin(eps * M_PI / 180), 0, std::cos(eps * M_PI / 180));
    const SrpResult r = model.compute(sun, s);
    EXPECT_LT(relErr(r.force_N, flatPlateForce(area_m2(ring), sun, sun, Optics{0.5, 0.5})), 1e-3) << eps;
    EXPECT_LT(relErr(r.torque_Nm, Vec3(0, 1.5, 0).cross(r.force_N)), 1e-3) << eps;
  }
}

}  // namespace
}  // namespace pixsrp::test
