#include "pixsrp/geometry/articulation.h"

#include <cmath>

namespace pixsrp {

double articulationAngle_rad(const Articulation& art, const Vec3& sun_B) {
  if (art.mode == Articulation::Mode::Fixed) return art.fixedAngle_rad;
  const Vec3 inPlane = sun_B - sun_B.dot(art.axis) * art.axis;
  if (inPlane.norm() < 1e-12) return 0.0;  // Sun along the axis: every angle is as good
  return std::atan2(art.normal.cross(inPlane).dot(art.axis), art.normal.dot(inPlane));
}

Rigid3 articulationTransform(const Articulation& art, double angle_rad) {
  Rigid3 xf = Rigid3::Identity();
  xf.translate(art.pivot_m);
  xf.rotate(Eigen::AngleAxisd(angle_rad, art.axis));
  xf.translate(-art.pivot_m);
  return xf;
}

std::vector<Rigid3> poseFor(const Spacecraft& craft, const Vec3& sun_B) {
  std::vector<Rigid3> pose;
  pose.reserve(craft.articulations.size());
  for (const auto& art : craft.articulations) pose.push_back(articulationTransform(art, articulationAngle_rad(art, sun_B)));
  return pose;
}

}  // namespace pixsrp
