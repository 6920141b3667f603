#pragma once
#include <string>
#include <vector>

#include "pixsrp/spacecraft.h"

namespace pixsrp {

struct ModelWarning {
  std::string component;  // the component it concerns (first of a pair)
  std::string message;
};

struct ComponentSummary {
  std::string name;
  std::string kind;
  std::size_t primitives = 0;  // triangles, or 1 for an analytic surface
  double area_m2 = 0.0;
  std::string articulation;    // empty when fixed to the body
};

struct MaterialArea {
  std::string name;
  double front_m2 = 0.0;  // area whose front side has this material
  double back_m2 = 0.0;
};

/// What `pixsrp check` prints: the model's summary and the warnings a user needs.
struct ModelSummary {
  std::string name;
  double mass_kg = 0.0;
  Vec3 centerOfMass_m = Vec3::Zero();
  Bounds3 bounds;
  std::size_t triangles = 0;
  double area_m2 = 0.0;
  std::vector<ComponentSummary> components;
  std::vector<MaterialArea> materials;
  std::vector<ModelWarning> warnings;
};

/// Summary and geometry warnings: open, non-manifold or inconsistently wound meshes, zero-area
/// faces, and components with faces that overlap in the same plane.
ModelSummary checkSpacecraft(const Spacecraft& craft);

}  // namespace pixsrp
