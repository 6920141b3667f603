#pragma once
#include <Eigen/Geometry>

namespace pixsrp {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Rigid3 = Eigen::Isometry3d;  // rotation + translation, double precision

/// Axis-aligned bounds in double.
struct Bounds3 {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Bounds3& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return (lo.array() > hi.array()).any(); }
  Vec3 center() const { return 0.5 * (lo + hi); }
  Vec3 diagonal() const { return hi - lo; }
  /// The eight corners, for projecting the bounds onto a plane.
  Vec3 corner(int i) const { return {(i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()}; }
  Bounds3 transformed(const Rigid3& xf) const {
    Bounds3 out;
    for (int i = 0; i < 8; ++i) out.extend(xf * corner(i));
    return out;
  }
};

}  // namespace pixsrp
