#include <stdexcept>

#include "pixsrp/tables/table.h"

namespace pixsrp {

SrpTable excludeParts(SrpTable t, bool thermal, bool emitters) {
  if (thermal && !t.effects.thermal) throw std::invalid_argument("the table has no thermal part to exclude (the model re-radiates nothing)");
  if (emitters && !t.effects.emitters) throw std::invalid_argument("the table has no emitters' part to exclude (the model has no emitters)");
  const auto exclude = [&](RowValues& r) {
    for (const auto& [excluded, part] : {std::pair{thermal, &r.thermal}, std::pair{emitters, &r.emitters}}) {
      if (!excluded) continue;
      r.force_N -= part->force_N;
      r.accel_mps2 -= part->accel_mps2;
      r.torque_Nm -= part->torque_Nm;
      *part = {};
    }
  };
  for (SweepRow& r : t.rows) {
    exclude(r);
    for (RowValues& d : r.partials) exclude(d);  // the partials of what is left
  }
  if (thermal) t.effects.thermal = false, t.effects.thermalRays = 0;
  if (emitters) t.effects.emitters = false;
  return t;
}

}  // namespace pixsrp
