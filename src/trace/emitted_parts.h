#pragma once
// The parts of the force summed over surfaces rather than traced (internal): isothermal
// components' re-radiation and the emitters (docs/thermal.md).
#include <vector>

#include "trace/accumulator.h"
#include "trace/surface_emission.h"

namespace pixsrp::detail {

/// What a model radiates from whole surfaces, set up once per model.
class SurfaceEmitters {
 public:
  explicit SurfaceEmitters(const Spacecraft& craft);

  /// Adds to `r` the isothermal components' emission of the power `total` pooled, and the
  /// emitters', for the posed components and groups; its parts, components and ledger.
  void add(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, const std::vector<Rigid3>& bodyFromGroup,
           SrpResult& r) const;

 private:
  const Spacecraft& craft_;
  std::vector<EmissionMoments> isothermal_;  // per component (empty moments unless isothermal)
  std::vector<EmissionMoments> front_;       // per component named by a radiator
};

}  // namespace pixsrp::detail
