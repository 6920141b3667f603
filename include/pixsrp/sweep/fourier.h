#pragma once
// Least-squares Fourier series of the acceleration in the EPS angle (see docs/tables.md):
//   a(eps) = a0 + sum_{k=1..N} (a_k cos(k eps) + b_k sin(k eps)),  eps in radians, m/s^2 at 1 AU,
// fitted per axis to an EPS sweep.
#include <ostream>
#include <vector>

#include "pixsrp/sweep/sweep.h"

namespace pixsrp {

struct FourierModel {
  int order = 0;
  Vec3 a0 = Vec3::Zero();
  std::vector<Vec3> a, b;         // a[k - 1], b[k - 1] for k = 1..order, per axis
  double perturb_deg = 0.0;       // of the sweep it was fitted to
  Vec3 rms_mps2 = Vec3::Zero();   // of the residuals at the sweep's points, per axis
  Vec3 maxResidual_mps2 = Vec3::Zero();
  std::size_t points = 0;
  TableMetadata metadata;

  /// Acceleration at `eps_rad`.
  Vec3 operator()(double eps_rad) const;
};

/// Fits order `order` to the accelerations of an EPS table. Needs at least 2 order + 1 rows at
/// distinct angles; throws std::invalid_argument otherwise.
FourierModel fitFourier(const std::vector<double>& eps_rad, const std::vector<Vec3>& accel_mps2, int order);
FourierModel fitFourier(const SrpTable& epsTable, int order);

/// The default order of `pixsrp eps`: 8, or the highest a sweep of `points` rows supports.
int defaultFourierOrder(std::size_t points);

/// docs/tables.md JSON: {"format": "pixsrp-fourier", "order", "eps_unit": "rad", "accel_unit": "m/s^2",
/// "x"/"y"/"z": {"a0", "a": [..], "b": [..]}, "rms_mps2": [3], "max_residual_mps2": [3],
/// "points", "perturb_deg", "metadata": {...}}.
void writeFourierJson(std::ostream& out, const FourierModel& model);

}  // namespace pixsrp
