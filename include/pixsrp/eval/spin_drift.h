#pragma once
// Long-term drift of a spin axis under the spin-averaged SRP torque (van der Ha & Lappas 2007,
// Sec. VI), docs/commands.md `pixsrp drift`. The spin axis z follows the angular momentum H = I w z: over a
// revolution dH = <T> dt (Eq. 47), and with the spin rate held fixed the axis moves as
//   dz/dt = (T_x x_s + T_y y_s) / (I w)                                          (Eqs. 47-51)
// with the torque's components across the axis taken from the spin table at the instantaneous
// solar aspect angle gamma = acos(z . s) (its T_z changes the spin rate only: spin_rate.h). For the
// torque of Eq. (46), T = -T y_s with T = 4 P r_z sin^2(gamma) / (3 pi), this is Eq. (52),
// dz/dt = Q sin(gamma) (s x z). The Sun is the model of Eqs. (2)-(3) in the equatorial inertial
// frame, days counted from the vernal equinox. Eigen only.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "pixsrp/eval/spin_table.h"
#include "pixsrp/vec.h"

namespace pixsrp::eval {

inline constexpr double kEclipticObliquity_deg = 23.439;  // Eq. (3)
inline constexpr double kSunMeanRate_degpday = 0.9856;    // Eq. (3)

/// The unit vector to the Sun, equatorial inertial frame, `day` days after the vernal equinox (Eqs. 2-3).
Vec3 sunAtDay(double day);

/// Ecliptic components (xi, eta, zeta) of an equatorial vector (Eq. 56).
Vec3 eclipticFromEquatorial(const Vec3& v);

/// Equatorial unit vector of an ecliptic pole: north (0, -sin eps, cos eps) (Eq. 7), south its opposite.
Vec3 eclipticPole(bool north);

/// Equatorial unit vector of right ascension and declination (Eq. 1).
Vec3 fromRaDec(double ra_deg, double dec_deg);

struct DriftSettings {
  double inertia_kgm2 = 0.0;  // about the spin axis
  double spin_radps = 0.0;    // w, held fixed
  Vec3 axis0 = Vec3::UnitZ(); // z(start), equatorial inertial
  double startDay = 0.0;      // days after the vernal equinox
  double days = 365.25;
  double distance_au = 1.0;   // torque scaled by (1 AU / r)^2
  double step_day = 0.05;     // RK4 step
  double outputStep_day = 1.0;
};

struct DriftPoint {
  double day = 0.0;  // after the vernal equinox
  Vec3 axis = Vec3::UnitZ();
  double ra_deg = 0.0, dec_deg = 0.0;
  Vec3 ecliptic = Vec3::UnitZ();  // (xi, eta, zeta): the ecliptic-plane projection is (xi, eta)
  double gamma_deg = 0.0;
  double excursion_deg = 0.0;          // from the starting axis
  double analyticExcursion_deg = 0.0;  // of the approximate solution, Eq. (55)
};

struct DriftResult {
  std::vector<DriftPoint> track;
  double maxExcursion_deg = 0.0, dayOfMax = 0.0;  // integrated
  /// Eq. (55): z = z0 + W (S, -C cos eps, -C sin eps) x z0 with W = Q sin(gamma_ave) / w_sun, Q
  /// from the table's torque at gamma_ave; its largest excursion over the same days.
  double analyticMaxExcursion_deg = 0.0, analyticDayOfMax = 0.0;
  /// Eq. (60): 2 Q / w_sun with Q from the table's torque at gamma = 90 deg, the largest excursion
  /// of an axis near the ecliptic pole.
  double eq60MaxExcursion_deg = 0.0;
  double gammaAve_deg = 0.0;  // mean solar aspect angle of the fixed axis z0 over a year
  double W = 0.0;
};

/// Integrates dz/dt with RK4 (unit length restored each step); throws std::invalid_argument for a
/// non-positive inertia, spin rate, distance or step, or negative days.
DriftResult integrateDrift(const SpinLookup& table, const DriftSettings& settings);

/// The track as CSV: `# key: value` lines of `metadata`, then
///   day,ra_deg,dec_deg,xi,eta,zeta,gamma_deg,excursion_deg,analytic_excursion_deg
/// (xi, eta, zeta: the axis in the ecliptic frame of Eq. 56; days after the vernal equinox).
void writeDriftCsv(std::ostream& out, const DriftResult& result, const std::vector<std::pair<std::string, std::string>>& metadata);

}  // namespace pixsrp::eval
