// Spin-averaged force and torque (pixsrp spin) against the closed forms of van der Ha & Lappas
// (2007): a flat element normal to the spin axis (their Eqs. 32 and 35) and one parallel to it
// (Eqs. 41 and 43), both as the leading terms f1, f2, g1, g2 of their Table 1 and Eq. (45):
//   <F> = -P A {f1 x_s + f2 z_s},   <T> = -P A {g1 r_z - g2 r_p} y_s,
// in their notation rho = specular and sigma = diffuse coefficient of the normal force, so that
// their force -P (n.s) {(1 - rho) s + [sigma + 2 rho (n.s)] n} (Eq. 9a) is docs/conventions.md's with
// rho = rho_s and sigma = (2/3) rho_d. r_z is the lever arm along the spin axis (r sin chi),
// r_p its part across the axis along the element's normal (r cos chi, nu = tau).
//
// Derivation of the parallel element (mu = 0, our own check of Eqs. 40-43 at epsilon = 0): with
// n = cos(psi) x_s + sin(psi) y_s and s = sin(g) x_s + cos(g) z_s, n.s = sin(g) cos(psi) > 0 for
// |psi| < 90 deg. Averaging over 2 pi: <n.s> = sin(g)/pi, <(n.s) n_x> = sin(g)/4,
// <(n.s)^2 n_x> = 2 sin^2(g)/(3 pi), and every y_s average is odd in psi and vanishes; so
//   <F_x> = -P [(1 - rho) sin^2(g)/pi + sigma sin(g)/4 + 4 rho sin^2(g)/(3 pi)]
//         = -(P/pi) sin(g) [(1 + rho/3) sin(g) + pi sigma/4]                   (f1)
//   <F_z> = -P (1 - rho) sin(g) cos(g)/pi                                       (f2)
// and with r = r_p n + r_z z_s, T_y = r_z F_x - r_p n_x F_z averages to
//   -(P/pi) sin(g) {r_z [(1 + rho/3) sin(g) + pi sigma/4] - (pi/4)(1 - rho) r_p cos(g)}  (g1, g2).
// For the normal element n = z_s, n.s = cos(g) is constant; the lever arm across the axis circles
// and averages out, leaving T = r_z z_s x F: g1 = f1 = (1 - rho) sin(g) cos(g), g2 = 0, and
// f2 = cos(g) [(1 + rho) cos(g) + sigma].
//
// Both are exact for a fully lit flat element (no misalignment, epsilon = 0), so what is left is
// the pixel array's error (which shrinks with the pitch, asserted) and, for the parallel element,
// the spin-phase average's: the lit fraction has kinks at psi = +-90 deg, which the uniform phases
// hit exactly, so the trapezoid rule errs by about h^2 / 12 (h the phase step) on the cos(psi)
// terms, of which 360 phases leave about 1e-5.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pixsrp/sweep/spin.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct LeadingTerms {
  double f1, f2, g1, g2;
};

/// Table 1 of van der Ha & Lappas (2007), rho = rho_s, sigma = (2/3) rho_d.
LeadingTerms tableOne(bool normalToAxis, double gamma, double rhoS, double rhoD) {
  const double rho = rhoS, sigma = 2.0 / 3.0 * rhoD, s = std::sin(gamma), c = std::cos(gamma);
  if (normalToAxis) return {(1.0 - rho) * s * c, c * ((1.0 + rho) * c + sigma), (1.0 - rho) * s * c, 0.0};
  const double f1 = s * ((1.0 + rho / 3.0) * s / std::numbers::pi + sigma / 4.0);
  return {f1, (1.0 - rho) * s * c / std::numbers::pi, f1, 0.25 * (1.0 - rho) * s * c};
}

/// Eq. (45) for an element of area A.
void closedForm(const LeadingTerms& t, double area_m2, double rz_m, double rp_m, Vec3& force, Vec3& torque) {
  const double pa = kP * area_m2;
  force = -pa * Vec3(t.f1, 0.0, t.f2);
  torque = -pa * Vec3(0.0, t.g1 * rz_m - t.g2 * rp_m, 0.0);
}

struct Optic {
  double rhoS, rhoD;
};
constexpr Optic kOptics[] = {{0.0, 0.0}, {0.3, 0.2}, {0.8, 0.1}};

SrpTable spinOf(const Spacecraft& craft, int phases, double step_deg, double pitch_m) {
  const SrpModel model(craft);
  SpinSettings spin;
  spin.axis_B = Vec3::UnitZ();
  spin.phases = phases;
  spin.gammaStep_deg = step_deg;
  TraceSettings s;
  s.pitch_m = pitch_m;
  s.bounces = 0;
  return runSpinSweep(model, spin, s);
}

TEST(SpinFrame, PhasesTurnTheBodyAboutTheAxis) {
  const SpinAxes a = spinAxesFor(Vec3(0.2, -0.4, 1.0));
  EXPECT_NEAR(a.axis_B.norm(), 1.0, 1e-15);
  EXPECT_NEAR(a.reference_B.dot(a.axis_B), 0.0, 1e-15);
  EXPECT_NEAR((a.axis_B.cross(a.reference_B) - a.third_B).norm(), 0.0, 1e-15);
  for (double psi : {0.0, 0.7, 2.5}) {
    const SpinPhase p = spinPhase(a, 1.1, psi);
    EXPECT_NEAR(p.sun_B.dot(a.axis_B), std::cos(1.1), 1e-14);                           // gamma
    EXPECT_NEAR((p.sun_B - std::sin(1.1) * p.xs_B - std::cos(1.1) * a.axis_B).norm(), 0.0, 1e-14);  // Eq. (14)
    EXPECT_NEAR((a.axis_B.cross(p.xs_B) - p.ys_B).norm(), 0.0, 1e-14);                  // y_s = z_s x x_s
    // Eq. (8): the body's reference axis is cos(psi) x_s + sin(psi) y_s.
    EXPECT_NEAR((std::cos(psi) * p.xs_B + std::sin(psi) * p.ys_B - a.reference_B).norm(), 0.0, 1e-14);
  }
  EXPECT_THROW(spinAxesFor(Vec3::Zero()), std::invalid_argument);
}

TEST(SpinAverage, ElementNormalToTheSpinAxisMatchesEqs32And35) {
  // A 1 m^2 plate facing +z_s, its centre 0.4 m along the axis from the centre of mass and
  // (0.3, 0.2) m across it (the part across circles and averages out).
  const double rz = 0.4;
  for (const Optic& o : kOptics) {
    std::vector<double> errors;
    for (double pitch : {8e-3, 4e-3, 2e-3}) {
      const Spacecraft craft = craftOf({squarePlate(Vec3(0.3, 0.2, rz), Vec3::UnitZ(), 1.0)}, {Optics::fromSpecularDiffuse(o.rhoS, o.rhoD)},
                                       {{0, 0}});
      const SrpTable t = spinOf(craft, 8, 15.0, pitch);
      double worst = 0.0;
      for (const SweepRow& r : t.rows) {
        const double g = r.gamma_deg * kDeg;
        if (r.gamma_deg == 90.0) continue;
        // Lit from behind past 90 deg: the same element with its normal -z_s, i.e. Table 1 at
        // 180 - gamma with x_s kept and z_s (and y_s) turned over.
        const bool front = r.gamma_deg < 90.0;
        Vec3 f, tq;
        closedForm(tableOne(true, front ? g : std::numbers::pi - g, o.rhoS, o.rhoD), 1.0, front ? rz : -rz, 0.0, f, tq);
        if (!front) f.z() = -f.z(), tq.y() = -tq.y();
        const double scale = kP;  // force and torque per unit lever arm of a 1 m^2 plate
        worst = std::max({worst, (r.force_N - f).norm() / scale, (r.torque_Nm - tq).norm() / (scale * rz)});
      }
      errors.push_back(worst);
    }
    SCOPED_TRACE(fmt::format("rho_s {} rho_d {}: errors {:.2e} {:.2e} {:.2e}", o.rhoS, o.rhoD, errors[0], errors[1], errors[2]));
    EXPECT_LT(errors[2], 2e-4);
    EXPECT_LT(errors[2], errors[0]);
  }
}

TEST(SpinAverage, ElementParallelToTheSpinAxisMatchesEqs41And43) {
  // A 1 m^2 plate whose front faces the body's reference axis (x at phase 0), its centre 0.3 m out
  // along that normal and 0.25 m along the spin axis. Its back faces the other way with other
  // optics: the back is the same element with normal -n and lever arm -0.3 m along it.
  const double rz = 0.25, rp = 0.3;
  const Optic back{0.1, 0.5};
  for (const Optic& o : kOptics) {
    std::vector<double> errors;
    for (double pitch : {8e-3, 4e-3, 2e-3}) {
      const Spacecraft craft = craftOf({squarePlate(Vec3(rp, 0.0, rz), Vec3::UnitX(), 1.0, Vec3::UnitY())},
                                       {Optics::fromSpecularDiffuse(o.rhoS, o.rhoD), Optics::fromSpecularDiffuse(back.rhoS, back.rhoD)},
                                       {{0, 1}});
      const SrpTable t = spinOf(craft, 360, 30.0, pitch);
      double worst = 0.0;
      for (const SweepRow& r : t.rows) {
        const double g = r.gamma_deg * kDeg;
        Vec3 f1, t1, f2, t2;
        closedForm(tableOne(false, g, o.rhoS, o.rhoD), 1.0, rz, rp, f1, t1);
        closedForm(tableOne(false, g, back.rhoS, back.rhoD), 1.0, rz, -rp, f2, t2);
        worst = std::max({worst, (r.force_N - f1 - f2).norm() / kP, (r.torque_Nm - t1 - t2).norm() / (kP * rz)});
      }
      errors.push_back(worst);
    }
    SCOPED_TRACE(fmt::format("rho_s {} rho_d {}: errors {:.2e} {:.2e} {:.2e}", o.rhoS, o.rhoD, errors[0], errors[1], errors[2]));
    EXPECT_LT(errors[2], 3e-5);
    EXPECT_LT(errors[2], errors[0]);
  }
}

TEST(SpinAverage, PhaseAverageConvergesAsTheSquareOfTheStep) {
  // The parallel element's kinked lit fraction: the error of the phase average falls about 4x
  // when the phases double.
  const Spacecraft craft = craftOf({squarePlate(Vec3(0.3, 0.0, 0.0), Vec3::UnitX(), 1.0, Vec3::UnitY())},
                                   {Optics::fromSpecularDiffuse(0.0, 0.0), Optics::fromSpecularDiffuse(0.0, 0.0)}, {{0, 0}});
  std::vector<double> errors;
  for (int phases : {24, 48, 96}) {
    const SrpTable t = spinOf(craft, phases, 45.0, 4e-3);
    const SweepRow& r = t.rows[2];  // gamma 90: <F_x> = -2 P A / pi for the two black sides
    errors.push_back(std::abs(r.force_N.x() + 2.0 * kP / std::numbers::pi) / (2.0 * kP / std::numbers::pi));
  }
  SCOPED_TRACE(fmt::format("errors {:.2e} {:.2e} {:.2e}", errors[0], errors[1], errors[2]));
  EXPECT_GT(errors[0] / errors[1], 3.0);
  EXPECT_GT(errors[1] / errors[2], 3.0);
}

TEST(SpinAverage, RejectsABadStepOrPhaseCount) {
  const Spacecraft craft = craftOf({squarePlate(Vec3::Zero(), Vec3::UnitZ(), 1.0)}, {Optics::fromSpecularDiffuse(0.0, 0.0)}, {{0, 0}});
  EXPECT_THROW(spinOf(craft, 8, 7.0, 0.05), std::invalid_argument);
  EXPECT_THROW(spinOf(craft, 0, 10.0, 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace pixsrp::test
