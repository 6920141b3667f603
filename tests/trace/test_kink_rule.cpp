// The adaptive array's kink-corrected five-point rule (trace/kink_rule.h).
//
// Closed form: over the square [-1/2, 1/2]^2, f = c0 + c1 x + c2 y + c3 max(0, g), g the signed
// distance from a line, has the integral c0 + c3 * (area where g > 0) * g(centroid of that part),
// the ramp being affine there. The rule must return it for every line that separates the five
// samples, whatever the coefficients; the test computes it independently, by the midpoint sum
// of f on a fine grid (error below 1e-7 for a kink, which the midpoint sum makes second order).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "pixsrp/geometry/shape.h"
#include "test_util.h"
#include "trace/kink_rule.h"

namespace pixsrp::test {
namespace {

using Point = Eigen::Vector2d;

const std::array<Point, 5> kSamples{Point(0, 0), Point(-0.5, -0.5), Point(0.5, -0.5), Point(-0.5, 0.5), Point(0.5, 0.5)};

/// The midpoint sum of f over the unit square on an n x n grid.
template <class F>
double fineMean(const F& f, int n) {
  double sum = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) sum += f(Point(-0.5 + (i + 0.5) / n, -0.5 + (j + 0.5) / n));
  return sum / (static_cast<double>(n) * n);
}

TEST(KinkRule, ExactForAKinkedAffineIntegrand) {
  // Lines through the centre, near a corner, nearly along a side, steep and shallow.
  const std::vector<std::pair<Point, Point>> lines{
      {Point(-1, -0.3), Point(1, 0.4)},  {Point(0.3, -1), Point(0.1, 1)},   {Point(0.2, 0.6), Point(0.6, 0.2)},
      {Point(-0.6, -0.3), Point(-0.3, -0.6)}, {Point(-1, 0.45), Point(1, 0.43)}, {Point(0.0, 0.0), Point(0.7, 1.0)}};
  for (const auto& line : lines) {
    const Point a = line.first, b = line.second;  // (not a structured binding: the lambdas capture them)
    const auto rule = detail::kinkRule(a, b);
    ASSERT_TRUE(rule.has_value());
    const Point normal = Point(-(b - a).y(), (b - a).x()).normalized();
    for (const std::array<double, 4>& c : {std::array<double, 4>{1.0, 0.3, -0.7, 2.0}, std::array<double, 4>{-0.2, 1.1, 0.4, -5.0}}) {
      const auto f = [&](const Point& x) { return c[0] + c[1] * x.x() + c[2] * x.y() + c[3] * std::max(0.0, normal.dot(x - a)); };
      double ruleMean = 0.0, missed = 0.0;
      for (std::size_t k = 0; k < 5; ++k) ruleMean += rule->weights[k] * f(kSamples[k]), missed += rule->residual[k] * f(kSamples[k]);
      EXPECT_NEAR(ruleMean, fineMean(f, 3000), 1e-7) << "line " << a.transpose() << " -> " << b.transpose();
      EXPECT_NEAR(missed, 0.0, 1e-12);
    }
    EXPECT_NEAR(std::accumulate(rule->weights.begin(), rule->weights.end(), 0.0), 1.0, 1e-14);
    // The plain rule is off by a first-order amount for the same kink: the correction is needed.
    const auto ramp = [&](const Point& x) { return std::max(0.0, normal.dot(x - a)); };
    double plain = 2.0 / 3.0 * ramp(kSamples[0]);
    for (std::size_t k = 1; k < 5; ++k) plain += ramp(kSamples[k]) / 12.0;
    double corrected = 0.0;
    for (std::size_t k = 0; k < 5; ++k) corrected += rule->weights[k] * ramp(kSamples[k]);
    EXPECT_LT(std::abs(corrected - fineMean(ramp, 3000)), 1e-3 * std::abs(plain - fineMean(ramp, 3000)) + 1e-7);
  }
}

TEST(KinkRule, NoneWhereTheLineLeavesTheSamplesOnOneSide) {
  EXPECT_FALSE(detail::kinkRule(Point(-1, 0.7), Point(1, 0.8)).has_value());   // above the square
  EXPECT_FALSE(detail::kinkRule(Point(0.2, 0.2), Point(0.2, 0.2)).has_value());  // no line
}

TEST(KinkRule, AreaOfATriangleInTheSquare) {
  EXPECT_NEAR(detail::areaInSquare(Point(-2, -2), Point(3, -2), Point(-2, 3)), 1.0, 1e-15);          // covers it
  EXPECT_NEAR(detail::areaInSquare(Point(-0.2, -0.2), Point(0.2, -0.2), Point(0, 0.2)), 0.08, 1e-15);  // inside it
  EXPECT_NEAR(detail::areaInSquare(Point(-1, -1), Point(1, 1), Point(-1, 1)), 0.5, 1e-15);            // half, by the diagonal
  EXPECT_NEAR(detail::areaInSquare(Point(-1, -1), Point(-1, 1), Point(1, 1)), 0.5, 1e-15);            // either orientation
  EXPECT_NEAR(detail::areaInSquare(Point(2, 2), Point(3, 2), Point(2, 3)), 0.0, 1e-15);               // apart
}

}  // namespace
}  // namespace pixsrp::test
