#pragma once
// Reading a spin table (`pixsrp spin`, docs/commands.md) and its spin-averaged force and torque at any solar
// aspect angle, for the spin-axis analyses (spin_drift.h, spin_rate.h). Eigen only.
#include <map>
#include <string>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp::eval {

/// Spin averages at one solar aspect angle, in the sun-spin-axis frame x_s, y_s, z_s.
struct SpinValue {
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
};

struct SpinTableFile {
  std::map<std::string, std::string> metadata;  // every `# key: value` line
  double mass_kg = 0.0;
  std::vector<double> gamma_deg;  // 0 first, 180 last, ascending
  std::vector<Vec3> force_N, torque_Nm;

  /// At solar aspect angle gamma (clamped to [0, pi]), linear between the table's rows. At 1 AU.
  SpinValue at(double gamma_rad) const;
};

/// Parses CSV text written by writeSpinCsv; throws pixsrp::InputError naming `fileName` and the
/// line (wrong header, a cell that is not a number, gamma not ascending from 0 to 180).
SpinTableFile parseSpinCsv(const std::string& text, const std::string& fileName);

/// readFile + parseSpinCsv.
SpinTableFile loadSpinTable(const std::string& path);

}  // namespace pixsrp::eval
