// pixsrp::eval under Python: a table loaded once and evaluated for many Sun vectors at once, the
// spin tables, the spin-axis drift and the spin-rate change.
#include <fmt/format.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <numbers>

#include <nanobind/stl/filesystem.h>

#include <filesystem>

#include "bindings.h"
#include "pixsrp/earth/erp_response.h"
#include "pixsrp/eval/spin_drift.h"
#include "pixsrp/eval/spin_rate.h"
#include "pixsrp/eval/spin_table.h"
#include "pixsrp/eval/srp_lookup.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/tables/table_csv.h"

namespace pixsrp::py {
namespace {

using eval::SrpLookup;
using eval::SrpValue;

/// n values of a lookup as {"accel_mps2", "force_N", "torque_Nm"} arrays, n x 3.
/// With parts in the table, d["parts"] = {"thermal": {...}, "emitters": {...}} of the same arrays.
nb::dict valuesDict(const std::vector<SrpValue>& values) {
  std::vector<Vec3> a, f, t;
  for (const SrpValue& v : values) a.push_back(v.accel_mps2), f.push_back(v.force_N), t.push_back(v.torque_Nm);
  nb::dict d;
  d["accel_mps2"] = toNumpy(a);
  d["force_N"] = toNumpy(f);
  if (values.empty() || values.front().hasTorque) d["torque_Nm"] = toNumpy(t);
  if (values.empty()) return d;
  nb::dict parts;
  for (const auto& [name, present, member] : {std::tuple{"thermal", values.front().hasThermal, &SrpValue::thermal},
                                              std::tuple{"emitters", values.front().hasEmitters, &SrpValue::emitters}}) {
    if (!present) continue;
    std::vector<Vec3> pa, pf, pt;
    for (const SrpValue& v : values) pa.push_back((v.*member).accel_mps2), pf.push_back((v.*member).force_N), pt.push_back((v.*member).torque_Nm);
    nb::dict part;
    part["accel_mps2"] = toNumpy(pa);
    part["force_N"] = toNumpy(pf);
    part["torque_Nm"] = toNumpy(pt);
    parts[name] = part;
  }
  if (parts.size() > 0) d["parts"] = parts;
  return d;
}

/// The partials of n evaluations: d["partials"] = {"MATERIAL.PARAM": {"accel_mps2", "force_N",
/// "torque_Nm"}} of n x 3 arrays, and d["jacobian_mps2"] (n x 3 x parameters), d["parameters"].
void addPartials(nb::dict& d, const SrpLookup& l, const std::vector<eval::SrpPartials>& partials) {
  const std::size_t n = partials.size(), p = l.parameters().size();
  nb::dict named;
  for (std::size_t i = 0; i < p; ++i) {
    std::vector<Vec3> a, f, t;
    for (const auto& j : partials) {
      const auto c = static_cast<Eigen::Index>(i);
      a.push_back(j.accel_mps2.col(c)), f.push_back(j.force_N.col(c)), t.push_back(j.torque_Nm.col(c));
    }
    nb::dict entry;
    entry["accel_mps2"] = toNumpy(a);
    entry["force_N"] = toNumpy(f);
    entry["torque_Nm"] = toNumpy(t);
    named[l.parameters()[i].c_str()] = entry;
  }
  std::vector<double> jac;
  jac.reserve(n * 3 * p);
  for (const auto& j : partials)
    for (int row = 0; row < 3; ++row)
      for (std::size_t i = 0; i < p; ++i) jac.push_back(j.accel_mps2(row, static_cast<Eigen::Index>(i)));
  d["partials"] = named;
  d["jacobian_mps2"] = toNumpy(std::move(jac), {n, 3, p});
  d["parameters"] = l.parameters();
}

std::vector<double> scalarsOf(const Vectors& a, std::size_t n, const char* what) {
  if (a.ndim() == 0 || (a.ndim() == 1 && a.shape(0) == 1)) return std::vector<double>(n, a.data()[0]);
  if (a.ndim() != 1 || a.shape(0) != n) throw std::invalid_argument(fmt::format("{} must be one number or one per direction", what));
  return std::vector<double>(a.data(), a.data() + n);
}

}  // namespace

/// n ERP values as {"accel_mps2", "force_N", "torque_Nm", "parts": {"albedo": {...}, "ir": {...}}}, n x 3 arrays.
nb::dict erpDict(const std::vector<ErpValue>& v) {
  const auto col = [&](Vec3 ErpValue::*m) { return vectorColumn(v, [&](const ErpValue& x) { return x.*m; }); };
  nb::dict d, albedo, ir, parts;
  d["accel_mps2"] = col(&ErpValue::accel_mps2), d["force_N"] = col(&ErpValue::force_N), d["torque_Nm"] = col(&ErpValue::torque_Nm);
  albedo["accel_mps2"] = col(&ErpValue::albedoAccel_mps2), albedo["force_N"] = col(&ErpValue::albedoForce_N),
  albedo["torque_Nm"] = col(&ErpValue::albedoTorque_Nm);
  ir["accel_mps2"] = col(&ErpValue::irAccel_mps2), ir["force_N"] = col(&ErpValue::irForce_N), ir["torque_Nm"] = col(&ErpValue::irTorque_Nm);
  parts["albedo"] = albedo, parts["ir"] = ir;
  d["parts"] = parts;
  return d;
}

void bindEval(nb::module_& m) {
  m.def("unix_days", &unixDays, nb::arg("iso_date"), "Days from 1970-01-01 00:00 UTC to an ISO 8601 UTC date");
  m.def("knocke_days", nb::overload_cast<double>(&knockeDays), nb::arg("unix_days"), "Days from the Knocke model's epoch, 1981-12-22 00:00 UTC");
  nb::class_<ErpLookup>(m, "ErpLookup", "An Earth radiation response table, loaded once and evaluated as an OD code does (docs/earth-radiation.md)")
      .def_static("load", &ErpLookup::load, nb::arg("path"))
      .def_prop_ro("min_altitude_m", [](const ErpLookup& l) { return l.table().minAltitude_m; })
      .def_prop_ro("mass_kg", [](const ErpLookup& l) { return l.table().metadata.mass_kg; })
      .def(
          "at_body",
          [](const ErpLookup& l, const Vectors& suns, const Vectors& altitudes_m, const std::string& earthName, double albedo, double exitance,
             double knockeDaysSinceReference, const Vectors& norths, double solar_Wpm2, double mass_kg) {
            const std::vector<Vec3> s = vectorsOf(suns, "sun_B"), n = vectorsOf(norths, "north_B");
            const std::vector<double> h = scalarsOf(altitudes_m, s.size(), "altitude_m");
            if (n.size() != 1 && n.size() != s.size()) throw std::invalid_argument("north_B must be one vector or one per Sun");
            const EarthModel earth = earthName == "knocke" ? EarthModel::knocke(knockeDaysSinceReference) : EarthModel::uniform(albedo, exitance);
            std::vector<ErpValue> out(s.size());
            {
              nb::gil_scoped_release release;
              for (std::size_t i = 0; i < s.size(); ++i) out[i] = l.atBody(s[i], h[i], earth, n[n.size() == 1 ? 0 : i], solar_Wpm2, mass_kg);
            }
            return erpDict(out);
          },
          nb::arg("sun_B"), nb::arg("altitude_m"), nb::arg("earth"), nb::arg("albedo"), nb::arg("ir_exitance_Wpm2"), nb::arg("knocke_days"),
          nb::arg("north_B"), nb::arg("solar_Wpm2"), nb::arg("mass_kg"))
      .def(
          "at_state",
          [](const ErpLookup& l, const Vectors& positions, const Vectors& sunPositions, const Vectors& yaw_rad, const Vectors& unix_days,
             const std::string& earthName, double mass_kg, double albedo, double exitance) {
            const std::vector<Vec3> r = vectorsOf(positions, "position_m"), sp = vectorsOf(sunPositions, "sun_position_m");
            if (sp.size() != 1 && sp.size() != r.size()) throw std::invalid_argument("sun_position_m must be one vector or one per position");
            const std::vector<double> yaw = scalarsOf(yaw_rad, r.size(), "yaw"), days = scalarsOf(unix_days, r.size(), "date");
            const EarthModel::Kind kind = earthName == "knocke" ? EarthModel::Kind::Knocke : EarthModel::Kind::Uniform;
            std::vector<ErpValue> out(r.size());
            {
              nb::gil_scoped_release release;
              for (std::size_t i = 0; i < r.size(); ++i)
                out[i] = l.atState(r[i], sp[sp.size() == 1 ? 0 : i], yaw[i], days[i], kind, mass_kg, albedo, exitance);
            }
            return erpDict(out);
          },
          nb::arg("position_m"), nb::arg("sun_position_m"), nb::arg("yaw_rad"), nb::arg("unix_days"), nb::arg("earth"), nb::arg("mass_kg"),
          nb::arg("albedo"), nb::arg("ir_exitance_Wpm2"));

  nb::class_<SrpLookup>(m, "Lookup", "A grid, EPS table or Fourier model, loaded once and evaluated as an OD code does (see docs/library.md)")
      .def_static("load", &SrpLookup::load, nb::arg("path"), nb::arg("flux_Wpm2") = 0.0)
      .def_prop_ro("flux_Wpm2", &SrpLookup::flux_Wpm2)
      .def_prop_ro("kind",
                   [](const SrpLookup& l) {
                     return l.kind() == SrpLookup::Kind::LatLonGrid ? "latlon_grid" : l.kind() == SrpLookup::Kind::Eps ? "eps" : "fourier";
                   })
      .def_prop_ro("mass_kg", &SrpLookup::mass_kg)
      .def(
          "at_sun",
          [](const SrpLookup& l, const Vectors& suns, const Vectors& distance_m, double mass_kg, bool partials) {
            const std::vector<Vec3> s = vectorsOf(suns, "sun");
            const std::vector<double> r = scalarsOf(distance_m, s.size(), "distance_m");
            std::vector<SrpValue> out(s.size());
            std::vector<eval::SrpPartials> jac(partials ? s.size() : 0, l.partialsStorage());
            {
              nb::gil_scoped_release release;
              for (std::size_t i = 0; i < s.size(); ++i) out[i] = partials ? l.atSun(s[i], r[i], mass_kg, jac[i]) : l.atSun(s[i], r[i], mass_kg);
            }
            nb::dict d = valuesDict(out);
            if (partials) addPartials(d, l, jac);
            return d;
          },
          nb::arg("sun_B"), nb::arg("distance_m"), nb::arg("mass_kg"), nb::arg("partials") = false)
      .def(
          "at_eps",
          [](const SrpLookup& l, const Vectors& eps_deg, const Vectors& distance_m, double mass_kg, bool partials) {
            const std::size_t n = eps_deg.ndim() == 0 ? 1 : eps_deg.shape(0);
            const std::vector<double> e = scalarsOf(eps_deg, n, "eps_deg"), r = scalarsOf(distance_m, n, "distance_m");
            std::vector<SrpValue> out(n);
            std::vector<eval::SrpPartials> jac(partials ? n : 0, l.partialsStorage());
            {
              nb::gil_scoped_release release;
              for (std::size_t i = 0; i < n; ++i) out[i] = partials ? l.atEps(e[i], r[i], mass_kg, jac[i]) : l.atEps(e[i], r[i], mass_kg);
            }
            nb::dict d = valuesDict(out);
            if (partials) addPartials(d, l, jac);
            return d;
          },
          nb::arg("eps_deg"), nb::arg("distance_m"), nb::arg("mass_kg"), nb::arg("partials") = false)
      .def_prop_ro("parameters", &SrpLookup::parameters, "The optical parameters of the table's partials (empty without)");

  m.def(
      "read_spin_table",
      [](const std::filesystem::path& path) {
        SrpTable t = readTableCsv(eval::readFile(path), path);
        eval::SpinLookup::fromTable(t, path);  // refuses a table that is not a spin table
        return t;
      },
      nb::arg("path"));

  m.def(
      "integrate_drift",
      [](const SrpTable& spinTable, double inertia_kgm2, double spin_rpm, const Vectors& axis0, double startDay, double days,
         double distance_au, double step_day, double outputStep_day) {
        eval::DriftSettings s;
        s.inertia_kgm2 = inertia_kgm2;
        s.spin_radps = spin_rpm * eval::kRadpsPerRpm;
        s.axis0 = vectorsOf(axis0, "axis0").at(0).normalized();
        s.startDay = startDay;
        s.days = days;
        s.distance_au = distance_au;
        s.step_day = step_day;
        s.outputStep_day = outputStep_day;
        const eval::DriftResult r = eval::integrateDrift(eval::SpinLookup::fromTable(spinTable, "spin table"), s);
        std::vector<double> day, ra, dec, gamma, excursion, analytic;
        std::vector<Vec3> ecliptic, axis;
        for (const auto& p : r.track) {
          day.push_back(p.day), ra.push_back(p.ra_deg), dec.push_back(p.dec_deg), gamma.push_back(p.gamma_deg);
          excursion.push_back(p.excursion_deg), analytic.push_back(p.analyticExcursion_deg);
          ecliptic.push_back(p.ecliptic), axis.push_back(p.axis);
        }
        const std::size_t n = day.size();
        nb::dict d;
        d["day"] = toNumpy(std::move(day), {n});
        d["ra_deg"] = toNumpy(std::move(ra), {n});
        d["dec_deg"] = toNumpy(std::move(dec), {n});
        d["gamma_deg"] = toNumpy(std::move(gamma), {n});
        d["excursion_deg"] = toNumpy(std::move(excursion), {n});
        d["analytic_excursion_deg"] = toNumpy(std::move(analytic), {n});
        d["ecliptic"] = toNumpy(ecliptic);
        d["axis"] = toNumpy(axis);
        d["max_excursion_deg"] = r.maxExcursion_deg;
        d["day_of_max"] = r.dayOfMax;
        d["analytic_max_excursion_deg"] = r.analyticMaxExcursion_deg;
        d["eq60_max_excursion_deg"] = r.eq60MaxExcursion_deg;
        d["gamma_ave_deg"] = r.gammaAve_deg;
        d["W"] = r.W;
        return d;
      },
      nb::arg("table"), nb::arg("inertia_kgm2"), nb::arg("spin_rpm"), nb::arg("axis0"), nb::arg("start_day"), nb::arg("days"),
      nb::arg("distance_au"), nb::arg("step_day"), nb::arg("output_step_day"),
      "Spin-axis drift (van der Ha & Lappas 2007): axis0 in the equatorial frame");
  m.def("ecliptic_pole", [](bool north) { return toNumpy(eval::eclipticPole(north)); }, nb::arg("north"),
        "The ecliptic pole in the equatorial frame");
  m.def("from_ra_dec", [](double ra_deg, double dec_deg) { return toNumpy(eval::fromRaDec(ra_deg, dec_deg)); }, nb::arg("ra_deg"),
        nb::arg("dec_deg"), "A unit vector of the equatorial frame");

  m.def(
      "integrate_spin_rate",
      [](const SrpTable& spinTable, double inertia_kgm2, double spin_rpm, double days, double sunAngle_deg,
         double eccentricity, double aphelionDay, double outputStep_day) {
        eval::SpinRateSettings s;
        s.inertia_kgm2 = inertia_kgm2;
        s.spin0_radps = spin_rpm * eval::kRadpsPerRpm;
        s.days = days;
        s.eccentricity = eccentricity;
        s.aphelionDay = aphelionDay;
        s.outputStep_day = outputStep_day;
        const double phi_rad = sunAngle_deg * std::numbers::pi / 180.0;
        const eval::SpinRateResult r = eval::integrateSpinRate(eval::SpinLookup::fromTable(spinTable, "spin table"), s, [&](double) { return phi_rad; });
        std::vector<double> day, rpm, torque;
        for (const auto& p : r.track) day.push_back(p.day), rpm.push_back(p.spin_rpm), torque.push_back(p.torque_z_Nm);
        const std::size_t n = day.size();
        nb::dict d;
        d["day"] = toNumpy(std::move(day), {n});
        d["spin_rpm"] = toNumpy(std::move(rpm), {n});
        d["torque_z_Nm"] = toNumpy(std::move(torque), {n});
        d["spin_rpm_start"] = r.spinStart_rpm;
        d["spin_rpm_end"] = r.spinEnd_rpm;
        return d;
      },
      nb::arg("table"), nb::arg("inertia_kgm2"), nb::arg("spin_rpm"), nb::arg("days"), nb::arg("sun_angle_deg"), nb::arg("eccentricity"),
      nb::arg("aphelion_day"), nb::arg("output_step_day"), "Spin-rate change (Fedor 1963) at a fixed sun angle");
}

}  // namespace pixsrp::py
