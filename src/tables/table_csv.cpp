#include "pixsrp/tables/table_csv.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "pixsrp/error.h"
#include "pixsrp/sun.h"
#include "text_fields.h"

namespace pixsrp {
namespace {

/// The value columns, in file order: header `STEMx_UNIT`, `STEMy_UNIT`, `STEMz_UNIT`. A new column
/// of every table is one line here and a member of SweepRow.
template <class Of>
struct VectorColumn {
  const char* stem;
  const char* unit;
  Vec3 Of::*member;
};
constexpr VectorColumn<RowValues> kValueColumns[] = {
    {"f", "N", &RowValues::force_N},
    {"a", "mps2", &RowValues::accel_mps2},
    {"t", "Nm", &RowValues::torque_Nm},
};

/// The column groups of the parts, after the totals when the table has them: header
/// `STEMx_PART_UNIT`, e.g. fx_thermal_N, tz_emitters_Nm.
constexpr VectorColumn<PartValues> kPartColumns[] = {
    {"f", "N", &PartValues::force_N},
    {"a", "mps2", &PartValues::accel_mps2},
    {"t", "Nm", &PartValues::torque_Nm},
};
struct PartGroup {
  const char* name;
  bool TableEffects::*present;
  PartValues RowValues::*values;
};
constexpr PartGroup kPartGroups[] = {
    {"thermal", &TableEffects::thermal, &RowValues::thermal},
    {"emitters", &TableEffects::emitters, &RowValues::emitters},
};

/// The label columns of each kind, and whether its rows carry the Sun vector.
struct Labels {
  std::vector<const char*> names;
  bool sun;
};
Labels labelsOf(SweepKind kind) {
  switch (kind) {
    case SweepKind::Eps: return {{"eps_deg", "perturb_deg"}, true};
    case SweepKind::Spin: return {{"gamma_deg"}, false};
    case SweepKind::LatLonGrid:
    case SweepKind::List: break;
  }
  return {{"lat_deg", "lon_deg"}, true};
}

/// The value columns' names: the totals, then the parts the table has.
std::vector<std::string> valueHeaderOf(const TableEffects& effects) {
  std::vector<std::string> h;
  for (const auto& c : kValueColumns)
    for (const char* axis : {"x", "y", "z"}) h.push_back(fmt::format("{}{}_{}", c.stem, axis, c.unit));
  for (const PartGroup& g : kPartGroups)
    if (effects.*g.present)
      for (const auto& c : kPartColumns)
        for (const char* axis : {"x", "y", "z"}) h.push_back(fmt::format("{}{}_{}_{}", c.stem, axis, g.name, c.unit));
  return h;
}

/// The label columns' names: the direction (or gamma) and the Sun vector.
std::vector<std::string> labelHeaderOf(SweepKind kind) {
  const Labels labels = labelsOf(kind);
  std::vector<std::string> h(labels.names.begin(), labels.names.end());
  if (labels.sun) h.insert(h.end(), {"sun_x", "sun_y", "sun_z"});
  return h;
}

std::vector<std::string> headerOf(SweepKind kind, const TableEffects& effects = {}) {
  std::vector<std::string> h = labelHeaderOf(kind);
  for (std::string& v : valueHeaderOf(effects)) h.push_back(std::move(v));
  return h;
}

/// A row's values in column order (valueHeaderOf).
template <class Cell>
void valueCells(const RowValues& r, const TableEffects& effects, Cell&& cell) {
  for (const auto& c : kValueColumns)
    for (int k = 0; k < 3; ++k) cell((r.*c.member)[k]);
  for (const PartGroup& g : kPartGroups)
    if (effects.*g.present)
      for (const auto& c : kPartColumns)
        for (int k = 0; k < 3; ++k) cell(((r.*g.values).*c.member)[k]);
}

/// A row's values read from `v` at `next` onwards, in column order.
void readValues(RowValues& r, const TableEffects& effects, const std::vector<double>& v, std::size_t& next) {
  for (const auto& c : kValueColumns) {
    r.*c.member = Vec3(v[next], v[next + 1], v[next + 2]);
    next += 3;
  }
  for (const PartGroup& g : kPartGroups)
    if (effects.*g.present)
      for (const auto& c : kPartColumns) {
        (r.*g.values).*c.member = Vec3(v[next], v[next + 1], v[next + 2]);
        next += 3;
      }
}

/// A row's label cells (labelHeaderOf).
template <class Cell>
void labelCells(const SweepRow& r, SweepKind kind, Cell&& cell) {
  const SweepDirection& d = r.direction;
  if (kind == SweepKind::Spin) cell(r.gamma_deg);
  else if (kind == SweepKind::Eps) cell(d.eps_deg), cell(d.perturb_deg);
  else cell(d.lat_deg), cell(d.lon_deg);
  if (labelsOf(kind).sun)
    for (int k = 0; k < 3; ++k) cell(d.sun_B[k]);
}

/// "reflection, thermal, emitters": what the totals include.
std::string effectsText(const TableEffects& e) {
  std::string text = "reflection";
  for (const PartGroup& g : kPartGroups)
    if (e.*g.present) text += std::string(", ") + g.name;
  return text;
}

constexpr const char* kSpinFrame = "sun-spin-axis x_s, y_s, z_s (van der Ha & Lappas 2007, Eq. 4); spin averages";

double plusZero(double v) { return v + 0.0; }  // -0 is written as 0

std::string vectorText(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

/// The metadata lines of a file, each with its line for messages.
struct MetadataLines {
  std::map<std::string, std::pair<std::string, int>> byKey;
  const std::string& file;

  const std::string* text(const char* key) const {
    const auto it = byKey.find(key);
    return it == byKey.end() ? nullptr : &it->second.first;
  }
  int line(const char* key) const { return byKey.at(key).second; }
  double number(const char* key, double fallback) const {
    const std::string* t = text(key);
    return t ? detail::parseNumber(*t, file, line(key), key) : fallback;
  }
  int whole(const char* key) const {
    const double v = number(key, 0.0);
    if (v != std::floor(v) || std::abs(v) > 1e9) throw InputError(file, line(key), fmt::format("{} must be a whole number, not {}", key, v));
    return static_cast<int>(v);
  }
  Vec3 vector(const char* key, const Vec3& fallback) const {
    const std::string* t = text(key);
    if (!t) return fallback;
    const std::string s = detail::trim(*t);
    if (s.size() < 2 || s.front() != '[' || s.back() != ']')
      throw InputError(file, line(key), fmt::format("{} must be [x, y, z], not '{}'", key, s));
    const std::vector<std::string> cells = detail::csvCells(s.substr(1, s.size() - 2));
    if (cells.size() != 3) throw InputError(file, line(key), fmt::format("{} must be [x, y, z], not '{}'", key, s));
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = detail::parseNumber(cells[static_cast<std::size_t>(k)], file, line(key), key);
    return v;
  }
  std::string string(const char* key) const { return text(key) ? *text(key) : std::string(); }
};

/// The metadata every table starts with, in file order: its key, how it is written and how it is
/// read back. The one list of them: the writer, the reader and tableMetadataLines use it.
struct MetadataField {
  const char* key;
  std::string (*text)(const TableMetadata&);
  void (*read)(TableMetadata&, const MetadataLines&, const char* key);
};
const MetadataField kMetadataFields[] = {
    {"pixsrp_version", [](const TableMetadata& m) { return m.version; }, [](TableMetadata& m, const MetadataLines& l, const char* k) { m.version = l.string(k); }},
    {"model_file", [](const TableMetadata& m) { return m.modelFile; }, [](TableMetadata& m, const MetadataLines& l, const char* k) { m.modelFile = l.string(k); }},
    {"model_sha256", [](const TableMetadata& m) { return m.modelSha256; },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.modelSha256 = l.string(k); }},
    {"mass_kg", [](const TableMetadata& m) { return fmt::format("{}", m.mass_kg); },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.mass_kg = l.number(k, 0.0); }},
    {"center_of_mass_m", [](const TableMetadata& m) { return vectorText(m.centerOfMass_m); },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.centerOfMass_m = l.vector(k, Vec3::Zero()); }},
    {"flux_Wpm2", [](const TableMetadata& m) { return fmt::format("{}", m.flux_Wpm2); },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.flux_Wpm2 = l.number(k, 0.0); }},
    {"pitch_m", [](const TableMetadata& m) { return fmt::format("{}", m.pitch_m); },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.pitch_m = l.number(k, 0.0); }},
    {"bounces", [](const TableMetadata& m) { return fmt::format("{}", m.bounces); },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.bounces = l.whole(k); }},
    {"diffuse_rays", [](const TableMetadata& m) { return fmt::format("{}", m.diffuseRays); },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.diffuseRays = l.whole(k); }},
    {"command_line", [](const TableMetadata& m) { return m.commandLine; },
     [](TableMetadata& m, const MetadataLines& l, const char* k) { m.commandLine = l.string(k); }},
    {"utc_time", [](const TableMetadata& m) { return m.utcTime; }, [](TableMetadata& m, const MetadataLines& l, const char* k) { m.utcTime = l.string(k); }},
};

SweepKind kindNamed(const std::string& name, const std::string& file, int line) {
  for (const SweepKind k : {SweepKind::Eps, SweepKind::LatLonGrid, SweepKind::List, SweepKind::Spin})
    if (name == tableKindName(k)) return k;
  throw InputError(file, line, fmt::format("unknown table kind '{}' (eps, latlon_grid, directions or spin)", name));
}

}  // namespace

const char* tableKindName(SweepKind kind) {
  switch (kind) {
    case SweepKind::Eps: return "eps";
    case SweepKind::LatLonGrid: return "latlon_grid";
    case SweepKind::List: return "directions";
    case SweepKind::Spin: return "spin";
  }
  return "directions";
}

std::vector<std::pair<std::string, std::string>> tableMetadataLines(const SrpTable& t) {
  std::vector<std::pair<std::string, std::string>> lines;
  for (const MetadataField& f : kMetadataFields) lines.emplace_back(f.key, f.text(t.metadata));
  lines.emplace_back("table", tableKindName(t.kind));
  if (t.kind == SweepKind::Spin) {
    lines.emplace_back("spin_axis_B", vectorText(t.spinAxes.axis_B));
    lines.emplace_back("phase_reference_B", vectorText(t.spinAxes.reference_B));
    lines.emplace_back("phases", fmt::format("{}", t.phases));
  }
  if (t.kind != SweepKind::List) lines.emplace_back("step_deg", fmt::format("{}", t.step_deg));
  if (t.kind == SweepKind::Spin) lines.emplace_back("frame", kSpinFrame);
  if (t.effects.any()) {  // a table of sunlight alone has neither line
    lines.emplace_back("effects", effectsText(t.effects));
    lines.emplace_back("thermal_rays", fmt::format("{}", t.effects.thermalRays));
  }
  return lines;
}

void writeTableCsv(std::ostream& out, const SrpTable& t) {
  for (const auto& [key, value] : tableMetadataLines(t)) fmt::print(out, "# {}: {}\n", key, value);
  const std::vector<std::string> header = headerOf(t.kind, t.effects);
  fmt::print(out, "{}\n", fmt::join(header, ","));

  fmt::memory_buffer line;
  for (const SweepRow& r : t.rows) {
    line.clear();
    const auto cell = [&](double v) { fmt::format_to(std::back_inserter(line), "{}{}", line.size() ? "," : "", plusZero(v)); };
    labelCells(r, t.kind, cell);
    valueCells(r, t.effects, cell);
    line.push_back('\n');
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

std::string partialsPathFor(const std::string& tablePath) {
  const std::filesystem::path p(tablePath);
  return (p.parent_path() / (p.stem().string() + ".partials.csv")).string();
}

void writePartialsCsv(std::ostream& out, const SrpTable& t) {
  if (t.parameters.empty()) throw std::invalid_argument("the table has no partials");
  for (const auto& [key, value] : tableMetadataLines(t)) fmt::print(out, "# {}: {}\n", key, value);
  fmt::print(out, "# partials: {}\n", fmt::join(t.parameters, ", "));
  std::vector<std::string> header = labelHeaderOf(t.kind);
  const std::vector<std::string> values = valueHeaderOf(t.effects);
  for (const std::string& p : t.parameters)
    for (const std::string& v : values) header.push_back(fmt::format("d{}/d{}", v, p));
  fmt::print(out, "{}\n", fmt::join(header, ","));
  fmt::memory_buffer line;
  for (const SweepRow& r : t.rows) {
    if (r.partials.size() != t.parameters.size()) throw std::invalid_argument("a row of the table lacks its partials");
    line.clear();
    const auto cell = [&](double v) { fmt::format_to(std::back_inserter(line), "{}{}", line.size() ? "," : "", plusZero(v)); };
    labelCells(r, t.kind, cell);
    for (const RowValues& d : r.partials) valueCells(d, t.effects, cell);
    line.push_back('\n');
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

void readPartialsCsv(const std::string& text, const std::string& fileName, SrpTable& t) {
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  std::vector<std::string> parameters, header;
  int partialsLine = 0;
  std::size_t row = 0;
  const std::vector<std::string> labels = labelHeaderOf(t.kind);
  // Written with the table, the file repeats its metadata: a partials file left from another run
  // (another time, pitch or model) is refused, never read as this table's.
  std::map<std::string, std::string> tableMetadata;
  for (auto& [key, value] : tableMetadataLines(t)) tableMetadata[key] = value;
  while (std::getline(in, line)) {
    ++lineNo;
    if (detail::trim(line).empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;
      const std::string key = detail::trim(line.substr(1, colon - 1)), value = detail::trim(line.substr(colon + 1));
      if (key == "partials") {
        partialsLine = lineNo;
        for (const std::string& p : detail::csvCells(value)) parameters.push_back(detail::trim(p));
      } else if (const auto it = tableMetadata.find(key); it != tableMetadata.end() && it->second != value) {
        throw InputError(fileName, lineNo,
                         fmt::format("the partials are of another run: their {} is '{}', the table's '{}'", key, value, it->second));
      }
      continue;
    }
    const std::vector<std::string> cells = detail::csvCells(line);
    if (header.empty()) {
      if (parameters.empty()) throw InputError(fileName, lineNo, "not a pixsrp partials table: no '# partials: ...' line before the header");
      header = labels;
      for (const std::string& p : parameters)
        for (const std::string& v : valueHeaderOf(t.effects)) header.push_back(fmt::format("d{}/d{}", v, p));
      if (cells != header)
        throw InputError(fileName, lineNo,
                         fmt::format("the header does not match the table: expected {}, then d<column>/d<parameter> for each of the {} "
                                     "parameters of line {} and the table's columns",
                                     fmt::join(labels, ","), parameters.size(), partialsLine));
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(fileName, lineNo, fmt::format("expected {} values, found {}", header.size(), cells.size()));
    if (row >= t.rows.size()) throw InputError(fileName, lineNo, fmt::format("more rows than the table's {}", t.rows.size()));
    std::vector<double> v(header.size());
    for (std::size_t i = 0; i < header.size(); ++i) v[i] = detail::parseNumber(cells[i], fileName, lineNo, header[i]);
    SweepRow& r = t.rows[row++];
    // The same rows in the same order: the labels must be the table's, bit for bit.
    std::size_t next = 0;
    bool same = true;
    labelCells(r, t.kind, [&](double x) { same = same && plusZero(x) == v[next++]; });
    if (!same) throw InputError(fileName, lineNo, fmt::format("row {} is not the table's row {} (its direction differs)", row, row));
    r.partials.assign(parameters.size(), {});
    for (RowValues& d : r.partials) readValues(d, t.effects, v, next);
  }
  if (header.empty()) throw InputError(fileName, lineNo, "not a pixsrp partials table: no header row");
  if (row != t.rows.size()) throw InputError(fileName, lineNo, fmt::format("{} rows, but the table has {}", row, t.rows.size()));
  t.parameters = std::move(parameters);
}

SrpTable readTableCsv(const std::string& text, const std::string& fileName) {
  SrpTable t;
  MetadataLines meta{{}, fileName};
  std::istringstream in(text);
  std::string line;
  int lineNo = 0, headerLine = 0;
  std::optional<SweepKind> headerKind;
  TableEffects headerEffects;
  std::vector<std::pair<int, std::vector<double>>> cellsByLine;
  std::vector<std::string> header;  // the header row, once read
  while (std::getline(in, line)) {
    ++lineNo;
    if (detail::trim(line).empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(':');
      if (colon != std::string::npos)
        meta.byKey[detail::trim(line.substr(1, colon - 1))] = {detail::trim(line.substr(colon + 1)), lineNo};
      continue;
    }
    const std::vector<std::string> cells = detail::csvCells(line);
    if (!headerKind) {
      for (const SweepKind k : {SweepKind::List, SweepKind::Eps, SweepKind::Spin})
        for (const bool thermal : {false, true})
          for (const bool emitters : {false, true}) {
            const TableEffects e{thermal, emitters, 0};
            if (cells == headerOf(k, e)) headerKind = k, header = cells, headerEffects = e;
          }
      if (!headerKind)
        throw InputError(fileName, lineNo,
                         "not a pixsrp table: the header must be lat_deg,lon_deg (or eps_deg,perturb_deg),sun_x,...,tz_Nm, or "
                         "gamma_deg,fx_N,...,tz_Nm for a spin table, then the thermal and emitters columns if any (see docs/tables.md)");
      headerLine = lineNo;
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(fileName, lineNo, fmt::format("expected {} values, found {}", header.size(), cells.size()));
    std::vector<double> v(header.size());
    for (std::size_t i = 0; i < header.size(); ++i) v[i] = detail::parseNumber(cells[i], fileName, lineNo, header[i]);
    cellsByLine.emplace_back(lineNo, std::move(v));
  }
  if (!headerKind) throw InputError(fileName, lineNo, "not a pixsrp table: no header row");
  if (cellsByLine.empty()) throw InputError(fileName, lineNo, "the table has no rows");

  // The kind: the `table` key, which must agree with the header (a directions table and a grid
  // share one), or else what the header says.
  t.kind = meta.text("table") ? kindNamed(*meta.text("table"), fileName, meta.line("table")) : *headerKind;
  const SweepKind labelled = t.kind == SweepKind::LatLonGrid ? SweepKind::List : t.kind;
  if (labelled != *headerKind)
    throw InputError(fileName, headerLine, fmt::format("a '{}' table has the header {}", tableKindName(t.kind), fmt::join(headerOf(t.kind), ",")));

  for (const MetadataField& f : kMetadataFields) f.read(t.metadata, meta, f.key);
  t.step_deg = meta.number("step_deg", 0.0);
  t.effects = headerEffects;
  t.effects.thermalRays = meta.whole("thermal_rays");
  if (meta.text("effects") && *meta.text("effects") != effectsText(t.effects))
    throw InputError(fileName, meta.line("effects"),
                     fmt::format("effects '{}' do not match the columns, which hold '{}'", *meta.text("effects"), effectsText(t.effects)));
  if (t.kind == SweepKind::Spin) {
    t.spinAxes.axis_B = meta.vector("spin_axis_B", Vec3::UnitZ());
    t.spinAxes.reference_B = meta.vector("phase_reference_B", Vec3::UnitX());
    t.spinAxes.third_B = t.spinAxes.axis_B.cross(t.spinAxes.reference_B);
    t.phases = meta.whole("phases");
  }

  for (const auto& [rowLine, v] : cellsByLine) {
    SweepRow r;
    std::size_t next = 0;
    SweepDirection& d = r.direction;
    if (t.kind == SweepKind::Spin) {
      r.gamma_deg = v[next++];
      if (!t.rows.empty() && !(r.gamma_deg > t.rows.back().gamma_deg))
        throw InputError(fileName, rowLine, fmt::format("gamma_deg {} does not follow {}: the rows must ascend", r.gamma_deg, t.rows.back().gamma_deg));
      if (t.rows.empty() && r.gamma_deg != 0.0)
        throw InputError(fileName, rowLine, fmt::format("the first row must be gamma_deg 0, not {}", r.gamma_deg));
    } else {
      const double a = v[next++], b = v[next++];
      d.sun_B = Vec3(v[next], v[next + 1], v[next + 2]);
      next += 3;
      d.articulationSun_B = d.sun_B;
      if (t.kind == SweepKind::Eps) {
        d.eps_deg = a, d.perturb_deg = b;
        d.articulationSun_B = sunFromEps(a);
        latLonFromSun(d.sun_B, d.lat_deg, d.lon_deg);
      } else {
        d.lat_deg = a, d.lon_deg = b;
      }
    }
    readValues(r, t.effects, v, next);
    t.rows.push_back(r);
  }
  if (t.kind == SweepKind::Spin && (t.rows.size() < 2 || t.rows.back().gamma_deg != 180.0))
    throw InputError(fileName, lineNo, "a spin table must run from gamma_deg 0 to 180");
  return t;
}

}  // namespace pixsrp
