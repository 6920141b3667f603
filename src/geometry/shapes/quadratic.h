#pragma once
// Root finding for the quadric surfaces (internal), in double.
#include <cmath>
#include <optional>
#include <utility>

#include "pixsrp/vec.h"

namespace pixsrp::detail {

/// Real roots of a t^2 + b t + c = 0 in ascending order, by the cancellation-free form
/// q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2, t = q / a and c / q. A vanishing `a` (a ray parallel
/// to a cylinder's axis, a beam along a dish's axis) leaves the one finite root c / q.
struct Roots {
  int count = 0;
  double t[2] = {0.0, 0.0};
};

inline Roots solveQuadratic(double a, double b, double c) {
  Roots r;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return r;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  if (q == 0.0) {  // b = 0 and a c = 0
    if (a != 0.0 || c == 0.0) r.t[r.count++] = 0.0;
    return r;
  }
  if (a != 0.0) r.t[r.count++] = q / a;
  r.t[r.count++] = c / q;
  if (r.count == 2 && r.t[0] > r.t[1]) std::swap(r.t[0], r.t[1]);
  return r;
}

/// The root nearest `hint` with the discriminant clamped at zero: the double-precision redo of a
/// hit Embree found in float, where a grazing ray may miss by a hair.
inline double nearestRoot(double a, double b, double c, double hint) {
  const double disc = std::max(b * b - 4.0 * a * c, 0.0);
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double best = hint, bestGap = INFINITY;
  auto consider = [&](double t) {
    if (std::isfinite(t) && std::abs(t - hint) < bestGap) best = t, bestGap = std::abs(t - hint);
  };
  if (q != 0.0) {
    if (a != 0.0) consider(q / a);
    consider(c / q);
  } else if (a != 0.0) {
    consider(-0.5 * b / a);
  }
  return best;
}

/// The first root in (tMin, tMax) that `accept` takes (the axial range test of an open surface).
template <class Accept>
std::optional<double> firstRoot(const Roots& r, double tMin, double tMax, Accept accept) {
  for (int i = 0; i < r.count; ++i)
    if (r.t[i] > tMin && r.t[i] < tMax && accept(r.t[i])) return r.t[i];
  return std::nullopt;
}

/// A ray relative to an axis through `base`: along-axis and perpendicular parts of origin and dir.
struct AxialRay {
  double oa, da;  // origin and direction along the axis
  Vec3 op, dp;    // their parts perpendicular to it
};

inline AxialRay axial(const Vec3& origin, const Vec3& dir, const Vec3& base, const Vec3& axis) {
  const Vec3 o = origin - base;
  AxialRay r;
  r.oa = o.dot(axis);
  r.da = dir.dot(axis);
  r.op = o - r.oa * axis;
  r.dp = dir - r.da * axis;
  return r;
}

/// Bounds of a circle of radius r about `center` with unit normal n: r sqrt(1 - n_i^2) along axis i.
inline Bounds3 circleBounds(const Vec3& center, const Vec3& n, double r) {
  const Vec3 extent = r * (Vec3::Ones() - n.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  return {center - extent, center + extent};
}

}  // namespace pixsrp::detail
