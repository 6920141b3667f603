#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pixsrp/earth/earth_radiation.h"
#include "pixsrp/sweep/sweep.h"

namespace pixsrp {

ErpResponseTable buildErpResponse(const SrpModel& model, const TraceSettings& settings, double minAltitude_m, const ErpResponseGrid& grid,
                                  const CapRule& rule, int threads, const std::function<void(std::size_t, std::size_t)>& progress) {
  checkCap(minAltitude_m, kEarthRadius_m, Vec3::UnitZ(), rule);
  if (grid.rings < 2 || grid.azimuths < 4 || grid.rings > 2000 || grid.azimuths > 2000 || !(grid.arrayStep_deg >= 0.1 && grid.arrayStep_deg <= 180.0) ||
      !(grid.edgeOnStep_deg >= 0.1 && grid.edgeOnStep_deg <= grid.arrayStep_deg))
    throw std::invalid_argument("the response grid needs 2 to 2000 rings, 4 to 2000 azimuths, an array step in [0.1, 180] deg and an edge-on step in [0.1, the array step]");
  const Spacecraft& craft = model.spacecraft();
  ErpResponseTable t;
  t.metadata = metadataFor(model, settings);
  t.minAltitude_m = minAltitude_m;
  t.alphaMax_deg = std::asin(kEarthRadius_m / (kEarthRadius_m + minAltitude_m)) * 180.0 / std::numbers::pi;
  t.grid = grid;
  t.rule = rule;
  const Articulation* tracking = nullptr;
  for (const Articulation& a : craft.articulations) {
    if (a.mode != Articulation::Mode::SunTracking) continue;
    if (tracking && ((a.axis - tracking->axis).norm() > 1e-12 || (a.normal - tracking->normal).norm() > 1e-12))
      throw std::invalid_argument("the response table has one array angle: the sun-tracking groups '" + tracking->name + "' and '" + a.name +
                                  "' turn about different axes or from different normals");
    tracking = &a;
  }
  if (tracking) {
    t.articulationAxis_B = tracking->axis;
    t.articulationNormal_B = tracking->normal;
    // Every arrayStep, and every edgeOnStep where some direction of the cone (within alphaMax of
    // the nadir, +Z) lies in the arrays' plane: |n(theta).Z| <= sin(alphaMax), with a margin of
    // two edge-on steps (the interpolation's stencil).
    const double deg = std::numbers::pi / 180.0;
    const Vec3 side = t.articulationAxis_B.cross(t.articulationNormal_B);
    const double reach = std::sin(std::min(90.0, t.alphaMax_deg + 2.0 * grid.edgeOnStep_deg) * deg);
    t.articulation_deg.clear();
    const int fine = static_cast<int>(std::ceil(360.0 / grid.edgeOnStep_deg - 1e-9));
    const int every = std::max(1, static_cast<int>(std::lround(grid.arrayStep_deg / (360.0 / fine))));
    for (int m = 0; m < fine; ++m) {
      const double theta = 360.0 * m / fine;
      const Vec3 n = std::cos(theta * deg) * t.articulationNormal_B + std::sin(theta * deg) * side;
      if (m % every == 0 || std::abs(n.z()) <= reach) t.articulation_deg.push_back(theta);
    }
  }
  // One trace per (array angle, direction); the nadir (ring 0) once per angle, copied to its azimuths.
  TraceSettings unit = settings;
  unit.flux_Wpm2 = 1.0;
  unit.infraredResponse = true;
  const double deg = std::numbers::pi / 180.0;
  std::vector<std::pair<Vec3, Vec3>> directions;
  const int angles = static_cast<int>(t.articulation_deg.size());
  for (const double theta_deg : t.articulation_deg) {
    const double theta = theta_deg * deg;
    const Vec3 arraySun = std::cos(theta) * t.articulationNormal_B + std::sin(theta) * t.articulationAxis_B.cross(t.articulationNormal_B);
    for (int i = 0; i < grid.rings; ++i)
      for (int j = 0; j < (i == 0 ? 1 : grid.azimuths); ++j) {
        const double alpha = t.alphaMax_deg * i / (grid.rings - 1) * deg, phi = 2.0 * std::numbers::pi * j / grid.azimuths;
        directions.emplace_back(Vec3(std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha)), arraySun);
      }
  }
  const std::vector<SrpResult> traced = model.computeAll(directions, unit, threads, progress);
  std::size_t next = 0;
  t.entries.reserve(static_cast<std::size_t>(angles * grid.rings * grid.azimuths));
  for (int k = 0; k < angles; ++k)
    for (int i = 0; i < grid.rings; ++i)
      for (int j = 0; j < grid.azimuths; ++j) {
        const SrpResult& r = traced[i == 0 ? next : next + static_cast<std::size_t>(j)];
        t.entries.push_back({r.parts.reflection.force_N + r.parts.thermal.force_N, r.parts.reflection.torque_Nm + r.parts.thermal.torque_Nm,
                             r.infrared.force_N, r.infrared.torque_Nm});
        if (j == grid.azimuths - 1) next += i == 0 ? 1 : static_cast<std::size_t>(grid.azimuths);
      }
  return t;
}

}  // namespace pixsrp
