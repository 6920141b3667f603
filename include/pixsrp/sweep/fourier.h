#pragma once
// Least-squares Fourier series of the acceleration in the EPS angle (see docs/tables.md):
//   a(eps) = a0 + sum_{k=1..N} (a_k cos(k eps) + b_k sin(k eps)),  eps in radians, m/s^2 at 1 AU,
// fitted per axis to an EPS sweep.
#include <ostream>
#include <vector>

#include "pixsrp/sweep/sweep.h"
#include "pixsrp/tables/fourier_json.h"

namespace pixsrp {


/// Fits order `order` to the accelerations of an EPS table. Needs at least 2 order + 1 rows at
/// distinct angles; throws std::invalid_argument otherwise.
FourierModel fitFourier(const std::vector<double>& eps_rad, const std::vector<Vec3>& accel_mps2, int order);
FourierModel fitFourier(const SrpTable& epsTable, int order);

/// The default order of `pixsrp eps`: 8, or the highest a sweep of `points` rows supports.
int defaultFourierOrder(std::size_t points);


}  // namespace pixsrp
