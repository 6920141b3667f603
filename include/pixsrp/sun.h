#pragma once
#include "pixsrp/vec.h"

namespace pixsrp {

/// Sun unit vector in B from latitude/longitude [deg] (see docs/conventions.md): lat = asin(s_z), lon = atan2(s_y, s_x).
Vec3 sunFromLatLon(double lat_deg, double lon_deg);

/// Latitude and longitude [deg] of a Sun unit vector in B; lon in [-180, 180].
void latLonFromSun(const Vec3& sun_B, double& lat_deg, double& lon_deg);

/// Nominal yaw-steered Sun for EPS angle `eps_deg`: (sin eps, 0, cos eps) (see docs/conventions.md).
Vec3 sunFromEps(double eps_deg);

/// The Sun of Ziebart's non-nominal attitude: the nominal Sun rotated by `perturb_deg` about
/// (cos eps, 0, -sin eps): (cos d sin eps, -sin d, cos d cos eps) (see docs/conventions.md).
Vec3 sunFromEpsPerturbed(double eps_deg, double perturb_deg);

}  // namespace pixsrp
