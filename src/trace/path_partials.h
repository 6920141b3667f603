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
/// force and torque of the reflection and of the thermal part, and the power pooled in an
/// isothermal component (its emission is summed over its surfaces afterwards).
struct PartialTerm {
  std::uint32_t param;
  std::uint32_t component;
  Vec3 reflectionForce_N, reflectionTorque_Nm;
  Vec3 thermalForce_N, thermalTorque_Nm;  // set when `thermal`
  double pooled_W;                        // isothermal components
  bool thermal;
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

/// Books every derivative term of one hit into `sink` (sink.partial(term)), one term per
/// parameter. Every force here is a combination of the ray's direction d and the lit normal n:
///   reflection (Ziebart Eqs. 5-6): F = W g, g = [(1 - rho_s) d - (2 rho_s cos + (2/3) rho_d) n] / c,
///     dF/d rho_s = (W / c)(-d - 2 cos n), dF/d rho_d = -(2/3)(W / c) n;
///   thermal (reemission.h), alpha = 1 - rho_s - rho_d, kL = -(2/3) / c:
///     insulated  R = kL W alpha n: dR/d rho_s = dR/d rho_d = -kL W n;
///     two_sided  R = kL W (alpha - eta)(2 s - 1) n, s = eps_lit / (eps_lit + eps_other):
///                dR/d rho = dR/d eta = -kL W (2 s - 1) n, d(2 s - 1)/d eps_lit = 2 eps_other / sum^2,
///                d(2 s - 1)/d eps_other = -2 eps_lit / sum^2;
///     isothermal the pooled power P = W alpha: dP/d rho_s = dP/d rho_d = -W;
/// and through W, dF = dW (F / W) for each entry of the path's dW.
template <class Sink>
void bookHitPartials(const HitForPartials& h, const ParameterIndex& index, const std::vector<Material>& materials, Sink& sink) {
  const double cosTheta = -h.dir.dot(h.normalLit);
  const double rhoS = h.optics->specular(), rhoD = h.optics->diffuse(), alpha = h.optics->absorbed();
  const double perC = 1.0 / kSpeedOfLight_mps, W = h.power_W;
  const auto m = static_cast<std::size_t>(h.material);
  const auto sIndex = static_cast<std::uint32_t>(index.specular[m]), dIndex = static_cast<std::uint32_t>(index.diffuse[m]);
  const ThermalModel::Kind kind = h.thermal->kind;
  const bool thermal = kind == ThermalModel::Kind::Insulated || kind == ThermalModel::Kind::TwoSided;
  // Per watt arriving: the reflection's force, the thermal recoil (along n), the power pooled.
  const Vec3 g = perC * ((1.0 - rhoS) * h.dir - (2.0 * rhoS * cosTheta + (2.0 / 3.0) * rhoD) * h.normalLit);
  double recoilPerWatt = 0.0, pooledPerWatt = kind == ThermalModel::Kind::Isothermal ? alpha : 0.0;
  double twoSidedShare = 0.0, epsLit = 0.0, epsOther = 0.0, sum = 0.0;
  if (kind == ThermalModel::Kind::Insulated) recoilPerWatt = kLambertRecoil_NpW * alpha;
  if (kind == ThermalModel::Kind::TwoSided) {
    epsLit = materials[m].infrared.emissivity.value_or(0.0);
    epsOther = materials[static_cast<std::size_t>(h.otherMaterial)].infrared.emissivity.value_or(0.0);
    sum = epsLit + epsOther;
    twoSidedShare = sum > 0.0 ? 2.0 * epsLit / sum - 1.0 : 0.0;  // sum 0 is refused by the loader
    recoilPerWatt = kLambertRecoil_NpW * (alpha - h.thermal->electricalEfficiency) * twoSidedShare;
  }
  const auto emit = [&](std::uint32_t param, const Vec3& reflection_N, double recoil_N, double pooled_W) {
    PartialTerm t{param, h.component, reflection_N, h.arm.cross(reflection_N), Vec3::Zero(), Vec3::Zero(), pooled_W, thermal};
    if (thermal) {
      t.thermalForce_N = recoil_N * h.normalLit;
      t.thermalTorque_Nm = h.arm.cross(t.thermalForce_N);
    }
    sink.partial(t);
  };
  // The hit's own parameters' terms (zero when no power arrives); the path's specular
  // reflectances after, the lit side's own specular merged into its term.
  double sRecoil = 0.0, sPooled = 0.0;
  Vec3 sReflection = Vec3::Zero();
  if (W != 0.0) {
    sReflection = (W * perC) * (-h.dir - 2.0 * cosTheta * h.normalLit);
    const double dRecoil = kind == ThermalModel::Kind::Insulated  ? -kLambertRecoil_NpW * W
                           : kind == ThermalModel::Kind::TwoSided ? -kLambertRecoil_NpW * W * twoSidedShare
                                                                  : 0.0;
    sRecoil = dRecoil, sPooled = -W * (kind == ThermalModel::Kind::Isothermal ? 1.0 : 0.0);
    emit(dIndex, (-(2.0 / 3.0) * W * perC) * h.normalLit, dRecoil, sPooled);
    if (kind == ThermalModel::Kind::TwoSided) {
      emit(static_cast<std::uint32_t>(index.efficiency[h.component]), Vec3::Zero(), dRecoil, 0.0);
      if (sum > 0.0) {
        const double dShare = kLambertRecoil_NpW * W * (alpha - h.thermal->electricalEfficiency) * 2.0 / (sum * sum);
        // (A side without emissivity, in a model built in code past the loader, has no parameter.)
        const int lit = index.emissivity[m], other = index.emissivity[static_cast<std::size_t>(h.otherMaterial)];
        if (lit != other) {  // the same material on both sides: the two cancel
          if (lit >= 0) emit(static_cast<std::uint32_t>(lit), Vec3::Zero(), epsOther * dShare, 0.0);
          if (other >= 0) emit(static_cast<std::uint32_t>(other), Vec3::Zero(), -epsLit * dShare, 0.0);
        }
      }
    }
  }
  for (std::uint32_t k = 0; k < h.count; ++k) {
    const double dW = h.dW[k].dW;
    if (h.dW[k].param == sIndex && W != 0.0) {
      sReflection += dW * g, sRecoil += dW * recoilPerWatt, sPooled += dW * pooledPerWatt;
      continue;
    }
    emit(h.dW[k].param, dW * g, dW * recoilPerWatt, dW * pooledPerWatt);
  }
  if (W != 0.0) emit(sIndex, sReflection, sRecoil, sPooled);
}

/// A path's power derivative after a specular reflection off the hit's side: d(W rho_s) =
/// rho_s dW + W e_s. `dW` has room for one entry per hit of the path (bounces + 1); returns the new count.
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
