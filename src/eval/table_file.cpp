#include "pixsrp/eval/table_file.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "text_fields.h"
#include "pixsrp/error.h"

namespace pixsrp::eval {
namespace {

using detail::trim;

double toNumber(const std::string& cell, const std::string& fileName, int line) { return detail::parseNumber(cell, fileName, line); }

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TableFile parseCsvTable(const std::string& text, const std::string& fileName) {
  static const char* const kTail[] = {"sun_x", "sun_y", "sun_z", "fx_N", "fy_N", "fz_N", "ax_mps2", "ay_mps2",
                                      "az_mps2", "tx_Nm", "ty_Nm", "tz_Nm"};
  TableFile t;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    if (line[0] == '#') {
      detail::readMetadataLine(line, t.metadata);
      continue;
    }
    const std::vector<std::string> cells = detail::csvCells(line);
    if (!header) {
      bool ok = cells.size() == 14 && ((cells[0] == "lat_deg" && cells[1] == "lon_deg") || (cells[0] == "eps_deg" && cells[1] == "perturb_deg"));
      for (int i = 0; ok && i < 12; ++i) ok = cells[2 + i] == kTail[i];
      if (!ok)
        throw InputError(fileName, lineNo,
                         "not a pixsrp table: the header must be lat_deg,lon_deg (or eps_deg,perturb_deg),sun_x,...,tz_Nm (see docs/tables.md)");
      header = true;
      continue;
    }
    if (cells.size() != 14) throw InputError(fileName, lineNo, fmt::format("expected 14 values, found {}", cells.size()));
    double v[14];
    for (int i = 0; i < 14; ++i) v[i] = toNumber(cells[i], fileName, lineNo);
    TableFile::Row r;
    r.label0 = v[0], r.label1 = v[1];
    r.sun_B = Vec3(v[2], v[3], v[4]);
    r.force_N = Vec3(v[5], v[6], v[7]);
    r.accel_mps2 = Vec3(v[8], v[9], v[10]);
    r.torque_Nm = Vec3(v[11], v[12], v[13]);
    t.rows.push_back(r);
  }
  if (!header) throw InputError(fileName, lineNo, "not a pixsrp table: no header row");
  if (t.rows.empty()) throw InputError(fileName, lineNo, "the table has no rows");
  auto meta = [&](const char* key) -> const std::string* {
    const auto it = t.metadata.find(key);
    return it == t.metadata.end() ? nullptr : &it->second;
  };
  t.kind = meta("table") ? *meta("table") : "directions";
  if (const auto* step = meta("step_deg")) t.step_deg = toNumber(*step, fileName, 0);
  if (const auto* mass = meta("mass_kg")) t.mass_kg = toNumber(*mass, fileName, 0);
  return t;
}

FourierFile parseFourierJson(const std::string& text, const std::string& fileName) {
  using nlohmann::json;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number beyond a double's range
    throw InputError(fileName, 0, fmt::format("not valid JSON: {}", e.what()));
  }
  try {
    if (j.value("format", std::string()) != "pixsrp-fourier") throw InputError(fileName, 0, "not a pixsrp Fourier model (format must be 'pixsrp-fourier')");
    FourierFile f;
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
    if (j.contains("metadata")) {
      f.mass_kg = j["metadata"].value("mass_kg", 0.0);
      f.flux_Wpm2 = j["metadata"].value("flux_Wpm2", 0.0);
    }
    return f;
  } catch (const json::exception& e) {
    throw InputError(fileName, 0, fmt::format("Fourier model: {}", e.what()));
  }
}

}  // namespace pixsrp::eval
