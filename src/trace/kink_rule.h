#pragma once
// The adaptive array's five-point rule for a square that a smooth surface's triangle edge crosses
// (internal). A mesh's interpolated normal is continuous across the edge but its derivative is
// not, so the force over the square is continuous with a kink along the edge's projection. The
// plain rule (2 f_centre + mean f_corners) / 3 is exact to third order for a smooth integrand but
// only to first order for a kinked one; this rule is exact for every function
//   f = c0 + c1 x + c2 y + c3 max(0, g(x, y)),
// g the signed distance from the edge's line, and leaves one combination of the five samples to
// measure what that model misses. Derivation: docs/how-it-works.md.
#include <array>
#include <cstddef>
#include <optional>

#include <Eigen/Core>

namespace pixsrp::detail {

struct KinkRule {
  /// Per sample, in the order centre, corners (-,-), (+,-), (-,+), (+,+); they sum to 1 (the
  /// square's mean) and are the plain rule's 2/3, 1/12 plus the least change, in the 2-norm, that
  /// makes the ramp max(0, g) exact too.
  std::array<double, 5> weights;
  /// Unit vector orthogonal, over the five samples, to 1, x, y and the ramp: sum_k residual[k] f_k
  /// is zero for every f of the model and measures the rest.
  std::array<double, 5> residual;
  /// g at the five samples (sign by the line's direction a -> b: positive on its left).
  std::array<double, 5> side;
};

/// The rule for the square [-1/2, 1/2]^2 crossed by the line through a and b (in the square's
/// coordinates), or nothing when the line leaves all five samples on one side or the system is
/// degenerate.
std::optional<KinkRule> kinkRule(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// A convex polygon of at most eight corners, in order: the unit square clipped by up to four
/// lines (each adds at most one corner). Kept on the stack: the adaptive array clips a few per
/// square it judges.
struct SmallPolygon {
  std::array<Eigen::Vector2d, 8> corners;
  std::size_t size = 0;
  bool empty() const { return size == 0; }
  const Eigen::Vector2d* begin() const { return corners.data(); }
  const Eigen::Vector2d* end() const { return corners.data() + size; }
  void push(const Eigen::Vector2d& p) { corners[size++] = p; }
};

/// The part of the square [-1/2, 1/2]^2 inside the triangle (p0, p1, p2), empty when they do not
/// overlap.
SmallPolygon squareInTriangle(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2);

/// The area of a convex polygon.
double polygonArea(const SmallPolygon& poly);

/// The part of the square [-1/2, 1/2]^2 inside the triangle (p0, p1, p2), as an area: to check that
/// two triangles cover a square.
double areaInSquare(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2);

}  // namespace pixsrp::detail
