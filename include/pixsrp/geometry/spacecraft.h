#pragma once
#include <optional>
#include <string>
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/trace/optics.h"
#include "pixsrp/geometry/shape.h"
#include "pixsrp/geometry/thermal.h"

namespace pixsrp {

struct Material {
  std::string name;
  Optics optics;
  Infrared infrared;
  int sourceLine = 0;  // line of the material in the spacecraft file
};

/// One named surface of the spacecraft, in the body frame at articulation angle 0.
struct Component {
  std::string name;        // given, or kind#position (1-based) when unnamed
  std::string kind;        // "box", "polygon", "disc", "mesh", ...
  Shape shape;
  int frontMaterial = -1;  // index into Spacecraft::materials
  int backMaterial = -1;
  int articulation = -1;   // index into Spacecraft::articulations, -1 = fixed to the body
  int sourceLine = 0;      // line of the component in the spacecraft file
  int tessellation = 0;    // segments of a curved primitive turned into triangles, 0 = native
  ThermalModel thermal;    // how it re-radiates what it absorbs (docs/thermal.md)
  /// Of a triangle mesh: adjacent triangles of one material whose normals differ by more than 0
  /// and at most this are one smooth surface (docs/geometry.md): its normal is interpolated over
  /// the triangles, and refinement follows the force across it instead of marking each crease.
  /// 0 = every crease is sharp (flat facets).
  double smoothAngle_deg = kDefaultSmoothAngle_deg;

  /// Material of the side of primitive `prim` that is lit (front when `front`).
  int materialOf(std::size_t prim, bool front) const {
    if (const auto* mesh = std::get_if<TriangleMesh>(&shape)) {
      const auto& perTri = front ? mesh->frontMaterialOfTriangle : mesh->backMaterialOfTriangle;
      if (!perTri.empty()) return perTri[prim];
    }
    return front ? frontMaterial : backMaterial;
  }
};

/// How an articulated group is set for a Sun direction.
struct Articulation {
  enum class Mode { SunTracking, Fixed };
  std::string name;
  std::vector<int> components;
  Vec3 axis = Vec3::UnitY();   // unit
  Vec3 pivot_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitX(); // unit, perpendicular to axis: the group's front normal at angle 0
  Mode mode = Mode::SunTracking;
  double fixedAngle_rad = 0.0;
};

struct Spacecraft {
  std::string name;
  std::string sourceFile;   // the spacecraft file it was read from
  double mass_kg = 0.0;
  Vec3 centerOfMass_m = Vec3::Zero();
  std::vector<Material> materials;
  std::vector<Component> components;
  std::vector<Articulation> articulations;
  std::vector<Emitter> emitters;

  /// Whether any component re-radiates (a thermal model other than none).
  bool hasThermal() const;
  /// Whether the force has parts besides reflection: thermal re-radiation or emitters.
  bool hasParts() const { return hasThermal() || !emitters.empty(); }

  /// Bounds of every surface at articulation angle 0.
  Bounds3 bounds() const;
};

/// Throws InputError, naming the spacecraft file, the material and its line, unless every material
/// has an emissivity: infrared (thermal rays, the infrared response) can strike any side; `why`
/// ends the message.
void requireInfrared(const Spacecraft& craft,
                     const std::string& why = "thermal rays are absorbed with the emissivity of the side they strike");

}  // namespace pixsrp
