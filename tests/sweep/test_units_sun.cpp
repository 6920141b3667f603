// Command-line lengths and Sun directions of docs/conventions.md.
#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "pixsrp/sun.h"
#include "pixsrp/units.h"

namespace pixsrp {
namespace {

TEST(Units, Lengths) {
  EXPECT_DOUBLE_EQ(parseLength_m("2mm"), 2e-3);
  EXPECT_DOUBLE_EQ(parseLength_m("0.5cm"), 5e-3);
  EXPECT_DOUBLE_EQ(parseLength_m("0.002"), 2e-3);
  EXPECT_DOUBLE_EQ(parseLength_m("0.01m"), 1e-2);
  for (const char* bad : {"", "mm", "2 parsecs", "-1mm", "0", "nan", "inf"}) EXPECT_THROW(parseLength_m(bad), std::invalid_argument) << bad;
}

TEST(Sun, LatLonAndEps) {
  EXPECT_LT((sunFromLatLon(0, 0) - Vec3::UnitX()).norm(), 1e-15);
  EXPECT_LT((sunFromLatLon(0, 90) - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((sunFromLatLon(90, 0) - Vec3::UnitZ()).norm(), 1e-15);
  double lat = 0, lon = 0;
  latLonFromSun(sunFromLatLon(-35.0, -120.0), lat, lon);
  EXPECT_NEAR(lat, -35.0, 1e-12);
  EXPECT_NEAR(lon, -120.0, 1e-12);
  EXPECT_LT((sunFromEps(0) - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((sunFromEps(90) - Vec3::UnitX()).norm(), 1e-15);
  // The perturbed Sun is the nominal one turned by delta about (cos eps, 0, -sin eps).
  const double eps = 50.0, delta = 7.0, e = eps * std::numbers::pi / 180, d = delta * std::numbers::pi / 180;
  const Vec3 axis(std::cos(e), 0, -std::sin(e));
  const Vec3 turned = Eigen::AngleAxisd(d, axis) * sunFromEps(eps);
  EXPECT_LT((sunFromEpsPerturbed(eps, delta) - turned).norm(), 1e-14);
}

}  // namespace
}  // namespace pixsrp
