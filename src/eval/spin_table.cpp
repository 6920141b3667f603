#include "pixsrp/eval/spin_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "text_fields.h"
#include "pixsrp/error.h"
#include "pixsrp/eval/table_file.h"

namespace pixsrp::eval {

SpinValue SpinTableFile::at(double gamma_rad) const {
  const double g = std::clamp(gamma_rad * 180.0 / std::numbers::pi, 0.0, 180.0);
  const auto upper = std::upper_bound(gamma_deg.begin(), gamma_deg.end(), g);
  const std::size_t i = upper == gamma_deg.end() ? gamma_deg.size() - 1 : static_cast<std::size_t>(upper - gamma_deg.begin());
  if (i == 0) return {force_N.front(), torque_Nm.front()};
  const double w = gamma_deg[i] > gamma_deg[i - 1] ? (g - gamma_deg[i - 1]) / (gamma_deg[i] - gamma_deg[i - 1]) : 1.0;
  return {(1.0 - w) * force_N[i - 1] + w * force_N[i], (1.0 - w) * torque_Nm[i - 1] + w * torque_Nm[i]};
}

SpinTableFile parseSpinCsv(const std::string& text, const std::string& fileName) {
  static const char* const kHeader[] = {"gamma_deg", "fx_N", "fy_N", "fz_N", "ax_mps2", "ay_mps2", "az_mps2", "tx_Nm", "ty_Nm", "tz_Nm"};
  SpinTableFile t;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (detail::trim(line).empty()) continue;
    if (line[0] == '#') {
      detail::readMetadataLine(line, t.metadata);
      continue;
    }
    const std::vector<std::string> cells = detail::csvCells(line);
    if (!header) {
      bool ok = cells.size() == 10;
      for (std::size_t i = 0; ok && i < 10; ++i) ok = cells[i] == kHeader[i];
      if (!ok) throw InputError(fileName, lineNo, "not a spin table: the header must be gamma_deg,fx_N,fy_N,fz_N,ax_mps2,...,tz_Nm (pixsrp spin)");
      header = true;
      continue;
    }
    if (cells.size() != 10) throw InputError(fileName, lineNo, fmt::format("expected 10 values, found {}", cells.size()));
    double v[10];
    for (std::size_t i = 0; i < 10; ++i) v[i] = detail::parseNumber(cells[i], fileName, lineNo, kHeader[i]);
    if (!t.gamma_deg.empty() && !(v[0] > t.gamma_deg.back()))
      throw InputError(fileName, lineNo, fmt::format("gamma_deg {} does not follow {}: the rows must ascend", v[0], t.gamma_deg.back()));
    if (t.gamma_deg.empty() && v[0] != 0.0) throw InputError(fileName, lineNo, fmt::format("the first row must be gamma_deg 0, not {}", v[0]));
    t.gamma_deg.push_back(v[0]);
    t.force_N.emplace_back(v[1], v[2], v[3]);
    t.torque_Nm.emplace_back(v[7], v[8], v[9]);
  }
  if (!header) throw InputError(fileName, lineNo, "not a spin table: no header row");
  if (t.gamma_deg.size() < 2 || t.gamma_deg.back() != 180.0)
    throw InputError(fileName, lineNo, "a spin table must run from gamma_deg 0 to 180");
  if (const auto it = t.metadata.find("mass_kg"); it != t.metadata.end()) t.mass_kg = detail::parseNumber(it->second, fileName, 0, "mass_kg");
  return t;
}

SpinTableFile loadSpinTable(const std::string& path) { return parseSpinCsv(readFile(path), path); }

}  // namespace pixsrp::eval
