#pragma once
#include <vector>

#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp {

/// Rotation angle [rad] about the articulation axis (right-handed) that a group takes for the Sun
/// direction `sun_B`. sun_tracking brings the group normal as close to the Sun as the axis allows.
double articulationAngle_rad(const Articulation& art, const Vec3& sun_B);

/// Body-from-group transform for rotation `angle_rad` about the axis through the pivot.
Rigid3 articulationTransform(const Articulation& art, double angle_rad);

/// The transform of every articulation for the Sun direction `sun_B` (see docs/spacecraft-file.md).
std::vector<Rigid3> poseFor(const Spacecraft& craft, const Vec3& sun_B);

}  // namespace pixsrp
