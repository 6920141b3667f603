#pragma once
// Comma-separated numbers of a command-line option (`--sun 1,0,0`, `--axis-radec 0,90`).
#include <fmt/format.h>

#include <cmath>
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include "pixsrp/error.h"

namespace pixsrp::app {

/// Exactly `count` finite numbers, or InputError naming `option`.
inline std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (used == 0 || used != item.size() || !std::isfinite(v)) throw InputError(option, 0, fmt::format("'{}' is not a number", item));
    values.push_back(v);
  }
  if (values.size() != count) throw InputError(option, 0, fmt::format("expected {} comma-separated numbers, got '{}'", count, text));
  return values;
}

}  // namespace pixsrp::app
