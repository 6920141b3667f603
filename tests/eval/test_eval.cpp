// pixsrp::eval on lat/lon grids and EPS tables: node values exactly, bilinear between nodes,
// continuity across lon +-180 and at the poles, (AU/r)^2 and mass scaling, and the CSV round trip.
#include <omp.h>

#include <limits>
#include <numbers>
#include <sstream>

#include "pixsrp/error.h"
#include "pixsrp/eval/srp_lookup.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/sun.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/tables/table_csv.h"
#include "pixsrp/tables/table_formats.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

/// A smooth field on the sphere (so that lon = -180 and 180 and a pole's longitudes agree).
Vec3 field(const Vec3& s) { return 1e-5 * Vec3(-s.x() + 0.3 * s.y() * s.z(), -0.5 * s.y() + 0.1 * s.x(), -s.z() - 0.2 * s.x() * s.x()); }

SrpTable syntheticGrid(double step) {
  SrpTable t;
  t.kind = SweepKind::LatLonGrid;
  t.step_deg = step;
  t.metadata.mass_kg = 1000.0;
  for (const SweepDirection& d : latLonGrid(step)) {
    SweepRow r;
    r.direction = d;
    r.force_N = field(d.sun_B);
    r.accel_mps2 = r.force_N / 1000.0;
    r.torque_Nm = 0.1 * r.force_N.cross(Vec3::UnitZ());
    t.rows.push_back(r);
  }
  return t;
}

std::string csvOf(const SrpTable& t) {
  std::ostringstream out;
  writeTableCsv(out, t);
  return out.str();
}

TEST(Eval, CsvRoundTripReturnsWhatWasWritten) {
  const SrpTable t = syntheticGrid(30.0);
  const SrpTable f = readTableCsv(csvOf(t), "g.csv");
  ASSERT_EQ(f.rows.size(), t.rows.size());
  EXPECT_EQ(f.kind, SweepKind::LatLonGrid);
  EXPECT_EQ(f.step_deg, 30.0);
  EXPECT_EQ(f.metadata.mass_kg, 1000.0);
  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    EXPECT_EQ(f.rows[i].force_N, t.rows[i].force_N);  // shortest round-trip digits: exact
    EXPECT_EQ(f.rows[i].accel_mps2, t.rows[i].accel_mps2);
    EXPECT_EQ(f.rows[i].torque_Nm, t.rows[i].torque_Nm);
    EXPECT_EQ(f.rows[i].direction.sun_B, t.rows[i].direction.sun_B);
    EXPECT_EQ(f.rows[i].direction.lat_deg, t.rows[i].direction.lat_deg);
    EXPECT_EQ(f.rows[i].direction.lon_deg, t.rows[i].direction.lon_deg);
  }
  EXPECT_EQ(csvOf(f), csvOf(t));  // written again, byte for byte
}

/// One reader and one writer for every kind: EPS sweeps (with their articulation Sun and lat/lon
/// restored), lists and spin tables read back and write the same bytes.
TEST(Eval, EveryKindOfTableRoundTrips) {
  SrpTable e;
  e.kind = SweepKind::Eps;
  e.step_deg = 30.0;
  e.metadata.mass_kg = 5.0;
  for (const SweepDirection& d : epsSweep(30.0, 2.0)) e.rows.push_back(rowOf(d, field(d.sun_B), field(d.sun_B) / 5.0, field(d.sun_B) * 0.1));
  const SrpTable eBack = readTableCsv(csvOf(e), "e.csv");
  EXPECT_EQ(eBack.kind, SweepKind::Eps);
  EXPECT_EQ(csvOf(eBack), csvOf(e));
  for (std::size_t i = 0; i < e.rows.size(); ++i) {
    EXPECT_EQ(eBack.rows[i].direction.eps_deg, e.rows[i].direction.eps_deg);
    EXPECT_EQ(eBack.rows[i].direction.perturb_deg, 2.0);
    EXPECT_LT((eBack.rows[i].direction.articulationSun_B - e.rows[i].direction.articulationSun_B).norm(), 1e-15);
    EXPECT_NEAR(eBack.rows[i].direction.lat_deg, e.rows[i].direction.lat_deg, 1e-12);
  }
  SrpTable spin;
  spin.kind = SweepKind::Spin;
  spin.step_deg = 90.0;
  spin.phases = 12;
  spin.spinAxes = {Vec3(0, 0.6, 0.8), Vec3(1, 0, 0), Vec3(0, 0.8, -0.6)};
  for (const double g : {0.0, 90.0, 180.0}) {
    SweepRow r;
    r.gamma_deg = g;
    r.force_N = Vec3(g, -1e-6, 2e-7);
    r.torque_Nm = Vec3(-0.0, 1e-9, g * 1e-8);
    spin.rows.push_back(r);
  }
  const SrpTable sBack = readTableCsv(csvOf(spin), "s.csv");
  EXPECT_EQ(sBack.kind, SweepKind::Spin);
  EXPECT_EQ(sBack.phases, 12);
  EXPECT_EQ(sBack.spinAxes.axis_B, spin.spinAxes.axis_B);
  EXPECT_EQ(csvOf(sBack), csvOf(spin));
  SrpTable list;
  for (const Vec3& s : {Vec3(1, 0, 0), Vec3(0.6, 0, -0.8)}) list.rows.push_back(rowOf(listDirection(s), field(s), field(s), field(s)));
  EXPECT_EQ(csvOf(readTableCsv(csvOf(list), "l.csv")), csvOf(list));
  // A table kind that contradicts the header, and a metadata number that is not one, name the line.
  std::string wrong = csvOf(e);
  wrong.replace(wrong.find("# table: eps"), 12, "# table: spin");
  EXPECT_THROW(readTableCsv(wrong, "w.csv"), InputError);
  std::string badMass = csvOf(list);
  badMass.replace(badMass.find("# mass_kg: 0"), 12, "# mass_kg: x");
  try {
    readTableCsv(badMass, "m.csv");
    FAIL();
  } catch (const InputError& err) {
    EXPECT_EQ(err.line(), 4);
  }
}

TEST(Eval, CsvMetadataRoundTrips) {
  SrpTable t = syntheticGrid(90.0);
  TableMetadata& m = t.metadata;
  m.version = "9.9.9", m.modelFile = "models/x.yaml", m.modelSha256 = "ab12", m.centerOfMass_m = Vec3(0.1, -0.25, 1.5);
  m.flux_Wpm2 = 1361.0, m.pitch_m = 0.0025, m.bounces = 4, m.diffuseRays = 16, m.commandLine = "pixsrp grid x.yaml -o g.csv";
  m.utcTime = "2026-12-14T04:00:00Z";
  const TableMetadata back = readTableCsv(csvOf(t), "g.csv").metadata;
  EXPECT_EQ(back.version, m.version);
  EXPECT_EQ(back.modelFile, m.modelFile);
  EXPECT_EQ(back.modelSha256, m.modelSha256);
  EXPECT_EQ(back.mass_kg, m.mass_kg);
  EXPECT_EQ(back.centerOfMass_m, m.centerOfMass_m);
  EXPECT_EQ(back.flux_Wpm2, m.flux_Wpm2);
  EXPECT_EQ(back.pitch_m, m.pitch_m);
  EXPECT_EQ(back.bounces, m.bounces);
  EXPECT_EQ(back.diffuseRays, m.diffuseRays);
  EXPECT_EQ(back.commandLine, m.commandLine);
  EXPECT_EQ(back.utcTime, m.utcTime);
}

TEST(Eval, NodesExactlyAndBilinearBetween) {
  const double step = 10.0;
  const SrpTable t = syntheticGrid(step);
  const eval::SrpLookup lookup = eval::SrpLookup::fromCsv(csvOf(t), "g.csv");
  for (const SweepRow& r : t.rows) {
    const eval::SrpValue v = lookup.atLatLon(r.direction.lat_deg, r.direction.lon_deg);
    EXPECT_EQ(v.force_N, r.force_N) << r.direction.lat_deg << " " << r.direction.lon_deg;
    EXPECT_EQ(v.torque_Nm, r.torque_Nm);
    EXPECT_LT((lookup.atSun(r.direction.sun_B).force_N - r.force_N).norm(), 1e-12 * r.force_N.norm());
  }
  // Inside cell (lon 20..30, lat 40..50), at fractions (0.3, 0.8).
  auto node = [&](double lat, double lon) { return field(sunFromLatLon(lat, lon)); };
  const Vec3 want = 0.7 * 0.2 * node(40, 20) + 0.3 * 0.2 * node(40, 30) + 0.7 * 0.8 * node(50, 20) + 0.3 * 0.8 * node(50, 30);
  EXPECT_LT((lookup.atLatLon(48.0, 23.0).force_N - want).norm(), 1e-18);
}

TEST(Eval, ContinuousAcrossTheDateLineAndAtThePoles) {
  const eval::SrpLookup lookup = eval::SrpLookup::fromCsv(csvOf(syntheticGrid(5.0)), "g.csv");
  for (double lat : {-60.0, -2.5, 0.0, 33.3, 87.0}) {
    const Vec3 east = lookup.atLatLon(lat, 180.0 - 1e-9).force_N, west = lookup.atLatLon(lat, -180.0 + 1e-9).force_N;
    EXPECT_LT((east - west).norm(), 1e-14) << lat;
    EXPECT_LT((lookup.atLatLon(lat, 180.0).force_N - lookup.atLatLon(lat, -180.0).force_N).norm(), 1e-20) << lat;
  }
  const Vec3 north = lookup.atLatLon(90.0, 0.0).force_N;
  for (double lon = -180.0; lon <= 180.0; lon += 7.3) {
    EXPECT_LT((lookup.atLatLon(90.0 - 1e-9, lon).force_N - north).norm(), 1e-14) << lon;
    EXPECT_LT((lookup.atLatLon(90.0, lon).force_N - north).norm(), 1e-20) << lon;
  }
  // A Sun vector straight at a pole, however it is written.
  EXPECT_LT((lookup.atSun(Vec3(0, 0, 1)).force_N - north).norm(), 1e-20);
  EXPECT_LT((lookup.atSun(Vec3(1e-17, -1e-17, 1)).force_N - north).norm(), 1e-20);
}

TEST(Eval, DistanceAndMassScaling) {
  const SrpTable t = syntheticGrid(30.0);
  const eval::SrpLookup lookup = eval::SrpLookup::fromCsv(csvOf(t), "g.csv");
  const eval::SrpValue at1 = lookup.atLatLon(0.0, 0.0);
  const eval::SrpValue at3 = lookup.atLatLon(0.0, 0.0, 3.0 * kAstronomicalUnit_m);
  EXPECT_LT((at3.force_N - at1.force_N / 9.0).norm(), 1e-20);
  EXPECT_LT((at1.accel_mps2 - at1.force_N / 1000.0).norm(), 1e-22);
  const eval::SrpValue heavy = lookup.atLatLon(0.0, 0.0, kAstronomicalUnit_m, 4000.0);
  EXPECT_LT((heavy.accel_mps2 - at1.accel_mps2 / 4.0).norm(), 1e-22);
  EXPECT_EQ(heavy.force_N, at1.force_N);
}

TEST(Eval, EpsTableLinearBetweenRows) {
  SrpTable t;
  t.kind = SweepKind::Eps;
  t.step_deg = 10.0;
  t.metadata.mass_kg = 200.0;
  for (const SweepDirection& d : epsSweep(10.0)) {
    SweepRow r;
    r.direction = d;
    r.force_N = Vec3(d.eps_deg, 0.0, -d.eps_deg * d.eps_deg) * 1e-7;
    r.accel_mps2 = r.force_N / 200.0;
    t.rows.push_back(r);
  }
  const eval::SrpLookup lookup = eval::SrpLookup::fromCsv(csvOf(t), "e.csv");
  EXPECT_EQ(lookup.atEps(30.0).force_N, t.rows[3].force_N);
  EXPECT_LT((lookup.atEps(34.0).force_N - (0.6 * t.rows[3].force_N + 0.4 * t.rows[4].force_N)).norm(), 1e-20);
  EXPECT_THROW(lookup.atEps(181.0), InputError);
  EXPECT_THROW(lookup.atSun(Vec3::UnitZ()), InputError);
}

TEST(Eval, ThreadSafeEvaluation) {
  const eval::SrpLookup lookup = eval::SrpLookup::fromCsv(csvOf(syntheticGrid(5.0)), "g.csv");
  std::vector<Vec3> serial(2000), parallel(2000);
  auto sunOf = [](int i) { return Vec3(std::sin(0.37 * i), std::cos(0.11 * i), std::sin(0.05 * i + 0.3)); };
  for (int i = 0; i < 2000; ++i) serial[i] = lookup.atSun(sunOf(i)).accel_mps2;
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 2000; ++i) parallel[i] = lookup.atSun(sunOf(i)).accel_mps2;
  EXPECT_EQ(serial, parallel);
}

TEST(Eval, BadTables) {
  EXPECT_THROW(eval::SrpLookup::fromCsv("a,b\n1,2\n", "x.csv"), InputError);
  SrpTable t = syntheticGrid(30.0);
  t.rows.pop_back();
  EXPECT_THROW(eval::SrpLookup::fromCsv(csvOf(t), "x.csv"), InputError);  // a node missing
  t = syntheticGrid(30.0);
  std::swap(t.rows[0], t.rows[1]);
  EXPECT_THROW(eval::SrpLookup::fromCsv(csvOf(t), "x.csv"), InputError);  // out of order
  // An EPS table of one row cannot be interpolated (its stencil once read the row before the first).
  SrpTable e;
  e.kind = SweepKind::Eps;
  e.step_deg = 5.0;
  e.metadata.mass_kg = 10.0;
  e.rows.push_back(rowOf(epsSweep(5.0)[0], Vec3::UnitX(), Vec3::UnitX() / 10.0, Vec3::Zero()));
  EXPECT_THROW(eval::SrpLookup::fromCsv(csvOf(e), "one.csv"), InputError);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN(), kInf = std::numeric_limits<double>::infinity();

/// Bad arguments to the lookup are InputError, never undefined behaviour (a NaN once reached an
/// int cast), and the lookup keeps working after.
TEST(Eval, BadArgumentsAreInputErrors) {
  SrpTable t = syntheticGrid(30.0);
  t.metadata.flux_Wpm2 = 1361.0;
  const eval::SrpLookup lookup = eval::SrpLookup::fromCsv(csvOf(t), "g.csv");
  for (const Vec3& bad : {Vec3(NAN, 0, 0), Vec3(0, 0, 0), Vec3(INFINITY, 0, 0), Vec3(-INFINITY, NAN, 1)})
    EXPECT_THROW(lookup.atSun(bad), InputError) << bad.transpose();
  for (const double r : {0.0, -1.0, kNaN, kInf}) EXPECT_THROW(lookup.atSun(Vec3::UnitX(), r), InputError) << r;
  for (const double m : {-1.0, kNaN, kInf}) EXPECT_THROW(lookup.atSun(Vec3::UnitX(), kAstronomicalUnit_m, m), InputError) << m;
  for (const double lat : {kNaN, 90.5, -1e300}) EXPECT_THROW(lookup.atLatLon(lat, 0.0), InputError) << lat;
  EXPECT_THROW(lookup.atLatLon(0.0, NAN), InputError);
  EXPECT_THROW(lookup.atEps(10.0), InputError);  // a grid is not evaluated at an EPS angle
  // A Sun vector need not be a unit vector, even one whose norm overflows or underflows.
  const Vec3 unit = lookup.atSun(Vec3(1, 1, 0)).force_N;
  EXPECT_EQ(lookup.atSun(Vec3(1e308, 1e308, 0)).force_N, unit);
  EXPECT_EQ(lookup.atSun(Vec3(1e-320, 1e-320, 0)).force_N, unit);
  // Longitudes beyond +-180 deg are taken modulo 360.
  EXPECT_LT((lookup.atLatLon(20.0, 190.0).force_N - lookup.atLatLon(20.0, -170.0).force_N).norm(), 1e-20);
  EXPECT_LT((lookup.atLatLon(20.0, -535.0).force_N - lookup.atLatLon(20.0, -175.0).force_N).norm(), 1e-20);

  SrpTable e;
  e.kind = SweepKind::Eps;
  e.step_deg = 90.0;
  e.metadata.mass_kg = 10.0;
  for (const SweepDirection& d : epsSweep(90.0)) e.rows.push_back(rowOf(d, field(d.sun_B), field(d.sun_B) / 10.0, Vec3::Zero()));
  const eval::SrpLookup eps = eval::SrpLookup::fromCsv(csvOf(e), "e.csv");
  for (const double bad : {kNaN, kInf, -0.5, 180.5}) EXPECT_THROW(eps.atEps(bad), InputError) << bad;
  EXPECT_NO_THROW(eps.atEps(180.0));
}

/// SPAD files hold F / P: the force is P = flux / c times them at the flux the caller's model
/// assumes; a pixsrp table's forces scale from the flux they were traced at.
TEST(Eval, FluxOfTheCallersForceModel) {
  SrpTable t = syntheticGrid(30.0);
  t.metadata.flux_Wpm2 = 1361.0;
  std::ostringstream spad;
  writeSpad(spad, t, "synthetic");
  const Vec3 sun = Vec3(0.3, -0.2, 0.9).normalized();
  const Vec3 at1361 = eval::SrpLookup::fromSpad(spad.str(), "g.spo").atSun(sun, kAstronomicalUnit_m, 1000.0).force_N;
  const eval::SrpLookup at1300 = eval::SrpLookup::fromSpad(spad.str(), "g.spo", 1300.0);
  EXPECT_EQ(at1300.flux_Wpm2(), 1300.0);
  EXPECT_LT(relErr(at1300.atSun(sun, kAstronomicalUnit_m, 1000.0).force_N, at1361 * (1300.0 / 1361.0)), 1e-14);
  const Vec3 csv1361 = eval::SrpLookup::fromCsv(csvOf(t), "g.csv").atSun(sun).force_N;
  EXPECT_LT(relErr(csv1361, at1361), 1e-9);  // the SPAD file holds 10 digits
  EXPECT_LT(relErr(eval::SrpLookup::fromCsv(csvOf(t), "g.csv", 1300.0).atSun(sun).force_N, csv1361 * (1300.0 / 1361.0)), 1e-14);
  for (const double bad : {-1.0, kNaN, kInf}) EXPECT_THROW(eval::SrpLookup::fromSpad(spad.str(), "g.spo", bad), InputError);
  SrpTable unknown = syntheticGrid(30.0);  // no flux_Wpm2 recorded: nothing to scale from
  EXPECT_THROW(eval::SrpLookup::fromCsv(csvOf(unknown), "u.csv", 1300.0), InputError);
}

}  // namespace
}  // namespace pixsrp::test
