#pragma once
#include <string>
#include <vector>

#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp {

/// One finding of the model check. An error makes the model unfit to trace (the tracing commands
/// refuse it); a warning is for the user to judge (`--strict` makes it an error).
struct ModelWarning {
  enum class Severity { Warning, Error };
  std::string component;  // the component it concerns (first of a pair)
  std::string message;
  Severity severity = Severity::Warning;
  int line = 0;  // of the component in the spacecraft file, 0 when unknown
};

struct ComponentSummary {
  std::string name;
  std::string kind;
  std::size_t primitives = 0;  // triangles, or 1 for an analytic surface
  double area_m2 = 0.0;
  std::string articulation;    // empty when fixed to the body
  std::string thermal;         // its thermal model (none, insulated, two_sided eta=..., isothermal)
  std::string emissivity;      // the front and back emissivities it will use, "-" where a side has none
};

struct EmitterSummary {
  std::string name;
  std::string kind;   // "beam" or "lambertian"
  double power_W = 0.0;
  std::string where;  // the beam's direction, or the radiator's component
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
  std::vector<EmitterSummary> emitters;
  bool thermal = false;  // some component re-radiates
  std::vector<ModelWarning> warnings;
};

struct CheckOptions {
  bool strict = false;    // every warning is an error
  /// Also the checks that cost an AABB-tree pass over the faces: self-intersections of a mesh and
  /// faces of two components that cross. The tracing commands run the rest (the fast checks).
  bool thorough = true;
};

/// Summary, errors and warnings (Polygon_mesh_processing on every triangle mesh, welded first):
/// - errors: a closed mesh oriented inward (its front material would face inside);
/// - warnings: open meshes (fine for a sheet), non-manifold or inconsistently wound meshes,
///   degenerate (zero-area) and duplicated faces, self-intersecting meshes, components whose faces
///   cross, components with faces that coincide (overlap in the same plane, facing the same way),
///   a centre of mass outside the bounds, a component with a thermal model whose side has no
///   emissivity (the infrared of --thermal-rays has none to be absorbed with there).
/// Non-planar and self-crossing polygons are rejected when the file is read (spacecraft_loader).
ModelSummary checkSpacecraft(const Spacecraft& craft, const CheckOptions& options = {});

/// How many findings are errors.
std::size_t errorCount(const ModelSummary& summary);

/// The fast checks before tracing: throws InputError (the model file, the component's line) for
/// the first error, saying how many there are.
void requireTraceable(const Spacecraft& craft, bool strict = false);

}  // namespace pixsrp
