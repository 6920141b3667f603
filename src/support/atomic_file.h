#pragma once
// Internal to pixsrp's own programs (the command line, the Python module): not installed.
#include <functional>
#include <ostream>
#include <string>

namespace pixsrp {

/// Writes a file through `write` to a temporary name beside it and renames it into place when
/// complete, so that a failed run leaves no partial output (see docs/commands.md). Throws std::runtime_error.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary = false);

}  // namespace pixsrp
