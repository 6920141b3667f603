#include "pixsrp/earth/erp_output.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include "pixsrp/sun.h"
#include "pixsrp/tables/table_csv.h"

namespace pixsrp {
namespace {

nlohmann::json array3(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
std::string text3(const Vec3& v) { return fmt::format("[{:.9e}, {:.9e}, {:.9e}]", v.x(), v.y(), v.z()); }
nlohmann::json part(const ErpPart& p) {
  return {{"force_N", array3(p.force_N)}, {"accel_mps2", array3(p.accel_mps2)}, {"torque_Nm", array3(p.torque_Nm)}};
}

nlohmann::json earthJson(const ErpSetup& s) {
  nlohmann::json e = {{"model", s.earth.name()}, {"solar_irradiance_Wpm2", s.solar_Wpm2}};
  if (s.earth.kind() == EarthModel::Kind::Uniform) {
    e["albedo"] = s.earth.uniformAlbedo();
    e["ir_exitance_Wpm2"] = s.earth.uniformExitance_Wpm2();
  } else {
    e["date"] = s.date;
    e["days_since_1981_12_22"] = s.earth.daysSinceReference();
  }
  return e;
}

}  // namespace

std::string erpReportJson(const ErpResult& r, const ErpGeometry& g, const ErpSetup& s) {
  nlohmann::json j;
  j["sun_B"] = array3(g.sun_B);
  if (s.earth.kind() == EarthModel::Kind::Knocke) j["north_B"] = array3(g.north_B);
  j["altitude_km"] = s.altitude_m / 1e3;
  j["force_N"] = array3(r.total.force_N);
  j["accel_mps2"] = array3(r.total.accel_mps2);
  j["torque_Nm"] = array3(r.total.torque_Nm);
  j["parts"] = {{"albedo", part(r.albedo)}, {"ir", part(r.ir)}};
  j["earth"] = earthJson(s);
  j["irradiance_Wpm2"] = {{"albedo", r.irradianceAlbedo_Wpm2}, {"ir", r.irradianceIr_Wpm2}};
  const double norm = r.total.force_N.norm();
  j["quadrature"] = {{"rings", r.rule.rings},
                     {"azimuths", r.rule.azimuths},
                     {"directions", r.nodes},
                     {"cap_half_angle_deg", r.capHalfAngle_deg},
                     {"estimated_error_N", r.estimatedError_N},
                     {"estimated_relative_error", norm > 0.0 ? r.estimatedError_N / norm : 0.0}};
  j["rays"] = r.rays;
  j["seconds"] = r.seconds;
  return j.dump(2) + "\n";
}

std::string erpReportText(const ErpResult& r, const ErpGeometry& g, const ErpSetup& s) {
  std::string out;
  const auto line = [&](const std::string& key, const std::string& value) { out += key + ": " + value + "\n"; };
  line("sun_B", text3(g.sun_B));
  line("altitude_km", fmt::format("{}", s.altitude_m / 1e3));
  line("earth", s.earth.kind() == EarthModel::Kind::Uniform
                    ? fmt::format("uniform, albedo {}, ir_exitance {} W/m^2", s.earth.uniformAlbedo(), s.earth.uniformExitance_Wpm2())
                    : fmt::format("knocke, {}", s.date));
  line("force_N", text3(r.total.force_N));
  line("accel_mps2", text3(r.total.accel_mps2));
  line("torque_Nm", text3(r.total.torque_Nm));
  line("albedo_force_N", text3(r.albedo.force_N));
  line("albedo_accel_mps2", text3(r.albedo.accel_mps2));
  line("ir_force_N", text3(r.ir.force_N));
  line("ir_accel_mps2", text3(r.ir.accel_mps2));
  line("irradiance_Wpm2", fmt::format("albedo {:.6g}, ir {:.6g} (on a plate facing the Earth)", r.irradianceAlbedo_Wpm2, r.irradianceIr_Wpm2));
  const double norm = r.total.force_N.norm();
  line("quadrature", fmt::format("{} rings x {} azimuths, {} directions over a cap of {:.3f} deg, estimated error {:.3e} N ({:.2e} of the force)",
                                 r.rule.rings, r.rule.azimuths, r.nodes, r.capHalfAngle_deg, r.estimatedError_N,
                                 norm > 0.0 ? r.estimatedError_N / norm : 0.0));
  line("rays", fmt::format("{}", r.rays));
  line("seconds", fmt::format("{:.3f}", r.seconds));
  return out;
}

void writeErpTableCsv(std::ostream& out, const TableMetadata& metadata, const ErpSetup& setup, double step_deg,
                      const std::vector<ErpResult>& rows) {
  SrpTable frame;  // the metadata lines every table has
  frame.kind = SweepKind::Eps;
  frame.metadata = metadata;
  frame.metadata.flux_Wpm2 = setup.solar_Wpm2;
  for (auto [key, value] : tableMetadataLines(frame)) {
    if (key == "table") value = "erp_eps";
    if (key == "step_deg") value = fmt::format("{}", step_deg);
    fmt::print(out, "# {}: {}\n", key, value);
  }
  fmt::print(out, "# altitude_km: {}\n# earth: {}\n# albedo: {}\n# ir_exitance_Wpm2: {}\n", setup.altitude_m / 1e3, setup.earth.name(),
             setup.earth.uniformAlbedo(), setup.earth.uniformExitance_Wpm2());
  if (!rows.empty()) fmt::print(out, "# cap_rule: {} x {}\n", rows.front().rule.rings, rows.front().rule.azimuths);
  std::vector<std::string> header{"eps_deg", "sun_x", "sun_y", "sun_z"};
  for (const char* part : {"", "_albedo", "_ir"})
    for (const char* q : {"f{}{}_N", "a{}{}_mps2", "t{}{}_Nm"})
      for (const char* axis : {"x", "y", "z"}) header.push_back(fmt::format(fmt::runtime(q), axis, part));
  header.push_back("error_N");
  fmt::print(out, "{}\n", fmt::join(header, ","));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double eps = std::min(180.0, static_cast<double>(i) * step_deg);
    const Vec3 sun = sunFromEps(eps);
    const auto plain = [](double x) { return x == 0.0 ? 0.0 : x; };  // no -0
    std::string line = fmt::format("{},{},{},{}", eps, plain(sun.x()), plain(sun.y()), plain(sun.z()));
    for (const ErpPart* p : {&rows[i].total, &rows[i].albedo, &rows[i].ir})
      for (const Vec3* v : {&p->force_N, &p->accel_mps2, &p->torque_Nm})
        for (int k = 0; k < 3; ++k) line += fmt::format(",{}", (*v)[k] == 0.0 ? 0.0 : (*v)[k]);
    fmt::print(out, "{},{}\n", line, rows[i].estimatedError_N);
  }
}

}  // namespace pixsrp
