// The adaptive array's kink-corrected five-point rule (trace/kink_rule.h) and the proof that a
// smooth triangle's first reflections leave the spacecraft (trace/mirror_escape.h), on which the
// rule relies where the samples reflect.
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
#include "trace/mirror_escape.h"
#include "trace/outline.h"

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

TEST(SmoothReflections, ALoneConvexSphereReflectsEverythingAway) {
  const std::vector<Optics> optics{{0.7, 0.5}};
  Sphere s;
  s.radius_m = 0.5;
  const Spacecraft craft = craftOf({tessellate(Shape(s), 32)}, optics, {{0, 0}});
  const std::vector<detail::OutlineMesh> outlines{detail::outlineOf(craft.components[0], optics)};
  ASSERT_TRUE(outlines[0].convex);
  const std::vector<Rigid3> pose{Rigid3::Identity()};
  const auto posed = detail::posedVertices(outlines, pose);
  const auto leave = detail::smoothReflectionsLeave(outlines, pose, posed, Vec3(0.3, -0.2, 0.9).normalized());
  ASSERT_EQ(leave[0].size(), outlines[0].triangles.size());
  for (std::size_t t = 0; t < leave[0].size(); ++t) {
    if (outlines[0].smoothOf[t] >= 0) {
      EXPECT_TRUE(leave[0][t]) << t;
    }
  }
}

TEST(SmoothReflections, APartInTheReflectedLightIsNotProvenAway) {
  // The Sun along +Z, a sphere at the origin, and a small ball 3 m out along the mirror
  // reflection of sunlight off one of the sphere's triangles, the one facing most nearly 45 deg up
  // toward +X (it sends the light off roughly horizontally). That triangle is not proven away; the
  // sphere's top (normals near +Z, reflecting straight back to the Sun) is.
  const std::vector<Optics> optics{{0.7, 0.5}};
  Sphere big;
  big.radius_m = 0.5;
  const Shape bigMesh = tessellate(Shape(big), 32);
  const Spacecraft alone = craftOf({bigMesh}, optics, {{0, 0}});
  const detail::OutlineMesh o = detail::outlineOf(alone.components[0], optics);
  std::size_t aimed = 0;
  double best = -1.0;
  for (std::size_t t = 0; t < o.triangles.size(); ++t) {
    const double facing = (o.outwardSign * o.normals[t]).dot(Vec3(1.0, 0.0, 1.0).normalized());
    if (o.smoothOf[t] >= 0 && facing > best) best = facing, aimed = t;
  }
  const Vec3 n = o.outwardSign * o.normals[aimed];
  const Vec3 down = -Vec3::UnitZ();
  const Vec3 reflected = down - 2.0 * down.dot(n) * n;
  const Vec3 centre = (o.vertices_m[o.triangles[aimed][0]] + o.vertices_m[o.triangles[aimed][1]] + o.vertices_m[o.triangles[aimed][2]]) / 3.0;
  Sphere small;
  small.center_m = centre + 3.0 * reflected;
  small.radius_m = 0.05;
  const Spacecraft craft = craftOf({bigMesh, tessellate(Shape(small), 16)}, optics, {{0, 0}, {0, 0}});
  const std::vector<detail::OutlineMesh> outlines{detail::outlineOf(craft.components[0], optics), detail::outlineOf(craft.components[1], optics)};
  const std::vector<Rigid3> pose{Rigid3::Identity(), Rigid3::Identity()};
  const auto posed = detail::posedVertices(outlines, pose);
  const auto leave = detail::smoothReflectionsLeave(outlines, pose, posed, Vec3::UnitZ());
  EXPECT_FALSE(leave[0][aimed]);
  std::size_t top = 0, topAway = 0;
  for (std::size_t t = 0; t < o.triangles.size(); ++t)
    if (o.smoothOf[t] >= 0 && (o.outwardSign * o.normals[t]).z() > 0.95) ++top, topAway += leave[0][t];
  ASSERT_GT(top, 0u);
  EXPECT_EQ(topAway, top);
}

TEST(SmoothReflections, ADishReflectsItsOwnLightAway) {
  // A paraboloid dish (rim radius 1 m, depth 0.25 m: its rim climbs at atan 0.5 = 26.6 deg) lit
  // down its axis from the front: a height field, so its own inside is set aside where the light
  // it reflects climbs more steeply than that, which it does everywhere here (at the rim the light
  // heads for the focus, 53 deg from the axis). Alone, every triangle is proven away. A strut below
  // the dish, along its back from the bus up to 6 cm under the rim, lies below nearly every
  // triangle along a plane leaning away from it (the triangles just above its top end are left
  // to be cast). A closed bus under the dish lies behind the plane of its own top, which every
  // reflection leaves. A ball at the focus blocks them all.
  const std::vector<Optics> optics{{0.7, 0.5}};
  Paraboloid dish;
  dish.vertex_m = Vec3(0.0, 0.0, 1.1);
  dish.rimCenter_m = Vec3(0.0, 0.0, 1.35);
  dish.radius_m = 1.0;
  const Shape dishMesh = tessellate(Shape(dish), 32);
  Cylinder strut;
  strut.base_m = Vec3(0.3, 0.0, 0.2);
  strut.top_m = Vec3(0.95, 0.0, 1.25);
  strut.radius_m = 0.02;
  Cylinder bus;  // closed and convex, its top 10 cm under the dish's vertex: behind the top's plane
  bus.base_m = Vec3(0.0, 0.0, -0.8);
  bus.top_m = Vec3(0.0, 0.0, 1.0);
  bus.radius_m = 0.9;
  bus.caps = true;
  Sphere feed;
  feed.center_m = Vec3(0.0, 0.0, 2.1);
  feed.radius_m = 0.05;
  const auto fractionAway = [&](const std::vector<Shape>& others) {
    std::vector<Shape> shapes{dishMesh};
    for (const Shape& s : others) shapes.push_back(tessellate(s, 16));
    const Spacecraft craft = craftOf(shapes, optics, std::vector<std::pair<int, int>>(shapes.size(), {0, 0}));
    std::vector<detail::OutlineMesh> outlines;
    for (const auto& c : craft.components) outlines.push_back(detail::outlineOf(c, optics));
    const std::vector<Rigid3> pose(outlines.size(), Rigid3::Identity());
    EXPECT_TRUE(outlines[0].heightField.valid);
    EXPECT_FALSE(outlines[0].convex);
    EXPECT_NEAR(outlines[0].heightField.slope, 0.5, 0.05);
    std::size_t smooth = 0, away = 0;
    const auto leave = detail::smoothReflectionsLeave(outlines, pose, detail::posedVertices(outlines, pose), Vec3::UnitZ());
    for (std::size_t t = 0; t < outlines[0].triangles.size(); ++t)
      if (outlines[0].smoothOf[t] >= 0) ++smooth, away += leave[0][t];
    EXPECT_GT(smooth, 0u);
    return static_cast<double>(away) / static_cast<double>(smooth);
  };
  EXPECT_EQ(fractionAway({}), 1.0);
  EXPECT_GT(fractionAway({Shape(strut)}), 0.95);
  EXPECT_EQ(fractionAway({Shape(bus)}), 1.0);
  EXPECT_EQ(fractionAway({Shape(feed)}), 0.0);
}

TEST(SmoothReflections, ABowlDeeperThanItsLightIsNotAHeightFieldProof) {
  // Lit from 80 deg off its axis, a dish's far side sends light low across its own inside: those
  // triangles are not proven away, though the near side's steep reflections are.
  const std::vector<Optics> optics{{0.7, 0.5}};
  Paraboloid dish;
  dish.vertex_m = Vec3::Zero();
  dish.rimCenter_m = Vec3(0.0, 0.0, 0.5);
  dish.radius_m = 1.0;
  const Spacecraft craft = craftOf({tessellate(Shape(dish), 32)}, optics, {{0, 0}});
  const std::vector<detail::OutlineMesh> outlines{detail::outlineOf(craft.components[0], optics)};
  ASSERT_TRUE(outlines[0].heightField.valid);
  ASSERT_FALSE(outlines[0].convex);
  const std::vector<Rigid3> pose{Rigid3::Identity()};
  const double tilt = 80.0 * 3.14159265358979323846 / 180.0;
  const auto leave = detail::smoothReflectionsLeave(outlines, pose, detail::posedVertices(outlines, pose), Vec3(std::sin(tilt), 0.0, std::cos(tilt)));
  std::size_t proven = 0, unproven = 0;
  for (std::size_t t = 0; t < outlines[0].triangles.size(); ++t)
    if (outlines[0].smoothOf[t] >= 0) (leave[0][t] ? proven : unproven) += 1;
  EXPECT_GT(unproven, 0u);
}

}  // namespace
}  // namespace pixsrp::test
