#pragma once
// Estimation partials carried along light paths (internal; docs/partials.md). Along a pixel's
// path the power arriving at hit k is W_k = W_0 prod_{j<k} rho_s(m_j), and what the hit does is
// W_k times a function of the struck side's own parameters, so forward-mode derivatives ride
// along: each path carries dW_k/dp (sparse: only the specular reflectances it has met), and each
// hit books dF = dW g + W dg/dp, g the force per watt. A path whose power is zero but whose
// derivative is not (a reflection off a side of specular 0) goes on carrying its derivative only.
#include <cstdint>
#include <vector>

#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/trace/optics.h"
#include "trace/reemission.h"

namespace pixsrp::detail {

/// dW/dp of one parameter: the derivative of a path's power.
struct PowerPartial {
  std::uint32_t param;
  double dW;
};

/// One term of a hit's derivative as a sink books it: with respect to parameter `param`, the
/// force and torque of the reflection or thermal part, or the power pooled in an isothermal
/// component (its emission is summed over its surfaces afterwards).
struct PartialTerm {
  enum class Kind : std::uint8_t { Reflection, Thermal, Pooled };
  std::uint32_t param;
  Kind kind;
  std::uint32_t component;  // Pooled
  Vec3 force_N, torque_Nm;  // Reflection, Thermal
  double pooled_W;          // Pooled
};

/// The derivative sums of one parameter.
struct PartialSums {
  Vec3 reflectionForce_N = Vec3::Zero(), reflectionTorque_Nm = Vec3::Zero();
  Vec3 thermalForce_N = Vec3::Zero(), thermalTorque_Nm = Vec3::Zero();
};

/// What the tracer knows of a hit of sunlight, for its partials.
struct HitForPartials {
  double power_W;                 // W_k
  const PowerPartial* dW;         // dW_k/dp, `count` entries
  std::uint32_t count;
  const Optics* optics;           // of the lit side
  int material, otherMaterial;    // lit side's, and the other side's
  unsigned component;
  const ThermalModel* thermal;
  Vec3 dir, normalLit, arm;       // ray direction, lit normal, hit point less the centre of mass
};

/// Books every derivative term of one hit into `sink` (sink.partial(term)).
template <class Sink>
void bookHitPartials(const HitForPartials& h, const ParameterIndex& index, const std::vector<Material>& materials, Sink& sink) {
  const double cosTheta = -h.dir.dot(h.normalLit);
  const double rhoS = h.optics->specular(), rhoD = h.optics->diffuse();
  const double perC = 1.0 / kSpeedOfLight_mps;
  const auto m = static_cast<std::size_t>(h.material);
  const auto sIndex = static_cast<std::uint32_t>(index.specular[m]), dIndex = static_cast<std::uint32_t>(index.diffuse[m]);
  const auto term = [&](std::uint32_t param, PartialTerm::Kind kind, const Vec3& force_N) {
    sink.partial(PartialTerm{param, kind, h.component, force_N, h.arm.cross(force_N), 0.0});
  };
  // Reflection (Ziebart Eqs. 5-6): F = W g, g = [(1 - rho_s) d - (2 rho_s cos + (2/3) rho_d) n] / c.
  const Vec3 g = perC * ((1.0 - rhoS) * h.dir - (2.0 * rhoS * cosTheta + (2.0 / 3.0) * rhoD) * h.normalLit);
  for (std::uint32_t k = 0; k < h.count; ++k) term(h.dW[k].param, PartialTerm::Kind::Reflection, h.dW[k].dW * g);
  if (h.power_W != 0.0) {
    term(sIndex, PartialTerm::Kind::Reflection, (h.power_W * perC) * (-h.dir - 2.0 * cosTheta * h.normalLit));
    term(dIndex, PartialTerm::Kind::Reflection, (-(2.0 / 3.0) * h.power_W * perC) * h.normalLit);
  }
  // Thermal re-radiation (reemission.h): the absorptance alpha = 1 - rho_s - rho_d.
  const double alpha = h.optics->absorbed();
  switch (h.thermal->kind) {
    case ThermalModel::Kind::None: return;
    case ThermalModel::Kind::Insulated: {  // R = kL W alpha n
      const Vec3 perWatt = (kLambertRecoil_NpW * alpha) * h.normalLit;
      for (std::uint32_t k = 0; k < h.count; ++k) term(h.dW[k].param, PartialTerm::Kind::Thermal, h.dW[k].dW * perWatt);
      if (h.power_W != 0.0) {
        const Vec3 dAlpha = (-kLambertRecoil_NpW * h.power_W) * h.normalLit;
        term(sIndex, PartialTerm::Kind::Thermal, dAlpha);
        term(dIndex, PartialTerm::Kind::Thermal, dAlpha);
      }
      return;
    }
    case ThermalModel::Kind::TwoSided: {  // R = kL W (alpha - eta) (2 s - 1) n, s = eps_lit / (eps_lit + eps_other)
      const double epsLit = materials[m].infrared.emissivity.value_or(0.0);
      const double epsOther = materials[static_cast<std::size_t>(h.otherMaterial)].infrared.emissivity.value_or(0.0);
      const double sum = epsLit + epsOther;
      if (!(sum > 0.0)) return;  // refused by the loader
      const double share = epsLit / sum, q = alpha - h.thermal->electricalEfficiency;
      const Vec3 perWatt = (kLambertRecoil_NpW * q * (2.0 * share - 1.0)) * h.normalLit;
      for (std::uint32_t k = 0; k < h.count; ++k) term(h.dW[k].param, PartialTerm::Kind::Thermal, h.dW[k].dW * perWatt);
      if (h.power_W == 0.0) return;
      const Vec3 dQ = (-kLambertRecoil_NpW * h.power_W * (2.0 * share - 1.0)) * h.normalLit;  // d/d alpha = -d/d rho, -d/d eta
      term(sIndex, PartialTerm::Kind::Thermal, dQ);
      term(dIndex, PartialTerm::Kind::Thermal, dQ);
      term(static_cast<std::uint32_t>(index.efficiency[h.component]), PartialTerm::Kind::Thermal, dQ);
      // d(2 s - 1)/d eps_lit = 2 eps_other / sum^2, d/d eps_other = -2 eps_lit / sum^2 (the same
      // material on both sides: the two cancel).
      const Vec3 dShare = (kLambertRecoil_NpW * h.power_W * q * 2.0 / (sum * sum)) * h.normalLit;
      term(static_cast<std::uint32_t>(index.emissivity[m]), PartialTerm::Kind::Thermal, epsOther * dShare);
      term(static_cast<std::uint32_t>(index.emissivity[static_cast<std::size_t>(h.otherMaterial)]), PartialTerm::Kind::Thermal,
           -epsLit * dShare);
      return;
    }
    case ThermalModel::Kind::Isothermal: {  // pooled P = W alpha
      const auto pooled = [&](std::uint32_t param, double dP) { sink.partial(PartialTerm{param, PartialTerm::Kind::Pooled, h.component, Vec3::Zero(), Vec3::Zero(), dP}); };
      for (std::uint32_t k = 0; k < h.count; ++k) pooled(h.dW[k].param, h.dW[k].dW * alpha);
      if (h.power_W != 0.0) {
        pooled(sIndex, -h.power_W);
        pooled(dIndex, -h.power_W);
      }
      return;
    }
  }
}

/// A path's power derivative after a specular reflection off the hit's side: d(W rho_s) =
/// rho_s dW + W e_s. `dW` has room for the path's reflections (the bounce limit); returns the new count.
inline std::uint32_t reflectPowerPartials(PowerPartial* dW, std::uint32_t count, double power_W, double rhoS, std::uint32_t specularParam) {
  bool found = false;
  for (std::uint32_t k = 0; k < count; ++k) {
    dW[k].dW *= rhoS;
    if (dW[k].param == specularParam) dW[k].dW += power_W, found = true;
  }
  if (!found && power_W != 0.0) dW[count++] = {specularParam, power_W};
  return count;
}

}  // namespace pixsrp::detail
