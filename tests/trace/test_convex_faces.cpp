// The face planes of a closed convex component (trace/convex_faces.h), which the escape proofs of
// smooth_leave.cpp ask whether one separates a patch's reflections from the component. The faces
// are looked at in blocks that bounds pass over; the answer must be the plain loop's over every
// face, bit for bit, also where a direction or a point lies on a face's bound to the last bits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lane_test_util.h"
#include "trace/angle_below.h"
#include "trace/convex_faces.h"

namespace pixsrp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A closed cylinder as the CAD model's bus is tessellated: radius 0.8 m, z -0.8 .. 0.8 m,
/// `segments` around, `stacks` high, flat caps fanned from their centres; its outward face planes
/// from each triangle's own corners (so coplanar triangles differ in their last bits), with the
/// slack the proofs add, each with its first corner.
struct Tube {
  std::vector<detail::ConvexFaces::Plane> planes;
  std::vector<Vec3> corners;
};
Tube tube(int segments, int stacks, double slack_m) {
  const double r = 0.8, h = 0.8;
  const auto ring = [&](int i, double z) {
    const double a = 2.0 * kPi * i / segments;
    return Vec3(r * std::cos(a), r * std::sin(a), z);
  };
  Tube t;
  const auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a).normalized();
    t.planes.push_back({n, n.dot(a) + slack_m});
    t.corners.push_back(a);
  };
  for (int i = 0; i < segments; ++i)
    for (int k = 0; k < stacks; ++k) {
      const double z0 = -h + 2.0 * h * k / stacks, z1 = -h + 2.0 * h * (k + 1) / stacks;
      add(ring(i, z0), ring(i + 1, z0), ring(i + 1, z1));
      add(ring(i, z0), ring(i + 1, z1), ring(i, z1));
    }
  for (int i = 0; i < segments; ++i) {
    add(Vec3(0, 0, h), ring(i, h), ring(i + 1, h));
    add(Vec3(0, 0, -h), ring(i + 1, -h), ring(i, -h));
  }
  return t;
}

TEST(ConvexFaces, TheBlocksAnswerAsEveryFaceDoesBitForBit) {
  const double slack_m = 1e-5 * 5.0;
  const Tube t = tube(96, 4, slack_m);
  const detail::ConvexFaces faces(t.planes, t.corners, 5.0);
  ASSERT_EQ(faces.planes().size(), 960u);
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> unit(0.0, 1.0), span(-3.0, 3.0);
  std::size_t yes = 0, no = 0, nearPlane = 0, nearCone = 0;
  for (int k = 0; k < 40000; ++k) {
    // Patches of 1 to 8 points: anywhere around the tube, or a few bits off one face's plane.
    const std::size_t count = 1 + static_cast<std::size_t>(k % 8);
    std::array<Vec3, 8> points;
    const std::size_t f = static_cast<std::size_t>(unit(rng) * static_cast<double>(t.planes.size())) % t.planes.size();
    const auto& plane = t.planes[f];
    const bool onPlane = k % 3 == 0;
    for (std::size_t i = 0; i < count; ++i) {
      if (onPlane) {
        // On the plane (slack included) to within a few ulps, or just ahead of it.
        const Vec3 along = plane.normal.unitOrthogonal();
        Vec3 p = t.corners[f] + 0.05 * span(rng) * along + (plane.offset_m - plane.normal.dot(t.corners[f])) * plane.normal;
        p += (i % 2 == 0 ? 1e-15 * span(rng) : 1e-4 * unit(rng)) * plane.normal;
        points[i] = p;
      } else {
        points[i] = Vec3(span(rng), span(rng), span(rng));
      }
    }
    nearPlane += onPlane;
    // The cone's axis: anywhere, or on the direction test's bound for the chosen face.
    const double cone = k % 5 == 0 ? 0.0 : 1.2 * unit(rng), limit = 0.5 * kPi - 1e-3;
    Vec3 axis = randomUnit(rng);
    if (k % 4 == 1) {
      const double a = std::clamp(limit - cone, 0.0, kPi) + (static_cast<double>(k % 9) - 4.0) * 2e-16;
      axis = std::cos(a) * plane.normal + std::sin(a) * plane.normal.unitOrthogonal();
      ++nearCone;
    }
    const detail::AngleBelow away(axis, cone, limit);
    const bool blocks = faces.anyAhead(away, points.data(), count);
    ASSERT_EQ(blocks, faces.anyAheadEveryFace(away, points.data(), count)) << k;
    (blocks ? yes : no)++;
  }
  // Both answers were given often, near the bounds too.
  EXPECT_GT(yes, 4000u);
  EXPECT_GT(no, 4000u);
  EXPECT_GT(nearPlane, 10000u);
  EXPECT_GT(nearCone, 8000u);
}

TEST(ConvexFaces, NoFaceAnswersNo) {
  const detail::ConvexFaces none;
  EXPECT_TRUE(none.empty());
  const Vec3 p(1.0, 0.0, 0.0);
  EXPECT_FALSE(none.anyAhead(detail::AngleBelow(Vec3::UnitX(), 0.1, 1.5), &p, 1));
}

}  // namespace
}  // namespace pixsrp::test
