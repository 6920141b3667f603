#pragma once
// A spin table (`pixsrp spin`, see docs/spinning.md) evaluated at any solar aspect angle, for the
// spin-axis analyses (spin_drift.h, spin_rate.h). Eigen only.
#include <string>
#include <vector>

#include "pixsrp/tables/table.h"

namespace pixsrp::eval {

/// Spin averages at one solar aspect angle, in the sun-spin-axis frame x_s, y_s, z_s.
struct SpinValue {
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
};

/// The spin averages of a spin table, linear in gamma between its rows. At 1 AU.
class SpinLookup {
 public:
  /// `table` must be a spin table (readTableCsv checks its rows ascend from gamma 0 to 180);
  /// InputError naming `fileName` otherwise.
  static SpinLookup fromTable(const SrpTable& table, const std::string& fileName);
  /// readFile + readTableCsv + fromTable.
  static SpinLookup load(const std::string& path);

  /// At solar aspect angle gamma (clamped to [0, pi]).
  SpinValue at(double gamma_rad) const;
  /// The table's own mass [kg], 0 if it says none.
  double mass_kg() const { return mass_kg_; }

 private:
  std::vector<double> gamma_deg_;  // 0 first, 180 last, ascending
  std::vector<Vec3> force_N_, torque_Nm_;
  double mass_kg_ = 0.0;
};

}  // namespace pixsrp::eval
