#pragma once
// The optical parameters of a model that estimation partials are taken with respect to
// (docs/partials.md): each material's specular and diffuse reflectance, each emissivity a thermal
// model uses, and each two_sided component's electrical efficiency.
#include <string>
#include <vector>

#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp {

struct OpticalParameter {
  enum class Kind { Specular, Diffuse, Emissivity, ElectricalEfficiency };
  Kind kind = Kind::Specular;
  int owner = 0;      // index into Spacecraft::materials, or ::components for ElectricalEfficiency
  std::string name;   // "MATERIAL.specular", "MATERIAL.diffuse", "MATERIAL.emissivity", "COMPONENT.electrical_efficiency"
  double value = 0.0; // its value in the model
};

/// The suffix of a parameter's name: "specular", "diffuse", "emissivity", "electrical_efficiency".
const char* parameterSuffix(OpticalParameter::Kind kind);

/// The model's parameters, in this order: for each material in file order its specular and
/// diffuse reflectance (rho_s, rho_d, whichever notation the file used; the other held fixed),
/// then its emissivity if a two_sided or isothermal component has it on a side; then the
/// electrical efficiency of each two_sided component, in file order.
std::vector<OpticalParameter> opticalParameters(const Spacecraft& craft);

/// Where each parameter is in that list, by what it belongs to (-1: not a parameter).
struct ParameterIndex {
  std::vector<int> specular, diffuse, emissivity;  // per material
  std::vector<int> efficiency;                     // per component
  std::size_t count = 0;

  explicit ParameterIndex(const std::vector<OpticalParameter>& parameters, std::size_t materials, std::size_t components);
};

/// The same model with one parameter set to `value` (a material's specular or diffuse changed
/// with the other held fixed): for finite differences and for fitting. Not range-checked.
Spacecraft withParameter(Spacecraft craft, const OpticalParameter& parameter, double value);

}  // namespace pixsrp
