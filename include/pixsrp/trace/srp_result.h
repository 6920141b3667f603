#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp {

/// One ray-surface hit, for the point cloud of docs/tables.md.
struct HitRecord {
  Vec3 point_B;
  Vec3 normal_B;      // normal of the lit side
  Vec3 force_N;       // force of this hit on the spacecraft
  int bounce = 0;     // 0 = primary, 1 = secondary, ...
  int component = 0;  // index into Spacecraft::components
};

struct ComponentResult {
  std::string name;
  Vec3 force_N = Vec3::Zero();    // everything on it: reflection, thermal, a radiator's emission
  Vec3 torque_Nm = Vec3::Zero();  // about the centre of mass
  Vec3 thermalForce_N = Vec3::Zero();  // of which thermal re-radiation
  Vec3 thermalTorque_Nm = Vec3::Zero();
  std::uint64_t hits = 0;         // all bounce levels
  double incidentPower_W = 0.0;   // light arriving on it, every bounce level
  double absorbedPower_W = 0.0;
};

/// One part of the force: the momentum of one kind of photons.
struct ForcePart {
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();  // about the centre of mass
};

/// The force split by where its photons come from (docs/thermal.md); the parts sum to the total.
struct ForceParts {
  ForcePart reflection;  // sunlight reflected and absorbed (Ziebart 2004 Eqs. 5-6)
  ForcePart thermal;     // heat re-radiated by the components' thermal models
  ForcePart emitters;    // power the spacecraft radiates itself
};

/// The derivatives of a result with respect to one optical parameter (docs/partials.md).
struct ParameterPartials {
  std::string parameter;  // "MATERIAL.PARAM" (opticalParameters)
  Vec3 force_N = Vec3::Zero();
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
  ForceParts parts;  // of each part; they sum to the totals' derivatives
};

/// SRP on the spacecraft for one Sun direction, at the irradiance of the settings (1 AU by default).
struct SrpResult {
  Vec3 sun_B = Vec3::Zero();              // unit vector to the Sun in B
  Vec3 force_N = Vec3::Zero();
  Vec3 accel_mps2 = Vec3::Zero();         // force / mass
  Vec3 torque_Nm = Vec3::Zero();          // about the centre of mass
  double interceptedArea_m2 = 0.0;        // primary hits x pixel area
  std::uint64_t pixels = 0;               // pixels of the array at the pitch
  std::uint64_t primaryRays = 0;          // primary rays cast: the pixels of blocks that can hit
                                          // anything (uniform), or the samples and refined pixels
  std::uint64_t samples = 0;              // of the primary rays, adaptive samples (the rest: pixels)
  bool adaptive = false;                  // traced with adaptive refinement
  std::uint64_t rays = 0;                 // every ray cast, primaries and reflections
  std::vector<std::uint64_t> hitsPerBounce;  // [0] primary hits, [1] secondary, ...
  std::vector<ComponentResult> components;
  std::vector<HitRecord> hits;            // only when asked for
  ForceParts parts;                       // reflection + thermal + emitters = force_N, torque_Nm
  /// With TraceSettings::infraredResponse: the force and torque of infrared light of the flux's
  /// irradiance from the same direction (its momentum and the recoil of the heat it leaves); not
  /// in force_N. Its hits are not in the counts, the components or the power ledger.
  ForcePart infrared;
  bool thermal = false;                   // the model re-radiates (some thermal model is on)
  bool emitters = false;                  // the model has emitters
  // Power ledger: incident + emitted = absorbed + escaped + untraced, to rounding.
  double incidentPower_W = 0.0;           // primary hits x pixel power
  double emittedPower_W = 0.0;            // heat re-emitted and the emitters' power
  double absorbedPower_W = 0.0;           // at every hit, sunlight and infrared
  double escapedPower_W = 0.0;            // reflected rays traced until they left the spacecraft
  double untracedPower_W = 0.0;           // reflected light not traced further: at the bounce limit,
                                          // and diffuse light when diffuse rays are off; emitted
                                          // power not traced as rays
  /// With TraceSettings::partials: d/dp of everything above, one entry per parameter of
  /// opticalParameters(spacecraft), in that order.
  std::vector<ParameterPartials> partials;
  double seconds = 0.0;                   // tracing time
  double pitch_m = 0.0;
  int bounces = 0;
};

}  // namespace pixsrp
