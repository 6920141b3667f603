#pragma once
// The heat a hit of sunlight gives back (internal): how much of the power a side absorbs leaves
// again as Lambertian emission, and from which side, under the component's thermal model
// (docs/thermal.md). Power Q leaving the side of outward normal n recoils with -(2/3) (Q / c) n.
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/geometry/spacecraft.h"
#include "pixsrp/trace/optics.h"

namespace pixsrp::detail {

/// -(2/3) / c: the Lambertian recoil of one watt [N/W], a product in the kernel, not a division.
inline constexpr double kLambertRecoil_NpW = -(2.0 / 3.0) / kSpeedOfLight_mps;

/// Power re-emitted because of one hit.
struct Reemission {
  double lit_W = 0.0;     // from the lit side (insulated, two_sided)
  double other_W = 0.0;   // from the other side (two_sided)
  double pooled_W = 0.0;  // to the component's one temperature (isothermal), emitted from all of it afterwards

  double total_W() const { return lit_W + other_W + pooled_W; }
  /// The recoil of the lit and other sides' emission, n the lit side's normal.
  Vec3 recoil_N(const Vec3& normalLit) const { return (kLambertRecoil_NpW * (lit_W - other_W)) * normalLit; }
};

/// What a side of incident power `incident_W` that absorbs `absorbed_W` re-emits; `litShare` is
/// the lit side's emissivity over the sum of both sides' (used by two_sided only).
inline Reemission reemission(const ThermalModel& t, double incident_W, double absorbed_W, double litShare) {
  Reemission r;
  switch (t.kind) {
    case ThermalModel::Kind::None: break;
    case ThermalModel::Kind::Insulated: r.lit_W = absorbed_W; break;
    case ThermalModel::Kind::TwoSided: {
      const double q = absorbed_W - t.electricalEfficiency * incident_W;
      r.lit_W = q * litShare;
      r.other_W = q - r.lit_W;
      break;
    }
    case ThermalModel::Kind::Isothermal: r.pooled_W = absorbed_W; break;
  }
  return r;
}

/// How a side reflects infrared light, in the Optics of the force kernel: reflectivity
/// 1 - epsilon, of which ir_specular specularly. A side without emissivity is black (never used:
/// thermal rays need every emissivity, requireInfrared).
inline Optics infraredOptics(const Infrared& ir) {
  const double eps = ir.emissivity.value_or(1.0);
  const double nu = 1.0 - eps;
  return {nu, nu > 0.0 ? ir.specular / nu : 0.0};
}

}  // namespace pixsrp::detail

namespace pixsrp::detail {

/// The infrared properties the tracer looks up per material.
struct InfraredTables {
  std::vector<Optics> optics;     // per material, infraredOptics
  std::vector<double> litShare;   // [lit x n + other]: eps_lit / (eps_lit + eps_other), 0 where both are 0
  std::size_t n = 0;

  explicit InfraredTables(const std::vector<Material>& materials) : n(materials.size()) {
    for (const auto& m : materials) optics.push_back(infraredOptics(m.infrared));
    for (const auto& lit : materials)
      for (const auto& other : materials) {
        const double a = lit.infrared.emissivity.value_or(0.0), b = other.infrared.emissivity.value_or(0.0);
        litShare.push_back(a + b > 0.0 ? a / (a + b) : 0.0);
      }
  }
  double share(int lit, int other) const { return litShare[static_cast<std::size_t>(lit) * n + static_cast<std::size_t>(other)]; }
};

}  // namespace pixsrp::detail
