#include "trace/emitted_parts.h"

#include "pixsrp/constants.h"

namespace pixsrp::detail {

SurfaceEmitters::SurfaceEmitters(const Spacecraft& craft) : craft_(craft) {
  isothermal_.resize(craft.components.size());
  front_.resize(craft.components.size());
  for (std::size_t c = 0; c < craft.components.size(); ++c)
    if (craft.components[c].thermal.kind == ThermalModel::Kind::Isothermal) isothermal_[c] = isothermalSides(craft.components[c], craft.materials);
  for (const Emitter& e : craft.emitters)
    if (e.kind == Emitter::Kind::Lambertian) front_[static_cast<std::size_t>(e.component)] = frontSides(craft.components[static_cast<std::size_t>(e.component)]);
}

void SurfaceEmitters::add(const Accumulator& total, const std::vector<Rigid3>& bodyFromComponent, const std::vector<Rigid3>& bodyFromGroup,
                          SrpResult& r) const {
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
    r.untracedPower_W += e.power_W;
  }
}

}  // namespace pixsrp::detail
