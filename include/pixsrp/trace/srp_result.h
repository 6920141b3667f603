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
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();  // about the centre of mass
  std::uint64_t hits = 0;         // all bounce levels
  double incidentPower_W = 0.0;   // light arriving on it, every bounce level
  double absorbedPower_W = 0.0;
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
  // Power ledger: incident = absorbed + escaped + untraced, to rounding.
  double incidentPower_W = 0.0;           // primary hits x pixel power
  double absorbedPower_W = 0.0;           // at every hit
  double escapedPower_W = 0.0;            // reflected rays traced until they left the spacecraft
  double untracedPower_W = 0.0;           // reflected light not traced further: at the bounce limit,
                                          // and diffuse light when diffuse rays are off
  double seconds = 0.0;                   // tracing time
  double pitch_m = 0.0;
  int bounces = 0;
};

}  // namespace pixsrp
