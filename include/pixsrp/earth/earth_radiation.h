#pragma once
// Earth radiation pressure (docs/earth-radiation.md): the sunlight the Earth reflects and the
// infrared it emits, on the traced spacecraft. Each direction of the visible cap is traced as
// parallel light, both kinds on the same rays (TraceSettings::infraredResponse), and summed.
#include <cstdint>
#include <functional>
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/earth/cap_quadrature.h"
#include "pixsrp/earth/earth_model.h"
#include "pixsrp/earth/erp_response.h"
#include "pixsrp/trace/srp_model.h"

namespace pixsrp {

/// Where the spacecraft is: nadir-pointing, the Earth's centre along +Z_B.
struct ErpGeometry {
  double altitude_m = 0.0;             // above the spherical Earth (kEarthRadius_m)
  Vec3 sun_B = Vec3::UnitX();          // unit, to the Sun (the terminator; the arrays track it)
  Vec3 north_B = Vec3::Zero();         // unit, the Earth's north pole: the Knocke model's latitudes
  double solar_Wpm2 = kDefaultFlux_Wpm2;  // the Sun's irradiance at the Earth
};

/// The force, acceleration and torque of one kind of the Earth's light.
struct ErpPart {
  Vec3 force_N = Vec3::Zero();
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();  // about the centre of mass
};

struct ErpResult {
  ErpPart total;   // albedo + ir
  ErpPart albedo;  // reflected sunlight, traced in the materials' optics
  ErpPart ir;      // the Earth's infrared, traced in their infrared optics
  /// Each part includes the recoil of the heat it leaves where a thermal model says so; neither
  /// includes the spacecraft's own emitters (they are the same with or without the Earth).
  CapRule rule;
  std::size_t nodes = 0;          // cap directions traced (those that send light)
  double capHalfAngle_deg = 0.0;  // beta
  /// |F - F_rings| + |F - F_azimuths| of the total force, the rules embedded in the rule
  /// (CapNode): the error of those coarser rules, an upper estimate of the rule's own.
  double estimatedError_N = 0.0;
  double irradianceAlbedo_Wpm2 = 0.0;  // on a plate facing the nadir: sum L cos(alpha) dOmega
  double irradianceIr_Wpm2 = 0.0;
  std::uint64_t rays = 0;
  double seconds = 0.0;
};

/// Earth radiation pressure for one geometry: the cap's directions traced with `settings` (its
/// pitch, bounces, adaptive; its flux is ignored: the Earth's radiances set each direction's
/// irradiance) on `threads` threads (0 = every core), the articulations set for the Sun.
/// Direct sunlight is not included (that is SrpModel::compute). The result does not depend on
/// the thread count. Throws InputError for a material without emissivity, std::invalid_argument
/// for a geometry out of range or settings with diffuse rays, thermal rays or partials.
ErpResult computeEarthRadiation(const SrpModel& model, const ErpGeometry& geometry, const EarthModel& earth, const TraceSettings& settings,
                                const CapRule& rule = {}, int threads = 0);

/// The yaw-steered EPS table of a uniform Earth: one row per EPS angle 0, step, ..., 180 deg, the
/// Sun at (sin eps, 0, cos eps). `progress(done, total)` after each row.
std::vector<ErpResult> earthRadiationEpsTable(const SrpModel& model, double altitude_m, double step_deg, const EarthModel& earth,
                                              const TraceSettings& settings, const CapRule& rule = {}, int threads = 0,
                                              const std::function<void(std::size_t, std::size_t)>& progress = nullptr);

/// The response table pixsrp::eval's ErpLookup evaluates (erp_response.h): every direction of its
/// grid over the nadir cone of `minAltitude_m` traced once per array angle with `settings`
/// (unit irradiance, both kinds of light), on `threads` threads. The array angles are those of the
/// model's sun-tracking groups, which must share one axis and one normal (std::invalid_argument
/// otherwise); without any, one step. `rule` is the cap's rule the lookup will sum with.
ErpResponseTable buildErpResponse(const SrpModel& model, const TraceSettings& settings, double minAltitude_m, const ErpResponseGrid& grid,
                                  const CapRule& rule = {}, int threads = 0,
                                  const std::function<void(std::size_t, std::size_t)>& progress = nullptr);

}  // namespace pixsrp
