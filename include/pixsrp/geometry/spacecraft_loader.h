#pragma once
#include <string>

#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp {

/// Reads a spacecraft file (see docs/spacecraft-file.md). Every problem is an InputError naming the file and line.
Spacecraft loadSpacecraft(const std::string& path);

/// Parses spacecraft YAML held in memory; `fileName` is used in messages, mesh paths are
/// relative to `baseDir`.
Spacecraft parseSpacecraft(const std::string& yamlText, const std::string& fileName, const std::string& baseDir);

}  // namespace pixsrp
