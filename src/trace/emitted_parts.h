#pragma once
// The parts of the force summed over surfaces rather than traced (internal): isothermal
// components' re-radiation and the emitters (docs/thermal.md).
#include <vector>

#include "trace/accumulator.h"
#include "trace/path_tracer.h"
#include "trace/surface_emission.h"
#include "trace/surface_sampler.h"

namespace pixsrp::detail {

/// What a model radiates from whole surfaces, set up once per model.
class SurfaceEmitters {
 public:
  explicit SurfaceEmitters(const Spacecraft& craft);

  /// Adds to `r` the recoil of the isothermal components' emission of the power `total` pooled,
  /// and the emitters', for the posed components and groups; its parts, components and ledger.
  /// `traced`: the emission is traced as rays too (emissionRays), so it is not untraced power.
  void add(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, const std::vector<Rigid3>& bodyFromGroup,
           bool traced, SrpResult& r) const;

  /// Adds to `infrared` the recoil of what the isothermal components pooled of the infrared
  /// response (TraceSettings::infraredResponse), emitted as they emit the sunlight's.
  void addInfraredPooled(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, ForcePart& infrared) const;

  /// The rays of that emission when thermal rays are on: `thermalRays` per pixel area (pitch^2) of
  /// each emitting surface, points drawn over it (surface_sampler.h), and one ray for a beam with a
  /// position. Deterministic in `seed`; launched `launchOffset_m` off the surface.
  /// Adds to `partials` the derivatives of the isothermal components' emission: through the power
  /// they pool (`total`'s pooled partials) and through the emissivities that share it out.
  void addPartials(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, const ParameterIndex& index,
                   std::vector<ParameterPartials>& partials) const;

  std::vector<PathTracer::EmissionRay> emissionRays(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent,
                                                    const std::vector<Rigid3>& bodyFromGroup, int thermalRays, double pitch_m,
                                                    std::uint64_t seed, double launchOffset_m) const;

 private:
  const Spacecraft& craft_;
  std::vector<EmissionMoments> isothermal_;  // per component (empty moments unless isothermal)
  std::vector<EmissionMoments> front_;       // per component named by a radiator
  /// Per isothermal component, each material's sides with weight 1 (the emissivity derivatives).
  std::vector<std::vector<std::pair<int, EmissionMoments>>> isothermalByMaterial_;
  std::vector<SurfaceSampler> isothermalSampler_, frontSampler_;
};

}  // namespace pixsrp::detail
