// Spin-axis drift (pixsrp drift) of the two spacecraft of van der Ha & Lappas (2007), Table 2,
// from their ray-traced spin tables: the largest yearly excursion with the axis at the ecliptic
// pole within 2 % of the paper's 1.23 deg (CONTOUR) and 1.60 deg (minisatellite), and with the
// axis at the equatorial pole within 2 % of its 1.08 deg (equinox start) and 1.18 deg (solstice
// start). The paper's own analytic Eq. (60), 8 p A r_z / (3 pi I w w_sun), is computed here from
// Table 2 and must agree too.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pixsrp/eval/spin_drift.h"
#include "pixsrp/eval/spin_table.h"
#include "pixsrp/sweep/spin.h"
#include "spin_test_util.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;

eval::SpinLookup spinTableOf(const std::string& model, int phases, double step_deg) {
  return spinTableFileOf(loadSpacecraft(std::string(PIXSRP_MODELS) + "/" + model), phases, step_deg, 1e-2);
}

/// Eq. (60) from the parameters of Table 2, with p = E / c.
double eq60_deg(double area_m2, double rz_m, double inertia, double rpm) {
  const double sunRate = eval::kSunMeanRate_degpday * kDeg / 86400.0;
  return 8.0 * kP * area_m2 * rz_m / (3.0 * std::numbers::pi * inertia * rpm * kRpm * sunRate) / kDeg;
}

eval::DriftResult drift(const eval::SpinLookup& t, double inertia, double rpm, const Vec3& axis0, double startDay) {
  eval::DriftSettings s;
  s.inertia_kgm2 = inertia;
  s.spin_radps = rpm * kRpm;
  s.axis0 = axis0;
  s.startDay = startDay;
  s.days = 365.25;
  return eval::integrateDrift(t, s);
}

const eval::SpinLookup& contour() {
  static const eval::SpinLookup t = spinTableOf("contour_cylinder.yaml", 2, 1.0);
  return t;
}

TEST(SpinDrift, ContourAtTheEclipticPoleMatchesTable2) {
  const double analytic = eq60_deg(2.0 * std::numbers::pi * 1.75 * 0.9, 0.05, 285.0, 15.0);
  EXPECT_NEAR(analytic, 1.23, 0.01);  // the paper's Eq. (60) value, with p = 1361 W/m^2 / c
  const eval::DriftResult r = drift(contour(), 285.0, 15.0, eval::eclipticPole(true), 0.0);
  SCOPED_TRACE(fmt::format("integrated {:.4f} deg on day {:.1f}, Eq. (55) {:.4f}, Eq. (60) from the table {:.4f}, from Table 2 {:.4f}",
                           r.maxExcursion_deg, r.dayOfMax, r.analyticMaxExcursion_deg, r.eq60MaxExcursion_deg, analytic));
  EXPECT_NEAR(r.maxExcursion_deg, 1.23, 0.02 * 1.23);
  EXPECT_NEAR(r.eq60MaxExcursion_deg, analytic, 2e-3 * analytic);   // the traced torque is Eq. (46)'s
  EXPECT_NEAR(r.analyticMaxExcursion_deg, r.maxExcursion_deg, 0.005 * r.maxExcursion_deg);  // "virtually identical"
  EXPECT_NEAR(r.dayOfMax, 182.6, 1.0);  // after half a year (Eq. 59)
  EXPECT_NEAR(r.gammaAve_deg, 90.0, 1e-6);
  // "The spin-axis motion starts out in an inertial direction that is 90 deg behind the initial
  // sun position": from the vernal equinox (Sun at ecliptic longitude 0) towards longitude -90.
  const eval::DriftPoint& early = r.track[10];
  EXPECT_LT(early.ecliptic.y(), 0.0);
  EXPECT_LT(std::abs(early.ecliptic.x()), 0.1 * std::abs(early.ecliptic.y()));
}

TEST(SpinDrift, MinisatelliteAtTheEclipticPoleMatchesTable2) {
  const double analytic = eq60_deg(4.0 * 0.8 * 1.1, 0.03, 70.0, 10.0);
  EXPECT_NEAR(analytic, 1.60, 0.01);
  const eval::SpinLookup t = spinTableOf("minisat_box.yaml", 24, 2.0);
  const eval::DriftResult r = drift(t, 70.0, 10.0, eval::eclipticPole(true), 0.0);
  SCOPED_TRACE(fmt::format("integrated {:.4f} deg, Eq. (55) {:.4f}, Eq. (60) from the table {:.4f}, from Table 2 {:.4f}", r.maxExcursion_deg,
                           r.analyticMaxExcursion_deg, r.eq60MaxExcursion_deg, analytic));
  EXPECT_NEAR(r.maxExcursion_deg, 1.60, 0.02 * 1.60);
  EXPECT_NEAR(r.eq60MaxExcursion_deg, analytic, 5e-3 * analytic);
}

TEST(SpinDrift, ContourAtTheEquatorialPoleMatchesTheEquinoxAndSolsticeStarts) {
  // Sec. VII.C: 1.08 deg from an equinox, 1.18 deg from a solstice (numerical integration).
  const double solstice = 90.0 / eval::kSunMeanRate_degpday;
  const eval::DriftResult equinox = drift(contour(), 285.0, 15.0, Vec3::UnitZ(), 0.0);
  const eval::DriftResult summer = drift(contour(), 285.0, 15.0, Vec3::UnitZ(), solstice);
  SCOPED_TRACE(fmt::format("equinox {:.4f} deg (Eq. 55: {:.4f}), solstice {:.4f} deg (Eq. 55: {:.4f})", equinox.maxExcursion_deg,
                           equinox.analyticMaxExcursion_deg, summer.maxExcursion_deg, summer.analyticMaxExcursion_deg));
  EXPECT_NEAR(equinox.maxExcursion_deg, 1.08, 0.02 * 1.08);
  EXPECT_NEAR(summer.maxExcursion_deg, 1.18, 0.02 * 1.18);
  EXPECT_GT(summer.maxExcursion_deg, equinox.maxExcursion_deg);
}

TEST(SpinDrift, AxisAlongTheSunAndZeroTorqueStayPut) {
  // No torque across the axis: a table of zeros leaves the axis where it started.
  const eval::SpinLookup zero = constantSpinTable(Vec3::Zero(), Vec3::Zero());
  const eval::DriftResult r = drift(zero, 10.0, 5.0, eval::fromRaDec(30.0, 10.0), 0.0);
  EXPECT_EQ(r.maxExcursion_deg, 0.0);
  EXPECT_NEAR((r.track.back().axis - eval::fromRaDec(30.0, 10.0)).norm(), 0.0, 1e-15);
  eval::DriftSettings bad;
  EXPECT_THROW(eval::integrateDrift(zero, bad), std::invalid_argument);
}

TEST(SpinDrift, SunModelIsEqs2And3) {
  EXPECT_NEAR((eval::sunAtDay(0.0) - Vec3::UnitX()).norm(), 0.0, 1e-15);
  const Vec3 s = eval::sunAtDay(90.0 / eval::kSunMeanRate_degpday);  // summer solstice
  EXPECT_NEAR(std::asin(s.z()) / kDeg, eval::kEclipticObliquity_deg, 1e-9);
  EXPECT_NEAR(eval::eclipticFromEquatorial(s).z(), 0.0, 1e-15);  // the Sun stays in the ecliptic
  EXPECT_NEAR((eval::eclipticFromEquatorial(eval::eclipticPole(true)) - Vec3::UnitZ()).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace pixsrp::test
