#include "pixsrp/tables/fourier_json.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "pixsrp/error.h"

namespace pixsrp {

Vec3 FourierModel::operator()(double eps_rad) const {
  Vec3 v = a0;
  for (int k = 1; k <= order; ++k) v += std::cos(k * eps_rad) * a[k - 1] + std::sin(k * eps_rad) * b[k - 1];
  return v;
}

void writeFourierJson(std::ostream& out, const FourierModel& m) {
  using nlohmann::json;
  auto vec = [](const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); };
  json j;
  j["format"] = "pixsrp-fourier";
  j["order"] = m.order;
  j["eps_unit"] = "rad";
  j["accel_unit"] = "m/s^2";
  const char* axes[] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) {
    json a = json::array(), b = json::array();
    for (int k = 0; k < m.order; ++k) a.push_back(m.a[k][c]), b.push_back(m.b[k][c]);
    j[axes[c]] = {{"a0", m.a0[c]}, {"a", a}, {"b", b}};
  }
  j["rms_mps2"] = vec(m.rms_mps2);
  j["max_residual_mps2"] = vec(m.maxResidual_mps2);
  j["points"] = m.points;
  j["perturb_deg"] = m.perturb_deg;
  const TableMetadata& md = m.metadata;
  j["metadata"] = {{"pixsrp_version", md.version},   {"model_file", md.modelFile}, {"model_sha256", md.modelSha256},
                   {"mass_kg", md.mass_kg},          {"center_of_mass_m", vec(md.centerOfMass_m)},
                   {"flux_Wpm2", md.flux_Wpm2},      {"pitch_m", md.pitch_m},      {"bounces", md.bounces},
                   {"diffuse_rays", md.diffuseRays}, {"command_line", md.commandLine}, {"utc_time", md.utcTime}};
  out << j.dump(2) << "\n";
}

FourierModel readFourierJson(const std::string& text, const std::string& fileName) {
  using nlohmann::json;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number beyond a double's range
    throw InputError(fileName, 0, fmt::format("not valid JSON: {}", e.what()));
  }
  try {
    if (j.value("format", std::string()) != "pixsrp-fourier") throw InputError(fileName, 0, "not a pixsrp Fourier model (format must be 'pixsrp-fourier')");
    FourierModel f;
    const json& order = j.at("order");
    // Each coefficient takes some characters of the file: an order beyond its length is not real.
    if (!order.is_number_integer() || order.get<long long>() < 0 || order.get<long long>() > static_cast<long long>(text.size()))
      throw InputError(fileName, 0, "the order must be a whole number from 0 to the number of coefficients given");
    f.order = static_cast<int>(order.get<long long>());
    const char* axes[] = {"x", "y", "z"};
    f.a.assign(f.order, Vec3::Zero());
    f.b.assign(f.order, Vec3::Zero());
    for (int c = 0; c < 3; ++c) {
      const json& axis = j.at(axes[c]);
      f.a0[c] = axis.at("a0").get<double>();
      const auto a = axis.at("a").get<std::vector<double>>(), b = axis.at("b").get<std::vector<double>>();
      if (static_cast<int>(a.size()) != f.order || static_cast<int>(b.size()) != f.order)
        throw InputError(fileName, 0, fmt::format("axis {}: a and b must have {} coefficients each", axes[c], f.order));
      for (int k = 0; k < f.order; ++k) f.a[k][c] = a[k], f.b[k][c] = b[k];
    }
    f.perturb_deg = j.value("perturb_deg", 0.0);
    const auto vec = [](const json& v) { return Vec3(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()); };
    if (j.contains("rms_mps2")) f.rms_mps2 = vec(j["rms_mps2"]);
    if (j.contains("max_residual_mps2")) f.maxResidual_mps2 = vec(j["max_residual_mps2"]);
    f.points = j.value("points", std::size_t{0});
    if (j.contains("metadata")) {
      const json& md = j["metadata"];
      TableMetadata& m = f.metadata;
      m.version = md.value("pixsrp_version", std::string());
      m.modelFile = md.value("model_file", std::string());
      m.modelSha256 = md.value("model_sha256", std::string());
      m.mass_kg = md.value("mass_kg", 0.0);
      if (md.contains("center_of_mass_m")) m.centerOfMass_m = vec(md["center_of_mass_m"]);
      m.flux_Wpm2 = md.value("flux_Wpm2", 0.0);
      m.pitch_m = md.value("pitch_m", 0.0);
      m.bounces = md.value("bounces", 0);
      m.diffuseRays = md.value("diffuse_rays", 0);
      m.commandLine = md.value("command_line", std::string());
      m.utcTime = md.value("utc_time", std::string());
    }
    return f;
  } catch (const json::exception& e) {
    throw InputError(fileName, 0, fmt::format("Fourier model: {}", e.what()));
  }
}

}  // namespace pixsrp
