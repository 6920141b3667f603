#include "pixsrp/geometry/spacecraft.h"

#include <algorithm>

#include "pixsrp/error.h"

namespace pixsrp {

Bounds3 Spacecraft::bounds() const {
  Bounds3 b;
  for (const auto& c : components) b.extend(pixsrp::bounds(c.shape));
  return b;
}

bool Spacecraft::hasThermal() const {
  return std::any_of(components.begin(), components.end(), [](const Component& c) { return c.thermal.on(); });
}

void requireInfrared(const Spacecraft& craft, const std::string& why) {
  for (const auto& m : craft.materials)
    if (!m.infrared.emissivity)
      throw InputError(craft.sourceFile, m.sourceLine,
                       "material '" + m.name + "' needs 'emissivity': " + why);
}

}  // namespace pixsrp
