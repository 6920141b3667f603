#pragma once
// The angle between unit vectors, and a test of it against a bound that spares the arc cosine
// (internal; the escape proofs of smooth_leave.cpp take it for every face of a component).
#include <algorithm>
#include <cmath>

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

 private:
  static constexpr double kMargin = 1e-9;
  static constexpr double kPi = 3.14159265358979323846;
  Vec3 x_;
  double spread_, limit_, cosBound_ = 0.0;
  bool fast_ = false;
};

}  // namespace pixsrp::detail
