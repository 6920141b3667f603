#include "pixsrp/eval/spin_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pixsrp/error.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/tables/table_csv.h"

namespace pixsrp::eval {

SpinLookup SpinLookup::fromTable(const SrpTable& table, const std::string& fileName) {
  if (table.kind != SweepKind::Spin)
    throw InputError(fileName, 0, fmt::format("not a spin table: a '{}' table (pixsrp spin writes spin tables)", tableKindName(table.kind)));
  if (table.rows.size() < 2 || table.rows.front().gamma_deg != 0.0 || table.rows.back().gamma_deg != 180.0)
    throw InputError(fileName, 0, "a spin table must run from gamma_deg 0 to 180");
  SpinLookup l;
  l.mass_kg_ = table.metadata.mass_kg;
  for (const SweepRow& r : table.rows) {
    if (!l.gamma_deg_.empty() && !(r.gamma_deg > l.gamma_deg_.back()))
      throw InputError(fileName, 0, fmt::format("gamma_deg {} does not follow {}: the rows must ascend", r.gamma_deg, l.gamma_deg_.back()));
    l.gamma_deg_.push_back(r.gamma_deg);
    l.force_N_.push_back(r.force_N);
    l.torque_Nm_.push_back(r.torque_Nm);
  }
  return l;
}

SpinLookup SpinLookup::load(const std::string& path) { return fromTable(readTableCsv(readFile(path), path), path); }

SpinValue SpinLookup::at(double gamma_rad) const {
  const double g = std::clamp(gamma_rad * 180.0 / std::numbers::pi, 0.0, 180.0);
  const auto upper = std::upper_bound(gamma_deg_.begin(), gamma_deg_.end(), g);
  const std::size_t i = upper == gamma_deg_.end() ? gamma_deg_.size() - 1 : static_cast<std::size_t>(upper - gamma_deg_.begin());
  if (i == 0) return {force_N_.front(), torque_Nm_.front()};
  const double w = gamma_deg_[i] > gamma_deg_[i - 1] ? (g - gamma_deg_[i - 1]) / (gamma_deg_[i] - gamma_deg_[i - 1]) : 1.0;
  return {(1.0 - w) * force_N_[i - 1] + w * force_N_[i], (1.0 - w) * torque_Nm_[i - 1] + w * torque_Nm_[i]};
}

}  // namespace pixsrp::eval
