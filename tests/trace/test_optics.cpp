// The force kernel of one ray (see docs/conventions.md, Ziebart 2004 Eqs. 5-6) and the two optical notations.
#include <gtest/gtest.h>

#include "pixsrp/constants.h"
#include "pixsrp/trace/optics.h"

namespace pixsrp {
namespace {

TEST(Optics, NotationsAgree) {
  const Optics o = Optics::fromSpecularDiffuse(0.238, 0.042);  // nu 0.28, mu 0.85
  EXPECT_NEAR(o.reflectivity, 0.28, 1e-15);
  EXPECT_NEAR(o.specularity, 0.85, 1e-15);
  EXPECT_NEAR(o.absorbed(), 0.72, 1e-15);
  EXPECT_EQ(Optics::fromSpecularDiffuse(0.0, 0.0).specularity, 0.0);
}

TEST(Optics, NormalAndShearComponentsAreZiebartEq5And6) {
  const Optics o{0.6, 0.3};
  const double theta = 0.7, W = 2.5;
  const Vec3 n = Vec3::UnitZ(), shear = Vec3::UnitX();
  const Vec3 d = -std::cos(theta) * n + std::sin(theta) * shear;
  const Interaction out = interact(o, n, d, W);
  const double P = W / std::cos(theta) / kSpeedOfLight_mps;  // the ray covers A = W / (E cos theta)
  const double mu = o.specularity, nu = o.reflectivity, c = std::cos(theta);
  // Eq. (5) and (6) with the A cos(theta) factor of Appendix A.
  EXPECT_NEAR(out.force_N.dot(n), -P * c * ((1 + mu * nu) * c + 2.0 / 3.0 * nu * (1 - mu)), 1e-20);
  EXPECT_NEAR(out.force_N.dot(shear), P * c * (1 - mu * nu) * std::sin(theta), 1e-20);
  EXPECT_NEAR(out.reflectedPower_W, W * mu * nu, 1e-15);
  EXPECT_LT((out.reflectedDir - (std::cos(theta) * n + std::sin(theta) * shear)).norm(), 1e-15);
}

TEST(Optics, LimitingCases) {
  const Vec3 n = Vec3::UnitZ(), d = -Vec3::UnitZ();
  const double W = kSpeedOfLight_mps;  // W / c = 1 N
  EXPECT_LT((interact({0.0, 0.0}, n, d, W).force_N - d).norm(), 1e-15);              // black: absorbs
  EXPECT_LT((interact({1.0, 1.0}, n, d, W).force_N - 2.0 * d).norm(), 1e-15);        // mirror: twice
  EXPECT_LT((interact({1.0, 0.0}, n, d, W).force_N - (5.0 / 3.0) * d).norm(), 1e-15);  // Lambert: 1 + 2/3
}

}  // namespace
}  // namespace pixsrp
