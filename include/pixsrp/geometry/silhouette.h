#pragma once
// An exact oracle for the intercepted area of a polyhedral model: the area of the union of
// its faces projected along the Sun line, by CGAL's 2D Boolean set operations in exact arithmetic.
// A fully absorbing model feels exactly F = -P A s, self-shadowing included, so this is an exact
// reference for the pixel array on arbitrarily complex meshes.
#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp {

/// The silhouette area [m^2] of the spacecraft seen from the Sun direction `sun_B`, articulations
/// set for that Sun. Throws std::invalid_argument if a component is curved (not polyhedral: give
/// it `tessellate` to use its triangles) or the direction is zero.
double silhouetteArea_m2(const Spacecraft& craft, const Vec3& sun_B);

}  // namespace pixsrp
