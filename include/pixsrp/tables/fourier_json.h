#pragma once
// The Fourier model of an EPS sweep (see docs/tables.md), its JSON writer and reader:
//   a(eps) = a0 + sum_{k=1..N} (a_k cos(k eps) + b_k sin(k eps)),  eps in radians, m/s^2 at 1 AU.
// Eigen only (fitFourier, in pixsrp/sweep/fourier.h, makes one from a table).
#include <ostream>
#include <string>
#include <vector>

#include "pixsrp/tables/table.h"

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

/// docs/tables.md JSON: {"format": "pixsrp-fourier", "order", "eps_unit": "rad", "accel_unit": "m/s^2",
/// "x"/"y"/"z": {"a0", "a": [..], "b": [..]}, "rms_mps2": [3], "max_residual_mps2": [3],
/// "points", "perturb_deg", "metadata": {...}}.
void writeFourierJson(std::ostream& out, const FourierModel& model);

/// Reads what writeFourierJson writes: the coefficients, the fit's figures and the metadata.
/// Throws InputError naming `fileName`: not JSON, not a pixsrp Fourier model, an order that is no
/// whole number, coefficients of the wrong count, values of the wrong type.
FourierModel readFourierJson(const std::string& text, const std::string& fileName);

}  // namespace pixsrp
