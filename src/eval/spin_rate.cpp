#include "pixsrp/eval/spin_rate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "text_fields.h"
#include "pixsrp/error.h"

namespace pixsrp::eval {

SpinRateResult integrateSpinRate(const SpinLookup& table, const SpinRateSettings& st,
                                 const std::function<double(double day)>& sunAngle_rad) {
  if (!(st.inertia_kgm2 > 0.0)) throw std::invalid_argument(fmt::format("the moment of inertia must be positive, not {}", st.inertia_kgm2));
  if (!std::isfinite(st.spin0_radps)) throw std::invalid_argument("the starting spin rate must be a number");
  if (!(st.days >= 0.0)) throw std::invalid_argument(fmt::format("the number of days must not be negative, not {}", st.days));
  if (!(st.eccentricity >= 0.0 && st.eccentricity < 1.0))
    throw std::invalid_argument(fmt::format("the eccentricity must lie in [0, 1), not {}", st.eccentricity));
  if (!(st.step_day > 0.0) || !(st.outputStep_day > 0.0) || !(st.year_days > 0.0))
    throw std::invalid_argument("the integration and output steps and the year must be positive");
  constexpr double kSecondsPerDay = 86400.0;
  // Eq. (6): the pressure over its mean (1 AU) value.
  const auto pressureRatio = [&](double day) {
    const double q = 1.0 + st.eccentricity * std::cos(2.0 * std::numbers::pi * (day - st.aphelionDay) / st.year_days);
    return 1.0 / (q * q);
  };
  const auto torque = [&](double day) { return table.at(sunAngle_rad(day)).torque_Nm.z() * pressureRatio(day); };
  SpinRateResult r;
  const auto record = [&](double day, double w) {
    r.track.push_back({day, sunAngle_rad(day) * 180.0 / std::numbers::pi, torque(day), w / kRadpsPerRpm});
  };
  const auto steps = static_cast<long>(std::ceil(st.days / st.step_day - 1e-9));
  const double h = steps > 0 ? st.days / static_cast<double>(steps) : 0.0;
  const auto every = std::max(1L, std::lround(st.outputStep_day / std::max(h, 1e-300)));
  double w = st.spin0_radps;
  record(0.0, w);
  for (long k = 0; k < steps; ++k) {
    const double d = h * static_cast<double>(k);
    w += h * kSecondsPerDay / st.inertia_kgm2 * (torque(d) + 4.0 * torque(d + 0.5 * h) + torque(d + h)) / 6.0;
    if ((k + 1) % every == 0 || k + 1 == steps) record(d + h, w);
  }
  r.spinStart_rpm = st.spin0_radps / kRadpsPerRpm;
  r.spinEnd_rpm = w / kRadpsPerRpm;
  return r;
}

double SunAngleHistory::at_rad(double d) const {
  double phi = phi_deg.front();
  if (d >= day.back()) phi = phi_deg.back();
  else if (d > day.front()) {
    const auto i = static_cast<std::size_t>(std::upper_bound(day.begin(), day.end(), d) - day.begin());
    const double w = (d - day[i - 1]) / (day[i] - day[i - 1]);
    phi = (1.0 - w) * phi_deg[i - 1] + w * phi_deg[i];
  }
  return phi * std::numbers::pi / 180.0;
}

SunAngleHistory parseSunAngles(const std::string& text, const std::string& fileName) {
  SunAngleHistory h;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = detail::trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = detail::csvCells(t);
    if (first) {
      first = false;
      if (cells.size() == 2 && !cells[0].empty() && !std::isdigit(static_cast<unsigned char>(cells[0][0])) && cells[0][0] != '-' &&
          cells[0][0] != '.' && cells[0][0] != '+')
        continue;  // a header row
    }
    if (cells.size() != 2) throw InputError(fileName, lineNo, fmt::format("expected 2 values (day, phi_deg), found {}", cells.size()));
    const double d = detail::parseNumber(cells[0], fileName, lineNo, "day");
    const double phi = detail::parseNumber(cells[1], fileName, lineNo, "phi_deg");
    if (!h.day.empty() && !(d > h.day.back()))
      throw InputError(fileName, lineNo, fmt::format("day {} does not follow {}: the days must ascend", d, h.day.back()));
    if (phi < 0.0 || phi > 180.0) throw InputError(fileName, lineNo, fmt::format("the sun angle {} deg is outside 0..180", phi));
    h.day.push_back(d);
    h.phi_deg.push_back(phi);
  }
  if (h.day.empty()) throw InputError(fileName, lineNo, "no sun angles in the file");
  return h;
}


void writeSpinRateCsv(std::ostream& out, const SpinRateResult& result, const std::vector<std::pair<std::string, std::string>>& metadata) {
  for (const auto& [key, value] : metadata) out << fmt::format("# {}: {}\n", key, value);
  out << "day,phi_deg,torque_z_Nm,spin_rpm\n";
  for (const SpinRatePoint& p : result.track) out << fmt::format("{},{},{},{}\n", p.day, p.phi_deg, p.torque_z_Nm, p.spin_rpm);
}

}  // namespace pixsrp::eval
