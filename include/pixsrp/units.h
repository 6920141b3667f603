#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace pixsrp {

/// A length as written on the command line: `2mm`, `0.5cm`, `0.002m` or a bare number of metres.
/// Throws std::invalid_argument for anything else, or for a value that is not positive and finite.
double parseLength_m(const std::string& text);

}  // namespace pixsrp
