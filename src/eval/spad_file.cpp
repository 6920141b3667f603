// Reading SPAD "Tabulated Area Vector" files (see docs/tables.md) with the checks GMAT's SPADFileReader
// makes, so that a file pixsrp accepts GMAT accepts too.
#include "pixsrp/eval/spad_file.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "text_fields.h"
#include "pixsrp/error.h"
#include "pixsrp/sun.h"

namespace pixsrp::eval {
namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

double areaUnit(const std::string& unit, const std::string& file, int line) {
  if (unit == "m^2") return 1.0;
  if (unit == "mm^2") return 1e-6;
  if (unit == "cm^2") return 1e-4;
  if (unit == "in^2") return 6.4516e-4;
  if (unit == "ft^2") return 9.290304e-2;
  throw InputError(file, line, fmt::format("force unit '{}' is not one of m^2, mm^2, cm^2, in^2, ft^2", unit));
}

double number(const std::string& s, const std::string& file, int line, const char* what) {
  return detail::parseNumber(s, file, line, what);
}

}  // namespace

SpadFile parseSpad(const std::string& text, const std::string& file) {
  SpadFile f;
  struct Motion {
    std::string name, method;
    double min = NAN, max = NAN;
    int step = 0;
  };
  std::vector<Motion> motions;
  enum { Header, Meta, AfterEnd, Data } state = Header;
  bool haveRecordCount = false, haveAnalysis = false;
  int columnsTorqueX = -1;
  double unitScale[3] = {1.0, 1.0, 1.0};
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = detail::trim(line);
    if (t.empty()) continue;
    if (state == Data && t.find_first_not_of("- ") == std::string::npos) continue;  // dashed rule
    if (state != Data && startsWith(t, "Azimuth")) {
      if (motions.size() != 2) throw InputError(file, lineNo, "a SPAD file needs exactly two Motion blocks, Azimuth then Elevation");
      if (!haveRecordCount) throw InputError(file, lineNo, "missing 'Record count'");
      // Column titles: find Torque(X) if present. NASA's files may run "AzimuthElevation" together.
      std::istringstream titles(t);
      std::vector<std::string> names;
      for (std::string w; titles >> w;) names.push_back(w);
      const int offset = names[0] == "Azimuth" ? 0 : 1;
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == "Torque(X)") columnsTorqueX = static_cast<int>(i) + offset;
      state = Data;
      continue;
    }
    if (state == Data) {
      std::istringstream cells(t);
      std::vector<std::string> v;
      for (std::string w; cells >> w;) v.push_back(w);
      if (startsWith(t, "degree")) {
        if (v.size() < 5 || v[0] != "degrees" || v[1] != "degrees") throw InputError(file, lineNo, "azimuth and elevation must be in degrees");
        for (int k = 0; k < 3; ++k) unitScale[k] = areaUnit(v[2 + k], file, lineNo);
        continue;
      }
      if (v.size() < 5) throw InputError(file, lineNo, fmt::format("a record needs azimuth, elevation and three force values, found {} values", v.size()));
      SpadFile::Record r;
      r.azimuth_deg = number(v[0], file, lineNo, "azimuth");
      r.elevation_deg = number(v[1], file, lineNo, "elevation");
      for (int k = 0; k < 3; ++k) r.area_m2[k] = number(v[2 + k], file, lineNo, "force") * unitScale[k];
      if (columnsTorqueX >= 0 && static_cast<int>(v.size()) >= columnsTorqueX + 3) {
        for (int k = 0; k < 3; ++k) r.arm_m3[k] = number(v[columnsTorqueX + k], file, lineNo, "torque");
        f.hasTorque = true;
      }
      f.records.push_back(r);
      continue;
    }
    if (startsWith(t, "Current")) continue;  // its time holds colons
    if (state == AfterEnd && !startsWith(t, "Record ")) throw InputError(file, lineNo, "'Record count' must follow ': END'");
    if (state == Meta && t.find("END") != std::string::npos) {
      state = AfterEnd;
      continue;
    }
    if (state == Header && startsWith(t, "Motion")) state = Meta;
    const auto colon = t.find(':');
    if (colon == std::string::npos || t.find(':', colon + 1) != std::string::npos)
      throw InputError(file, lineNo, fmt::format("expected one 'key : value' pair, found '{}'", t));
    const std::string key = detail::trim(t.substr(0, colon)), value = detail::trim(t.substr(colon + 1));
    if (state == Header) {
      if (key == "Analysis Type") {
        if (value != "Area") throw InputError(file, lineNo, fmt::format("Analysis Type must be Area, not '{}'", value));
        haveAnalysis = true;
      }
      f.header[key] = value;
    } else if (key == "Motion") {
      if (value != "1" && value != "2") throw InputError(file, lineNo, "Motion must be 1 or 2");
      motions.push_back({});
    } else if (key == "Record count") {
      const double n = number(value, file, lineNo, "Record count");
      if (n != std::floor(n) || n < 1 || n > 1e9) throw InputError(file, lineNo, "Record count must be a whole number from 1 to 10^9");
      f.recordCount = static_cast<std::size_t>(n);
      haveRecordCount = true;
      state = Meta;
    } else if (motions.empty()) {
      throw InputError(file, lineNo, fmt::format("'{}' outside a Motion block", key));
    } else if (key == "Name") {
      motions.back().name = value;
    } else if (key == "Method") {
      if (value != "Step") throw InputError(file, lineNo, "Method must be Step");
      motions.back().method = value;
    } else if (key == "Minimum") {
      motions.back().min = number(value, file, lineNo, "Minimum");
    } else if (key == "Maximum") {
      motions.back().max = number(value, file, lineNo, "Maximum");
    } else if (key == "Step") {
      const double s = number(value, file, lineNo, "Step");
      if (s != std::floor(s) || s <= 0 || s > 360) throw InputError(file, lineNo, "Step must be a whole number of degrees from 1 to 360");
      motions.back().step = static_cast<int>(s);
    } else {
      throw InputError(file, lineNo, fmt::format("unknown field '{}' in the Motion blocks", key));
    }
  }
  if (!haveAnalysis) throw InputError(file, 0, "missing 'Analysis Type'");
  if (state != Data) throw InputError(file, lineNo, "no data records");
  if (motions.size() != 2) throw InputError(file, 0, fmt::format("expected two Motion blocks (Azimuth, Elevation), found {}", motions.size()));
  const Motion &az = motions[0], &el = motions[1];
  if (az.name != "Azimuth" || el.name != "Elevation") throw InputError(file, 0, "the Motion blocks must be Azimuth first and Elevation second");
  if (az.min != -180.0 || az.max != 180.0) throw InputError(file, 0, "the Azimuth range must be -180 to 180");
  if (el.min != -90.0 || el.max != 90.0) throw InputError(file, 0, "the Elevation range must be -90 to 90");
  if (az.step <= 0 || el.step <= 0 || 360 % az.step != 0 || 180 % el.step != 0)
    throw InputError(file, 0, "each Step must divide its range (360 and 180 deg)");
  f.azimuthStep_deg = az.step;
  f.elevationStep_deg = el.step;
  const std::size_t nAz = static_cast<std::size_t>(360 / az.step + 1), nEl = static_cast<std::size_t>(180 / el.step + 1);
  if (f.records.size() != f.recordCount)
    throw InputError(file, 0, fmt::format("Record count is {} but the file holds {} records", f.recordCount, f.records.size()));
  if (f.recordCount != nAz * nEl)
    throw InputError(file, 0, fmt::format("a {} x {} deg grid has {} records, not {}", az.step, el.step, nAz * nEl, f.recordCount));
  for (std::size_t k = 0; k < f.records.size(); ++k) {
    const double wantAz = -180.0 + static_cast<double>(k / nEl) * az.step, wantEl = -90.0 + static_cast<double>(k % nEl) * el.step;
    if (std::abs(f.records[k].azimuth_deg - wantAz) > 1e-6 || std::abs(f.records[k].elevation_deg - wantEl) > 1e-6)
      throw InputError(file, 0,
                       fmt::format("record {} is at azimuth {} elevation {}: expected {} {} (azimuth-major, elevation ascending)", k + 1,
                                   f.records[k].azimuth_deg, f.records[k].elevation_deg, wantAz, wantEl));
  }
  return f;
}

SrpTable spadTable(const SpadFile& f, double flux_Wpm2) {
  SrpTable t;
  t.kind = SweepKind::LatLonGrid;
  t.step_deg = f.elevationStep_deg;
  t.lonStep_deg = f.azimuthStep_deg;
  t.hasTorque = f.hasTorque;
  TableMetadata& m = t.metadata;
  m.flux_Wpm2 = flux_Wpm2;
  const auto header = [&](const char* key) {
    const auto it = f.header.find(key);
    return it == f.header.end() ? std::string() : it->second;
  };
  const auto number = [](const std::string& s, double fallback) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    return !s.empty() && end && *end == '\0' && std::isfinite(v) ? v : fallback;
  };
  m.version = header("Version");
  m.pitch_m = number(header("Pixel Size"), 0.0);
  const double reflections = number(header("Reflections"), 0.0);
  m.bounces = reflections >= 0.0 && reflections < 1e6 ? static_cast<int>(reflections) : 0;
  double com[3] = {0.0, 0.0, 0.0};
  if (std::sscanf(header("Center of Mass").c_str(), " ( %lf , %lf , %lf )", &com[0], &com[1], &com[2]) == 3 && std::isfinite(com[0]) &&
      std::isfinite(com[1]) && std::isfinite(com[2]))
    m.centerOfMass_m = Vec3(com[0], com[1], com[2]);
  m.utcTime = header("Current time");
  const double pressure = flux_Wpm2 / kSpeedOfLight_mps;  // N/m^2 at 1 AU: force = P x area
  for (const SpadFile::Record& r : f.records) {
    SweepRow row;
    row.direction.lat_deg = r.elevation_deg;
    row.direction.lon_deg = r.azimuth_deg;
    row.direction.sun_B = row.direction.articulationSun_B = sunFromLatLon(r.elevation_deg, r.azimuth_deg);
    row.force_N = pressure * r.area_m2;
    row.torque_Nm = pressure * r.arm_m3;
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace pixsrp::eval
