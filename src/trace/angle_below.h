#pragma once
// The angle between unit vectors, and tests of it against bounds that spare the arc cosine and
// sines (internal; the escape proofs of smooth_leave.cpp take them for every face of a component
// and every ball).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "pixsrp/vec.h"

namespace pixsrp::detail {

/// The angle between unit vectors x and y, in radians ([0, pi]; their dot product clamped).
inline double angle(const Vec3& x, const Vec3& y) { return std::acos(std::clamp(x.dot(y), -1.0, 1.0)); }

/// Whether angle(x, y) + spread < limit, for many y against one x, spread and limit, with one
/// cosine for all instead of an arc cosine each. The arc cosine falls, so x . y above
/// cos(limit - spread) by more than kMargin means yes and below it by more means no; within the
/// margin the angle itself is taken. The margin dwarfs the rounding of either side (the angle
/// moves at least as fast as x . y), so the answer is always angle(x, y) + spread < limit's.
class AngleBelow {
 public:
  AngleBelow(const Vec3& x, double spread, double limit) : x_(x), spread_(spread), limit_(limit) {
    const double bound = limit - spread;
    fast_ = bound > kMargin && bound < kPi - kMargin;
    if (fast_) cosBound_ = std::cos(bound);
  }

  bool operator()(const Vec3& y) const {
    if (fast_) {
      const double c = x_.dot(y);  // (NaN falls through to the angle)
      if (c > cosBound_ + kMargin) return true;
      if (c < cosBound_ - kMargin) return false;
    }
    return angle(x_, y) + spread_ < limit_;
  }

  /// Whether every unit y within `reach` of the unit vector `mean` (|y - mean| <= reach) surely
  /// gets no: x . y <= x . mean + reach (Cauchy-Schwarz) lies below cos(limit - spread) by more
  /// than the margin, where operator() answers no from the cosine alone.
  bool noneWithin(const Vec3& mean, double reach) const { return fast_ && x_.dot(mean) + reach + 1e-14 < cosBound_ - kMargin; }

 private:
  static constexpr double kMargin = 1e-9;
  static constexpr double kPi = std::numbers::pi;
  Vec3 x_;
  double spread_, limit_, cosBound_ = 0.0;
  bool fast_ = false;
};

/// Whether angle(x, y) > reach (1 + 1e-9) + 1e-12, where reach = cone + asin(a) + asin(b), a and b
/// in [0, 1], cone >= 0 with (cosCone, sinCone) its cosine and sine: the test of an escape proof's
/// ball (smooth_leave.cpp), taken thousands of times a direction. Where reach is surely below pi
/// (asin a <= a pi / 2), cos(reach) comes from the angle sums with square roots only (cos asin a =
/// sqrt(1 - a^2)), within about 1e-15 of it, and x . y below it by more than kMargin means yes, above it by more means no:
/// the arc cosine falls at least as fast as its argument, so that is at least kMargin of angle,
/// above the 1e-9 pi + 1e-12 of the slack and the rounding of either side. Within the margin, and
/// for a NaN, the arc sines and cosine themselves are taken: the answer is always theirs.
inline bool angleBeyondReach(const Vec3& x, const Vec3& y, double cone, double cosCone, double sinCone, double a, double b) {
  constexpr double kMargin = 1e-8, kPi = std::numbers::pi;
  const double c = std::clamp(x.dot(y), -1.0, 1.0);
  if (cone >= 0.0 && a >= 0.0 && b >= 0.0 && cone + (a + b) * (kPi / 2) < kPi - 1e-6) {
    // (1 - a)(1 + a), not 1 - a a: within a few bits of 1 - a^2 also where a is near 1.
    const double cosA = std::sqrt((1.0 - a) * (1.0 + a)), cosB = std::sqrt((1.0 - b) * (1.0 + b));
    const double cosAB = cosA * cosB - a * b, sinAB = a * cosB + cosA * b;
    const double cosReach = cosCone * cosAB - sinCone * sinAB;
    if (c < cosReach - kMargin) return true;
    if (c > cosReach + kMargin) return false;
  }
  const double reach = cone + std::asin(a) + std::asin(b);
  return std::acos(c) > reach * (1.0 + 1e-9) + 1e-12;
}

}  // namespace pixsrp::detail
