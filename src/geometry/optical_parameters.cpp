#include "pixsrp/geometry/optical_parameters.h"

#include <set>

namespace pixsrp {

const char* parameterSuffix(OpticalParameter::Kind kind) {
  switch (kind) {
    case OpticalParameter::Kind::Specular: return "specular";
    case OpticalParameter::Kind::Diffuse: return "diffuse";
    case OpticalParameter::Kind::Emissivity: return "emissivity";
    case OpticalParameter::Kind::ElectricalEfficiency: return "electrical_efficiency";
  }
  return "specular";
}

std::vector<OpticalParameter> opticalParameters(const Spacecraft& craft) {
  // Emissivity is a parameter where a thermal model shares heat by it: both sides of a two_sided
  // plate, every side of an isothermal component.
  std::set<int> radiating;
  for (const Component& c : craft.components) {
    if (c.thermal.kind != ThermalModel::Kind::TwoSided && c.thermal.kind != ThermalModel::Kind::Isothermal) continue;
    for (std::size_t p = 0; p < primitiveCount(c.shape); ++p) radiating.insert({c.materialOf(p, true), c.materialOf(p, false)});
  }
  std::vector<OpticalParameter> out;
  const auto add = [&](OpticalParameter::Kind kind, int owner, const std::string& ownerName, double value) {
    out.push_back({kind, owner, ownerName + "." + parameterSuffix(kind), value});
  };
  for (std::size_t m = 0; m < craft.materials.size(); ++m) {
    const Material& mat = craft.materials[m];
    const int i = static_cast<int>(m);
    add(OpticalParameter::Kind::Specular, i, mat.name, mat.optics.specular());
    add(OpticalParameter::Kind::Diffuse, i, mat.name, mat.optics.diffuse());
    if (radiating.count(i) && mat.infrared.emissivity) add(OpticalParameter::Kind::Emissivity, i, mat.name, *mat.infrared.emissivity);
  }
  for (std::size_t c = 0; c < craft.components.size(); ++c) {
    const Component& comp = craft.components[c];
    if (comp.thermal.kind == ThermalModel::Kind::TwoSided)
      add(OpticalParameter::Kind::ElectricalEfficiency, static_cast<int>(c), comp.name, comp.thermal.electricalEfficiency);
  }
  return out;
}

ParameterIndex::ParameterIndex(const std::vector<OpticalParameter>& parameters, std::size_t materials, std::size_t components)
    : specular(materials, -1), diffuse(materials, -1), emissivity(materials, -1), efficiency(components, -1), count(parameters.size()) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const OpticalParameter& p = parameters[i];
    const auto owner = static_cast<std::size_t>(p.owner);
    switch (p.kind) {
      case OpticalParameter::Kind::Specular: specular[owner] = static_cast<int>(i); break;
      case OpticalParameter::Kind::Diffuse: diffuse[owner] = static_cast<int>(i); break;
      case OpticalParameter::Kind::Emissivity: emissivity[owner] = static_cast<int>(i); break;
      case OpticalParameter::Kind::ElectricalEfficiency: efficiency[owner] = static_cast<int>(i); break;
    }
  }
}

Spacecraft withParameter(Spacecraft craft, const OpticalParameter& parameter, double value) {
  const auto owner = static_cast<std::size_t>(parameter.owner);
  switch (parameter.kind) {
    case OpticalParameter::Kind::Specular: {
      Optics& o = craft.materials[owner].optics;
      o = Optics::fromSpecularDiffuse(value, o.diffuse());
      break;
    }
    case OpticalParameter::Kind::Diffuse: {
      Optics& o = craft.materials[owner].optics;
      o = Optics::fromSpecularDiffuse(o.specular(), value);
      break;
    }
    case OpticalParameter::Kind::Emissivity: craft.materials[owner].infrared.emissivity = value; break;
    case OpticalParameter::Kind::ElectricalEfficiency: craft.components[owner].thermal.electricalEfficiency = value; break;
  }
  return craft;
}

}  // namespace pixsrp
