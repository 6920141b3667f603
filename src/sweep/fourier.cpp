#include "pixsrp/sweep/fourier.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace pixsrp {

int defaultFourierOrder(std::size_t points) { return static_cast<int>(std::min<std::size_t>(8, points > 0 ? (points - 1) / 2 : 0)); }

FourierModel fitFourier(const std::vector<double>& eps_rad, const std::vector<Vec3>& accel_mps2, int order) {
  if (order < 0) throw std::invalid_argument("the Fourier order must not be negative");
  const std::size_t n = eps_rad.size(), columns = 2 * static_cast<std::size_t>(order) + 1;
  if (accel_mps2.size() != n) throw std::invalid_argument("one acceleration per EPS angle");
  if (n < columns)
    throw std::invalid_argument(fmt::format("a Fourier fit of order {} needs at least {} EPS angles, the table has {}", order, columns, n));
  Eigen::MatrixXd design(n, columns);
  Eigen::MatrixXd rhs(n, 3);
  for (std::size_t i = 0; i < n; ++i) {
    design(i, 0) = 1.0;
    for (int k = 1; k <= order; ++k) {
      design(i, 2 * k - 1) = std::cos(k * eps_rad[i]);
      design(i, 2 * k) = std::sin(k * eps_rad[i]);
    }
    rhs.row(i) = accel_mps2[i].transpose();
  }
  // Column-pivoting QR: the least-squares solution, and a rank check for repeated angles.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < static_cast<Eigen::Index>(columns))
    throw std::invalid_argument(fmt::format("the EPS angles do not determine a Fourier series of order {}", order));
  const Eigen::MatrixXd coeff = qr.solve(rhs);
  FourierModel m;
  m.order = order;
  m.points = n;
  m.a0 = coeff.row(0).transpose();
  for (int k = 1; k <= order; ++k) {
    m.a.push_back(coeff.row(2 * k - 1).transpose());
    m.b.push_back(coeff.row(2 * k).transpose());
  }
  const Eigen::MatrixXd residual = design * coeff - rhs;
  for (int c = 0; c < 3; ++c) {
    m.rms_mps2[c] = std::sqrt(residual.col(c).squaredNorm() / static_cast<double>(n));
    m.maxResidual_mps2[c] = residual.col(c).cwiseAbs().maxCoeff();
  }
  return m;
}

FourierModel fitFourier(const SrpTable& epsTable, int order) {
  if (epsTable.kind != SweepKind::Eps) throw std::invalid_argument("a Fourier fit needs an EPS table");
  std::vector<double> eps;
  std::vector<Vec3> accel;
  for (const SweepRow& r : epsTable.rows) {
    eps.push_back(r.direction.eps_deg * std::numbers::pi / 180.0);
    accel.push_back(r.accel_mps2);
  }
  FourierModel m = fitFourier(eps, accel, order);
  m.perturb_deg = epsTable.rows.empty() ? 0.0 : epsTable.rows.front().direction.perturb_deg;
  m.metadata = epsTable.metadata;
  return m;
}


}  // namespace pixsrp
