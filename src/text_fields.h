#pragma once
// Reading the fields of text tables (internal, shared by the tracer library's direction lists and
// pixsrp::eval's table readers): trimming, CSV cells, and numbers that must fill their cell.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pixsrp/error.h"

namespace pixsrp::detail {

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

/// The comma-separated cells of a line, each trimmed.
inline std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(trim(cell));
  return cells;
}

/// `cell` as a finite number that fills it, or InputError at `file`:`line`: "WHAT 'cell' is not a number".
inline double parseNumber(const std::string& cell, const std::string& file, int line, const std::string& what = {}) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size() || !std::isfinite(v))
    throw InputError(file, line, fmt::format("{}'{}' is not a number", what.empty() ? "" : what + " ", cell));
  return v;
}

/// A `# key: value` metadata line of a table into `metadata`; a `#` line without a colon is a
/// plain comment.
inline void readMetadataLine(const std::string& line, std::map<std::string, std::string>& metadata) {
  const auto colon = line.find(':');
  if (colon != std::string::npos) metadata[trim(line.substr(1, colon - 1))] = trim(line.substr(colon + 1));
}

}  // namespace pixsrp::detail
