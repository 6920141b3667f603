#include "pixsrp/sweep/sweep.h"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "pixsrp/error.h"
#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/sun.h"
#include "pixsrp/tables/table_csv.h"
#include "pixsrp/version.h"
#include "text_fields.h"
#include "support/sha256.h"

namespace pixsrp {
namespace {

/// Number of steps of `step_deg` in `span_deg`, which it must divide exactly.
int stepsIn(double span_deg, double step_deg, const char* what) {
  if (!(step_deg > 0.0) || !std::isfinite(step_deg)) throw std::invalid_argument(fmt::format("the {} step must be positive", what));
  const double n = span_deg / step_deg;
  const double rounded = std::round(n);
  if (std::abs(n - rounded) > 1e-9 * n || rounded < 1.0)
    throw std::invalid_argument(fmt::format("the {} step {} deg does not divide {} deg", what, step_deg, span_deg));
  return static_cast<int>(rounded);
}

}  // namespace

std::vector<SweepDirection> latLonGrid(double step_deg) {
  const int nLat = stepsIn(180.0, step_deg, "grid"), nLon = 2 * nLat;
  const double step = 180.0 / nLat;  // exact multiples: no drift from repeated addition
  std::vector<SweepDirection> out;
  out.reserve(static_cast<std::size_t>(nLon + 1) * static_cast<std::size_t>(nLat + 1));
  for (int i = 0; i <= nLon; ++i)
    for (int j = 0; j <= nLat; ++j) {
      SweepDirection d;
      d.lon_deg = -180.0 + step * i;
      d.lat_deg = -90.0 + step * j;
      // The poles are one direction whatever the longitude: the same vector for every row there.
      d.sun_B = j == 0 ? Vec3(0, 0, -1) : j == nLat ? Vec3(0, 0, 1) : sunFromLatLon(d.lat_deg, d.lon_deg);
      d.articulationSun_B = d.sun_B;
      out.push_back(d);
    }
  return out;
}

std::vector<SweepDirection> epsSweep(double step_deg, double perturb_deg) {
  const int n = stepsIn(180.0, step_deg, "EPS");
  const double step = 180.0 / n;
  std::vector<SweepDirection> out;
  for (int i = 0; i <= n; ++i) {
    SweepDirection d;
    d.eps_deg = step * i;
    d.perturb_deg = perturb_deg;
    d.articulationSun_B = sunFromEps(d.eps_deg);
    d.sun_B = sunFromEpsPerturbed(d.eps_deg, perturb_deg);
    latLonFromSun(d.sun_B, d.lat_deg, d.lon_deg);
    out.push_back(d);
  }
  return out;
}

namespace {

SweepDirection listDirectionTo(const Vec3& sun_B) {
  SweepDirection d;
  d.sun_B = d.articulationSun_B = sun_B;
  latLonFromSun(d.sun_B, d.lat_deg, d.lon_deg);
  return d;
}

}  // namespace

SweepDirection listDirection(double lat_deg, double lon_deg) {
  if (!(std::abs(lat_deg) <= 90.0)) throw std::invalid_argument(fmt::format("latitude {} is outside [-90, 90]", lat_deg));
  return listDirectionTo(sunFromLatLon(lat_deg, lon_deg));
}

SweepDirection listDirection(const Vec3& sun_B) {
  if (!sun_B.allFinite()) throw std::invalid_argument("the Sun vector must be finite");
  if (sun_B.norm() < 1e-12) throw std::invalid_argument("the Sun vector must not be zero");
  return listDirectionTo(sun_B.normalized());
}

std::vector<SweepDirection> directionsFromCsv(const std::string& text, const std::string& fileName) {
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  std::vector<std::string> header;
  std::vector<SweepDirection> out;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const auto cells = detail::csvCells(line);
    if (header.empty()) {
      header = cells;
      if (header != std::vector<std::string>{"lat_deg", "lon_deg"} && header != std::vector<std::string>{"sun_x", "sun_y", "sun_z"})
        throw InputError(fileName, lineNo, "the header must be 'lat_deg,lon_deg' or 'sun_x,sun_y,sun_z'");
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(fileName, lineNo, fmt::format("expected {} values, found {}", header.size(), cells.size()));
    std::vector<double> v;
    for (const auto& c : cells) v.push_back(detail::parseNumber(c, fileName, lineNo));
    try {
      out.push_back(v.size() == 2 ? listDirection(v[0], v[1]) : listDirection(Vec3(v[0], v[1], v[2])));
    } catch (const std::invalid_argument& e) {
      throw InputError(fileName, lineNo, e.what());
    }
  }
  if (header.empty()) throw InputError(fileName, lineNo, "no header row");
  if (out.empty()) throw InputError(fileName, lineNo, "no directions");
  return out;
}

SrpTable runSweep(const SrpModel& model, SweepKind kind, double step_deg, const std::vector<SweepDirection>& directions,
                  const TraceSettings& settings, const std::function<void(std::size_t, std::size_t)>& progress,
                  const RunControl& control) {
  SrpTable table;
  table.kind = kind;
  table.step_deg = step_deg;
  table.metadata = metadataFor(model, settings);
  table.effects = effectsOf(model, settings);
  table.parameters = tableParameters(model, settings);
  // Exact repeats (the grid's pole rows) are traced once: keyed by both Sun vectors' bits.
  std::map<std::array<double, 6>, std::size_t> traced;
  std::vector<std::size_t> source(directions.size());
  std::vector<std::pair<Vec3, Vec3>> unique;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const SweepDirection& d = directions[i];
    const std::array<double, 6> key{d.sun_B.x(), d.sun_B.y(), d.sun_B.z(), d.articulationSun_B.x(), d.articulationSun_B.y(),
                                    d.articulationSun_B.z()};
    const auto [it, added] = traced.emplace(key, unique.size());
    if (added) unique.emplace_back(d.sun_B, d.articulationSun_B);
    source[i] = it->second;
  }
  const std::string sweep = kind == SweepKind::List ? tableKindName(kind) : fmt::format("{} step_deg={}", tableKindName(kind), step_deg);
  const std::vector<DirectionValues> results = traceDirections(model, unique, settings, control, sweep, [&](std::size_t done, std::size_t total) {
    if (progress) progress(done * directions.size() / total, directions.size());
  });
  if (!control.isRoot()) return table;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    SweepRow row;
    row.direction = directions[i];
    setRow(row, results[source[i]], model.spacecraft().mass_kg, table.effects.any());
    table.rows.push_back(row);
  }
  return table;
}

TableEffects effectsOf(const SrpModel& model, const TraceSettings& settings) {
  const Spacecraft& craft = model.spacecraft();
  return {craft.hasThermal(), !craft.emitters.empty(), craft.hasParts() ? settings.thermalRays : 0};
}

RowValues rowValues(const DirectionValues& v, double mass_kg, bool parts) {
  RowValues out;
  out.force_N = v.force_N, out.accel_mps2 = v.accel_mps2, out.torque_Nm = v.torque_Nm;
  if (parts) {
    out.thermal = {v.thermalForce_N, v.thermalForce_N / mass_kg, v.thermalTorque_Nm};
    out.emitters = {v.emitterForce_N, v.emitterForce_N / mass_kg, v.emitterTorque_Nm};
  }
  return out;
}

void setRow(SweepRow& row, const DirectionValues& v, double mass_kg, bool parts) {
  static_cast<RowValues&>(row) = rowValues(v, mass_kg, parts);
  row.partials.clear();
  for (const DirectionValues& d : v.partials) row.partials.push_back(rowValues(d, mass_kg, parts));
}

std::vector<std::string> tableParameters(const SrpModel& model, const TraceSettings& settings) {
  std::vector<std::string> names;
  if (settings.partials)
    for (const OpticalParameter& p : opticalParameters(model.spacecraft())) names.push_back(p.name);
  return names;
}

TableMetadata metadataFor(const SrpModel& model, const TraceSettings& settings) {
  TableMetadata m;
  m.version = kVersion;
  m.mass_kg = model.spacecraft().mass_kg;
  m.centerOfMass_m = model.spacecraft().centerOfMass_m;
  m.flux_Wpm2 = settings.flux_Wpm2;
  m.pitch_m = settings.pitch_m;
  m.bounces = settings.bounces;
  m.diffuseRays = settings.diffuseRays;
  m.modelFile = model.spacecraft().sourceFile;
  // A model parsed from text in memory names a file that need not exist: no checksum then.
  if (!m.modelFile.empty() && std::filesystem::is_regular_file(m.modelFile)) m.modelSha256 = sha256OfFile(m.modelFile);
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  m.utcTime = buffer;
  return m;
}

namespace {

/// SHA-256 in hex of the bytes `feed` hands to its `update` callback.
std::string sha256Of(const std::function<void(const std::function<void(const char*, std::size_t)>&)>& feed) {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  feed([&](const char* data, std::size_t size) { EVP_DigestUpdate(ctx, data, size); });
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(ctx, digest, &length);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

}  // namespace

std::string sha256OfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read '{}' for its checksum", path));
  return sha256Of([&](const auto& update) {
    char buffer[1 << 16];
    while (in) {
      in.read(buffer, sizeof buffer);
      update(buffer, static_cast<std::size_t>(in.gcount()));
    }
  });
}

std::string sha256OfBytes(const std::string& bytes) {
  return sha256Of([&](const auto& update) { update(bytes.data(), bytes.size()); });
}

}  // namespace pixsrp
