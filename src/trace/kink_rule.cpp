#include "trace/kink_rule.h"

#include <cmath>

#include <Eigen/Dense>

namespace pixsrp::detail {

namespace {

using Point = Eigen::Vector2d;

/// The sample points: centre, then corners (-,-), (+,-), (-,+), (+,+) (BlockTracer's order).
const std::array<Point, 5>& samplePoints() {
  static const std::array<Point, 5> points{Point(0, 0), Point(-0.5, -0.5), Point(0.5, -0.5), Point(-0.5, 0.5), Point(0.5, 0.5)};
  return points;
}

/// The unit square's corners, counter-clockwise.
SmallPolygon unitSquare() {
  SmallPolygon square;
  for (const Point& p : {Point(-0.5, -0.5), Point(0.5, -0.5), Point(0.5, 0.5), Point(-0.5, 0.5)}) square.push(p);
  return square;
}

/// Sutherland-Hodgman: the part of convex polygon `poly` where h(x) >= 0, h affine.
template <class H>
SmallPolygon clip(const SmallPolygon& poly, const H& h) {
  SmallPolygon out;
  for (std::size_t i = 0; i < poly.size; ++i) {
    const Point& p = poly.corners[i];
    const Point& q = poly.corners[(i + 1) % poly.size];
    const double hp = h(p), hq = h(q);
    if (hp >= 0.0) out.push(p);
    if ((hp >= 0.0) != (hq >= 0.0)) out.push(p + hp / (hp - hq) * (q - p));
  }
  return out;
}

/// Area and centroid of a simple polygon (shoelace).
std::pair<double, Point> areaAndCentroid(const SmallPolygon& poly) {
  double area2 = 0.0;
  Point moment = Point::Zero();
  for (std::size_t i = 0; i < poly.size; ++i) {
    const Point& p = poly.corners[i];
    const Point& q = poly.corners[(i + 1) % poly.size];
    const double cross = p.x() * q.y() - q.x() * p.y();
    area2 += cross;
    moment += cross * (p + q);
  }
  if (area2 == 0.0) return {0.0, Point::Zero()};
  return {0.5 * area2, moment / (3.0 * area2)};
}

}  // namespace

std::optional<KinkRule> kinkRule(const Point& a, const Point& b) {
  const Point along = b - a;
  const double length = along.norm();
  if (!(length > 0.0)) return std::nullopt;
  const Point normal = Point(-along.y(), along.x()) / length;  // left of a -> b
  const auto g = [&](const Point& x) { return normal.dot(x - a); };
  KinkRule rule;
  bool left = false, right = false;
  for (std::size_t k = 0; k < 5; ++k) {
    rule.side[k] = g(samplePoints()[k]);
    left = left || rule.side[k] > 0.0;
    right = right || rule.side[k] < 0.0;
  }
  if (!left || !right) return std::nullopt;
  // The ramp's integral over the square: over the part where g >= 0, g is affine, so its
  // integral is that part's area times g at its centroid.
  const auto [area, centroid] = areaAndCentroid(clip(unitSquare(), g));
  const double rampIntegral = area * g(centroid);
  // Conditions on the weights: exact for 1, x, y and the ramp.
  Eigen::Matrix<double, 4, 5> A;
  for (int k = 0; k < 5; ++k) {
    const Point& x = samplePoints()[static_cast<std::size_t>(k)];
    A(0, k) = 1.0, A(1, k) = x.x(), A(2, k) = x.y(), A(3, k) = std::max(0.0, rule.side[static_cast<std::size_t>(k)]);
  }
  Eigen::Matrix<double, 5, 1> plain;
  plain << 2.0 / 3.0, 1.0 / 12.0, 1.0 / 12.0, 1.0 / 12.0, 1.0 / 12.0;
  const Eigen::Vector4d exact(1.0, 0.0, 0.0, rampIntegral);
  // The least change dw with A (plain + dw) = exact: dw = A^T (A A^T)^-1 (exact - A plain). The
  // plain rule is exact for 1, x and y already, so only the ramp's row moves it.
  const Eigen::Matrix4d gram = A * A.transpose();
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(gram);
  if (lu.rank() < 4) return std::nullopt;
  const Eigen::Matrix<double, 5, 1> w = plain + A.transpose() * lu.solve(exact - A * plain);
  // The residual direction: the null space of A, one-dimensional when A has rank 4.
  const Eigen::FullPivLU<Eigen::Matrix<double, 4, 5>> luA(A);
  const Eigen::MatrixXd kernel = luA.kernel();
  if (kernel.cols() != 1) return std::nullopt;
  const Eigen::VectorXd z = kernel.col(0).normalized();
  for (std::size_t k = 0; k < 5; ++k) rule.weights[k] = w(static_cast<int>(k)), rule.residual[k] = z(static_cast<int>(k));
  return rule;
}

SmallPolygon squareInTriangle(const Point& p0, const Point& p1, const Point& p2) {
  const double orient = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
  if (orient == 0.0) return {};
  SmallPolygon poly = unitSquare();
  const std::array<const Point*, 3> corner{&p0, &p1, &p2};
  for (std::size_t k = 0; k < 3 && !poly.empty(); ++k) {
    const Point& u = *corner[k];
    const Point& v = *corner[(k + 1) % 3];
    poly = clip(poly, [&](const Point& x) { return ((v - u).x() * (x - u).y() - (v - u).y() * (x - u).x()) * (orient > 0.0 ? 1.0 : -1.0); });
  }
  if (poly.size < 3) poly.size = 0;
  return poly;
}

double polygonArea(const SmallPolygon& poly) { return poly.size < 3 ? 0.0 : std::abs(areaAndCentroid(poly).first); }

double areaInSquare(const Point& p0, const Point& p1, const Point& p2) { return polygonArea(squareInTriangle(p0, p1, p2)); }

}  // namespace pixsrp::detail
