#include "pixsrp/tables/table_csv.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace pixsrp {

const char* tableKindName(SweepKind kind) {
  switch (kind) {
    case SweepKind::Eps: return "eps";
    case SweepKind::LatLonGrid: return "latlon_grid";
    case SweepKind::List: return "directions";
  }
  return "directions";
}

void writeTableMetadata(std::ostream& out, const TableMetadata& m) {
  fmt::print(out, "# pixsrp_version: {}\n", m.version);
  fmt::print(out, "# model_file: {}\n", m.modelFile);
  fmt::print(out, "# model_sha256: {}\n", m.modelSha256);
  fmt::print(out, "# mass_kg: {}\n", m.mass_kg);
  fmt::print(out, "# center_of_mass_m: [{}, {}, {}]\n", m.centerOfMass_m.x(), m.centerOfMass_m.y(), m.centerOfMass_m.z());
  fmt::print(out, "# flux_Wpm2: {}\n", m.flux_Wpm2);
  fmt::print(out, "# pitch_m: {}\n", m.pitch_m);
  fmt::print(out, "# bounces: {}\n", m.bounces);
  fmt::print(out, "# diffuse_rays: {}\n", m.diffuseRays);
  fmt::print(out, "# command_line: {}\n", m.commandLine);
  fmt::print(out, "# utc_time: {}\n", m.utcTime);
}

void writeTableCsv(std::ostream& out, const SrpTable& table) {
  writeTableMetadata(out, table.metadata);
  fmt::print(out, "# table: {}\n", tableKindName(table.kind));
  if (table.kind != SweepKind::List) fmt::print(out, "# step_deg: {}\n", table.step_deg);
  const bool eps = table.kind == SweepKind::Eps;
  fmt::print(out, "{},sun_x,sun_y,sun_z,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,tx_Nm,ty_Nm,tz_Nm\n",
             eps ? "eps_deg,perturb_deg" : "lat_deg,lon_deg");
  auto z = [](double v) { return v + 0.0; };  // -0 is written as 0
  for (const SweepRow& r : table.rows) {
    const SweepDirection& d = r.direction;
    fmt::print(out, "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", z(eps ? d.eps_deg : d.lat_deg), z(eps ? d.perturb_deg : d.lon_deg),
               z(d.sun_B.x()), z(d.sun_B.y()), z(d.sun_B.z()), z(r.force_N.x()), z(r.force_N.y()), z(r.force_N.z()),
               z(r.accel_mps2.x()), z(r.accel_mps2.y()), z(r.accel_mps2.z()), z(r.torque_Nm.x()), z(r.torque_Nm.y()),
               z(r.torque_Nm.z()));
  }
}

TableMetadata tableMetadataFrom(const std::map<std::string, std::string>& header) {
  auto text = [&](const char* key) {
    const auto it = header.find(key);
    return it == header.end() ? std::string() : it->second;
  };
  auto number = [&](const char* key) { return std::strtod(text(key).c_str(), nullptr); };
  TableMetadata m;
  m.version = text("pixsrp_version");
  m.modelFile = text("model_file");
  m.modelSha256 = text("model_sha256");
  m.mass_kg = number("mass_kg");
  double com[3] = {0.0, 0.0, 0.0};
  if (std::sscanf(text("center_of_mass_m").c_str(), " [ %lf , %lf , %lf ]", &com[0], &com[1], &com[2]) == 3)
    m.centerOfMass_m = Vec3(com[0], com[1], com[2]);
  m.flux_Wpm2 = number("flux_Wpm2");
  m.pitch_m = number("pitch_m");
  const auto whole = [&](const char* key) {  // a count; anything out of range reads as 0
    const double v = number(key);
    return std::isfinite(v) && std::abs(v) < 1e9 ? static_cast<int>(v) : 0;
  };
  m.bounces = whole("bounces");
  m.diffuseRays = whole("diffuse_rays");
  m.commandLine = text("command_line");
  m.utcTime = text("utc_time");
  return m;
}

}  // namespace pixsrp
