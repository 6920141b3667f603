// SPAD (GMAT/STK), Basilisk XML and Surfer grids: what each reader checks, and writer -> reader
// round trips. GMAT's own sample SPAD files (shared/data) are read as the reference.
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "pixsrp/error.h"
#include "pixsrp/eval/spad_file.h"
#include "pixsrp/eval/srp_lookup.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/tables/table_formats.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

SrpTable smoothGrid(double step) {
  SrpTable t;
  t.kind = SweepKind::LatLonGrid;
  t.step_deg = step;
  t.metadata.mass_kg = 800.0;
  t.metadata.flux_Wpm2 = kDefaultFlux_Wpm2;
  t.metadata.centerOfMass_m = Vec3(0.1, -0.2, 0.3);
  t.metadata.pitch_m = 0.005;
  t.metadata.bounces = 3;
  t.metadata.version = "test";
  for (const SweepDirection& d : latLonGrid(step)) {
    SweepRow r;
    r.direction = d;
    r.force_N = -1e-5 * (d.sun_B + 0.2 * Vec3(d.sun_B.y() * d.sun_B.z(), 0.0, d.sun_B.x()));
    r.accel_mps2 = r.force_N / 800.0;
    r.torque_Nm = 1e-6 * Vec3(d.sun_B.z(), -d.sun_B.x(), 0.3);
    t.rows.push_back(r);
  }
  return t;
}

std::string spadOf(const SrpTable& t) {
  std::ostringstream out;
  writeSpad(out, t, "Test: craft");
  return out.str();
}

TEST(Spad, WriterFollowsGmatsRulesAndRoundTrips) {
  const SrpTable t = smoothGrid(10.0);
  const std::string text = spadOf(t);
  const eval::SpadFile f = eval::parseSpad(text, "t.spo");
  EXPECT_EQ(f.header.at("Analysis Type"), "Area");
  EXPECT_EQ(f.header.at("Pressure"), "1");
  EXPECT_EQ(f.header.at("System"), "Test  craft");  // no colon to split GMAT's key : value
  EXPECT_EQ(f.azimuthStep_deg, 10);
  EXPECT_EQ(f.recordCount, 37u * 19u);
  ASSERT_TRUE(f.hasTorque);
  const double P = kDefaultFlux_Wpm2 / kSpeedOfLight_mps;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(f.records[i].azimuth_deg, t.rows[i].direction.lon_deg);
    EXPECT_EQ(f.records[i].elevation_deg, t.rows[i].direction.lat_deg);
    EXPECT_LT((f.records[i].area_m2 * P - t.rows[i].force_N).norm(), 1e-9 * t.rows[i].force_N.norm());  // 10 digits
    EXPECT_LT((f.records[i].arm_m3 * P - t.rows[i].torque_Nm).norm(), 1e-9 * t.rows[i].torque_Nm.norm());
  }
  // The area vector points along the force, away from the Sun.
  EXPECT_LT(f.records[100].area_m2.dot(t.rows[100].direction.sun_B), 0.0);
  // And the evaluation library reads it back as a grid (mass from the caller: SPAD has none).
  const eval::SrpLookup lookup = eval::SrpLookup::fromSpad(text, "t.spo");
  EXPECT_LT((lookup.atLatLon(20.0, -30.0, kAstronomicalUnit_m, 800.0).force_N - t.rows[15 * 19 + 11].force_N).norm(), 1e-9 * 1e-5);
  EXPECT_THROW(lookup.atLatLon(20.0, -30.0), InputError);  // no mass
}

TEST(Spad, WholeDegreeStepsOnly) {
  std::ostringstream out;
  EXPECT_THROW(writeSpad(out, smoothGrid(2.5), "x"), std::invalid_argument);
}

TEST(Spad, ReaderRefusesWhatGmatRefuses) {
  const std::string good = spadOf(smoothGrid(30.0));
  auto bad = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return text;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"Analysis Type      : Area", "Analysis Type      : Force"},
      {"Record count       : 91", "Record count       : 90"},
      {"Record count       : 91", ""},
      {"  Method  : Step\n  Minimum : -180", "  Method  : Interval\n  Minimum : -180"},
      {"  Minimum : -180", "  Minimum : -170"},
      {"  Maximum : 90", "  Maximum : 80"},
      {"  Step    : 30\nMotion", "  Step    : 7\nMotion"},
      {"  Name    : Azimuth", "  Name    : Elevation"},
      {" degrees   degrees              m^2", " radians   degrees              m^2"},
      {" degrees   degrees              m^2", " degrees   degrees              yd^2"},
      {"  Step    : 30\nMotion", "  Step    : 30\n  Speed   : 3\nMotion"},
      {"Pixel Size         : 0.005", "Pixel Size         : 0.005 : 1"},
  };
  for (const auto& [from, to] : cases) EXPECT_THROW(eval::parseSpad(bad(from, to), "t.spo"), InputError) << from << " -> " << to;
  // Records out of order.
  std::string swapped = good;
  const auto first = swapped.find(" -180.00    -90.00"), second = swapped.find(" -180.00    -60.00");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  swapped.replace(second, 18, " -180.00    -90.00");
  EXPECT_THROW(eval::parseSpad(swapped, "t.spo"), InputError);
}

TEST(Spad, ReadsGmatsSampleFiles) {
  struct Sample {
    const char* file;
    std::size_t records;
    int azStep, elStep;
    bool torque;
  };
  for (const Sample& s : {Sample{"JWST-10cm1R.spo", 1369, 10, 5, true}, Sample{"One-Wing-Sat.spo", 65341, 1, 1, false},
                          Sample{"SphericalModel.spo", 2701, 5, 5, false}}) {
    const std::string path = std::string(PIXSRP_SHARED_DATA) + "/gmat-spad/" + s.file;
    const std::string text = eval::readFile(path);
    const eval::SpadFile f = eval::parseSpad(text, path);
    EXPECT_EQ(f.records.size(), s.records) << s.file;
    EXPECT_EQ(f.azimuthStep_deg, s.azStep) << s.file;
    EXPECT_EQ(f.elevationStep_deg, s.elStep) << s.file;
    EXPECT_EQ(f.hasTorque, s.torque) << s.file;
    const eval::SrpLookup lookup = eval::SrpLookup::fromSpad(text, path);
    const double P = kDefaultFlux_Wpm2 / kSpeedOfLight_mps;
    for (std::size_t k = 0; k < f.records.size(); k += 97) {
      const auto& r = f.records[k];
      const Vec3 got = lookup.atLatLon(r.elevation_deg, r.azimuth_deg, kAstronomicalUnit_m, 1000.0).force_N;
      EXPECT_LT((got - P * r.area_m2).norm(), 1e-15 * (1.0 + (P * r.area_m2).norm())) << s.file << " record " << k;
    }
  }
  // JWST's first record, as printed in the file.
  const eval::SpadFile jwst = eval::parseSpad(eval::readFile(std::string(PIXSRP_SHARED_DATA) + "/gmat-spad/JWST-10cm1R.spo"), "j");
  EXPECT_EQ(jwst.records[0].area_m2, Vec3(31.20, 0.27, 287.13));
  EXPECT_EQ(jwst.records[0].arm_m3, Vec3(-5.37, 28.23, 0.18));
}

TEST(Basilisk, XmlRoundTrip) {
  const SrpTable t = smoothGrid(30.0);
  std::ostringstream out;
  writeBasiliskXml(out, t);
  const std::string xml = out.str();
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  // Read it back the way Basilisk's SRPLookupTableHandler does: per list, entries by index.
  auto readList = [&](const std::string& list, const std::string& entry) {
    const auto begin = xml.find("<" + list + ">"), end = xml.find("</" + list + ">");
    EXPECT_NE(begin, std::string::npos);
    const std::string body = xml.substr(begin, end - begin);
    const std::regex item("<" + entry + " index=\"(\\d+)\"><value_1>([^<]+)</value_1><value_2>([^<]+)</value_2><value_3>([^<]+)</value_3></" +
                          entry + ">");
    std::vector<Vec3> values(t.rows.size(), Vec3::Constant(NAN));
    for (auto it = std::sregex_iterator(body.begin(), body.end(), item); it != std::sregex_iterator(); ++it)
      values.at(std::stoul((*it)[1])) = Vec3(std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4]));
    return values;
  };
  const auto sHat = readList("sHatBValues", "sHat_B"), force = readList("forceBValues", "force_B"), torque = readList("torqueBValues", "torque_B");
  const Vec3 com = t.metadata.centerOfMass_m;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(sHat[i], t.rows[i].direction.sun_B);
    EXPECT_EQ(force[i], t.rows[i].force_N);
    EXPECT_LT((torque[i] - (t.rows[i].torque_Nm + com.cross(t.rows[i].force_N))).norm(), 1e-22);  // about the origin
  }
}

TEST(Surfer, GridRoundTrip) {
  const SrpTable t = smoothGrid(15.0);
  for (int axis = 0; axis < 3; ++axis) {
    std::ostringstream out;
    writeSurferGrid(out, t, axis);
    std::istringstream in(out.str());
    std::string tag;
    int nx = 0, ny = 0;
    double x0, x1, y0, y1, z0, z1;
    in >> tag >> nx >> ny >> x0 >> x1 >> y0 >> y1 >> z0 >> z1;
    EXPECT_EQ(tag, "DSAA");
    EXPECT_EQ(nx, 25);
    EXPECT_EQ(ny, 13);
    EXPECT_EQ(x0, -180.0);
    EXPECT_EQ(x1, 180.0);
    EXPECT_EQ(y0, -90.0);
    EXPECT_EQ(y1, 90.0);
    double lo = INFINITY, hi = -INFINITY;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double v;
        ASSERT_TRUE(in >> v);
        const SweepRow& r = t.rows[static_cast<std::size_t>(i) * 13 + static_cast<std::size_t>(j)];
        EXPECT_EQ(v, r.accel_mps2[axis]);
        EXPECT_EQ(r.direction.lon_deg, -180.0 + 15.0 * i);
        EXPECT_EQ(r.direction.lat_deg, -90.0 + 15.0 * j);
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
    EXPECT_EQ(z0, lo);
    EXPECT_EQ(z1, hi);
    double extra;
    EXPECT_FALSE(in >> extra);
  }
  EXPECT_EQ(surferPathFor("out/grid.grd", 1), "out/grid_y.grd");
}

}  // namespace
}  // namespace pixsrp::test
