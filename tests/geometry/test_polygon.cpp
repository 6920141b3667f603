// Polygon triangulation: convex and concave polygons keep their area and winding; bad ones are refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "pixsrp/geometry/polygon.h"
#include "pixsrp/geometry/shapes/triangle_mesh.h"

namespace pixsrp {
namespace {

double triangulatedArea(const std::vector<Vec3>& v, Vec3* normalSum = nullptr) {
  TriangleMesh m;
  m.vertices_m = v;
  m.triangles = triangulatePolygon(v);
  Vec3 n = Vec3::Zero();
  for (std::size_t t = 0; t < m.size(); ++t) n += m.areaNormal(t);
  if (normalSum) *normalSum = n;
  return area_m2(m);
}

TEST(Polygon, ConvexAndConcave) {
  // Hexagon in a tilted plane.
  std::vector<Vec3> hex;
  const Vec3 e1 = Vec3(1, 1, 0).normalized(), e2 = Vec3(0, 0, 1);
  for (int k = 0; k < 6; ++k) hex.push_back(std::cos(k * M_PI / 3) * e1 + std::sin(k * M_PI / 3) * e2 + Vec3(3, 0, 1));
  EXPECT_NEAR(triangulatedArea(hex), 1.5 * std::sqrt(3.0), 1e-12);
  // L shape (concave), 3 m^2, counter-clockwise about +z.
  const std::vector<Vec3> ell = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  Vec3 n;
  EXPECT_NEAR(triangulatedArea(ell, &n), 3.0, 1e-12);
  EXPECT_GT(n.z(), 0.0);  // winding kept
  // A comb with several reflex vertices, and a collinear vertex on an edge.
  const std::vector<Vec3> comb = {{0, 0, 0}, {5, 0, 0}, {5, 3, 0}, {4, 3, 0}, {4, 1, 0}, {3, 1, 0},
                                  {3, 3, 0}, {2, 3, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}, {0, 1.5, 0}};
  EXPECT_NEAR(triangulatedArea(comb), 5.0 + 3 * 2.0, 1e-12);  // a 5 x 1 base and three 1 x 2 teeth
}

TEST(Polygon, RefusesBadPolygons) {
  EXPECT_THROW(triangulatePolygon({{0, 0, 0}, {1, 0, 0}}), std::invalid_argument);                          // 2 vertices
  EXPECT_THROW(triangulatePolygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), std::invalid_argument);               // collinear
  EXPECT_THROW(triangulatePolygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 0}}), std::invalid_argument);  // non-planar
  EXPECT_THROW(triangulatePolygon({{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);    // bow tie
  EXPECT_THROW(triangulatePolygon({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);    // repeated vertex
}

}  // namespace
}  // namespace pixsrp
