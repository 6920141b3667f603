// Estimation partials (docs/partials.md) against closed forms and finite differences.
//
// Dihedral mirror (test_bounces.cpp's geometry): sunlight along d = -x on plate M (normal n_M =
// (1, 1, 0)/sqrt 2, cos = 1/sqrt 2), reflected along +y onto plate R (normal -y, cos 1), back along
// -y onto M and out along +x. With m = P L^2 cos the momentum M intercepts, s1, d1 the specular and
// diffuse reflectance of M and s2, d2 of R, the bounce levels are
//   F0 = m [(1 - s1) d - (2 s1 cos + 2/3 d1) n_M]
//   F1 = m s1 [(1 - s2) + 2 s2 + 2/3 d2] y = m s1 (1 + s2 + 2/3 d2) y
//   F2 = m s1 s2 [-(1 - s1) y - (2 s1 cos + 2/3 d1) n_M]
// and so, differentiating by hand,
//   dF0/ds1 = m (-d - 2 cos n_M)          dF0/dd1 = -(2/3) m n_M
//   dF1/ds1 = m (1 + s2 + 2/3 d2) y       dF1/ds2 = m s1 y          dF1/dd2 = (2/3) m s1 y
//   dF2/ds1 = F2 / s1 + m s1 s2 (y - 2 cos n_M)
//   dF2/ds2 = F2 / s2                     dF2/dd1 = -(2/3) m s1 s2 n_M
//
// Isothermal cube (test_util.h): a unit cube, one shaded face k of emissivity e_k, the others e;
// it absorbs Q = E alpha A_p (A_p its projected area) and its thermal force is
//   F = -(2/3) (Q / c) (e_k - e) / (5 e + e_k) n_k,
// so dF/de_k = -(2/3) (Q / c) 6 e / (5 e + e_k)^2 n_k, dF/de = +(2/3) (Q / c) 6 e_k / (5 e + e_k)^2 n_k,
// and through alpha = 1 - rho_s - rho_d, d(thermal)/d rho = -F / alpha for both reflectances.
#include <fmt/format.h>

#include <algorithm>
#include <random>

#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

TraceSettings settingsAt(double pitch_m, int bounces, bool adaptive = true) {
  TraceSettings s;
  s.pitch_m = pitch_m;
  s.bounces = bounces;
  s.adaptive = adaptive;
  s.partials = true;
  return s;
}

int parameterNamed(const std::vector<OpticalParameter>& ps, const std::string& name) {
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

const double kD = 0.7313;  // R exactly edge-on (test_bounces.cpp)

Spacecraft dihedral(const Optics& mirror, const Optics& receiver) {
  const Vec3 nM = Vec3(1, 1, 0).normalized();
  return craftOf({squarePlate(Vec3::Zero(), nM, 1.0, Vec3::UnitZ()), squarePlate(Vec3(0, kD, 0), -Vec3::UnitY(), 2.0, Vec3::UnitX())},
                 {mirror, receiver}, {{0, 0}, {1, 1}});
}

/// dF/d(s1, d1, s2, d2) of the dihedral at 3 bounces (the header's derivation).
std::array<Vec3, 4> dihedralPartials(double s1, double d1, double s2, double d2) {
  const Vec3 d = -Vec3::UnitX(), y = Vec3::UnitY(), nM = Vec3(1, 1, 0).normalized();
  const double c = 1.0 / std::sqrt(2.0), m = kP * c;
  const Vec3 f2OverS1S2 = m * (-(1.0 - s1) * y - (2.0 * s1 * c + (2.0 / 3.0) * d1) * nM);
  return {m * (-d - 2.0 * c * nM) + m * (1.0 + s2 + (2.0 / 3.0) * d2) * y + s2 * f2OverS1S2 + m * s1 * s2 * (y - 2.0 * c * nM),
          -(2.0 / 3.0) * m * nM - (2.0 / 3.0) * m * s1 * s2 * nM,
          m * s1 * y + s1 * f2OverS1S2,
          (2.0 / 3.0) * m * s1 * y};
}

TEST(Partials, DihedralMatchesClosedFormErrorShrinks) {
  const double s1 = 0.6, d1 = 0.2, s2 = 0.45, d2 = 0.3;
  const SrpModel model(dihedral(Optics::fromSpecularDiffuse(s1, d1), Optics::fromSpecularDiffuse(s2, d2)));
  const auto want = dihedralPartials(s1, d1, s2, d2);
  for (bool adaptive : {true, false}) {
    std::vector<double> errors;
    for (double pitch : {16e-3, 4e-3, 1e-3}) {
      const SrpResult r = model.compute(Vec3::UnitX(), settingsAt(pitch, 3, adaptive));
      ASSERT_EQ(r.partials.size(), 4u);  // m0.specular, m0.diffuse, m1.specular, m1.diffuse
      double worst = 0.0;
      for (int k = 0; k < 4; ++k) worst = std::max(worst, relErr(r.partials[static_cast<std::size_t>(k)].force_N, want[static_cast<std::size_t>(k)]));
      errors.push_back(worst);
    }
    printErrors(fmt::format("dihedral partials ({}), 16/4/1 mm", adaptive ? "adaptive" : "uniform"), errors);
    EXPECT_LT(errors[2], 1e-3);
    EXPECT_LT(errors[2], 0.5 * errors[0]);
  }
}

TEST(Partials, IsothermalCubeEmissivitiesMatchClosedForm) {
  const Vec3 sun = Vec3(0.6, 0.5, 0.62).normalized(), oddFace = -Vec3::UnitY();
  const double e = 0.7, ek = 0.2, alpha = Optics::fromSpecularDiffuse(0.2, 0.3).absorbed();
  Spacecraft craft = isothermalCube(Vec3(0.3, 0.1, 0.0), oddFace);
  craft.materials[0].infrared.emissivity = e;
  craft.materials[1].infrared.emissivity = ek;
  const auto ps = opticalParameters(craft);
  const SrpModel model(craft);
  const double q_N = kDefaultFlux_Wpm2 * alpha * (sun.x() + sun.y() + sun.z()) / kSpeedOfLight_mps;
  const double den = (5.0 * e + ek) * (5.0 * e + ek);
  const Vec3 dEk = -(2.0 / 3.0) * q_N * 6.0 * e / den * oddFace, dE = (2.0 / 3.0) * q_N * 6.0 * ek / den * oddFace;
  const Vec3 thermal = -(2.0 / 3.0) * q_N * (ek - e) / (5.0 * e + ek) * oddFace;
  std::vector<double> errors;
  for (double pitch : {8e-3, 4e-3, 1e-3}) {
    const SrpResult r = model.compute(sun, settingsAt(pitch, 0, false));
    const auto& pe = r.partials[static_cast<std::size_t>(parameterNamed(ps, "m0.emissivity"))];
    const auto& pk = r.partials[static_cast<std::size_t>(parameterNamed(ps, "m1.emissivity"))];
    const auto& ds = r.partials[static_cast<std::size_t>(parameterNamed(ps, "m0.specular"))];
    errors.push_back(std::max({relErr(pe.force_N, dE), relErr(pk.force_N, dEk), relErr(ds.parts.thermal.force_N, -thermal / alpha)}));
    EXPECT_EQ(pe.parts.reflection.force_N, Vec3::Zero());  // emissivity does not change what sunlight does
  }
  printErrors("isothermal cube emissivity partials, 8/4/1 mm", errors);
  EXPECT_LT(errors[2], 1e-3);
  EXPECT_LT(errors[2], 0.5 * errors[0]);
}

/// Every parameter's partials against central differences of full traces with steps h and h/10:
/// returns the worst relative error at each step (relative to the largest partial of the model).
std::pair<double, double> finiteDifferenceErrors(const Spacecraft& craft, const Vec3& sun, const TraceSettings& s, double h) {
  const auto ps = opticalParameters(craft);
  const SrpResult r = SrpModel(craft).compute(sun, s);
  TraceSettings plain = s;
  plain.partials = false;
  double scale = 0.0;
  for (const auto& p : r.partials) scale = std::max({scale, p.force_N.norm(), p.torque_Nm.norm()});
  double worst[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      const double step = k == 0 ? h : h / 10.0;
      const SrpResult up = SrpModel(withParameter(craft, ps[i], ps[i].value + step)).compute(sun, plain);
      const SrpResult down = SrpModel(withParameter(craft, ps[i], ps[i].value - step)).compute(sun, plain);
      const Vec3 fd = (up.force_N - down.force_N) / (2.0 * step), td = (up.torque_Nm - down.torque_Nm) / (2.0 * step);
      const double err = std::max((fd - r.partials[i].force_N).norm(), (td - r.partials[i].torque_Nm).norm()) / scale;
      worst[k] = std::max(worst[k], err);
      if (k == 1) {
        EXPECT_LT(err, 1e-6) << ps[i].name;
      }
    }
  return {worst[0], worst[1]};
}

TEST(Partials, DihedralMatchesFiniteDifferences) {
  const Spacecraft craft = dihedral(Optics::fromSpecularDiffuse(0.6, 0.2), Optics::fromSpecularDiffuse(0.45, 0.3));
  const auto [coarse, fine] = finiteDifferenceErrors(craft, Vec3::UnitX(), settingsAt(4e-3, 3), 1e-3);
  std::puts(fmt::format("[ figures  ] dihedral, central differences h 1e-3 / 1e-4: {:.1e} {:.1e}", coarse, fine).c_str());
}

TEST(Partials, ConcaveDishMatchesFiniteDifferences) {
  Paraboloid dish;  // deep, lit inside obliquely: rays bounce around the bowl
  dish.vertex_m = Vec3::Zero();
  dish.rimCenter_m = Vec3(0.0, 0.0, 0.6);
  dish.radius_m = 0.5;
  dish.facing = Facing::Inward;
  const Spacecraft craft = craftOf({dish}, {Optics::fromSpecularDiffuse(0.7, 0.1), Optics::fromSpecularDiffuse(0.2, 0.3)}, {{0, 1}});
  const auto [coarse, fine] = finiteDifferenceErrors(craft, Vec3(0.3, 0.1, 1.0).normalized(), settingsAt(5e-3, 3), 1e-3);
  std::puts(fmt::format("[ figures  ] concave dish, central differences h 1e-3 / 1e-4: {:.1e} {:.1e}", coarse, fine).c_str());
}

TEST(Partials, OpenBoxOfFiveMaterialsMatchesFiniteDifferences) {
  // An open-topped box of mirrors, each face its own material, lit steeply from above: paths of
  // four hits on four materials, each adding a specular reflectance to dW.
  const std::vector<Shape> faces = {squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0),
                                    squarePlate(Vec3(0.5, 0, 0.5), -Vec3::UnitX(), 1.0, Vec3::UnitY()),
                                    squarePlate(Vec3(-0.5, 0, 0.5), Vec3::UnitX(), 1.0, Vec3::UnitY()),
                                    squarePlate(Vec3(0, 0.5, 0.5), -Vec3::UnitY(), 1.0, Vec3::UnitX()),
                                    squarePlate(Vec3(0, -0.5, 0.5), Vec3::UnitY(), 1.0, Vec3::UnitX())};
  std::vector<Optics> optics;
  for (int k = 0; k < 5; ++k) optics.push_back(Optics::fromSpecularDiffuse(0.55 + 0.08 * k, 0.05 + 0.02 * k));
  const Spacecraft craft = craftOf(faces, optics, {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}});
  const Vec3 sun = Vec3(1.0, 0.7, 0.5).normalized();
  const SrpResult r = SrpModel(craft).compute(sun, settingsAt(2e-2, 3));
  EXPECT_GT(r.hitsPerBounce[3], 0u);  // some paths make all four hits
  const auto [coarse, fine] = finiteDifferenceErrors(craft, sun, settingsAt(2e-2, 3, false), 1e-3);
  std::puts(fmt::format("[ figures  ] open box of five mirrors, central differences h 1e-3 / 1e-4: {:.1e} {:.1e}", coarse, fine).c_str());
}

Spacecraft boxWing() { return loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"); }

TEST(Partials, BoxWingMatchesFiniteDifferences) {
  // Thermal models on (insulated bus, two_sided wings): every kind of parameter; the uniform
  // array, whose samples do not move with the parameters.
  const Spacecraft craft = boxWing();
  for (const Vec3& sun : {Vec3(0.8, 0.0, 0.6).normalized(), Vec3(-0.3, 0.2, -0.9).normalized()}) {
    const auto [coarse, fine] = finiteDifferenceErrors(craft, sun, settingsAt(5e-2, 3, false), 1e-3);
    std::puts(fmt::format("[ figures  ] box-wing, central differences h 1e-3 / 1e-4: {:.1e} {:.1e}", coarse, fine).c_str());
  }
}

Spacecraft withoutThermal(Spacecraft craft) {
  for (auto& c : craft.components) c.thermal = {};
  craft.emitters.clear();
  return craft;
}

TEST(Partials, ExactlyLinearWithoutBounces) {
  // No bounce, no thermal model: F = sum over hits W [(1 - s) d - (2 s cos + 2/3 d) n] is linear
  // in every reflectance, so one step of any size lands on the traced force to rounding.
  const Spacecraft craft = withoutThermal(boxWing());
  const auto ps = opticalParameters(craft);
  const Vec3 sun = Vec3(0.5, -0.4, 0.77).normalized();
  for (bool adaptive : {true, false}) {
    const TraceSettings s = settingsAt(2e-2, 0, adaptive);
    const SrpResult r = SrpModel(craft).compute(sun, s);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> change(-0.05, 0.05);
    Spacecraft moved = craft;
    Vec3 predicted = r.force_N, predictedTorque = r.torque_Nm;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double dp = change(random);
      moved = withParameter(moved, ps[i], ps[i].value + dp);
      predicted += dp * r.partials[i].force_N;
      predictedTorque += dp * r.partials[i].torque_Nm;
    }
    const SrpResult m = SrpModel(moved).compute(sun, s);
    EXPECT_LT((m.force_N - predicted).norm(), 1e-12 * r.force_N.norm());
    EXPECT_LT((m.torque_Nm - predictedTorque).norm(), 1e-12 * r.force_N.norm());
  }
}

TEST(Partials, ZeroWhereNoLightFalls) {
  // m2 is on no surface; m1 only on the plate's back, and the Sun lights its front.
  Spacecraft craft = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)},
                             {Optics::fromSpecularDiffuse(0.3, 0.2), Optics::fromSpecularDiffuse(0.5, 0.1), Optics::fromSpecularDiffuse(0.1, 0.1)},
                             {{0, 1}});
  const SrpResult r = SrpModel(craft).compute(Vec3(0.2, 0.1, 1.0).normalized(), settingsAt(1e-2, 3));
  ASSERT_EQ(r.partials.size(), 6u);
  for (std::size_t i = 2; i < 6; ++i) {
    EXPECT_EQ(r.partials[i].force_N, Vec3::Zero()) << i;
    EXPECT_EQ(r.partials[i].torque_Nm, Vec3::Zero()) << i;
  }
  EXPECT_GT(r.partials[0].force_N.norm(), 0.0);
}

TEST(Partials, ForceUnchangedAndThreadCountIndependent) {
  const SrpModel model(boxWing());
  const Vec3 sun = Vec3(0.7, 0.1, 0.7).normalized();
  for (bool adaptive : {true, false}) {
    TraceSettings plain = settingsAt(2e-2, 3, adaptive);
    plain.partials = false;
    const SrpResult without = model.compute(sun, plain);
    TraceExecution one, two;
    one.threads = 1, two.threads = 2;
    const SrpResult a = model.compute(sun, settingsAt(2e-2, 3, adaptive), one);
    const SrpResult b = model.compute(sun, settingsAt(2e-2, 3, adaptive), two);
    EXPECT_EQ(a.force_N, without.force_N);  // carrying partials changes no bit of the force
    EXPECT_EQ(a.torque_Nm, without.torque_Nm);
    EXPECT_EQ(a.rays, without.rays);
    EXPECT_EQ(a.hitsPerBounce, without.hitsPerBounce);
    ASSERT_EQ(a.partials.size(), b.partials.size());
    for (std::size_t i = 0; i < a.partials.size(); ++i) {
      EXPECT_EQ(a.partials[i].force_N, b.partials[i].force_N);
      EXPECT_EQ(a.partials[i].torque_Nm, b.partials[i].torque_Nm);
    }
  }
}

TEST(Partials, AdaptiveAgreesWithUniform) {
  const SrpModel model(boxWing());
  const auto ps = opticalParameters(model.spacecraft());
  for (const Vec3& sun : {Vec3(0.8, 0.0, 0.6).normalized(), Vec3(0.3, 0.5, -0.8).normalized()}) {
    const SrpResult a = model.compute(sun, settingsAt(1e-2, 3, true));
    const SrpResult u = model.compute(sun, settingsAt(1e-2, 3, false));
    EXPECT_TRUE(a.adaptive);
    double scale = 0.0, worst = 0.0;
    for (const auto& p : u.partials) scale = std::max(scale, p.force_N.norm());
    for (std::size_t i = 0; i < ps.size(); ++i) worst = std::max(worst, (a.partials[i].force_N - u.partials[i].force_N).norm() / scale);
    std::puts(fmt::format("[ figures  ] box-wing partials, adaptive against uniform at 1 cm: {:.1e}", worst).c_str());
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(Partials, RefusedWithDiffuseOrThermalRays) {
  const SrpModel model(boxWing());
  TraceSettings s = settingsAt(5e-2, 3);
  s.diffuseRays = 4;
  EXPECT_THROW(model.compute(Vec3::UnitX(), s), std::invalid_argument);
  s.diffuseRays = 0;
  s.thermalRays = 4;
  EXPECT_THROW(model.compute(Vec3::UnitX(), s), std::invalid_argument);
}

TEST(Partials, ParameterNames) {
  const auto ps = opticalParameters(boxWing());
  std::vector<std::string> names;
  for (const auto& p : ps) names.push_back(p.name);
  // Every material's specular and diffuse; emissivity where two_sided wings use it; the wings'
  // electrical efficiency (the bus is insulated, which shares no heat by emissivity).
  const std::vector<std::string> want = {"mli.specular",    "mli.diffuse",      "radiator.specular",  "radiator.diffuse",
                                         "antenna.specular", "antenna.diffuse", "cells.specular",     "cells.diffuse",
                                         "cells.emissivity", "wing_back.specular", "wing_back.diffuse", "wing_back.emissivity"};
  ASSERT_GE(names.size(), want.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(want.size())), want);
  for (std::size_t i = want.size(); i < names.size(); ++i) EXPECT_NE(names[i].find(".electrical_efficiency"), std::string::npos);
}

}  // namespace
}  // namespace pixsrp::test
