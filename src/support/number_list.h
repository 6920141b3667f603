#pragma once
// Internal to pixsrp's own programs (the command line, the Python module): not installed.
#include <cstddef>
#include <string>
#include <vector>

namespace pixsrp {

/// Exactly `count` comma-separated finite numbers (`--sun 1,0,0`); otherwise an InputError
/// naming `what` (the option).
std::vector<double> parseNumberList(const std::string& text, std::size_t count, const std::string& what);

}  // namespace pixsrp
