#pragma once
// Spin-averaged force and torque of a spinning spacecraft (van der Ha & Lappas 2007), docs/commands.md
// `pixsrp spin`: for each solar aspect angle gamma, the force and the torque about the centre of
// mass traced at evenly spaced spin phases and averaged, in the sun-spin-axis frame of their Eq. (4):
//   z_s = a (the spin axis), x_s = (s - cos(gamma) a) / sin(gamma), y_s = z_s x x_s,
// so that the Sun is s = sin(gamma) x_s + cos(gamma) z_s (Eq. 14). At spin phase psi the body's
// reference axes are x = cos(psi) x_s + sin(psi) y_s and y = -sin(psi) x_s + cos(psi) y_s (Eq. 8).
#include <functional>
#include <ostream>
#include <vector>

#include "pixsrp/cluster/direction_run.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/sweep/sweep.h"

namespace pixsrp {

/// The spin axes of a body spinning about `axis_B` (SpinAxes, tables/table.h).
/// Throws std::invalid_argument for a zero or non-finite axis.
SpinAxes spinAxesFor(const Vec3& axis_B);

/// The Sun in B at solar aspect angle gamma and spin phase psi, with the sun-spin-axis frame's
/// x_s and y_s in B at that phase.
struct SpinPhase {
  Vec3 sun_B, xs_B, ys_B;
};
SpinPhase spinPhase(const SpinAxes& axes, double gamma_rad, double psi_rad);

struct SpinSettings {
  Vec3 axis_B = Vec3::UnitZ();
  int phases = 72;             // spin phases psi_k = 360 k / phases deg averaged per gamma
  double gammaStep_deg = 1.0;  // gamma 0..180, both ends; must divide 180
};

/// Traces every (gamma, phase) direction and averages over the phases. Articulations stay fixed in
/// the spinning body through a revolution: a sun-tracking group is set once per gamma, for the Sun
/// at phase 0 (as it would be when spun up), a fixed group keeps its angle. Throws
/// std::invalid_argument for a step that does not divide 180, fewer than 1 phase, or a bad axis.
/// The directions are traced by traceDirections under `control`; on the ranks other than rank 0
/// the table has no rows. The table is of kind Spin: rows of gamma_deg with the spin averages in
/// the sun-spin-axis frame x_s, y_s, z_s, written by writeTableCsv.
SrpTable runSpinSweep(const SrpModel& model, const SpinSettings& spin, const TraceSettings& settings,
                       const std::function<void(std::size_t done, std::size_t total)>& progress = {},
                       const RunControl& control = {});


}  // namespace pixsrp
