#include "pixsrp/tables/report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "pixsrp/sun.h"

namespace pixsrp {
namespace {

nlohmann::json array3(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
std::string text3(const Vec3& v) { return fmt::format("[{:.9e}, {:.9e}, {:.9e}]", v.x(), v.y(), v.z()); }
nlohmann::json part(const ForcePart& p) { return {{"force_N", array3(p.force_N)}, {"torque_Nm", array3(p.torque_Nm)}}; }
std::vector<std::string> effectsOf(const SrpResult& r) {
  std::vector<std::string> e{"reflection"};
  if (r.thermal) e.push_back("thermal");
  if (r.emitters) e.push_back("emitters");
  return e;
}

}  // namespace

std::string forceReportJson(const SrpResult& r) {
  nlohmann::json j;
  j["sun_B"] = array3(r.sun_B);
  j["force_N"] = array3(r.force_N);
  j["accel_mps2"] = array3(r.accel_mps2);
  j["torque_Nm"] = array3(r.torque_Nm);
  j["intercepted_area_m2"] = r.interceptedArea_m2;
  j["rays"] = r.rays;
  j["primary_rays"] = r.primaryRays;
  j["pixels"] = r.pixels;
  j["samples"] = r.samples;
  j["array"] = r.adaptive ? "adaptive" : "uniform";
  j["hits_per_bounce"] = r.hitsPerBounce;
  j["seconds"] = r.seconds;
  j["pitch_m"] = r.pitch_m;
  j["bounces"] = r.bounces;
  j["power_W"] = {{"incident", r.incidentPower_W},
                  {"absorbed", r.absorbedPower_W},
                  {"escaped", r.escapedPower_W},
                  {"untraced", r.untracedPower_W}};
  const bool parts = r.thermal || r.emitters;  // a model of sunlight alone reports as it always has
  if (parts) {
    j["power_W"]["emitted"] = r.emittedPower_W;
    j["effects"] = effectsOf(r);
    j["parts"] = {{"reflection", part(r.parts.reflection)}, {"thermal", part(r.parts.thermal)}, {"emitters", part(r.parts.emitters)}};
  }
  if (!r.partials.empty()) {
    j["partials"] = nlohmann::json::object();
    for (std::size_t i = 0; i < r.partials.size(); ++i) {
      const ParameterPartials& p = r.partials[i];
      nlohmann::json entry = {{"force_N", array3(p.force_N)}, {"accel_mps2", array3(p.accel_mps2)}, {"torque_Nm", array3(p.torque_Nm)}};
      if (parts) entry["parts"] = {{"reflection", part(p.parts.reflection)}, {"thermal", part(p.parts.thermal)}, {"emitters", part(p.parts.emitters)}};
      j["partials"][p.parameter] = entry;
    }
  }
  j["components"] = nlohmann::json::array();
  for (const auto& c : r.components) {
    nlohmann::json entry = {{"name", c.name},
                            {"force_N", array3(c.force_N)},
                            {"torque_Nm", array3(c.torque_Nm)},
                            {"hits", c.hits},
                            {"incident_W", c.incidentPower_W},
                            {"absorbed_W", c.absorbedPower_W}};
    if (r.thermal) entry["thermal_force_N"] = array3(c.thermalForce_N), entry["thermal_torque_Nm"] = array3(c.thermalTorque_Nm);
    j["components"].push_back(entry);
  }
  return j.dump(2) + "\n";
}

std::string forceReportText(const SrpResult& r) {
  double lat = 0, lon = 0;
  latLonFromSun(r.sun_B, lat, lon);
  std::string out;
  out += fmt::format("sun_B: {}\n", text3(r.sun_B));
  out += fmt::format("sun_lat_lon_deg: [{:.6f}, {:.6f}]\n", lat, lon);
  out += fmt::format("force_N: {}\n", text3(r.force_N));
  out += fmt::format("accel_mps2: {}\n", text3(r.accel_mps2));
  out += fmt::format("torque_Nm: {}\n", text3(r.torque_Nm));
  out += fmt::format("intercepted_area_m2: {:.9f}\n", r.interceptedArea_m2);
  out += fmt::format("rays: {}\nprimary_rays: {}\npixels: {}\narray: {}\n", r.rays, r.primaryRays, r.pixels,
                     r.adaptive ? "adaptive" : "uniform");
  out += fmt::format("hits_per_bounce: [{}]\n", fmt::join(r.hitsPerBounce, ", "));
  out += fmt::format("pitch_m: {}\nbounces: {}\nseconds: {:.3f}\n", r.pitch_m, r.bounces, r.seconds);
  if (r.thermal || r.emitters) {
    out += fmt::format("power_W: {{incident: {:.9e}, emitted: {:.9e}, absorbed: {:.9e}, escaped: {:.9e}, untraced: {:.9e}}}\n",
                       r.incidentPower_W, r.emittedPower_W, r.absorbedPower_W, r.escapedPower_W, r.untracedPower_W);
    out += "parts:\n";
    for (const auto& [name, p] : {std::pair{"reflection", &r.parts.reflection}, std::pair{"thermal", &r.parts.thermal},
                                  std::pair{"emitters", &r.parts.emitters}})
      out += fmt::format("  {:<10} force_N: {}  torque_Nm: {}\n", name, text3(p->force_N), text3(p->torque_Nm));
  } else {
    out += fmt::format("power_W: {{incident: {:.9e}, absorbed: {:.9e}, escaped: {:.9e}, untraced: {:.9e}}}\n", r.incidentPower_W,
                       r.absorbedPower_W, r.escapedPower_W, r.untracedPower_W);
  }
  if (!r.partials.empty()) {
    out += "partials (d/dp):\n";
    for (std::size_t i = 0; i < r.partials.size(); ++i)
      out += fmt::format("  {:<32} force_N: {}  torque_Nm: {}\n", r.partials[i].parameter, text3(r.partials[i].force_N),
                         text3(r.partials[i].torque_Nm));
  }
  out += "components:\n";
  out += fmt::format("  {:<24} {:>16} {:>16} {:>16} {:>16} {:>16} {:>16} {:>12}\n", "name", "fx_N", "fy_N", "fz_N", "tx_Nm",
                     "ty_Nm", "tz_Nm", "hits");
  for (const auto& c : r.components)
    out += fmt::format("  {:<24} {:>16.9e} {:>16.9e} {:>16.9e} {:>16.9e} {:>16.9e} {:>16.9e} {:>12}\n", c.name, c.force_N.x(),
                       c.force_N.y(), c.force_N.z(), c.torque_Nm.x(), c.torque_Nm.y(), c.torque_Nm.z(), c.hits);
  return out;
}

std::string checkReportText(const ModelSummary& s) {
  std::string out;
  out += fmt::format("name: {}\n", s.name);
  out += fmt::format("mass_kg: {}\n", s.mass_kg);
  out += fmt::format("center_of_mass_m: [{}, {}, {}]\n", s.centerOfMass_m.x(), s.centerOfMass_m.y(), s.centerOfMass_m.z());
  out += fmt::format("bounds_m: [{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]\n", s.bounds.lo.x(), s.bounds.lo.y(),
                     s.bounds.lo.z(), s.bounds.hi.x(), s.bounds.hi.y(), s.bounds.hi.z());
  out += fmt::format("components: {}\ntriangles: {}\narea_m2: {:.6f}\n", s.components.size(), s.triangles, s.area_m2);
  out += fmt::format("\n  {:<24} {:<26} {:>10} {:>14}  {}\n", "component", "kind", "prims", "area_m2", "articulation");
  for (const auto& c : s.components)
    out += fmt::format("  {:<24} {:<26} {:>10} {:>14.6f}  {}\n", c.name, c.kind, c.primitives, c.area_m2, c.articulation);
  if (s.thermal || !s.emitters.empty()) {  // the thermal table only for a model that re-radiates or emits
    out += fmt::format("\n  {:<24} {:<22} {}\n", "component", "thermal", "emissivity (front, back)");
    for (const auto& c : s.components) out += fmt::format("  {:<24} {:<22} {}\n", c.name, c.thermal, c.emissivity);
  }
  if (!s.emitters.empty()) {
    out += fmt::format("\n  {:<24} {:<12} {:>10}  {}\n", "emitter", "kind", "power_W", "where");
    for (const auto& e : s.emitters) out += fmt::format("  {:<24} {:<12} {:>10}  {}\n", e.name, e.kind, e.power_W, e.where);
  }
  out += fmt::format("\n  {:<24} {:>14} {:>14}\n", "material", "front_m2", "back_m2");
  for (const auto& m : s.materials) out += fmt::format("  {:<24} {:>14.6f} {:>14.6f}\n", m.name, m.front_m2, m.back_m2);
  const std::size_t errors = errorCount(s);
  out += fmt::format("\nerrors: {}\nwarnings: {}\n", errors, s.warnings.size() - errors);
  for (const auto& w : s.warnings) {
    const char* what = w.severity == ModelWarning::Severity::Error ? "error" : "warning";
    out += w.component.empty() ? fmt::format("  {}: {}\n", what, w.message) : fmt::format("  {}: component '{}': {}\n", what, w.component, w.message);
  }
  return out;
}

}  // namespace pixsrp
