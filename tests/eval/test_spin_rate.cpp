// Spin-rate change (pixsrp spinrate) of an Explorer XII-like spinner against Fedor (1963).
//
// Fedor's torque about the spin axis (Eqs. 1-3) sums, over four paddles of area A0 whose normals
// make the angle nz with the spin axis, the incident and specularly reflected light's moment at
// the paddle's arm h. The "rig" below is that configuration with nothing to shadow anything: the
// same four paddles, each moved along the spin axis (which changes no torque about it) far enough
// that none falls in another's shadow for phi in 30..150 deg. Its ray-traced spin average must
// equal the phase average of the exact flat-plate torque of each paddle, [h r x F]_z with
// F = P A0 |n.s| [(1 - rho) d - 2 rho (n.s) n] (see docs/conventions.md), computed here by quadrature.
//
// Fedor's approximate Eq. (11), I dw/dt = -beta I K sin(2 phi) with
// beta I = 2 (1 + rho) A0 p0 (h1 cos nz1 + h2 cos nz2) / pi, drops the N^2 terms of the projected
// areas and sets the mean incidence angle <ns> to 0; he finds it "satisfactory" for phi in 45..135
// deg and cos nz < 1/2. Its error against the exact torque is itself computed here, by the same
// quadrature, over that range (about 8 % at Explorer XII's nz = 59 deg 47 min, 10 % at 65 deg); the
// traced rig must match Eq. (11) within that error plus 0.5 % for pixels and phases.
//
// Fedor's sign rule: for small rho the Sun below the spin equator (phi > 90 deg) spins the
// satellite up, above it (phi < 90 deg) down. The bundled model (body included) must show it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pixsrp/error.h"
#include "pixsrp/eval/spin_rate.h"
#include "pixsrp/eval/spin_table.h"
#include "pixsrp/sweep/spin.h"
#include "spin_test_util.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;
constexpr double kA0 = 1.75 * kFt * kFt, kH = 2.35 * kFt, kRho = 0.10;
const double kNzExplorer = (59.0 + 47.0 / 60.0) * kDeg;

/// Paddle k's centre (at z) and front normal, at body azimuth 90k deg: a windmill about +Z.
void paddle(int k, double nz, Vec3& centre, Vec3& normal, Vec3& radial) {
  const double a = k * std::numbers::pi / 2.0;
  radial = Vec3(std::cos(a), std::sin(a), 0.0);
  const Vec3 tangent(-std::sin(a), std::cos(a), 0.0);
  centre = kH * radial;
  normal = std::sin(nz) * tangent + std::cos(nz) * Vec3::UnitZ();
}

Spacecraft rig(double nz) {
  std::vector<Shape> shapes;
  std::vector<std::pair<int, int>> sides;
  for (int k = 0; k < 4; ++k) {
    Vec3 c, n, r;
    paddle(k, nz, c, n, r);
    shapes.push_back(squarePlate(c + Vec3(0.0, 0.0, 3.0 * k), n, std::sqrt(kA0), r));
    sides.emplace_back(0, 0);
  }
  return craftOf(shapes, {Optics::fromSpecularDiffuse(kRho, 0.0)}, sides, 37.6);
}

/// The exact spin-averaged torque about +Z of the four unshadowed paddles, by quadrature.
double exactTorque(double phi, double nz) {
  constexpr int kPhases = 7200;
  const Vec3 d = -Vec3(std::sin(phi), 0.0, std::cos(phi));
  double sum = 0.0;
  for (int j = 0; j < kPhases; ++j) {
    const double psi = 2.0 * std::numbers::pi * j / kPhases;
    const Eigen::AngleAxisd turn(psi, Vec3::UnitZ());  // body azimuth alpha is at alpha + psi in the sun-spin frame
    for (int k = 0; k < 4; ++k) {
      Vec3 c, n, r;
      paddle(k, nz, c, n, r);
      c = turn * c, n = turn * n;
      double cosTheta = -d.dot(n);
      if (cosTheta < 0.0) n = -n, cosTheta = -cosTheta;
      const Vec3 f = kP * kA0 * cosTheta * ((1.0 - kRho) * d - 2.0 * kRho * cosTheta * n);
      sum += c.cross(f).z();
    }
  }
  return sum / kPhases;
}

double fedorEq11(double phi, double nz) {
  const double betaI = 2.0 * (1.0 + kRho) * kA0 * kP * (2.0 * kH * std::cos(nz)) / std::numbers::pi;
  return -betaI * std::sin(2.0 * phi);
}

eval::SpinLookup spinTableOf(const Spacecraft& craft, int phases, double step_deg) { return spinTableFileOf(craft, phases, step_deg, 5e-3); }

TEST(SpinRate, UnshadowedPaddlesMatchFedorsTorqueAndHisEq11WhereHeSaysItHolds) {
  for (const double nz : {kNzExplorer, 65.0 * kDeg}) {
    const eval::SpinLookup t = spinTableOf(rig(nz), 36, 15.0);
    const double scale = std::abs(exactTorque(45.0 * kDeg, nz));
    double eq11Error = 0.0;  // of Fedor's approximation against the exact torque
    for (double phiDeg = 45.0; phiDeg <= 135.0; phiDeg += 15.0)
      if (phiDeg != 90.0) {
        const double phi = phiDeg * kDeg;
        eq11Error = std::max(eq11Error, std::abs(fedorEq11(phi, nz) / exactTorque(phi, nz) - 1.0));
      }
    EXPECT_LT(eq11Error, 0.11);  // Fedor's "satisfactory"
    for (double phiDeg = 30.0; phiDeg <= 150.0; phiDeg += 15.0) {
      const double phi = phiDeg * kDeg, traced = t.at(phi).torque_Nm.z(), exact = exactTorque(phi, nz);
      SCOPED_TRACE(fmt::format("nz {:.2f} deg, phi {} deg: traced {:.5e}, exact {:.5e}, Eq. (11) {:.5e} N m; Eq. (11) within {:.1f} %",
                               nz / kDeg, phiDeg, traced, exact, fedorEq11(phi, nz), 100.0 * eq11Error));
      EXPECT_NEAR(traced, exact, 2e-3 * scale);
      if (phiDeg >= 45.0 && phiDeg <= 135.0 && phiDeg != 90.0) {
        EXPECT_NEAR(fedorEq11(phi, nz) / traced, 1.0, eq11Error + 0.005);
      }
      // The torque about the axis is all there is to Fedor's problem; the phase average leaves
      // the rig's (two-sided, symmetric) force in the sun-spin-axis plane.
      EXPECT_NEAR(t.at(phi).force_N.y(), 0.0, 1e-3 * kP * kA0);
    }
  }
}

TEST(SpinRate, ExplorerModelFollowsFedorsSignRule) {
  const eval::SpinLookup full = spinTableOf(loadSpacecraft(std::string(PIXSRP_MODELS) + "/explorer12.yaml"), 36, 15.0);
  const eval::SpinLookup bare = spinTableOf(rig(kNzExplorer), 36, 15.0);
  for (double phiDeg = 15.0; phiDeg <= 165.0; phiDeg += 15.0) {
    const double tz = full.at(phiDeg * kDeg).torque_Nm.z();
    SCOPED_TRACE(fmt::format("phi {} deg: T_z {:.4e} N m, shadow factor K = {:.3f}", phiDeg, tz, tz / bare.at(phiDeg * kDeg).torque_Nm.z()));
    if (phiDeg < 90.0) {
      EXPECT_LT(tz, 0.0);  // Sun above the spin equator: spin-down
    }
    if (phiDeg > 90.0) {
      EXPECT_GT(tz, 0.0);  // below it: spin-up
    }
    if (phiDeg >= 45.0 && phiDeg <= 135.0 && phiDeg != 90.0) {
      // The body's shadow on the paddles (Fedor's K): it can only take torque away, and here takes
      // a little.
      const double k = tz / bare.at(phiDeg * kDeg).torque_Nm.z();
      EXPECT_GT(k, 0.7);
      EXPECT_LT(k, 1.0 + 1e-3);
    }
  }
  eval::SpinRateSettings s;
  s.inertia_kgm2 = 3.53 * 14.59390294 * kFt * kFt;  // slug ft^2
  s.spin0_radps = 25.0 * eval::kRadpsPerRpm;
  s.days = 120.0;
  const auto up = eval::integrateSpinRate(full, s, [](double) { return 120.0 * kDeg; });
  const auto down = eval::integrateSpinRate(full, s, [](double) { return 60.0 * kDeg; });
  EXPECT_GT(up.spinEnd_rpm, up.spinStart_rpm);
  EXPECT_LT(down.spinEnd_rpm, down.spinStart_rpm);
  // Four months with the Sun 30 deg below the equator: of the order of Explorer XII's 20 %.
  EXPECT_GT(up.spinEnd_rpm / up.spinStart_rpm, 1.05);
  EXPECT_LT(up.spinEnd_rpm / up.spinStart_rpm, 1.5);
}

TEST(SpinRate, IntegratesTheTorqueWithFedorsSunDistance) {
  const eval::SpinLookup t = constantSpinTable(Vec3::Zero(), Vec3(0, 0, 1e-6));  // a constant 1e-6 N m about the axis
  eval::SpinRateSettings s;
  s.inertia_kgm2 = 2.0;
  s.spin0_radps = 1.0;
  s.days = s.year_days;
  s.eccentricity = 0.0;
  const auto flat = eval::integrateSpinRate(t, s, [](double) { return 1.0; });
  const double seconds = s.days * 86400.0;
  EXPECT_NEAR(flat.spinEnd_rpm * eval::kRadpsPerRpm - 1.0, 1e-6 * seconds / 2.0, 1e-12);
  // Over a whole year, the mean of 1 / (1 + e cos M)^2 is (1 - e^2)^(-3/2).
  s.eccentricity = 0.01674;
  s.aphelionDay = 40.0;
  const auto eccentric = eval::integrateSpinRate(t, s, [](double) { return 1.0; });
  EXPECT_NEAR(eccentric.spinEnd_rpm * eval::kRadpsPerRpm - 1.0, 1e-6 * seconds / 2.0 * std::pow(1.0 - 0.01674 * 0.01674, -1.5), 1e-10);
  s.inertia_kgm2 = 0.0;
  EXPECT_THROW(eval::integrateSpinRate(t, s, [](double) { return 1.0; }), std::invalid_argument);
}

TEST(SpinRate, ReadsSunAnglesAndRejectsBadFiles) {
  const eval::SunAngleHistory h = eval::parseSunAngles("day,phi_deg\n0,100\n10,120\n", "angles.csv");
  EXPECT_NEAR(h.at_rad(5.0) / kDeg, 110.0, 1e-12);
  EXPECT_NEAR(h.at_rad(20.0) / kDeg, 120.0, 1e-12);
  EXPECT_THROW(eval::parseSunAngles("0,100\n0,120\n", "a.csv"), InputError);
  EXPECT_THROW(eval::parseSunAngles("0,100\n1,200\n", "a.csv"), InputError);
  EXPECT_THROW(eval::parseSunAngles("0,abc\n", "a.csv"), InputError);
  try {
    readTableCsv("gamma_deg,fx_N\n0,1\n", "spin.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
  }
  EXPECT_THROW(readTableCsv("gamma_deg,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,tx_Nm,ty_Nm,tz_Nm\n0,0,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0,0,0\n",
                            "spin.csv"),
               InputError);
  // A table of another kind is no spin table.
  EXPECT_THROW(eval::SpinLookup::fromTable(readTableCsv("lat_deg,lon_deg,sun_x,sun_y,sun_z,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,tx_Nm,ty_Nm,tz_Nm\n"
                                                        "0,0,1,0,0,0,0,0,0,0,0,0,0,0\n",
                                                        "g.csv"),
                                           "g.csv"),
               InputError);
}

}  // namespace
}  // namespace pixsrp::test
