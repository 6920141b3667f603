#include "pixsrp/units.h"
#include "support/number_list.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "text_fields.h"

namespace pixsrp {

double parseLength_m(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) throw std::invalid_argument("'" + text + "' is not a length (examples: 2mm, 0.5cm, 0.002)");
  const std::string unit(end);
  double scale = 0.0;
  if (unit.empty() || unit == "m") scale = 1.0;
  else if (unit == "cm") scale = 1e-2;
  else if (unit == "mm") scale = 1e-3;
  else if (unit == "um") scale = 1e-6;
  else throw std::invalid_argument("'" + text + "': unknown length unit '" + unit + "' (use m, cm, mm or um)");
  const double metres = value * scale;
  if (!(metres > 0.0) || !std::isfinite(metres)) throw std::invalid_argument("'" + text + "' must be a positive length");
  return metres;
}

std::vector<double> parseNumberList(const std::string& text, std::size_t count, const std::string& what) {
  std::vector<double> values;
  for (const std::string& cell : detail::csvCells(text)) values.push_back(detail::parseNumber(cell, what, 0));
  if (values.size() != count) throw InputError(what, 0, fmt::format("expected {} comma-separated numbers, got '{}'", count, text));
  return values;
}

}  // namespace pixsrp
