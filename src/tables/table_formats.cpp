#include "pixsrp/tables/table_formats.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pixsrp/constants.h"

namespace pixsrp {
namespace {

void requireGrid(const SrpTable& t, const char* format) {
  if (t.kind != SweepKind::LatLonGrid) throw std::invalid_argument(fmt::format("{} files hold lat/lon grids (pixsrp grid)", format));
}

/// Cells of the grid in latitude (nLat) and longitude (2 nLat).
int latCells(const SrpTable& t) { return static_cast<int>(std::lround(180.0 / t.step_deg)); }

}  // namespace

void writeSpad(std::ostream& out, const SrpTable& t, const std::string& systemName) {
  requireGrid(t, "SPAD");
  if (std::abs(t.step_deg - std::round(t.step_deg)) > 1e-12)
    throw std::invalid_argument(fmt::format("SPAD files need a whole-degree step (GMAT reads it as an integer), not {} deg", t.step_deg));
  const int step = static_cast<int>(std::lround(t.step_deg));
  const TableMetadata& m = t.metadata;
  const double pressure = m.flux_Wpm2 / kSpeedOfLight_mps;  // N/m^2 at 1 AU: area = F / P
  std::string system = systemName;
  std::replace(system.begin(), system.end(), ':', ' ');  // a ':' would split GMAT's key : value
  fmt::print(out, "Version            : pixsrp {}\n", m.version);
  fmt::print(out, "System             : {}\n", system.empty() ? "pixsrp model" : system);
  fmt::print(out, "Analysis Type      : Area\n");
  fmt::print(out, "Reflections        : {}\n", m.bounces);
  fmt::print(out, "Pixel Size         : {}\n", m.pitch_m);
  fmt::print(out, "Pressure           : 1\n");
  fmt::print(out, "Center of Mass     :  ({}, {}, {})\n", m.centerOfMass_m.x(), m.centerOfMass_m.y(), m.centerOfMass_m.z());
  fmt::print(out, "Current time       : {}\n\n", m.utcTime);
  fmt::print(out, "Motion    : 1\n  Name    : Azimuth\n  Method  : Step\n  Minimum : -180\n  Maximum : 180\n  Step    : {}\n", step);
  fmt::print(out, "Motion    : 2\n  Name    : Elevation\n  Method  : Step\n  Minimum : -90\n  Maximum : 90\n  Step    : {}\n", step);
  fmt::print(out, ": END\n\nRecord count       : {}\n\n", t.rows.size());
  fmt::print(out, " Azimuth Elevation         Force(X)         Force(Y)         Force(Z)        Torque(X)        Torque(Y)        Torque(Z)\n");
  fmt::print(out, " degrees   degrees              m^2              m^2              m^2              m^3              m^3              m^3\n");
  fmt::print(out, " ------- --------- ---------------- ---------------- ---------------- ---------------- ---------------- ----------------\n");
  for (const SweepRow& r : t.rows) {
    const Vec3 area = r.force_N / pressure, arm = r.torque_Nm / pressure;
    fmt::print(out, " {:7.2f} {:9.2f} {:16.9e} {:16.9e} {:16.9e} {:16.9e} {:16.9e} {:16.9e}\n", r.direction.lon_deg + 0.0,
               r.direction.lat_deg + 0.0, area.x(), area.y(), area.z(), arm.x(), arm.y(), arm.z());
  }
}

void writeBasiliskXml(std::ostream& out, const SrpTable& t) {
  const Vec3 com = t.metadata.centerOfMass_m;
  auto block = [&](const char* list, const char* entry, auto value) {
    fmt::print(out, "  <{}>\n", list);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const Vec3 v = value(t.rows[i]);
      fmt::print(out, "    <{} index=\"{}\"><value_1>{}</value_1><value_2>{}</value_2><value_3>{}</value_3></{}>\n", entry, i,
                 v.x() + 0.0, v.y() + 0.0, v.z() + 0.0, entry);
    }
    fmt::print(out, "  </{}>\n", list);
  };
  fmt::print(out, "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<srp_values>\n");
  block("sHatBValues", "sHat_B", [](const SweepRow& r) { return r.direction.sun_B; });
  block("forceBValues", "force_B", [](const SweepRow& r) { return r.force_N; });
  // About the body-frame origin: T_O = T_CoM + r_CoM x F.
  block("torqueBValues", "torque_B", [&](const SweepRow& r) { return Vec3(r.torque_Nm + com.cross(r.force_N)); });
  fmt::print(out, "</srp_values>\n");
}

void writeSurferGrid(std::ostream& out, const SrpTable& t, int axis) {
  requireGrid(t, "Surfer");
  const int nLat = latCells(t), nLon = 2 * nLat;
  double lo = INFINITY, hi = -INFINITY;
  for (const SweepRow& r : t.rows) lo = std::min(lo, r.accel_mps2[axis]), hi = std::max(hi, r.accel_mps2[axis]);
  fmt::print(out, "DSAA\n{} {}\n-180 180\n-90 90\n{} {}\n", nLon + 1, nLat + 1, lo, hi);
  // The table is lon-major; a Surfer row is one latitude, west to east.
  for (int j = 0; j <= nLat; ++j) {
    for (int i = 0; i <= nLon; ++i) {
      const SweepRow& r = t.rows[static_cast<std::size_t>(i) * static_cast<std::size_t>(nLat + 1) + static_cast<std::size_t>(j)];
      fmt::print(out, "{}{}", i ? " " : "", r.accel_mps2[axis] + 0.0);
    }
    fmt::print(out, "\n");
  }
}

std::string surferPathFor(const std::string& base, int axis) {
  const char* suffix[] = {"_x", "_y", "_z"};
  const std::string stem = base.size() > 4 && base.ends_with(".grd") ? base.substr(0, base.size() - 4) : base;
  return stem + suffix[axis] + ".grd";
}

}  // namespace pixsrp
