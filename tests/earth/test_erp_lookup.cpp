// pixsrp::eval's Earth radiation lookup (docs/earth-radiation.md): the response table traced once,
// then summed over the same cap nodes as the direct trace with the response interpolated there.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "pixsrp/earth/earth_radiation.h"
#include "pixsrp/error.h"
#include "pixsrp/geometry/articulation.h"
#include "pixsrp/sun.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

const SrpModel& boxWing() {
  static const SrpModel model(loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"));
  return model;
}

TraceSettings coarse() {
  TraceSettings s;
  s.pitch_m = 4e-2;
  return s;
}

/// The box-wing's response for GNSS altitudes from 19 000 km, on the default grid.
const ErpResponseTable& gnssResponse() {
  static const ErpResponseTable t = buildErpResponse(boxWing(), coarse(), 19'000e3, {});
  return t;
}

/// At the table's nodes the lookup returns the traced values (a part of the test below, which
/// builds the same table: one build, one process).
void expectTracedValuesAtNodes(const ErpLookup& lookup) {
  const auto& t = lookup.table();
  TraceSettings s = coarse();
  s.flux_Wpm2 = 1.0;
  s.infraredResponse = true;
  const double deg = std::numbers::pi / 180.0;
  const int last = static_cast<int>(t.articulation_deg.size()) - 1;
  for (const auto [k, i, j] : {std::array{0, 0, 0}, std::array{3, 7, 11}, std::array{last, 14, 47}, std::array{last / 2, 1, 30}}) {
    const double theta = t.articulation_deg[static_cast<std::size_t>(k)] * deg;
    const double alpha = t.alphaMax_deg * i / (t.grid.rings - 1) * deg, phi = 2 * std::numbers::pi * j / t.grid.azimuths;
    const Vec3 u(std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha));
    const Vec3 arraySun = std::cos(theta) * t.articulationNormal_B + std::sin(theta) * t.articulationAxis_B.cross(t.articulationNormal_B);
    EXPECT_NEAR(articulationAngle_rad(boxWing().spacecraft().articulations[0], arraySun), std::remainder(theta, 2 * std::numbers::pi), 1e-12);
    const SrpResult r = boxWing().compute(u, arraySun, s);
    const ErpResponseEntry e = lookup.response(u, theta);
    EXPECT_LT(relErr(e.visibleForce_N, r.parts.reflection.force_N + r.parts.thermal.force_N), 1e-12) << k << " " << i << " " << j;
    EXPECT_LT(relErr(e.irForce_N, r.infrared.force_N), 1e-12);
    EXPECT_LT(relErr(e.irTorque_Nm, r.infrared.torque_Nm), 1e-12);
  }
}

TEST(ErpLookup, MatchesTheDirectTraceAtNodesAndRandomGeometries) {
  const ErpLookup lookup(gnssResponse());
  expectTracedValuesAtNodes(lookup);
  // Random Suns, altitudes from the table's lowest to 24 000 km, both Earths: within 1e-3 of the
  // direct trace of the same cap nodes (the response between the grid's directions and array
  // angles is interpolated).
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> uni(-1.0, 1.0), alt(19'000e3, 24'000e3);
  double worst = 0.0;
  for (int n = 0; n < 12; ++n) {
    Vec3 sun(uni(rng), uni(rng), uni(rng));
    sun.normalize();
    Vec3 north(uni(rng), uni(rng), uni(rng));
    north.normalize();
    ErpGeometry g;
    g.altitude_m = alt(rng);
    g.sun_B = sun;
    g.north_B = north;
    const EarthModel earth = n % 2 ? EarthModel::knocke(100.0 * n) : EarthModel::uniform();
    const ErpResult direct = computeEarthRadiation(boxWing(), g, earth, coarse());
    const ErpValue v = lookup.atBody(sun, g.altitude_m, earth, north, g.solar_Wpm2);
    const double e = (v.force_N - direct.total.force_N).norm() / direct.total.force_N.norm();
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-3) << n << ": " << v.force_N.transpose() << " / " << direct.total.force_N.transpose();
    EXPECT_LT((v.albedoForce_N - direct.albedo.force_N).norm(), 2e-3 * direct.total.force_N.norm());
    // The torque is small (the box-wing is nearly symmetric): against the force times the wings'
    // reach, 5.3 m.
    EXPECT_LT((v.torque_Nm - direct.total.torque_Nm).norm(), 1e-3 * direct.total.force_N.norm() * 5.3);
  }
  std::printf("[ figures  ] ERP lookup against the direct trace, 12 random geometries: worst %.2e\n", worst);
}

/// A small response (few directions, few array angles) for the tests of files and frames.
const ErpResponseTable& smallResponse() {
  static const ErpResponseTable t = buildErpResponse(boxWing(), coarse(), 19'000e3, {3, 8, 60.0, 30.0});
  return t;
}

TEST(ErpLookup, ReadsBackWhatItWrites) {
  std::ostringstream out;
  writeErpResponseCsv(out, smallResponse());
  const ErpResponseTable back = readErpResponseCsv(out.str(), "response.csv");
  ASSERT_EQ(back.entries.size(), smallResponse().entries.size());
  EXPECT_EQ(back.articulation_deg, smallResponse().articulation_deg);
  for (std::size_t k = 0; k < back.entries.size(); ++k) {
    EXPECT_EQ(back.entries[k].visibleForce_N, smallResponse().entries[k].visibleForce_N);
    EXPECT_EQ(back.entries[k].irTorque_Nm, smallResponse().entries[k].irTorque_Nm);
  }
  EXPECT_EQ(back.rule.rings, 7);
  EXPECT_EQ(back.minAltitude_m, 19'000e3);
  // Bad files: one line naming what is wrong.
  std::string text = out.str();
  EXPECT_THROW(readErpResponseCsv(text.substr(0, text.size() / 2), "half.csv"), InputError);
  std::string other = text;
  other.replace(other.find("table: erp_response"), 19, "table: eps");
  EXPECT_THROW(readErpResponseCsv(other, "other.csv"), InputError);
}

TEST(ErpLookup, FromAnOrbitState) {
  // The state's frame: +Z_B to the Earth, the Sun in X-Z with x >= 0 at yaw 0, turned by the yaw.
  const ErpLookup lookup(smallResponse());
  const Vec3 r(10'000e3, -20'000e3, 14'000e3), sun(kAstronomicalUnit_m * Vec3(0.3, 0.9, 0.2).normalized());
  const Mat3 b = ErpLookup::bodyFromInertial(r, sun, 0.0);
  const Vec3 sun_B = b * (sun - r).normalized();
  EXPECT_NEAR(sun_B.y(), 0.0, 1e-12);
  EXPECT_GT(sun_B.x(), 0.0);
  EXPECT_NEAR((b * -r.normalized() - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((b * b.transpose() - Mat3::Identity()).norm(), 0.0, 1e-12);
  const Mat3 yawed = ErpLookup::bodyFromInertial(r, sun, 0.3);
  EXPECT_NEAR(std::atan2(-(yawed * (sun - r).normalized()).y(), (yawed * (sun - r).normalized()).x()), 0.3, 1e-12);
  // atState is atBody of that frame, the Knocke Earth of its date.
  const double days = unixDays("2026-09-01T03:00");
  const ErpValue s = lookup.atState(r, sun, 0.3, days, EarthModel::Kind::Knocke);
  const ErpValue v = lookup.atBody(yawed * (sun - r).normalized(), r.norm() - kEarthRadius_m, EarthModel::knocke(knockeDays(days)),
                                   yawed * Vec3::UnitZ(), kDefaultFlux_Wpm2 / std::pow(sun.norm() / kAstronomicalUnit_m, 2));
  EXPECT_EQ(s.force_N, v.force_N);
  EXPECT_THROW(lookup.atState(Vec3(7000e3, 0, 0), sun, 0.0, days, EarthModel::Kind::Uniform), InputError);  // below the table's altitudes
  EXPECT_THROW(lookup.atBody(Vec3(NAN, 0, 1), 20'000e3, EarthModel::uniform(), Vec3::UnitZ(), 1361.0), InputError);
  EXPECT_THROW(lookup.atBody(Vec3(0, 0, 1), 20'000e3, EarthModel::knocke(0.0), Vec3::Zero(), 1361.0), InputError);
}

TEST(ErpLookup, ThreadSafeEvaluation) {
  const ErpLookup lookup(smallResponse());
  const auto sunOf = [](int i) { return Vec3(std::sin(0.37 * i), std::cos(0.11 * i), std::sin(0.05 * i + 0.3)); };
  const EarthModel knocke = EarthModel::knocke(3000.0);
  std::vector<Vec3> serial(200), parallel(200);
  for (int i = 0; i < 200; ++i) serial[i] = lookup.atBody(sunOf(i), 20'000e3 + 100.0 * i, knocke, Vec3(0, 0.6, 0.8), 1361.0).accel_mps2;
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 200; ++i) parallel[i] = lookup.atBody(sunOf(i), 20'000e3 + 100.0 * i, knocke, Vec3(0, 0.6, 0.8), 1361.0).accel_mps2;
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace pixsrp::test
