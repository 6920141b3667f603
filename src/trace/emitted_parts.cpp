#include "trace/emitted_parts.h"

#include <cmath>
#include <map>

#include "pixsrp/constants.h"
#include "trace/random.h"

namespace pixsrp::detail {

SurfaceEmitters::SurfaceEmitters(const Spacecraft& craft) : craft_(craft) {
  const std::size_t n = craft.components.size();
  isothermal_.resize(n);
  front_.resize(n);
  isothermalSampler_.resize(n);
  isothermalByMaterial_.resize(n);
  frontSampler_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    if (craft.components[c].thermal.kind != ThermalModel::Kind::Isothermal) continue;
    int closed = 0;  // the pieces once: a mesh's closedness is a CGAL pass
    std::vector<SurfacePiece> pieces = surfacePieces(craft.components[c], closed);
    const auto sides = isothermalSideList(pieces, closed, craft.materials);
    isothermal_[c] = momentsOf(pieces, sides);
    std::map<int, std::vector<EmittingSide>> byMaterial;
    for (const EmittingSide& s : sides) {
      const SurfacePiece& p = pieces[s.piece];
      byMaterial[s.side > 0.0 ? p.frontMaterial : p.backMaterial].push_back({s.piece, s.side, 1.0});
    }
    for (const auto& [m, list] : byMaterial) isothermalByMaterial_[c].emplace_back(m, momentsOf(pieces, list));
    isothermalSampler_[c] = SurfaceSampler(craft.components[c], std::move(pieces), sides);
  }
  for (const Emitter& e : craft.emitters) {
    if (e.kind != Emitter::Kind::Lambertian) continue;
    const auto c = static_cast<std::size_t>(e.component);
    int closed = 0;
    std::vector<SurfacePiece> pieces = surfacePieces(craft.components[c], closed);
    const auto sides = frontSideList(pieces);
    front_[c] = momentsOf(pieces, sides);
    frontSampler_[c] = SurfaceSampler(craft.components[c], std::move(pieces), sides);
  }
}

std::vector<PathTracer::EmissionRay> SurfaceEmitters::emissionRays(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent,
                                                                   const std::vector<Rigid3>& bodyFromGroup, int thermalRays,
                                                                   double pitch_m, std::uint64_t seed, double launchOffset_m) const {
  std::vector<PathTracer::EmissionRay> rays;
  // One stream per emitting surface, apart from the pixels' (a different seed per source).
  const auto spread = [&](const SurfaceSampler& sampler, const Rigid3& pose, double power_W, std::uint64_t stream, bool emitter) {
    if (!(power_W > 0.0) || sampler.empty()) return;
    const double count = std::ceil(static_cast<double>(thermalRays) * sampler.area_m2() / (pitch_m * pitch_m));
    const auto n = static_cast<std::uint64_t>(count);
    for (std::uint64_t i = 0; i < n; ++i) {
      PixelRng rng(seed ^ (0xE1F3A5C7B9D2E4F6ull * (stream + 1)), i);
      const double u1 = rng.uniform(), u2 = rng.uniform();
      const SideSample s = sampler.sample(u1, u2);
      const Vec3 normal_B = pose.linear() * s.normal;
      rays.push_back({pose * s.point_m + launchOffset_m * normal_B, normal_B, power_W * s.weight / count, rng.next(), false, emitter});
    }
  };
  for (std::size_t c = 0; c < craft_.components.size(); ++c)
    if (craft_.components[c].thermal.kind == ThermalModel::Kind::Isothermal)
      spread(isothermalSampler_[c], bodyFromComponent[c], total.components[c].pooled_W, c, false);
  for (std::size_t k = 0; k < craft_.emitters.size(); ++k) {
    const Emitter& e = craft_.emitters[k];
    const std::uint64_t stream = craft_.components.size() + k;
    if (e.kind == Emitter::Kind::Lambertian) {
      const auto c = static_cast<std::size_t>(e.component);
      spread(frontSampler_[c], bodyFromComponent[c], e.power_W, stream, true);
    } else if (e.position_m && e.power_W > 0.0) {
      const Rigid3 pose = e.articulation >= 0 ? bodyFromGroup[static_cast<std::size_t>(e.articulation)] : Rigid3::Identity();
      const Vec3 u_B = pose.linear() * e.direction;
      rays.push_back({pose * *e.position_m + launchOffset_m * u_B, u_B, e.power_W, stream, true, true});
    }
  }
  return rays;
}

void SurfaceEmitters::addPartials(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, const ParameterIndex& index,
                                  std::vector<ParameterPartials>& partials) const {
  const Vec3& cm = craft_.centerOfMass_m;
  const std::size_t n = partials.size();
  Vec3 f, t;
  for (std::size_t c = 0; c < craft_.components.size(); ++c) {
    if (craft_.components[c].thermal.kind != ThermalModel::Kind::Isothermal) continue;
    // F = P R(V) / A, V = sum_m eps_m V_m, A = sum_m eps_m A_m: linear in the pooled power P, and
    // dF/d eps_m = P R(V_m) / A - F A_m / A (the torque likewise).
    for (std::size_t i = 0; i < n; ++i) {
      isothermal_[c].recoil(total.pooledPartials_W[c * n + i], bodyFromComponent[c], cm, f, t);
      partials[i].parts.thermal.force_N += f;
      partials[i].parts.thermal.torque_Nm += t;
    }
    const double pooled_W = total.components[c].pooled_W, area_m2 = isothermal_[c].area_m2;
    if (pooled_W == 0.0 || !(area_m2 > 0.0)) continue;
    Vec3 force_N, torque_Nm;
    isothermal_[c].recoil(pooled_W, bodyFromComponent[c], cm, force_N, torque_Nm);
    for (const auto& [m, own] : isothermalByMaterial_[c]) {
      const int param = index.emissivity[static_cast<std::size_t>(m)];
      if (param < 0) continue;
      EmissionMoments shared = own;
      shared.area_m2 = area_m2;  // its moments over all of the component's weighted area
      shared.recoil(pooled_W, bodyFromComponent[c], cm, f, t);
      const double areaShare = own.area_m2 / area_m2;
      partials[static_cast<std::size_t>(param)].parts.thermal.force_N += f - areaShare * force_N;
      partials[static_cast<std::size_t>(param)].parts.thermal.torque_Nm += t - areaShare * torque_Nm;
    }
  }
}

void SurfaceEmitters::addInfraredPooled(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, ForcePart& infrared) const {
  Vec3 f, t;
  for (std::size_t c = 0; c < craft_.components.size(); ++c) {
    if (craft_.components[c].thermal.kind != ThermalModel::Kind::Isothermal) continue;
    isothermal_[c].recoil(total.components[c].infraredPooled_W, bodyFromComponent[c], craft_.centerOfMass_m, f, t);
    infrared.force_N += f;
    infrared.torque_Nm += t;
  }
}

void SurfaceEmitters::add(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, const std::vector<Rigid3>& bodyFromGroup,
                          bool traced, SrpResult& r) const {
  const Vec3& cm = craft_.centerOfMass_m;
  Vec3 f, t;
  for (std::size_t c = 0; c < craft_.components.size(); ++c) {
    if (craft_.components[c].thermal.kind != ThermalModel::Kind::Isothermal) continue;
    const double pooled_W = total.components[c].pooled_W;
    isothermal_[c].recoil(pooled_W, bodyFromComponent[c], cm, f, t);
    r.parts.thermal.force_N += f;
    r.parts.thermal.torque_Nm += t;
    r.components[c].thermalForce_N += f;
    r.components[c].thermalTorque_Nm += t;  // its power is in the ledger already: emitted, and untraced
  }
  for (const Emitter& e : craft_.emitters) {
    if (e.kind == Emitter::Kind::Beam) {
      const Rigid3 pose = e.articulation >= 0 ? bodyFromGroup[static_cast<std::size_t>(e.articulation)] : Rigid3::Identity();
      f = (-e.power_W / kSpeedOfLight_mps) * (pose.linear() * e.direction);
      t = e.position_m ? Vec3((pose * *e.position_m - cm).cross(f)) : Vec3::Zero();
    } else {
      const auto c = static_cast<std::size_t>(e.component);
      front_[c].recoil(e.power_W, bodyFromComponent[c], cm, f, t);
      r.components[c].force_N += f;
      r.components[c].torque_Nm += t;
    }
    r.parts.emitters.force_N += f;
    r.parts.emitters.torque_Nm += t;
    r.emittedPower_W += e.power_W;
    // Traced as rays when thermal rays are on, but for a beam with no point to leave from.
    if (!traced || (e.kind == Emitter::Kind::Beam && !e.position_m)) r.untracedPower_W += e.power_W;
  }
}

}  // namespace pixsrp::detail
