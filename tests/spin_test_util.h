#pragma once
// A spin table traced about +Z, written and read back as `pixsrp spin` and `drift` would.
#include <sstream>

#include "pixsrp/eval/spin_table.h"
#include "pixsrp/sweep/spin.h"

namespace pixsrp::test {

inline eval::SpinTableFile spinTableFileOf(const Spacecraft& craft, int phases, double step_deg, double pitch_m) {
  const SrpModel model(craft);
  SpinSettings spin;
  spin.phases = phases;
  spin.gammaStep_deg = step_deg;
  TraceSettings s;
  s.pitch_m = pitch_m;
  std::ostringstream csv;
  writeSpinCsv(csv, runSpinSweep(model, spin, s));
  return eval::parseSpinCsv(csv.str(), craft.name);
}

}  // namespace pixsrp::test
