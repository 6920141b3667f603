#include "pixsrp/earth/earth_radiation.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pixsrp/sun.h"

namespace pixsrp {

namespace {

ErpPart partOf(const Vec3& force_N, const Vec3& torque_Nm, double mass_kg) { return {force_N, force_N / mass_kg, torque_Nm}; }

}  // namespace

ErpResult computeEarthRadiation(const SrpModel& model, const ErpGeometry& g, const EarthModel& earth, const TraceSettings& settings,
                                const CapRule& rule, int threads) {
  const auto start = std::chrono::steady_clock::now();
  if (!(g.solar_Wpm2 > 0.0) || !std::isfinite(g.solar_Wpm2)) throw std::invalid_argument("the solar irradiance must be positive");
  if (earth.kind() == EarthModel::Kind::Knocke && (!g.north_B.allFinite() || std::abs(g.north_B.norm() - 1.0) > 1e-9))
    throw std::invalid_argument("the Knocke Earth needs the north pole in B (a unit vector) for its latitudes");
  const CapQuadrature cap = capQuadrature(g.altitude_m, kEarthRadius_m, g.sun_B, rule);
  // Each direction is traced once at unit irradiance, both kinds of light on the same rays; the
  // radiances weight them: irradiance L dOmega from the element's direction.
  TraceSettings unit = settings;
  unit.flux_Wpm2 = 1.0;
  unit.infraredResponse = true;
  struct Weights {
    double albedo_Wpm2, ir_Wpm2;  // L dOmega, and of the embedded rules
    double coarseRings, coarseAzimuths;
  };
  std::vector<std::pair<Vec3, Vec3>> directions;
  std::vector<Weights> weights;
  ErpResult out;
  for (const CapNode& n : cap.nodes) {
    const auto [albedo_Wpm2sr, ir_Wpm2sr] = earth.radiance(n.normal_B, n.day, g.sun_B, g.north_B, g.solar_Wpm2);
    out.irradianceAlbedo_Wpm2 += albedo_Wpm2sr * n.solidAngle_sr * n.toElement_B.z();
    out.irradianceIr_Wpm2 += ir_Wpm2sr * n.solidAngle_sr * n.toElement_B.z();
    if (albedo_Wpm2sr == 0.0 && ir_Wpm2sr == 0.0) continue;
    directions.emplace_back(n.toElement_B, g.sun_B);
    // The radiance split by kind for the sums, and its total for the estimate's coarser rules.
    weights.push_back({albedo_Wpm2sr * n.solidAngle_sr, ir_Wpm2sr * n.solidAngle_sr, n.coarseRings_sr / n.solidAngle_sr,
                       n.coarseAzimuths_sr / n.solidAngle_sr});
  }
  const std::vector<SrpResult> traced = model.computeAll(directions, unit, threads);
  Vec3 albedoF = Vec3::Zero(), albedoT = Vec3::Zero(), irF = Vec3::Zero(), irT = Vec3::Zero();
  Vec3 ringsF = Vec3::Zero(), azimuthsF = Vec3::Zero();
  for (std::size_t k = 0; k < traced.size(); ++k) {  // in node order: thread-count independent
    const SrpResult& r = traced[k];
    const Weights& w = weights[k];
    // The light's own part: reflection and the heat it leaves, not the emitters (not the Earth's doing).
    const Vec3 visibleF = r.parts.reflection.force_N + r.parts.thermal.force_N;
    const Vec3 visibleT = r.parts.reflection.torque_Nm + r.parts.thermal.torque_Nm;
    albedoF += w.albedo_Wpm2 * visibleF, albedoT += w.albedo_Wpm2 * visibleT;
    irF += w.ir_Wpm2 * r.infrared.force_N, irT += w.ir_Wpm2 * r.infrared.torque_Nm;
    const Vec3 nodeF = w.albedo_Wpm2 * visibleF + w.ir_Wpm2 * r.infrared.force_N;
    ringsF += w.coarseRings * nodeF, azimuthsF += w.coarseAzimuths * nodeF;
    out.rays += r.rays;
  }
  const double mass = model.spacecraft().mass_kg;
  out.albedo = partOf(albedoF, albedoT, mass);
  out.ir = partOf(irF, irT, mass);
  out.total = partOf(albedoF + irF, albedoT + irT, mass);
  out.rule = rule;
  out.nodes = directions.size();
  out.capHalfAngle_deg = cap.capHalfAngle_rad * 180.0 / std::numbers::pi;
  out.estimatedError_N = (out.total.force_N - ringsF).norm() + (out.total.force_N - azimuthsF).norm();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::vector<ErpResult> earthRadiationEpsTable(const SrpModel& model, double altitude_m, double step_deg, const EarthModel& earth,
                                              const TraceSettings& settings, const CapRule& rule, int threads,
                                              const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!(step_deg > 0.0) || !(step_deg <= 180.0) || std::abs(180.0 / step_deg - std::round(180.0 / step_deg)) > 1e-9)
    throw std::invalid_argument("the EPS step must divide 180 deg");
  if (earth.kind() != EarthModel::Kind::Uniform) throw std::invalid_argument("the EPS table is of a uniform Earth (the Knocke Earth depends on where the spacecraft is)");
  const auto count = static_cast<std::size_t>(std::lround(180.0 / step_deg)) + 1;
  std::vector<ErpResult> rows;
  for (std::size_t i = 0; i < count; ++i) {
    ErpGeometry g;
    g.altitude_m = altitude_m;
    g.sun_B = sunFromEps(std::min(180.0, static_cast<double>(i) * step_deg));
    rows.push_back(computeEarthRadiation(model, g, earth, settings, rule, threads));
    if (progress) progress(i + 1, count);
  }
  return rows;
}

}  // namespace pixsrp
