#pragma once
// A spin table traced about +Z, written and read back as `pixsrp spin` and `drift` would.
#include <sstream>

#include "pixsrp/eval/spin_table.h"
#include "pixsrp/sweep/spin.h"
#include "pixsrp/tables/table_csv.h"

namespace pixsrp::test {

inline eval::SpinLookup spinTableFileOf(const Spacecraft& craft, int phases, double step_deg, double pitch_m) {
  const SrpModel model(craft);
  SpinSettings spin;
  spin.phases = phases;
  spin.gammaStep_deg = step_deg;
  TraceSettings s;
  s.pitch_m = pitch_m;
  std::ostringstream csv;
  writeTableCsv(csv, runSpinSweep(model, spin, s));
  return eval::SpinLookup::fromTable(readTableCsv(csv.str(), craft.name), craft.name);
}

/// A spin table of the same force and torque at every solar aspect angle.
inline eval::SpinLookup constantSpinTable(const Vec3& force_N, const Vec3& torque_Nm) {
  SrpTable t;
  t.kind = SweepKind::Spin;
  for (const double gamma : {0.0, 180.0}) {
    SweepRow r;
    r.gamma_deg = gamma;
    r.force_N = force_N;
    r.torque_Nm = torque_Nm;
    t.rows.push_back(r);
  }
  return eval::SpinLookup::fromTable(t, "constant");
}

}  // namespace pixsrp::test
