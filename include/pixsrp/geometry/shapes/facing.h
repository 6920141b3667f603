#pragma once

namespace pixsrp {

/// Which side of a curved surface is its front (see docs/spacecraft-file.md): `Outward` = away from the axis (or the
/// centre), the convex side of a dish; `Inward` = towards it, the concave side of a dish.
enum class Facing { Outward, Inward };

inline double sign(Facing f) { return f == Facing::Outward ? 1.0 : -1.0; }

}  // namespace pixsrp
