#include "pixsrp/earth/erp_response.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <fmt/ranges.h>
#include <map>
#include <numbers>
#include <sstream>

#include "pixsrp/constants.h"
#include "pixsrp/error.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/tables/table_csv.h"
#include "text_fields.h"

namespace pixsrp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kValueColumns[12] = {"fx_visible_N", "fy_visible_N", "fz_visible_N", "tx_visible_Nm", "ty_visible_Nm", "tz_visible_Nm",
                                           "fx_ir_N",      "fy_ir_N",      "fz_ir_N",      "tx_ir_Nm",      "ty_ir_Nm",      "tz_ir_Nm"};

std::string vec(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

ErpResponseEntry blend(const ErpResponseEntry& a, const ErpResponseEntry& b, double t) {
  return {a.visibleForce_N + t * (b.visibleForce_N - a.visibleForce_N), a.visibleTorque_Nm + t * (b.visibleTorque_Nm - a.visibleTorque_Nm),
          a.irForce_N + t * (b.irForce_N - a.irForce_N), a.irTorque_Nm + t * (b.irTorque_Nm - a.irTorque_Nm)};
}

}  // namespace

void writeErpResponseCsv(std::ostream& out, const ErpResponseTable& t) {
  SrpTable frame;
  frame.kind = SweepKind::List;
  frame.metadata = t.metadata;
  for (auto [key, value] : tableMetadataLines(frame)) {
    if (key == "table") value = "erp_response";
    fmt::print(out, "# {}: {}\n", key, value);
  }
  fmt::print(out, "# min_altitude_km: {}\n# alpha_max_deg: {}\n# rings: {}\n# azimuths: {}\n# articulation_angles_deg: {}\n",
             t.minAltitude_m / 1e3, t.alphaMax_deg, t.grid.rings, t.grid.azimuths, fmt::join(t.articulation_deg, " "));
  fmt::print(out, "# articulation_axis_B: {}\n# articulation_normal_B: {}\n# cap_rule: {} x {}\n", vec(t.articulationAxis_B),
             vec(t.articulationNormal_B), t.rule.rings, t.rule.azimuths);
  fmt::print(out, "articulation_deg,alpha_deg,phi_deg,u_x,u_y,u_z");
  for (const char* c : kValueColumns) fmt::print(out, ",{}", c);
  fmt::print(out, "\n");
  const int R = t.grid.rings, A = t.grid.azimuths;
  for (int k = 0; k < static_cast<int>(t.articulation_deg.size()); ++k)
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < A; ++j) {
        const double alpha = t.alphaMax_deg * i / (R - 1), phi = 360.0 * j / A;
        const Vec3 u(std::sin(alpha * kDeg) * std::cos(phi * kDeg), std::sin(alpha * kDeg) * std::sin(phi * kDeg), std::cos(alpha * kDeg));
        const ErpResponseEntry& e = t.entries[static_cast<std::size_t>((k * R + i) * A + j)];
        std::string line = fmt::format("{},{},{},{},{},{}", t.articulation_deg[static_cast<std::size_t>(k)], alpha, phi, u.x(), u.y(), u.z());
        for (const Vec3* v : {&e.visibleForce_N, &e.visibleTorque_Nm, &e.irForce_N, &e.irTorque_Nm})
          for (int c = 0; c < 3; ++c) line += fmt::format(",{}", (*v)[c] == 0.0 ? 0.0 : (*v)[c]);
        fmt::print(out, "{}\n", line);
      }
}

ErpResponseTable readErpResponseCsv(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::map<std::string, std::pair<std::string, int>> meta;
  std::string line;
  int lineNo = 0, headerLine = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.starts_with("# ")) {
      const auto colon = line.find(": ");
      if (colon != std::string::npos) meta[line.substr(2, colon - 2)] = {detail::trim(line.substr(colon + 2)), lineNo};
      continue;
    }
    header = detail::csvCells(line);
    headerLine = lineNo;
    break;
  }
  const auto need = [&](const char* key) -> const std::pair<std::string, int>& {
    const auto it = meta.find(key);
    if (it == meta.end()) throw InputError(file, 0, fmt::format("no '{}' line: not a response table of pixsrp erp --response", key));
    return it->second;
  };
  if (need("table").first != "erp_response")
    throw InputError(file, need("table").second, fmt::format("a '{}' table, not an erp_response table", need("table").first));
  const auto number = [&](const char* key) { return detail::parseNumber(need(key).first, file, need(key).second, key); };
  const auto whole = [&](const char* key, int lo, int hi) {
    const double v = number(key);
    if (v != std::floor(v) || v < lo || v > hi) throw InputError(file, need(key).second, fmt::format("{} must be a whole number from {} to {}", key, lo, hi));
    return static_cast<int>(v);
  };
  const auto vector = [&](const char* key) {
    std::string s = need(key).first;
    if (s.size() < 2 || s.front() != '[' || s.back() != ']') throw InputError(file, need(key).second, fmt::format("{} must be [x, y, z]", key));
    const auto cells = detail::csvCells(s.substr(1, s.size() - 2));
    if (cells.size() != 3) throw InputError(file, need(key).second, fmt::format("{} must be [x, y, z]", key));
    Vec3 v;
    for (int c = 0; c < 3; ++c) v[c] = detail::parseNumber(cells[static_cast<std::size_t>(c)], file, need(key).second, key);
    if (std::abs(v.norm() - 1.0) > 1e-9) throw InputError(file, need(key).second, fmt::format("{} must be a unit vector", key));
    return v;
  };
  ErpResponseTable t;
  t.metadata.version = meta.count("pixsrp_version") ? meta["pixsrp_version"].first : "";
  t.metadata.modelFile = meta.count("model_file") ? meta["model_file"].first : "";
  t.metadata.modelSha256 = meta.count("model_sha256") ? meta["model_sha256"].first : "";
  t.metadata.mass_kg = number("mass_kg");
  t.metadata.flux_Wpm2 = number("flux_Wpm2");
  t.metadata.pitch_m = number("pitch_m");
  t.metadata.bounces = whole("bounces", 0, 1000);
  t.minAltitude_m = number("min_altitude_km") * 1e3;
  t.alphaMax_deg = number("alpha_max_deg");
  t.grid.rings = whole("rings", 2, 10000);
  t.grid.azimuths = whole("azimuths", 4, 10000);
  {
    const auto& [list, at] = need("articulation_angles_deg");
    std::istringstream words(list);
    t.articulation_deg.clear();
    for (std::string w; words >> w;) t.articulation_deg.push_back(detail::parseNumber(w, file, at, "articulation_angles_deg"));
    for (std::size_t k = 0; k < t.articulation_deg.size(); ++k)
      if (!(t.articulation_deg[k] >= 0.0 && t.articulation_deg[k] < 360.0) || (k > 0 && !(t.articulation_deg[k] > t.articulation_deg[k - 1])))
        throw InputError(file, at, "articulation_angles_deg must ascend in [0, 360)");
    if (t.articulation_deg.empty()) throw InputError(file, at, "articulation_angles_deg lists no angle");
  }
  t.articulationAxis_B = vector("articulation_axis_B");
  t.articulationNormal_B = vector("articulation_normal_B");
  if (!(t.metadata.mass_kg > 0.0) || !(t.metadata.flux_Wpm2 > 0.0) || !(t.minAltitude_m > 0.0) || !(t.alphaMax_deg > 0.0 && t.alphaMax_deg < 90.0))
    throw InputError(file, need("mass_kg").second, "mass_kg, flux_Wpm2, min_altitude_km must be positive and alpha_max_deg in (0, 90)");
  {
    const auto& [rule, at] = need("cap_rule");
    int rings = 0, azimuths = 0;
    if (std::sscanf(rule.c_str(), "%d x %d", &rings, &azimuths) != 2) throw InputError(file, at, "cap_rule must be 'RINGS x AZIMUTHS'");
    t.rule = {rings, azimuths};
    try {
      checkCap(t.minAltitude_m, kEarthRadius_m, Vec3::UnitZ(), t.rule);
    } catch (const std::invalid_argument& e) {
      throw InputError(file, at, e.what());
    }
  }
  const std::vector<std::string> want = [] {
    std::vector<std::string> h{"articulation_deg", "alpha_deg", "phi_deg", "u_x", "u_y", "u_z"};
    for (const char* c : kValueColumns) h.emplace_back(c);
    return h;
  }();
  if (header != want) throw InputError(file, headerLine, "the header is not an erp_response table's");
  const std::size_t count = t.articulation_deg.size() * static_cast<std::size_t>(t.grid.rings) * static_cast<std::size_t>(t.grid.azimuths);
  if (count > text.size() / 24 + 1)  // a row is at least 18 cells: more entries than the file can hold
    throw InputError(file, need("rings").second, fmt::format("the grid has {} entries, more than the file can hold", count));
  t.entries.reserve(count);
  while (std::getline(in, line)) {
    ++lineNo;
    if (detail::trim(line).empty()) continue;
    const auto cells = detail::csvCells(line);
    if (cells.size() != want.size()) throw InputError(file, lineNo, fmt::format("{} cells, expected {}", cells.size(), want.size()));
    if (t.entries.size() == count) throw InputError(file, lineNo, fmt::format("more rows than the {} the grid has", count));
    const std::size_t k = t.entries.size() / (static_cast<std::size_t>(t.grid.rings) * static_cast<std::size_t>(t.grid.azimuths));
    if (std::abs(detail::parseNumber(cells[0], file, lineNo, "articulation_deg") - t.articulation_deg[k]) > 1e-9)
      throw InputError(file, lineNo, fmt::format("articulation_deg {}: this row is of the angle {}", cells[0], t.articulation_deg[k]));
    double v[12];
    for (int c = 0; c < 12; ++c) v[c] = detail::parseNumber(cells[static_cast<std::size_t>(6 + c)], file, lineNo, want[static_cast<std::size_t>(6 + c)]);
    t.entries.push_back({Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]), Vec3(v[6], v[7], v[8]), Vec3(v[9], v[10], v[11])});
  }
  if (t.entries.size() != count) throw InputError(file, lineNo, fmt::format("{} rows, the grid has {}", t.entries.size(), count));
  return t;
}

ErpLookup ErpLookup::load(const std::string& path) { return ErpLookup(readErpResponseCsv(eval::readFile(path), path)); }

ErpLookup::ErpLookup(ErpResponseTable table) : table_(std::move(table)) {
  const std::size_t count = table_.articulation_deg.size() * static_cast<std::size_t>(table_.grid.rings) *
                            static_cast<std::size_t>(table_.grid.azimuths);
  if (table_.entries.size() != count || table_.grid.rings < 2 || table_.grid.azimuths < 4 || table_.articulation_deg.empty())
    throw InputError(table_.metadata.modelFile, 0, "an Earth radiation response whose entries do not fill its grid");
}

ErpResponseEntry ErpLookup::response(const Vec3& u, double articulation_rad) const {
  const ErpResponseGrid& g = table_.grid;
  const double ringStep = table_.alphaMax_deg * kDeg / (g.rings - 1);
  const double alpha = std::min(std::acos(std::clamp(u.z(), -1.0, 1.0)), table_.alphaMax_deg * kDeg);
  const double x = alpha / ringStep;
  const int i = std::min(static_cast<int>(x), g.rings - 2);
  const double ti = x - i;
  double phi = std::atan2(u.y(), u.x());
  if (phi < 0.0) phi += 2.0 * std::numbers::pi;
  const double y = phi / (2.0 * std::numbers::pi) * g.azimuths;
  const int j = std::min(static_cast<int>(y), g.azimuths - 1), j1 = (j + 1) % g.azimuths;
  const double tj = y - j;
  const auto at = [&](int k, int ring, int az) -> const ErpResponseEntry& {
    return table_.entries[static_cast<std::size_t>((k * g.rings + ring) * g.azimuths + az)];
  };
  const auto plane = [&](int k) {
    return blend(blend(at(k, i, j), at(k, i, j1), tj), blend(at(k, i + 1, j), at(k, i + 1, j1), tj), ti);
  };
  const std::vector<double>& nodes = table_.articulation_deg;
  const int n = static_cast<int>(nodes.size());
  if (n == 1) return plane(0);
  double a = articulation_rad * 180.0 / std::numbers::pi;
  a -= 360.0 * std::floor(a / 360.0);
  // The node at or below a (periodic: below the first is the last, a turn earlier).
  const int k = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), a) - nodes.begin()) - 1;  // -1: below the first
  const auto node = [&](int m) {  // the m-th node from k's, unwrapped about a
    const int idx = ((k + m) % n + n) % n;
    const int turns = static_cast<int>(std::floor(static_cast<double>(k + m) / n));
    return std::pair<int, double>{idx, nodes[static_cast<std::size_t>(idx)] + 360.0 * turns};
  };
  const auto [i1, x1] = node(0);
  const auto [i2, x2] = node(1);
  if (n < 4) return blend(plane(i1), plane(i2), (a - x1) / (x2 - x1));
  // Four-point Lagrange on the neighbouring angles: the arrays' response is smooth in the angle
  // but for the kinks where an array turns edge-on to some direction, where the nodes crowd.
  const auto [i0, x0] = node(-1);
  const auto [i3, x3] = node(2);
  const double c0 = (a - x1) * (a - x2) * (a - x3) / ((x0 - x1) * (x0 - x2) * (x0 - x3));
  const double c1 = (a - x0) * (a - x2) * (a - x3) / ((x1 - x0) * (x1 - x2) * (x1 - x3));
  const double c2 = (a - x0) * (a - x1) * (a - x3) / ((x2 - x0) * (x2 - x1) * (x2 - x3));
  const double c3 = (a - x0) * (a - x1) * (a - x2) / ((x3 - x0) * (x3 - x1) * (x3 - x2));
  const ErpResponseEntry p0 = plane(i0), p1 = plane(i1), p2 = plane(i2), p3 = plane(i3);
  const auto mix = [&](Vec3 ErpResponseEntry::*m) { return Vec3(c0 * (p0.*m) + c1 * (p1.*m) + c2 * (p2.*m) + c3 * (p3.*m)); };
  return {mix(&ErpResponseEntry::visibleForce_N), mix(&ErpResponseEntry::visibleTorque_Nm), mix(&ErpResponseEntry::irForce_N),
          mix(&ErpResponseEntry::irTorque_Nm)};
}

ErpValue ErpLookup::atBody(const Vec3& sunIn_B, double altitude_m, const EarthModel& earth, const Vec3& north_B, double solar_Wpm2,
                           double mass_kg) const {
  const std::string& file = table_.metadata.modelFile;
  if (!sunIn_B.allFinite() || !(sunIn_B.norm() > 0.0)) throw InputError(file, 0, "the Sun vector must be finite and not zero");
  if (!std::isfinite(altitude_m) || altitude_m < table_.minAltitude_m * (1.0 - 1e-12))
    throw InputError(file, 0, fmt::format("altitude {} km: the response serves {} km and above", altitude_m / 1e3, table_.minAltitude_m / 1e3));
  if (!(solar_Wpm2 > 0.0) || !std::isfinite(solar_Wpm2)) throw InputError(file, 0, "the solar irradiance must be positive");
  if (!(mass_kg >= 0.0) || !std::isfinite(mass_kg)) throw InputError(file, 0, "the mass must be positive (or 0: the table's)");
  const bool knocke = earth.kind() == EarthModel::Kind::Knocke;
  if (knocke && (!north_B.allFinite() || std::abs(north_B.norm() - 1.0) > 1e-9))
    throw InputError(file, 0, "the Knocke Earth needs the north pole in B as a unit vector");
  const Vec3 sun_B = sunIn_B.normalized();
  // The arrays' angle for this Sun, as articulationAngle_rad sets it.
  const Vec3& axis = table_.articulationAxis_B;
  const Vec3& normal = table_.articulationNormal_B;
  const Vec3 across = sun_B - sun_B.dot(axis) * axis;
  const double articulation = across.norm() < 1e-12 ? 0.0 : std::atan2(normal.cross(across).dot(axis), normal.dot(across));
  Vec3 albedoF = Vec3::Zero(), albedoT = Vec3::Zero(), irF = Vec3::Zero(), irT = Vec3::Zero();
  forEachCapNode(altitude_m, kEarthRadius_m, sun_B, table_.rule, [&](const CapNode& n) {
    const EarthModel::Radiance L = earth.radiance(n.normal_B, n.day, sun_B, north_B, solar_Wpm2);
    const double albedo = L.albedo_Wpm2sr * n.solidAngle_sr, ir = L.ir_Wpm2sr * n.solidAngle_sr;
    if (albedo == 0.0 && ir == 0.0) return;
    const ErpResponseEntry e = response(n.toElement_B, articulation);
    albedoF += albedo * e.visibleForce_N, albedoT += albedo * e.visibleTorque_Nm;
    irF += ir * e.irForce_N, irT += ir * e.irTorque_Nm;
  });
  const double m = mass_kg > 0.0 ? mass_kg : table_.metadata.mass_kg;
  ErpValue v;
  v.albedoForce_N = albedoF, v.albedoTorque_Nm = albedoT, v.albedoAccel_mps2 = albedoF / m;
  v.irForce_N = irF, v.irTorque_Nm = irT, v.irAccel_mps2 = irF / m;
  v.force_N = albedoF + irF, v.torque_Nm = albedoT + irT, v.accel_mps2 = v.force_N / m;
  return v;
}

Mat3 ErpLookup::bodyFromInertial(const Vec3& r, const Vec3& sunPosition, double yaw) {
  const Vec3 z = -r.normalized();
  const Vec3 s = (sunPosition - r).normalized();
  Vec3 x = s - s.dot(z) * z;
  if (x.norm() < 1e-12) x = Vec3::UnitZ() - Vec3::UnitZ().dot(z) * z;  // the Sun at the zenith or nadir: x to the north
  if (x.norm() < 1e-12) x = Vec3::UnitX() - Vec3::UnitX().dot(z) * z;
  x.normalize();
  const Vec3 y0 = z.cross(x);
  const Vec3 xYawed = std::cos(yaw) * x + std::sin(yaw) * y0;
  Mat3 m;
  m.row(0) = xYawed.transpose();
  m.row(1) = z.cross(xYawed).transpose();
  m.row(2) = z.transpose();
  return m;
}

ErpValue ErpLookup::atState(const Vec3& position_m, const Vec3& sunPosition_m, double yaw_rad, double unixDays, EarthModel::Kind kind,
                            double mass_kg, double uniformAlbedo, double uniformExitance_Wpm2) const {
  const std::string& file = table_.metadata.modelFile;
  if (!position_m.allFinite() || !sunPosition_m.allFinite() || !std::isfinite(yaw_rad) || !std::isfinite(unixDays))
    throw InputError(file, 0, "the positions, the yaw and the date must be finite");
  if (!(position_m.norm() > kEarthRadius_m)) throw InputError(file, 0, "the spacecraft must be above the Earth's surface");
  if (!(sunPosition_m.norm() > position_m.norm())) throw InputError(file, 0, "the Sun must be farther from the Earth than the spacecraft");
  if (kind == EarthModel::Kind::Uniform && (!(uniformAlbedo >= 0.0 && uniformAlbedo <= 1.0) || !(uniformExitance_Wpm2 >= 0.0)))
    throw InputError(file, 0, "the uniform Earth's albedo must be in [0, 1] and its exitance not negative");
  const Mat3 bodyFromI = bodyFromInertial(position_m, sunPosition_m, yaw_rad);
  const Vec3 sun_B = bodyFromI * (sunPosition_m - position_m).normalized();
  const Vec3 north_B = bodyFromI * Vec3::UnitZ();
  const double distance_au = sunPosition_m.norm() / kAstronomicalUnit_m;
  const double solar = table_.metadata.flux_Wpm2 / (distance_au * distance_au);
  const EarthModel earth = kind == EarthModel::Kind::Knocke ? EarthModel::knocke(knockeDays(unixDays)) : EarthModel::uniform(uniformAlbedo, uniformExitance_Wpm2);
  return atBody(sun_B, position_m.norm() - kEarthRadius_m, earth, north_B, solar, mass_kg);
}

}  // namespace pixsrp
