// Partials in tables (docs/partials.md): a sweep's partials are those of SrpModel::compute at the
// same directions, bit for bit; the partials file round-trips; --exclude takes a part out of the
// partials too; pixsrp::eval returns a node's partials exactly and blends them with the value's
// bilinear weights between nodes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pixsrp/error.h"
#include "pixsrp/eval/srp_lookup.h"
#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/tables/table_csv.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

namespace fs = std::filesystem;

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

struct PartialsTable : ::testing::Test {
  SrpModel model{loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml")};
  TraceSettings settings = [] {
    TraceSettings s;
    s.pitch_m = 0.05;
    s.partials = true;
    return s;
  }();
  fs::path dir = fs::temp_directory_path() / ("pixsrp_partials_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  PartialsTable() { fs::create_directories(dir); }
  ~PartialsTable() override { fs::remove_all(dir); }

  /// The table and its partials written beside it; returns the table's path.
  std::string write(const SrpTable& t, const std::string& name) const {
    const std::string path = (dir / name).string();
    std::ofstream(path) << [&] { std::ostringstream o; writeTableCsv(o, t); return o.str(); }();
    std::ofstream(partialsPathFor(path)) << [&] { std::ostringstream o; writePartialsCsv(o, t); return o.str(); }();
    return path;
  }
};

TEST_F(PartialsTable, SweepPartialsAreThoseOfComputeBitForBit) {
  const SrpTable t = runSweep(model, SweepKind::Eps, 45.0, epsSweep(45.0), settings);
  ASSERT_EQ(t.parameters.size(), opticalParameters(model.spacecraft()).size());
  for (const SweepRow& r : t.rows) {
    const SrpResult want = model.compute(r.direction.sun_B, r.direction.articulationSun_B, settings);
    ASSERT_EQ(r.partials.size(), want.partials.size());
    for (std::size_t i = 0; i < r.partials.size(); ++i) {
      EXPECT_TRUE(sameBits(r.partials[i].force_N, want.partials[i].force_N)) << t.parameters[i];
      EXPECT_TRUE(sameBits(r.partials[i].accel_mps2, want.partials[i].accel_mps2)) << t.parameters[i];
      EXPECT_TRUE(sameBits(r.partials[i].torque_Nm, want.partials[i].torque_Nm)) << t.parameters[i];
      EXPECT_TRUE(sameBits(r.partials[i].thermal.force_N, want.partials[i].parts.thermal.force_N)) << t.parameters[i];
    }
  }
}

TEST_F(PartialsTable, PartialsFileRoundTripsAndRefusesAnotherTable) {
  const SrpTable t = runSweep(model, SweepKind::LatLonGrid, 60.0, latLonGrid(60.0), settings);
  const std::string path = write(t, "grid.csv");
  EXPECT_EQ(partialsPathFor(path), (dir / "grid.partials.csv").string());
  std::stringstream text;
  text << std::ifstream(partialsPathFor(path)).rdbuf();
  SrpTable back = readTableCsv([&] { std::stringstream s; s << std::ifstream(path).rdbuf(); return s.str(); }(), path);
  readPartialsCsv(text.str(), "grid.partials.csv", back);
  EXPECT_EQ(back.parameters, t.parameters);
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    for (std::size_t i = 0; i < t.parameters.size(); ++i) {
      EXPECT_TRUE(sameBits(back.rows[k].partials[i].force_N, t.rows[k].partials[i].force_N));
      EXPECT_TRUE(sameBits(back.rows[k].partials[i].emitters.torque_Nm, t.rows[k].partials[i].emitters.torque_Nm));
    }
  // The partials of another table (other rows) are refused, naming the file; so are those of
  // another run of the same directions (a file left beside a table traced again).
  SrpTable other = runSweep(model, SweepKind::LatLonGrid, 90.0, latLonGrid(90.0), settings);
  EXPECT_THROW(readPartialsCsv(text.str(), "grid.partials.csv", other), InputError);
  SrpTable again = back;
  again.metadata.pitch_m = 0.02;
  again.rows = t.rows;
  try {
    readPartialsCsv(text.str(), "grid.partials.csv", again);
    ADD_FAILURE() << "the partials of another run were read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("partials are of another run: their pitch_m is '0.05', the table's '0.02'"), std::string::npos) << e.what();
  }
}

TEST_F(PartialsTable, ExcludingAPartTakesItOutOfThePartials) {
  const SrpTable t = runSweep(model, SweepKind::Eps, 90.0, epsSweep(90.0), settings);
  const SrpTable x = excludeParts(t, true, false);
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    for (std::size_t i = 0; i < t.parameters.size(); ++i) {
      const RowValues &a = t.rows[k].partials[i], &b = x.rows[k].partials[i];
      EXPECT_TRUE(sameBits(b.force_N, Vec3(a.force_N - a.thermal.force_N)));
      EXPECT_EQ(b.thermal.force_N, Vec3::Zero());
    }
}

TEST_F(PartialsTable, EvalReturnsNodePartialsAndBlendsThemBilinearly) {
  const SrpTable t = runSweep(model, SweepKind::LatLonGrid, 30.0, latLonGrid(30.0), settings);
  const eval::SrpLookup lookup = eval::SrpLookup::load(write(t, "grid.csv"));
  ASSERT_TRUE(lookup.hasPartials());
  eval::SrpPartials j = lookup.partialsStorage();
  const std::size_t n = lookup.parameters().size();
  const auto row = [&](double lat, double lon) -> const SweepRow& {
    for (const SweepRow& r : t.rows)
      if (r.direction.lat_deg == lat && r.direction.lon_deg == lon) return r;
    throw std::logic_error("no such node");
  };
  // At a node: the node's partials exactly.
  lookup.atLatLon(30.0, 60.0, kAstronomicalUnit_m, 0.0, j);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_TRUE(sameBits(Vec3(j.force_N.col(static_cast<Eigen::Index>(i))), row(30.0, 60.0).partials[i].force_N));
    EXPECT_TRUE(sameBits(Vec3(j.accel_mps2.col(static_cast<Eigen::Index>(i))), row(30.0, 60.0).partials[i].accel_mps2));
  }
  // Between nodes: the bilinear blend of the four around it, at 2 AU a quarter of it.
  const double fu = 0.25, fv = 0.6;  // lon 60 + 7.5, lat 30 + 18
  lookup.atLatLon(30.0 + 30.0 * fv, 60.0 + 30.0 * fu, 2.0 * kAstronomicalUnit_m, 0.0, j);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 want = 0.25 * ((1 - fu) * (1 - fv) * row(30, 60).partials[i].force_N + fu * (1 - fv) * row(30, 90).partials[i].force_N +
                              (1 - fu) * fv * row(60, 60).partials[i].force_N + fu * fv * row(60, 90).partials[i].force_N);
    EXPECT_LT((Vec3(j.force_N.col(static_cast<Eigen::Index>(i))) - want).norm(), 1e-14 * (want.norm() + 1e-12)) << lookup.parameters()[i];
  }
  // Storage of the wrong size is refused, not resized.
  eval::SrpPartials wrong;
  EXPECT_THROW(lookup.atLatLon(0.0, 0.0, kAstronomicalUnit_m, 0.0, wrong), InputError);
}

TEST_F(PartialsTable, EvalOfAnEpsTable) {
  const SrpTable t = runSweep(model, SweepKind::Eps, 30.0, epsSweep(30.0), settings);
  const eval::SrpLookup lookup = eval::SrpLookup::load(write(t, "eps.csv"));
  eval::SrpPartials j = lookup.partialsStorage();
  lookup.atEps(45.0, kAstronomicalUnit_m, 0.0, j);
  for (std::size_t i = 0; i < t.parameters.size(); ++i) {
    const Vec3 want = 0.5 * t.rows[1].partials[i].accel_mps2 + 0.5 * t.rows[2].partials[i].accel_mps2;
    EXPECT_LT((Vec3(j.accel_mps2.col(static_cast<Eigen::Index>(i))) - want).norm(), 1e-14 * (want.norm() + 1e-20));
  }
  // Without the partials file the table loads as before, and asking for partials is refused.
  fs::remove(dir / "eps.partials.csv");
  const eval::SrpLookup plain = eval::SrpLookup::load((dir / "eps.csv").string());
  EXPECT_FALSE(plain.hasPartials());
  eval::SrpPartials none = plain.partialsStorage();
  EXPECT_THROW(plain.atEps(45.0, kAstronomicalUnit_m, 0.0, none), InputError);
}

}  // namespace
}  // namespace pixsrp::test
