// Sweeps of the Sun direction: the grid and EPS directions, closed forms along a whole sweep,
// sun-tracking arrays re-posed per direction, and tables that do not depend on the thread count.
#include <fmt/format.h>

#include <numbers>

#include "curved_closed_forms.h"
#include "pixsrp/error.h"
#include "pixsrp/sun.h"
#include "pixsrp/sweep/sweep.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

TEST(Sweep, GridIsLonMajorLatAscendingWithBothEnds) {
  const auto grid = latLonGrid(2.5);
  ASSERT_EQ(grid.size(), 145u * 73u);
  EXPECT_EQ(grid.front().lon_deg, -180.0);
  EXPECT_EQ(grid.front().lat_deg, -90.0);
  EXPECT_EQ(grid[72].lat_deg, 90.0);
  EXPECT_EQ(grid[73].lon_deg, -177.5);
  EXPECT_EQ(grid.back().lon_deg, 180.0);
  EXPECT_EQ(grid.back().lat_deg, 90.0);
  for (const auto& d : grid) {
    EXPECT_NEAR(d.sun_B.norm(), 1.0, 1e-15);
    if (d.lat_deg == 90.0) {
      EXPECT_EQ(d.sun_B, Vec3(0, 0, 1));  // every pole row is the same direction
    }
    if (d.lat_deg == -90.0) {
      EXPECT_EQ(d.sun_B, Vec3(0, 0, -1));
    }
  }
  EXPECT_THROW(latLonGrid(7.0), std::invalid_argument);
  EXPECT_THROW(epsSweep(0.0), std::invalid_argument);
  EXPECT_EQ(epsSweep(1.0).size(), 181u);
}

TEST(Sweep, DirectionsFromCsv) {
  const auto a = directionsFromCsv("lat_deg,lon_deg\n10,20\n-90, 180\n", "d.csv");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_LT((a[0].sun_B - sunFromLatLon(10, 20)).norm(), 1e-15);
  const auto b = directionsFromCsv("# comment\nsun_x,sun_y,sun_z\n0,0,2\n", "d.csv");
  EXPECT_EQ(b[0].sun_B, Vec3(0, 0, 1));
  auto lineOf = [](const std::string& text) {
    try {
      directionsFromCsv(text, "d.csv");
    } catch (const InputError& e) {
      return e.line();
    }
    return -1;
  };
  EXPECT_EQ(lineOf("lat,lon\n1,2\n"), 1);
  EXPECT_EQ(lineOf("lat_deg,lon_deg\n1,2\n3\n"), 3);
  EXPECT_EQ(lineOf("lat_deg,lon_deg\n1,x\n"), 2);
  EXPECT_EQ(lineOf("lat_deg,lon_deg\n100,0\n"), 2);
  EXPECT_EQ(lineOf("sun_x,sun_y,sun_z\n0,0,0\n"), 2);
  EXPECT_EQ(lineOf("lat_deg,lon_deg\n"), 1);
}

TEST(Sweep, SphereGridPointsAwayFromTheSunWithConstantMagnitude) {
  Sphere sphere;
  sphere.center_m = Vec3(0.1, 0.0, -0.2);
  sphere.radius_m = 0.5;
  const Optics o{0.6, 0.3};
  const SrpModel model(craftOf({sphere}, {o}, {{0, 0}}));
  TraceSettings s;
  s.pitch_m = 4e-3;
  const SrpTable t = runSweep(model, SweepKind::LatLonGrid, 30.0, latLonGrid(30.0), s);
  ASSERT_EQ(t.rows.size(), 13u * 7u);
  double worst = 0.0;
  for (const SweepRow& r : t.rows) worst = std::max(worst, relErr(r.force_N, sphereForce(0.5, r.direction.sun_B, o)));
  std::printf("[ figures  ] sphere grid, 30 deg, 4 mm: worst relative error %.1e\n", worst);
  EXPECT_LT(worst, 5e-4);
}

/// A flat wing on a sun-tracking yoke about Y, and (optionally) a fixed cube bus.
Spacecraft wingCraft(bool withBus) {
  std::vector<Shape> shapes = {squarePlate(Vec3(0, 2.0, 0), Vec3::UnitX(), 1.5, Vec3::UnitY())};
  std::vector<std::pair<int, int>> sides = {{0, 1}};
  if (withBus) {
    shapes.push_back(makeBox(Vec3::Zero(), Vec3::Constant(1.0)));
    sides.push_back({2, 2});
  }
  Spacecraft craft = craftOf(shapes, {Optics{0.28, 0.85}, Optics{0.1, 0.0}, Optics{0.5, 0.4}}, sides, 500.0);
  craft.components[0].articulation = 0;
  Articulation art;
  art.components = {0};
  art.axis = Vec3::UnitY();
  art.normal = Vec3::UnitX();
  art.pivot_m = Vec3(0, 1.0, 0);
  craft.articulations.push_back(art);
  return craft;
}

TEST(Sweep, SunTrackingWingFacesTheSunWheneverTheSunIsAcrossItsAxis) {
  const SrpModel model(wingCraft(false));
  TraceSettings s;
  s.pitch_m = 4e-3;
  const SrpTable t = runSweep(model, SweepKind::LatLonGrid, 30.0, latLonGrid(30.0), s);
  const Optics cells{0.28, 0.85};
  int checked = 0;
  for (const SweepRow& r : t.rows) {
    if (std::abs(r.direction.sun_B.y()) > 1e-12) continue;  // lon 0 or +-180, or a pole
    const Vec3 want = flatPlateForce(1.5 * 1.5, r.direction.sun_B, r.direction.sun_B, cells);
    EXPECT_LT(relErr(r.force_N, want), 2e-4) << r.direction.lat_deg << " " << r.direction.lon_deg;
    ++checked;
  }
  EXPECT_EQ(checked, 3 * 5 + 2 * 13);  // lon -180, 0, 180 at every non-polar lat; both pole rows at every lon
}

TEST(Sweep, EpsSweepOfWingAndCubeMatchesClosedFormAtEveryStep) {
  const SrpModel model(wingCraft(true));
  const Optics cells{0.28, 0.85}, bus{0.5, 0.4};
  TraceSettings s;
  s.pitch_m = 4e-3;
  for (double perturb : {0.0, 12.0}) {
    const SrpTable t = runSweep(model, SweepKind::Eps, 15.0, epsSweep(15.0, perturb), s);
    ASSERT_EQ(t.rows.size(), 13u);
    double worst = 0.0;
    for (const SweepRow& r : t.rows) {
      const Vec3 sun = r.direction.sun_B, nominal = r.direction.articulationSun_B;
      // The wing faces the nominal Sun; the bus shows its lit faces, each a flat plate of 1 m^2.
      Vec3 want = flatPlateForce(1.5 * 1.5, nominal, sun, cells);
      for (int axis = 0; axis < 3; ++axis)
        if (std::abs(sun[axis]) > 1e-12) want += flatPlateForce(1.0, sun[axis] > 0 ? Vec3(Vec3::Unit(axis)) : Vec3(-Vec3::Unit(axis)), sun, bus);
      worst = std::max(worst, relErr(r.force_N, want));
    }
    std::printf("[ figures  ] wing + cube EPS sweep, perturb %.0f deg, 4 mm: worst relative error %.1e\n", perturb, worst);
    EXPECT_LT(worst, 2e-4) << "perturb " << perturb;
  }
}

TEST(Sweep, TablesIdenticalForOneAndTwoThreads) {
  const SrpModel model(wingCraft(true));
  TraceSettings s;
  s.pitch_m = 1e-2;
  RunControl run;
  run.threads = 1;
  const SrpTable one = runSweep(model, SweepKind::LatLonGrid, 30.0, latLonGrid(30.0), s, {}, run);
  run.threads = 2;
  const SrpTable two = runSweep(model, SweepKind::LatLonGrid, 30.0, latLonGrid(30.0), s, {}, run);
  ASSERT_EQ(one.rows.size(), two.rows.size());
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].force_N, two.rows[i].force_N);  // bit-identical by design
    EXPECT_EQ(one.rows[i].torque_Nm, two.rows[i].torque_Nm);
  }
}

}  // namespace
}  // namespace pixsrp::test
