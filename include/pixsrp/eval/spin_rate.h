#pragma once
// Spin-rate change under the SRP torque about the spin axis (Fedor 1963), docs/commands.md `pixsrp
// spinrate`: I dw/dt = T_z (Fedor Eq. 1), with T_z the spin-averaged torque about the axis from a
// ray-traced spin table at the sunline-spin axis angle phi = gamma, in place of Fedor's paddle
// formula (Eqs. 2-4) and his shadow factor K, and scaled by the Earth-Sun distance of Eqs. (5)-(6):
//   P(t) = P0 / (1 + e cos(2 pi (t - t_aphelion) / T))^2,
// P0 the table's (1 AU) pressure. The spin rate w is about +axis of the spin table: w > 0 is a
// right-handed spin about it. Eigen only.
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "pixsrp/eval/spin_table.h"

namespace pixsrp::eval {

struct SpinRateSettings {
  double inertia_kgm2 = 0.0;  // about the spin axis
  double spin0_radps = 0.0;   // w at day 0, signed about +axis
  double days = 0.0;
  double eccentricity = 0.01674;  // Fedor's e; 0 holds P at its 1 AU value
  double aphelionDay = 0.0;       // day of the run at the largest Earth-Sun distance (Fedor's t = 0)
  double year_days = 365.25;      // T
  double step_day = 0.01;         // Simpson step
  double outputStep_day = 1.0;
};

struct SpinRatePoint {
  double day = 0.0;
  double phi_deg = 0.0;
  double torque_z_Nm = 0.0;  // at the day's distance
  double spin_rpm = 0.0;
};

struct SpinRateResult {
  std::vector<SpinRatePoint> track;
  double spinStart_rpm = 0.0, spinEnd_rpm = 0.0;
};

/// w(t) = w0 + (1/I) int_0^t T_z(phi(t')) R(t') dt', by Simpson's rule on each step;
/// `sunAngle_rad(day)` gives phi. Throws std::invalid_argument for a non-positive inertia or
/// step, negative days, or an eccentricity outside [0, 1).
SpinRateResult integrateSpinRate(const SpinLookup& table, const SpinRateSettings& settings,
                                 const std::function<double(double day)>& sunAngle_rad);

/// A sun-angle history: CSV rows `day,phi_deg` (a header row and `#` lines allowed), days
/// ascending, linear in between and held at the ends.
struct SunAngleHistory {
  std::vector<double> day, phi_deg;
  double at_rad(double day) const;
};

/// Throws pixsrp::InputError naming `fileName` and the line.
SunAngleHistory parseSunAngles(const std::string& text, const std::string& fileName);

/// rad/s in one rpm.
inline constexpr double kRadpsPerRpm = 2.0 * 3.14159265358979323846 / 60.0;

/// w(t) as CSV: `# key: value` lines of `metadata`, then day,phi_deg,torque_z_Nm,spin_rpm.
void writeSpinRateCsv(std::ostream& out, const SpinRateResult& result, const std::vector<std::pair<std::string, std::string>>& metadata);

}  // namespace pixsrp::eval
