// Thermal re-radiation and emitters against their closed forms (docs/thermal.md), at several
// pitches with the error shrinking. Notation: P = E / c, s the unit vector to the Sun, n the lit
// side's normal, theta the incidence, alpha = 1 - rho_s - rho_d.
//
// A Lambertian side that emits power Q recoils with -(2/3) (Q / c) n: the radiance is uniform, so
// the momentum flux along n is (Q / c) (integral cos^2 dOmega) / (integral cos dOmega) = (2/3) Q / c.
//
// Insulated plate: it absorbs alpha P c A cos(theta) [W / c] and re-emits it from the lit side, so
//   F = -P A cos(theta) [(1 - rho_s) s + 2 (rho_s cos(theta) + (rho_d + alpha) / 3) n].
// Insulated sphere: each element emits from itself what it absorbs; integrating
// -(2/3) alpha P cos(i) n over the lit hemisphere gives -(2/3) alpha P (2 pi r^2 / 3) s, so with the
// reflection's P pi r^2 (1 + 4/9 rho_d) the total is -P pi r^2 (1 + 4/9 (1 - rho_s)) s.
// Two-sided plate: Q = P c A cos(theta) (alpha - eta) leaves the lit side in the share
// eps_l / (eps_l + eps_o) and the other side (normal -n) in the rest, so the thermal part is
//   -(2/3) P A cos(theta) (alpha - eta) (eps_l - eps_o) / (eps_l + eps_o) n.
// Isothermal body: its whole absorbed power Q leaves side j in the share eps_j A_j / sum eps A;
// with outward normals n_j the thermal part is -(2/3) (Q / c) sum eps_j A_j n_j / sum eps_j A_j,
// zero for a closed body of one emissivity (sum A_j n_j = 0); for a cube of side a whose one face
// k has emissivity eps_k and the others eps: -(2/3) (Q / c) (eps_k - eps) n_k / (5 eps + eps_k).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "pixsrp/error.h"
#include "pixsrp/sun.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

constexpr double kPi = std::numbers::pi;

void setEmissivity(Spacecraft& craft, int material, double eps, double irSpecular = 0.0) {
  craft.materials[static_cast<std::size_t>(material)].infrared.emissivity = eps;
  craft.materials[static_cast<std::size_t>(material)].infrared.specular = irSpecular;
}

/// A Lambertian radiator of `power_W` on component `component`'s front surfaces.
Emitter radiatorOn(int component, double power_W) {
  Emitter e;
  e.kind = Emitter::Kind::Lambertian;
  e.power_W = power_W;
  e.component = component;
  return e;
}

TraceSettings at(double pitch_m, bool adaptive = true) {
  TraceSettings s;
  s.pitch_m = pitch_m;
  s.adaptive = adaptive;
  return s;
}

TEST(Thermal, InsulatedPlateAt30And70Degrees) {
  const Optics o = Optics::fromSpecularDiffuse(0.3, 0.2);
  const double alpha = o.absorbed();
  const Vec3 n = Vec3(0.1, 0.2, 1.0).normalized();
  for (double incidence_deg : {30.0, 70.0}) {
    // A Sun at `incidence_deg` from n, in a plane oblique to the plate's edges.
    const Vec3 t = n.cross(Vec3(1.0, 0.4, 0.0)).normalized();
    const double th = incidence_deg * kPi / 180.0;
    const Vec3 sun = (std::cos(th) * n + std::sin(th) * t).normalized();
    Spacecraft craft = craftOf({squarePlate(Vec3(0.1, 0.0, -0.2), n, 1.0, Vec3(1.0, 0.3, 0.2))}, {o}, {{0, 0}});
    craft.components[0].thermal.kind = ThermalModel::Kind::Insulated;
    const SrpModel model(std::move(craft));
    const double c = std::cos(th);
    const Vec3 want = -kP * c * ((1.0 - o.specular()) * sun + 2.0 * (o.specular() * c + (o.diffuse() + alpha) / 3.0) * n);
    const std::vector<double> errors = errorsByPitch(model, sun, want);
    printErrors(fmt::format("insulated plate at {} deg, 8/4/1 mm", incidence_deg), errors);
    SCOPED_TRACE(fmt::format("{} deg: {:.2e} {:.2e} {:.2e}", incidence_deg, errors[0], errors[1], errors[2]));
    EXPECT_LT(errors[2], 1e-3);
    EXPECT_LT(errors[2], 0.5 * errors[0]);
    // The parts: the reflection is Ziebart's, the thermal part the re-emitted absorbed power.
    const SrpResult r = model.compute(sun, at(1e-3));
    EXPECT_LT(relErr(r.parts.reflection.force_N, flatPlateForce(1.0, n, sun, o)), 1e-3);
    EXPECT_LT(relErr(r.parts.thermal.force_N, -(2.0 / 3.0) * kP * c * alpha * n), 1e-3);
    EXPECT_TRUE(r.parts.emitters.force_N.isZero(0.0));
    EXPECT_LT((r.parts.reflection.force_N + r.parts.thermal.force_N - r.force_N).norm(), 1e-15);
    // Ledger: incident + emitted = absorbed + escaped + untraced.
    EXPECT_NEAR(r.emittedPower_W, r.absorbedPower_W, 1e-9 * r.incidentPower_W);
    EXPECT_NEAR(r.incidentPower_W + r.emittedPower_W, r.absorbedPower_W + r.escapedPower_W + r.untracedPower_W, 1e-9 * r.incidentPower_W);
  }
}

TEST(Thermal, InsulatedSphere) {
  Sphere sphere;
  sphere.center_m = Vec3(0.2, -0.1, 0.3);
  sphere.radius_m = 1.0;
  const Vec3 sun = Vec3(0.3, -0.5, 0.8).normalized();
  for (const Optics& o : {Optics::fromSpecularDiffuse(0.0, 0.0), Optics::fromSpecularDiffuse(0.4, 0.2), Optics{0.28, 0.85}}) {
    Spacecraft craft = craftOf({sphere}, {o}, {{0, 0}});
    craft.components[0].thermal.kind = ThermalModel::Kind::Insulated;
    const SrpModel model(std::move(craft));
    const Vec3 want = -kP * kPi * (1.0 + 4.0 / 9.0 * (1.0 - o.specular())) * sun;
    const std::vector<double> errors = errorsByPitch(model, sun, want);
    printErrors(fmt::format("insulated sphere rho_s {}, 8/4/1 mm", o.specular()), errors);
    EXPECT_LT(errors[2], 2e-4);
    EXPECT_LT(errors[2], 0.5 * errors[0]);
  }
}

TEST(Thermal, TwoSidedPlateEqualEmissivitiesGiveNoThermalForce) {
  const Optics cells{0.28, 0.85}, back = Optics::fromSpecularDiffuse(0.0, 0.1);
  Spacecraft craft = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitX(), 2.0)}, {cells, back}, {{0, 1}});
  setEmissivity(craft, 0, 0.85);
  setEmissivity(craft, 1, 0.85);
  craft.components[0].thermal = {ThermalModel::Kind::TwoSided, 0.1};
  const SrpModel model(std::move(craft));
  for (const Vec3& sun : {Vec3(0.8, 0.3, 0.2).normalized(), Vec3(-0.6, 0.2, 0.5).normalized()}) {
    const SrpResult r = model.compute(sun, at(4e-3));
    EXPECT_LT(r.parts.thermal.force_N.norm(), 1e-12 * r.force_N.norm());
    EXPECT_GT(r.emittedPower_W, 0.0);
  }
}

TEST(Thermal, TwoSidedPlateLitFromFrontAndBack) {
  const Optics cells{0.28, 0.85}, back = Optics::fromSpecularDiffuse(0.05, 0.1);
  const double epsCells = 0.82, epsBack = 0.30, eta = 0.12;
  const Vec3 n = Vec3(1.0, 0.2, -0.1).normalized();
  Spacecraft craft = craftOf({squarePlate(Vec3(0.0, 1.0, 0.0), n, 1.0, Vec3(0.3, 1.0, 0.2))}, {cells, back}, {{0, 1}});
  setEmissivity(craft, 0, epsCells);
  setEmissivity(craft, 1, epsBack);
  craft.components[0].thermal = {ThermalModel::Kind::TwoSided, eta};
  const SrpModel model(std::move(craft));
  for (bool fromFront : {true, false}) {
    const Vec3 nLit = fromFront ? n : Vec3(-n);
    const Vec3 sun = (nLit + Vec3(0.2, 0.5, 0.4)).normalized();
    const double c = sun.dot(nLit);
    const Optics& lit = fromFront ? cells : back;
    const double el = fromFront ? epsCells : epsBack, eo = fromFront ? epsBack : epsCells;
    const Vec3 thermal = -(2.0 / 3.0) * kP * c * (lit.absorbed() - eta) * (el - eo) / (el + eo) * nLit;
    const Vec3 want = flatPlateForce(1.0, nLit, sun, lit) + thermal;
    const std::vector<double> errors = errorsByPitch(model, sun, want);
    SCOPED_TRACE(fmt::format("front {}: {:.2e} {:.2e} {:.2e}", fromFront, errors[0], errors[1], errors[2]));
    EXPECT_LT(errors[2], 1e-3);
    EXPECT_LT(errors[2], 0.5 * errors[0]);
    EXPECT_LT(relErr(model.compute(sun, at(1e-3)).parts.thermal.force_N, thermal), 1e-3);
    // The electricity leaves the ledger: emitted = absorbed - eta x incident.
    const SrpResult r = model.compute(sun, at(1e-3));
    EXPECT_NEAR(r.emittedPower_W, r.absorbedPower_W - eta * r.incidentPower_W, 1e-9 * r.incidentPower_W);
  }
}

TEST(Thermal, IsothermalCube) {
  const Vec3 sun = Vec3(0.6, 0.5, 0.62).normalized();  // lights +x, +y, +z
  const Vec3 oddFace = -Vec3::UnitY();                 // in the shade
  const double eps = 0.7, epsOdd = 0.2;
  const double alpha = Optics::fromSpecularDiffuse(0.2, 0.3).absorbed();
  const double absorbed_W = kDefaultFlux_Wpm2 * alpha * (sun.x() + sun.y() + sun.z());  // projected area of a unit cube
  {
    Spacecraft uniform = isothermalCube(Vec3(0.3, 0.1, 0.0), oddFace);
    setEmissivity(uniform, 0, eps);
    setEmissivity(uniform, 1, eps);
    const SrpResult r = SrpModel(std::move(uniform)).compute(sun, at(4e-3));
    EXPECT_LT(r.parts.thermal.force_N.norm(), 1e-14 * r.force_N.norm());
    EXPECT_LT(r.parts.thermal.torque_Nm.norm(), 1e-14 * r.force_N.norm());
    EXPECT_NEAR(r.emittedPower_W, absorbed_W, 1e-3 * absorbed_W);  // the pixels' lit area
  }
  Spacecraft odd = isothermalCube(Vec3(0.3, 0.1, 0.0), oddFace);
  setEmissivity(odd, 0, eps);
  setEmissivity(odd, 1, epsOdd);
  const SrpModel model(std::move(odd));
  const Vec3 want = -(2.0 / 3.0) * absorbed_W / kSpeedOfLight_mps * (epsOdd - eps) / (5.0 * eps + epsOdd) * oddFace;
  std::vector<double> errors;
  for (double pitch : {8e-3, 4e-3, 1e-3}) errors.push_back(relErr(model.compute(sun, at(pitch, false)).parts.thermal.force_N, want));
  printErrors("isothermal cube, one face of another emissivity, 8/4/1 mm", errors);
  EXPECT_LT(errors[2], 1e-3);
  EXPECT_LT(errors[2], 0.5 * errors[0]);
  // Its torque about the centre of mass (the origin): the odd face's emission acts at its centre.
  const SrpResult r = model.compute(sun, at(1e-3));
  const Vec3 faceCentre = Vec3(0.3, 0.1, 0.0) + 0.5 * oddFace;
  EXPECT_LT(relErr(r.parts.thermal.torque_Nm, faceCentre.cross(want)), 1e-3);
}

// The isothermal recoil of a native primitive comes from its rims (surface_emission.h); a fine
// tessellation of it, summed triangle by triangle, must agree, sides and signs included.
TEST(Thermal, IsothermalPrimitivesMatchTheirTessellation) {
  Cylinder cyl;
  cyl.base_m = Vec3(0.1, 0.0, -0.3);
  cyl.top_m = Vec3(0.2, 0.1, 0.5);
  cyl.radius_m = 0.4;
  Cone cone;
  cone.base_m = Vec3(0.0, 0.2, 0.1);
  cone.apex_m = Vec3(0.3, 0.1, 0.9);
  cone.radius_m = 0.5;
  Paraboloid dish;
  dish.rimCenter_m = Vec3(0.0, 0.1, 1.2);
  dish.vertex_m = Vec3(0.1, 0.0, 0.9);
  dish.radius_m = 0.6;
  Disc ring;
  ring.center_m = Vec3(0.2, 0.3, 0.4);
  ring.normal = Vec3(0.3, 0.4, 0.8).normalized();
  ring.radius_m = 0.5;
  ring.innerRadius_m = 0.2;
  std::vector<std::pair<std::string, Shape>> shapes = {{"cylinder", cyl}, {"cone", cone}, {"dish", dish}, {"ring", ring}};
  Cone inwardCone = cone;
  inwardCone.facing = Facing::Inward;
  shapes.push_back({"inward cone", inwardCone});
  Paraboloid convexDish = dish;
  convexDish.facing = Facing::Outward;
  shapes.push_back({"convex dish", convexDish});
  const Vec3 sun = Vec3(0.5, -0.4, 0.77).normalized();
  for (const auto& [label, shape] : shapes) {
    Vec3 perWatt[2], torquePerWatt[2];
    for (int tessellated = 0; tessellated < 2; ++tessellated) {
      Spacecraft craft = craftOf({tessellated ? Shape(tessellate(shape, 512)) : shape}, {Optics{0.3, 0.0}, Optics{0.1, 0.0}}, {{0, 1}},
                                 100.0, Vec3(0.05, -0.1, 0.2));
      setEmissivity(craft, 0, 0.8);
      setEmissivity(craft, 1, 0.3);
      craft.components[0].thermal.kind = ThermalModel::Kind::Isothermal;
      const SrpResult r = SrpModel(std::move(craft)).compute(sun, at(20e-3));  // per watt: the pitch does not matter
      perWatt[tessellated] = r.parts.thermal.force_N / r.emittedPower_W;
      torquePerWatt[tessellated] = r.parts.thermal.torque_Nm / r.emittedPower_W;
    }
    SCOPED_TRACE(label);
    // Per watt, a recoil is at most (2/3) / c: an open cylinder's is zero in both forms.
    const double scale = (2.0 / 3.0) / kSpeedOfLight_mps;
    EXPECT_LT((perWatt[0] - perWatt[1]).norm(), 1e-4 * scale);
    EXPECT_LT((torquePerWatt[0] - torquePerWatt[1]).norm(), 1e-4 * scale);
    if (label != "cylinder") {
      EXPECT_GT(perWatt[0].norm(), 0.05 * scale);
    }
  }
}

TEST(Thermal, BeamEmitterIsExact) {
  const Optics o = Optics::fromSpecularDiffuse(0.2, 0.3);
  Spacecraft craft = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)}, {o}, {{0, 0}}, 500.0, Vec3(0.1, 0.0, -0.2));
  Emitter beam;
  beam.name = "nav";
  beam.power_W = 100.0;
  beam.direction = Vec3(0.0, 0.6, 0.8);
  beam.position_m = Vec3(0.3, -0.2, 1.35);
  craft.emitters.push_back(beam);
  Emitter fixedOnly = beam;
  fixedOnly.name = "no_position";
  fixedOnly.position_m.reset();
  fixedOnly.direction = -Vec3::UnitX();
  fixedOnly.power_W = 40.0;
  craft.emitters.push_back(fixedOnly);
  const Vec3 com = craft.centerOfMass_m;
  const SrpModel model(std::move(craft));
  const SrpResult r = model.compute(Vec3::UnitZ(), at(5e-3));
  const Vec3 f1 = -(100.0 / kSpeedOfLight_mps) * Vec3(0.0, 0.6, 0.8), f2 = (40.0 / kSpeedOfLight_mps) * Vec3::UnitX();
  EXPECT_EQ(r.parts.emitters.force_N, f1 + f2);
  EXPECT_LT((r.parts.emitters.torque_Nm - (Vec3(0.3, -0.2, 1.35) - com).cross(f1)).norm(), 1e-15 * f1.norm());
  EXPECT_EQ(r.force_N, r.parts.reflection.force_N + r.parts.thermal.force_N + r.parts.emitters.force_N);
  EXPECT_DOUBLE_EQ(r.emittedPower_W, 140.0);
  EXPECT_NEAR(r.incidentPower_W + r.emittedPower_W, r.absorbedPower_W + r.escapedPower_W + r.untracedPower_W, 1e-9 * r.incidentPower_W);
}

TEST(Thermal, BeamTurnsWithItsArticulation) {
  Spacecraft craft = craftOf({squarePlate(Vec3(0, 1.5, 0), Vec3::UnitX(), 1.0)}, {Optics{0.5, 0.5}}, {{0, 0}});
  craft.components[0].articulation = 0;
  Articulation art;
  art.components = {0};
  art.axis = Vec3::UnitY();
  art.normal = Vec3::UnitX();
  craft.articulations.push_back(art);
  Emitter beam;
  beam.power_W = 10.0;
  beam.direction = Vec3::UnitX();
  beam.articulation = 0;
  craft.emitters.push_back(beam);
  const SrpModel model(std::move(craft));
  const Vec3 sun = sunFromEps(60.0);  // the group turns its normal to the Sun
  const SrpResult r = model.compute(sun, at(5e-3));
  const Vec3 turned = (sun - sun.dot(Vec3::UnitY()) * Vec3::UnitY()).normalized();
  EXPECT_LT((r.parts.emitters.force_N + (10.0 / kSpeedOfLight_mps) * turned).norm(), 1e-15);
}

TEST(Thermal, LambertianRadiatorLeavesFromItsFrontSurfaces) {
  Disc disc;
  disc.center_m = Vec3(0.0, 0.0, 1.0);
  disc.normal = Vec3(0.0, 0.6, 0.8);
  disc.radius_m = 0.5;
  Spacecraft craft = craftOf({disc}, {Optics{0.2, 0.0}}, {{0, 0}});
  Emitter heat = radiatorOn(0, 300.0);
  craft.emitters.push_back(heat);
  const SrpResult r = SrpModel(std::move(craft)).compute(-Vec3::UnitZ(), at(5e-3));  // lights the back
  const Vec3 f = -(2.0 / 3.0) * 300.0 / kSpeedOfLight_mps * disc.normal;
  EXPECT_LT((r.parts.emitters.force_N - f).norm(), 1e-14 * f.norm());
  EXPECT_LT((r.parts.emitters.torque_Nm - disc.center_m.cross(f)).norm(), 1e-14 * f.norm());
  EXPECT_LT((r.components[0].force_N - r.parts.reflection.force_N - f).norm(), 1e-14 * f.norm());
}

/// View factor from a rectangle l x w to a perpendicular one l x h sharing the edge of length l
/// (Hottel and Sarofim, Radiative Transfer, 1967; the form of Howell's catalogue, C-14).
double perpendicularViewFactor(double l, double w, double h) {
  const double W = w / l, H = h / l, W2 = W * W, H2 = H * H, R = std::sqrt(W2 + H2);
  const double a = (1 + W2) * (1 + H2) / (1 + W2 + H2);
  const double b = W2 * (1 + W2 + H2) / ((1 + W2) * (W2 + H2));
  const double c = H2 * (1 + W2 + H2) / ((1 + H2) * (W2 + H2));
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - R * std::atan(1 / R) + 0.25 * (std::log(a) + W2 * std::log(b) + H2 * std::log(c))) /
         (kPi * W);
}

TEST(Thermal, TracedEmissionGivesTheViewFactor) {
  // Plate A (z = 0, 1 x 0.8 m, lit face up, insulated) emits onto B (x = 0, 1 x 0.6 m, black,
  // facing +x), which shares A's edge along y and is edge-on to the Sun (+z), so all B absorbs
  // is infrared from A.
  TriangleMesh a, b;
  a.vertices_m = {{0, 0, 0}, {0.8, 0, 0}, {0.8, 1, 0}, {0, 1, 0}};
  a.triangles = {{0, 1, 2}, {0, 2, 3}};
  b.vertices_m = {{0, 0, 0}, {0, 1, 0}, {0, 1, 0.6}, {0, 0, 0.6}};
  b.triangles = {{0, 1, 2}, {0, 2, 3}};
  const double fAB = perpendicularViewFactor(1.0, 0.8, 0.6);
  Spacecraft craft = craftOf({a, b}, {Optics::fromSpecularDiffuse(0.0, 0.2), Optics{0.0, 0.0}}, {{0, 0}, {1, 1}});
  setEmissivity(craft, 0, 0.8);
  setEmissivity(craft, 1, 1.0);
  craft.components[0].thermal.kind = ThermalModel::Kind::Insulated;
  const SrpModel model(std::move(craft));
  std::vector<double> rms;
  for (int k : {1, 4, 16, 64}) {
    double sum2 = 0.0;
    constexpr int kSeeds = 4;
    std::uint64_t rays = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      TraceSettings s = at(10e-3, false);
      s.thermalRays = k;
      s.seed = 1000 + static_cast<std::uint64_t>(seed);
      const SrpResult r = model.compute(Vec3::UnitZ(), s);
      ASSERT_EQ(r.components[1].incidentPower_W > 0.0, true);
      const double ratio = r.components[1].absorbedPower_W / r.emittedPower_W;
      sum2 += (ratio - fAB) * (ratio - fAB);
      rays = r.hitsPerBounce[0] * static_cast<std::uint64_t>(k);
      // The Monte Carlo error of a fraction estimated from `rays` rays: 5 sigma.
      EXPECT_NEAR(ratio, fAB, 5.0 * std::sqrt(fAB * (1 - fAB) / static_cast<double>(rays))) << "K " << k;
      EXPECT_NEAR(r.incidentPower_W + r.emittedPower_W, r.absorbedPower_W + r.escapedPower_W + r.untracedPower_W,
                  1e-9 * r.incidentPower_W);
    }
    rms.push_back(std::sqrt(sum2 / kSeeds));
    std::puts(fmt::format("[ figures  ] view factor {:.5f}: K {} rms error {:.2e} (sigma {:.2e})", fAB, k, rms.back(),
                          std::sqrt(fAB * (1 - fAB) / static_cast<double>(rays))).c_str());
  }
  // 1 / sqrt(K): from K = 1 to 64 the error falls 8-fold; demand 3-fold of the noisy estimate.
  EXPECT_LT(rms[3], rms[0] / 3.0);
}

/// The two plates of the view-factor test: A (z = 0, 0.8 x 1 m, front +z) and B (x = 0, 1 x 0.6 m,
/// front +x, black), which share the edge along y; B is edge-on to a Sun along +z.
Spacecraft perpendicularPlates(const Optics& a) {
  TriangleMesh pa, pb;
  pa.vertices_m = {{0, 0, 0}, {0.8, 0, 0}, {0.8, 1, 0}, {0, 1, 0}};
  pa.triangles = {{0, 1, 2}, {0, 2, 3}};
  pb.vertices_m = {{0, 0, 0}, {0, 1, 0}, {0, 1, 0.6}, {0, 0, 0.6}};
  pb.triangles = {{0, 1, 2}, {0, 2, 3}};
  Spacecraft craft = craftOf({pa, pb}, {a, Optics{0.0, 0.0}, a}, {{0, 2}, {1, 1}});
  setEmissivity(craft, 1, 1.0);
  return craft;
}

TEST(Thermal, TracedIsothermalEmissionGivesTheViewFactor) {
  // A isothermal, front emissivity 0.8 and back 0.2: of its heat Q, 0.8 / (0.8 + 0.2) leaves the
  // front, which sees B with the view factor F; B absorbs all that reaches it.
  Spacecraft craft = perpendicularPlates(Optics::fromSpecularDiffuse(0.1, 0.2));
  setEmissivity(craft, 0, 0.8);
  setEmissivity(craft, 2, 0.2);
  craft.components[0].thermal.kind = ThermalModel::Kind::Isothermal;
  const SrpModel model(std::move(craft));
  const double fAB = perpendicularViewFactor(1.0, 0.8, 0.6);
  TraceSettings s = at(10e-3, false);
  s.thermalRays = 16;
  const SrpResult r = model.compute(Vec3::UnitZ(), s);
  const double rays = 16.0 * 0.8 / (s.pitch_m * s.pitch_m);  // front and back are drawn in proportion to eps x area
  const double want = 0.8 * fAB, got = r.components[1].absorbedPower_W / r.emittedPower_W;
  EXPECT_NEAR(got, want, 5.0 * std::sqrt(want * (1 - want) / rays)) << got << " vs " << want;
  std::puts(fmt::format("[ figures  ] isothermal plate onto black plate, K 16: {:.5f} (0.8 F = {:.5f}, sigma {:.1e})", got, want,
                        std::sqrt(want * (1 - want) / rays)).c_str());
  EXPECT_NEAR(r.incidentPower_W + r.emittedPower_W, r.absorbedPower_W + r.escapedPower_W + r.untracedPower_W, 1e-9 * r.incidentPower_W);
  // With no bounce to book them at, the surfaces' rays are not traced: their power is untraced.
  TraceSettings noBounce = s;
  noBounce.bounces = 0;
  const SrpResult rb = model.compute(Vec3::UnitZ(), noBounce);
  EXPECT_EQ(rb.components[1].absorbedPower_W, 0.0);
  EXPECT_NEAR(rb.incidentPower_W + rb.emittedPower_W, rb.absorbedPower_W + rb.escapedPower_W + rb.untracedPower_W, 1e-9 * rb.incidentPower_W);
  // B's absorbed infrared pushes it along -x: the thermal part gains that, against K = 0.
  TraceSettings plain = at(10e-3, false);
  const SrpResult r0 = model.compute(Vec3::UnitZ(), plain);
  EXPECT_LT(r.parts.thermal.force_N.x() - r0.parts.thermal.force_N.x(), 0.0);
}

TEST(Thermal, TracedRadiatorAndBeamStrikeWhatTheyFace) {
  Spacecraft craft = perpendicularPlates(Optics{0.0, 0.0});
  setEmissivity(craft, 0, 0.9);
  setEmissivity(craft, 2, 0.9);
  Emitter radiator = radiatorOn(0, 200.0);
  radiator.name = "radiator";
  Emitter beam;
  beam.name = "beam";
  beam.power_W = 30.0;
  beam.direction = -Vec3::UnitX();  // from in front of B, into it
  beam.position_m = Vec3(0.5, 0.5, 0.3);
  craft.emitters = {radiator, beam};
  const SrpModel model(std::move(craft));
  TraceSettings s = at(10e-3, false);
  s.thermalRays = 16;
  const SrpResult r = model.compute(-Vec3::UnitZ(), s);  // sunlight on A's back only: B has no sunlight
  const double fAB = perpendicularViewFactor(1.0, 0.8, 0.6);
  const double rays = 16.0 * 0.8 / (s.pitch_m * s.pitch_m);
  // B absorbs the beam whole and F of the radiator's power.
  const double got = (r.components[1].absorbedPower_W - 30.0) / 200.0;
  EXPECT_NEAR(got, fAB, 5.0 * std::sqrt(fAB * (1 - fAB) / rays)) << got;
  std::puts(fmt::format("[ figures  ] radiator onto black plate, K 16: {:.5f} (F = {:.5f})", got, fAB).c_str());
  // The beam's recoil and its absorption on B cancel: its x momentum leaves nothing net; the radiator's
  // rays that reach B push it along -x.
  EXPECT_NEAR(r.incidentPower_W + r.emittedPower_W, r.absorbedPower_W + r.escapedPower_W + r.untracedPower_W, 1e-9 * r.incidentPower_W);
  TraceSettings plain = at(10e-3, false);
  const SrpResult r0 = model.compute(-Vec3::UnitZ(), plain);
  const double beamRecoil = 30.0 / kSpeedOfLight_mps;
  EXPECT_NEAR(r0.parts.emitters.force_N.x(), beamRecoil, 1e-15 * beamRecoil);  // untraced: the recoil alone, along +x
  EXPECT_LT(r.parts.emitters.force_N.x(), r0.parts.emitters.force_N.x() - 0.99 * beamRecoil);
}

TEST(Thermal, TracedEmissionOfAConvexBodyChangesNothing) {
  // Rays from a sphere's surface never strike it again: the traced force is the summed one, bit for bit.
  Sphere sphere;
  sphere.center_m = Vec3(0.1, 0.2, -0.1);
  sphere.radius_m = 0.7;
  Spacecraft craft = craftOf({sphere}, {Optics::fromSpecularDiffuse(0.1, 0.3)}, {{0, 0}});
  setEmissivity(craft, 0, 0.85);
  craft.components[0].thermal.kind = ThermalModel::Kind::Isothermal;
  Emitter heat = radiatorOn(0, 50.0);
  craft.emitters.push_back(heat);
  const SrpModel model(std::move(craft));
  TraceSettings traced = at(10e-3, false), plain = at(10e-3, false);
  traced.thermalRays = 4;
  const Vec3 sun = Vec3(0.3, 0.4, 0.87).normalized();
  const SrpResult a = model.compute(sun, traced), b = model.compute(sun, plain);
  EXPECT_EQ(a.force_N, b.force_N);
  EXPECT_EQ(a.parts.thermal.torque_Nm, b.parts.thermal.torque_Nm);
  EXPECT_GT(a.rays, b.rays);
  EXPECT_NEAR(a.escapedPower_W - b.escapedPower_W, a.emittedPower_W, 1e-9 * a.emittedPower_W);  // all of it leaves
}

TEST(Thermal, ThreadCountDoesNotChangeTracedEmission) {
  TriangleMesh a = squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0), b = squarePlate(Vec3(-0.5, 0, 0.5), Vec3::UnitX(), 1.0);
  Sphere ball;  // isothermal, with a radiator on it: its emission is traced in chunks over the threads
  ball.center_m = Vec3(0.2, 0.1, 0.6);
  ball.radius_m = 0.25;
  Spacecraft craft = craftOf({a, b, ball}, {Optics::fromSpecularDiffuse(0.1, 0.2), Optics{0.3, 0.5}}, {{0, 0}, {1, 1}, {1, 1}});
  setEmissivity(craft, 0, 0.8, 0.1);
  setEmissivity(craft, 1, 0.6, 0.2);
  craft.components[0].thermal.kind = ThermalModel::Kind::Insulated;
  craft.components[1].thermal = {ThermalModel::Kind::TwoSided, 0.0};
  craft.components[2].thermal.kind = ThermalModel::Kind::Isothermal;
  Emitter heat = radiatorOn(2, 40.0);
  craft.emitters.push_back(heat);
  const SrpModel model(std::move(craft));
  TraceSettings s = at(10e-3);
  s.thermalRays = 8;
  s.diffuseRays = 4;
  const Vec3 sun = Vec3(-0.3, 0.2, 0.9).normalized();
  TraceExecution one, two;
  one.threads = 1;
  two.threads = 2;
  const SrpResult r1 = model.compute(sun, s, one), r2 = model.compute(sun, s, two);
  EXPECT_EQ(r1.force_N, r2.force_N);
  EXPECT_EQ(r1.parts.thermal.torque_Nm, r2.parts.thermal.torque_Nm);
  EXPECT_EQ(r1.parts.emitters.force_N, r2.parts.emitters.force_N);
  EXPECT_EQ(r1.absorbedPower_W, r2.absorbedPower_W);
}

TEST(Thermal, HitCloudCarriesEachHitsLightAndHeat) {
  // Insulated and two-sided heat is booked at the hits, infrared included: the cloud sums to the
  // reflection and thermal parts, with thermal rays or without.
  TriangleMesh a = squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0), b = squarePlate(Vec3(-0.5, 0, 0.5), Vec3::UnitX(), 1.0);
  Spacecraft craft = craftOf({a, b}, {Optics::fromSpecularDiffuse(0.1, 0.2), Optics{0.3, 0.5}}, {{0, 0}, {1, 1}});
  setEmissivity(craft, 0, 0.8, 0.1);
  setEmissivity(craft, 1, 0.6, 0.2);
  craft.components[0].thermal.kind = ThermalModel::Kind::Insulated;
  craft.components[1].thermal = {ThermalModel::Kind::TwoSided, 0.05};
  const SrpModel model(std::move(craft));
  TraceExecution cloud;
  cloud.recordHits = true;
  for (int k : {0, 4}) {
    TraceSettings s = at(20e-3);
    s.thermalRays = k;
    const SrpResult r = model.compute(Vec3(-0.3, 0.2, 0.9).normalized(), s, cloud);
    Vec3 sum = Vec3::Zero();
    for (const HitRecord& h : r.hits) sum += h.force_N;
    const Vec3 want = r.parts.reflection.force_N + r.parts.thermal.force_N;
    EXPECT_LT((sum - want).norm(), 1e-6 * want.norm()) << "K " << k;  // the cloud is in float
  }
}

TEST(Thermal, ThermalRaysNeedEveryEmissivity) {
  Spacecraft craft = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)}, {Optics{0.3, 0.5}}, {{0, 0}});
  craft.components[0].thermal.kind = ThermalModel::Kind::Insulated;
  const SrpModel model(std::move(craft));
  TraceSettings s = at(10e-3);
  EXPECT_NO_THROW(model.compute(Vec3::UnitZ(), s));
  s.thermalRays = 2;
  EXPECT_THROW(model.compute(Vec3::UnitZ(), s), InputError);
}

}  // namespace
}  // namespace pixsrp::test
