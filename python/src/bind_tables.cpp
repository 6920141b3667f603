// Tables: a sweep's table (traced or read back from its CSV), a spin table, the Fourier fit, and
// their writers (see docs/tables.md).
#include <fmt/format.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <numbers>

#include <nanobind/stl/filesystem.h>

#include <filesystem>

#include "bindings.h"
#include "support/atomic_file.h"
#include "pixsrp/error.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/sweep/fourier.h"
#include "pixsrp/sweep/spin.h"
#include "pixsrp/sun.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/tables/table_csv.h"
#include "pixsrp/tables/table_formats.h"

namespace pixsrp::py {
namespace {

/// Every `# key: value` line the table's CSV starts with.
std::map<std::string, std::string> metadataMap(const SrpTable& t) {
  const auto lines = tableMetadataLines(t);
  return {lines.begin(), lines.end()};
}

/// A table read back from the CSV `pixsrp grid`, `eps`, `dirs` or `spin` (or a table's write_csv) wrote.
/// A CSV table, with its partials when TABLE.partials.csv is beside it.
SrpTable readTable(const std::filesystem::path& path) {
  SrpTable t = readTableCsv(eval::readFile(path), path);
  const std::string partials = partialsPathFor(path);
  if (std::filesystem::is_regular_file(partials)) readPartialsCsv(eval::readFile(partials), partials, t);
  return t;
}

void requireGrid(const SrpTable& t, const char* format) {
  if (t.kind != SweepKind::LatLonGrid) throw std::invalid_argument(fmt::format("{} files hold lat/lon grids", format));
}

}  // namespace

void bindTables(nb::module_& m) {
  nb::class_<SrpTable>(m, "Table", "A sweep's table: one row per Sun direction, or per solar aspect angle of a spin table (see docs/tables.md)")
      .def_prop_ro("kind", [](const SrpTable& t) { return std::string(tableKindName(t.kind)); })
      .def_ro("step_deg", &SrpTable::step_deg)
      .def_prop_ro("mass_kg", [](const SrpTable& t) { return t.metadata.mass_kg; })
      .def_prop_ro("metadata", [](const SrpTable& t) { return metadataMap(t); })
      .def("__len__", [](const SrpTable& t) { return t.rows.size(); })
      .def_prop_ro("lat_deg", [](const SrpTable& t) { return scalarColumn(t.rows, [](const SweepRow& r) { return r.direction.lat_deg; }); })
      .def_prop_ro("lon_deg", [](const SrpTable& t) { return scalarColumn(t.rows, [](const SweepRow& r) { return r.direction.lon_deg; }); })
      .def_prop_ro("eps_deg", [](const SrpTable& t) { return scalarColumn(t.rows, [](const SweepRow& r) { return r.direction.eps_deg; }); })
      .def_prop_ro("perturb_deg",
                   [](const SrpTable& t) { return scalarColumn(t.rows, [](const SweepRow& r) { return r.direction.perturb_deg; }); })
      .def_prop_ro("gamma_deg", [](const SrpTable& t) { return scalarColumn(t.rows, [](const SweepRow& r) { return r.gamma_deg; }); })
      .def_prop_ro("axis_B", [](const SrpTable& t) { return toNumpy(t.spinAxes.axis_B); })
      .def_ro("phases", &SrpTable::phases)
      .def_prop_ro("sun_B", [](const SrpTable& t) { return vectorColumn(t.rows, [](const SweepRow& r) { return r.direction.sun_B; }); })
      .def_prop_ro("force_N", [](const SrpTable& t) { return vectorColumn(t.rows, [](const SweepRow& r) { return r.force_N; }); })
      .def_prop_ro("accel_mps2", [](const SrpTable& t) { return vectorColumn(t.rows, [](const SweepRow& r) { return r.accel_mps2; }); })
      .def_prop_ro("torque_Nm", [](const SrpTable& t) { return vectorColumn(t.rows, [](const SweepRow& r) { return r.torque_Nm; }); })
      .def_prop_ro("effects",
                   [](const SrpTable& t) {
                     std::vector<std::string> e{"reflection"};
                     if (t.effects.thermal) e.push_back("thermal");
                     if (t.effects.emitters) e.push_back("emitters");
                     return e;
                   },
                   "What the totals include: reflection, and thermal and emitters when the model has them")
      .def(
          "part",
          [](const SrpTable& t, const std::string& name) {
            if (name != "thermal" && name != "emitters") throw std::invalid_argument("a part is 'thermal' or 'emitters'");
            const bool thermal = name == "thermal";
            if (!(thermal ? t.effects.thermal : t.effects.emitters)) throw std::invalid_argument("the table has no '" + name + "' part");
            const auto of = [thermal](const SweepRow& r) -> const PartValues& { return thermal ? r.thermal : r.emitters; };
            nb::dict d;
            d["force_N"] = vectorColumn(t.rows, [&](const SweepRow& r) { return of(r).force_N; });
            d["accel_mps2"] = vectorColumn(t.rows, [&](const SweepRow& r) { return of(r).accel_mps2; });
            d["torque_Nm"] = vectorColumn(t.rows, [&](const SweepRow& r) { return of(r).torque_Nm; });
            return d;
          },
          nb::arg("name"), "One part's force_N, accel_mps2 and torque_Nm columns: 'thermal' or 'emitters'")
      .def_ro("parameters", &SrpTable::parameters, "The optical parameters of the table's partials (empty without)")
      .def(
          "partials",
          [](const SrpTable& t) {
            nb::dict d;
            for (std::size_t i = 0; i < t.parameters.size(); ++i) {
              nb::dict entry;
              entry["force_N"] = vectorColumn(t.rows, [&](const SweepRow& r) { return r.partials.at(i).force_N; });
              entry["accel_mps2"] = vectorColumn(t.rows, [&](const SweepRow& r) { return r.partials.at(i).accel_mps2; });
              entry["torque_Nm"] = vectorColumn(t.rows, [&](const SweepRow& r) { return r.partials.at(i).torque_Nm; });
              d[t.parameters[i].c_str()] = entry;
            }
            return d;
          },
          "{'MATERIAL.PARAM': {'force_N', 'accel_mps2', 'torque_Nm'}}: each parameter's derivative columns, rows x 3")
      .def(
          "exclude",
          [](const SrpTable& t, bool thermal, bool emitters) { return excludeParts(t, thermal, emitters); },
          nb::arg("thermal") = false, nb::arg("emitters") = false,
          "The table with a part taken out of its totals and columns (as --exclude does)")
      .def(
          "write_csv",
          [](const SrpTable& t, const std::filesystem::path& path) {
            writeFileAtomically(path, [&](std::ostream& out) { writeTableCsv(out, t); });
            if (!t.parameters.empty())
              writeFileAtomically(partialsPathFor(path), [&](std::ostream& out) { writePartialsCsv(out, t); });
          },
          nb::arg("path"), "The table as CSV, and its partials beside it (TABLE.partials.csv) when it has them")
      .def(
          "write_spad",
          [](const SrpTable& t, const std::filesystem::path& path, const std::string& systemName) {
            requireGrid(t, "SPAD");
            if (std::abs(t.step_deg - std::round(t.step_deg)) > 1e-12)
              throw std::invalid_argument("SPAD files need a whole-degree step (GMAT reads it as an integer)");
            writeFileAtomically(path, [&](std::ostream& out) { writeSpad(out, t, systemName); });
          },
          nb::arg("path"), nb::arg("system_name"))
      .def(
          "write_basilisk",
          [](const SrpTable& t, const std::filesystem::path& path) {
            writeFileAtomically(path, [&](std::ostream& out) { writeBasiliskXml(out, t); });
          },
          nb::arg("path"))
      .def(
          "write_surfer",
          [](const SrpTable& t, const std::filesystem::path& path) {
            requireGrid(t, "Surfer");
            std::vector<std::string> written;
            for (int axis = 0; axis < 3; ++axis) {
              written.push_back(surferPathFor(path, axis));
              writeFileAtomically(written.back(), [&](std::ostream& out) { writeSurferGrid(out, t, axis); });
            }
            return written;
          },
          nb::arg("path"), "The three DSAA grids TABLE_x.grd, _y, _z; returns their paths");
  m.def("read_table", &readTable, nb::arg("path"), "A table (CSV) written by pixsrp grid, eps, dirs or spin");

  nb::class_<FourierModel>(m, "FourierModel", "Least-squares Fourier series of an EPS table's acceleration (see docs/tables.md)")
      .def_ro("order", &FourierModel::order)
      .def_prop_ro("a0", [](const FourierModel& f) { return toNumpy(f.a0); })
      .def_prop_ro("a", [](const FourierModel& f) { return toNumpy(f.a); })
      .def_prop_ro("b", [](const FourierModel& f) { return toNumpy(f.b); })
      .def_prop_ro("rms_mps2", [](const FourierModel& f) { return toNumpy(f.rms_mps2); })
      .def_prop_ro("max_residual_mps2", [](const FourierModel& f) { return toNumpy(f.maxResidual_mps2); })
      .def_ro("points", &FourierModel::points)
      .def_ro("perturb_deg", &FourierModel::perturb_deg)
      .def(
          "__call__",
          [](const FourierModel& f, const std::vector<double>& eps_deg) {
            std::vector<Vec3> v;
            for (const double e : eps_deg) v.push_back(f(e * std::numbers::pi / 180.0));
            return toNumpy(v);
          },
          nb::arg("eps_deg"), "Acceleration [m/s^2] at the EPS angles [deg], n x 3")
      .def(
          "write_json",
          [](const FourierModel& f, const std::filesystem::path& path) {
            writeFileAtomically(path, [&](std::ostream& out) { writeFourierJson(out, f); });
          },
          nb::arg("path"));
  m.def(
      "fit_fourier",
      [](const SrpTable& t, std::optional<int> order) {
        if (t.kind != SweepKind::Eps) throw std::invalid_argument("a Fourier fit needs an eps table");
        return fitFourier(t, order.value_or(defaultFourierOrder(t.rows.size())));
      },
      nb::arg("table"), nb::arg("order").none() = nb::none(), "The fit `pixsrp eps` writes beside its table");

}

}  // namespace pixsrp::py
