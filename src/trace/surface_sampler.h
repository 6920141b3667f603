#pragma once
// Points on a component's emitting sides, for tracing emission that leaves whole surfaces
// (internal): an isothermal component's heat and a Lambertian radiator's power when thermal rays
// are on. A side is chosen in proportion to weight x area (emissivity x area, or area), a point on
// it uniformly in area where the shape allows an exact inversion (triangles, discs and rings,
// cylinder and cone sides, spheres) and with a weight of mean 1 on a dish (uniform in rho^2, the
// weight the ratio of the surface to the projected area element).
#include <vector>

#include "trace/surface_emission.h"

namespace pixsrp::detail {

struct SideSample {
  Vec3 point_m;     // in the component's frame, on the surface
  Vec3 normal;      // unit, of the emitting side
  double weight;    // power factor, 1 on average
};

class SurfaceSampler {
 public:
  SurfaceSampler() = default;
  /// Over `sides` of `pieces` (surface_emission.h), the pieces being those of `c`.
  SurfaceSampler(const Component& c, std::vector<SurfacePiece> pieces, const std::vector<EmittingSide>& sides);

  bool empty() const { return cdf_.empty() || !(cdf_.back() > 0.0); }
  double area_m2() const { return area_m2_; }  // of the emitting sides, unweighted
  /// A sample from two uniform numbers in [0, 1).
  SideSample sample(double u1, double u2) const;

 private:
  const Component* component_ = nullptr;
  std::vector<SurfacePiece> pieces_;
  std::vector<EmittingSide> sides_;
  std::vector<double> cdf_;  // cumulative weight x area, over sides_
  double area_m2_ = 0.0;
};

}  // namespace pixsrp::detail
