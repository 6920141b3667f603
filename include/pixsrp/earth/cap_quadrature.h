#pragma once
// The quadrature of the Earth's visible cap as seen from a nadir-pointing spacecraft
// (docs/earth-radiation.md): the directions the Earth's light arrives from, each with its solid
// angle. Eigen only.
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp {

/// How finely the cap is divided: `rings` nodes (a multiple of 7: panels of the 7-point
/// Gauss-Kronrod rule) from the horizon to the nadir in tau, cos(alpha) = cos(beta) + (1 -
/// cos(beta)) tau^2 (alpha the nadir angle: smooth to the horizon, and crowding there); on each
/// ring `azimuths` equally spaced nodes (even, >= 4) where the ring lies wholly in day or in
/// night, or, where the terminator crosses it, panels of the 7-point rule on its day arc and on
/// its night arc, about azimuths / 7 panels a full turn (at least one an arc).
struct CapRule {
  int rings = 7;
  int azimuths = 8;
};

/// One direction of the cap. The light of the element there arrives along -toElement_B with the
/// irradiance L solidAngle_sr (L the element's radiance towards the spacecraft). The two coarse
/// weights are those of the rules embedded in the rule (the 3-point Gauss nodes of each panel;
/// every other azimuth): the error estimate.
struct CapNode {
  Vec3 toElement_B;        // unit, from the spacecraft to the element
  Vec3 normal_B;           // the element's outward normal (from the Earth's centre)
  double solidAngle_sr = 0.0;
  double coarseRings_sr = 0.0;     // the weight in the rule with the rings' embedded Gauss rule
  double coarseAzimuths_sr = 0.0;  // the weight in the rule with the azimuths' embedded rule
  double emission_rad = 0.0;       // theta_e: the element's normal to the spacecraft
  bool day = false;                // the element sees the Sun (its normal . Sun > 0)
};

struct CapQuadrature {
  double capHalfAngle_rad = 0.0;  // beta: sin(beta) = R / r
  CapRule rule;
  std::vector<CapNode> nodes;
};

/// The cap of a spacecraft `altitude_m` above a spherical Earth of radius `earthRadius_m`, the
/// Earth's centre along +Z_B and the Sun along unit `sun_B` (for the terminator). Throws
/// std::invalid_argument for an altitude that is not positive and finite or a rule out of range.
/// The solid angles sum to the cap's, 2 pi (1 - cos beta), to rounding.
CapQuadrature capQuadrature(double altitude_m, double earthRadius_m, const Vec3& sun_B, const CapRule& rule = {});

}  // namespace pixsrp
