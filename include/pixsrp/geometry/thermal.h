#pragma once
// What the spacecraft radiates as heat and as power of its own (see docs/thermal.md): a
// component's thermal model, a material's infrared properties, and the emitters.
#include <optional>
#include <string>

#include "pixsrp/vec.h"

namespace pixsrp {

/// How a component gives back, as heat, the sunlight it absorbs. Re-emission is instantaneous
/// (no transient temperatures) and Lambertian: power Q leaving a side of outward normal n pushes
/// the spacecraft with -(2/3) (Q / c) n.
struct ThermalModel {
  enum class Kind {
    None,        // the absorbed power stays (the force of Ziebart 2004 Eqs. 5-6 alone)
    Insulated,   // each side re-emits at once what it absorbs, from itself (MLI blankets)
    TwoSided,    // a thin plate in equilibrium: absorbed less eta x incident leaves both sides, shared as their emissivities
    Isothermal,  // one temperature: all it absorbs leaves all its surfaces, shared as emissivity x area
  };
  Kind kind = Kind::None;
  double electricalEfficiency = 0.0;  // TwoSided: eta, the fraction of the incident power taken away as electricity

  bool on() const { return kind != Kind::None; }
};

/// The name of a thermal model as the spacecraft file spells it.
inline const char* thermalName(ThermalModel::Kind kind) {
  switch (kind) {
    case ThermalModel::Kind::None: return "none";
    case ThermalModel::Kind::Insulated: return "insulated";
    case ThermalModel::Kind::TwoSided: return "two_sided";
    case ThermalModel::Kind::Isothermal: return "isothermal";
  }
  return "none";
}

/// The infrared side of a material (gray body: IR absorptance = emissivity).
struct Infrared {
  std::optional<double> emissivity;  // epsilon of that side; unset where the file gives none
  double specular = 0.0;             // ir_specular: specular IR reflectance; IR diffuse = 1 - epsilon - specular
};

/// Power the spacecraft radiates itself.
struct Emitter {
  enum class Kind {
    Beam,        // along `direction`: recoil -(P / c) u
    Lambertian,  // from the front surfaces of `component`, in proportion to area
  };
  std::string name;
  Kind kind = Kind::Beam;
  double power_W = 0.0;
  Vec3 direction = Vec3::UnitZ();    // Beam: unit, the way the power leaves (body frame, articulation angle 0)
  std::optional<Vec3> position_m;    // Beam: where it leaves, for its torque about the centre of mass
  int articulation = -1;             // Beam: the group it turns with, -1 = fixed to the body
  int component = -1;                // Lambertian: index into Spacecraft::components
  int sourceLine = 0;
};

}  // namespace pixsrp
