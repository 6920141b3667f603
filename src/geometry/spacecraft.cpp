#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp {

Bounds3 Spacecraft::bounds() const {
  Bounds3 b;
  for (const auto& c : components) b.extend(pixsrp::bounds(c.shape));
  return b;
}

}  // namespace pixsrp
