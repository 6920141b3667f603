// A spacecraft made ready to trace: one direction, and the sweeps (grid, eps, dirs, spin).
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <memory>
#include <mutex>

#include <nanobind/stl/filesystem.h>

#include <filesystem>

#include "bindings.h"
#include "pixsrp/earth/earth_radiation.h"
#include "pixsrp/earth/erp_response.h"
#include "support/atomic_file.h"
#include "support/atomic_file.h"
#include "pixsrp/tables/hit_cloud.h"
#include "pixsrp/geometry/model_check.h"
#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/tables/report.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sweep/spin.h"
#include "pixsrp/sun.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/units.h"

namespace pixsrp::py {
namespace {

std::atomic<int> gInterrupt = 0;
std::atomic<bool> gCancel = false;
extern "C" void onInterrupt(int signal) {
  gInterrupt.store(signal);
  gCancel.store(true);
}

/// While tracing with the GIL released, Ctrl-C stops the trace (Python's own handler would only
/// run once the trace is over): SIGINT sets the stop flags, and the old handler comes back after.
/// Python threads may trace at once: the first scope in installs the handler, the last one out
/// puts Python's back.
class InterruptScope {
 public:
  InterruptScope() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (active_++ > 0) return;
    gInterrupt = 0;
    gCancel = false;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_);
  }
  ~InterruptScope() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--active_ == 0) sigaction(SIGINT, &previous_, nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  static inline std::mutex mutex_;
  static inline int active_ = 0;
  static inline struct sigaction previous_ {};
};

/// The rows of an n x 2 (or a 2-element) array of latitudes and longitudes [deg].
std::vector<std::pair<double, double>> latLonPairsOf(const Vectors& a) {
  const bool one = a.ndim() == 1 && a.shape(0) == 2;
  if (!one && !(a.ndim() == 2 && a.shape(1) == 2)) throw std::invalid_argument("latlon must be a pair or an n x 2 array");
  std::vector<std::pair<double, double>> out(one ? 1 : a.shape(0));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {a.data()[2 * i], a.data()[2 * i + 1]};
  return out;
}

/// The settings as Python holds them: what changes the answer, and the thread count, which the
/// library takes apart (TraceExecution, RunControl).
struct PyTraceSettings : TraceSettings {
  int threads = 0;
};

struct Model {
  std::unique_ptr<SrpModel> model;
};

Model loadModel(const std::filesystem::path& path, int threads, bool strict) {
  Spacecraft craft = loadSpacecraft(path);
  requireTraceable(craft, strict);
  return Model{std::make_unique<SrpModel>(std::move(craft), threads)};
}

Model parseModel(const std::string& yaml, const std::string& fileName, const std::string& baseDir, int threads, bool strict) {
  Spacecraft craft = parseSpacecraft(yaml, fileName, baseDir);
  requireTraceable(craft, strict);
  return Model{std::make_unique<SrpModel>(std::move(craft), threads)};
}

RunControl controlOf(const std::optional<std::string>& checkpoint, bool resume) {
  if (resume && !checkpoint) throw std::invalid_argument("resume needs a checkpoint file");
  RunControl c;
  c.checkpointPath = checkpoint.value_or("");
  c.resume = resume;
  c.stopSignal = &gInterrupt;
  return c;
}

}  // namespace

void bindModel(nb::module_& m) {
  nb::class_<PyTraceSettings>(m, "TraceSettings", "How a direction is traced (the tracing commands' common options)")
      .def(nb::init<>())
      .def_rw("pitch_m", &PyTraceSettings::pitch_m)
      .def_rw("bounces", &PyTraceSettings::bounces)
      .def_rw("diffuse_rays", &PyTraceSettings::diffuseRays)
      .def_rw("thermal_rays", &PyTraceSettings::thermalRays)
      .def_rw("seed", &PyTraceSettings::seed)
      .def_rw("flux_Wpm2", &PyTraceSettings::flux_Wpm2)
      .def_rw("threads", &PyTraceSettings::threads)
      .def_rw("adaptive", &PyTraceSettings::adaptive)
      .def_rw("partials", &PyTraceSettings::partials);

  nb::class_<SrpResult>(m, "ForceResult", "Force, acceleration and torque of one direction, with the trace's figures")
      .def_prop_ro("sun_B", [](const SrpResult& r) { return toNumpy(r.sun_B); })
      .def_prop_ro("force_N", [](const SrpResult& r) { return toNumpy(r.force_N); })
      .def_prop_ro("accel_mps2", [](const SrpResult& r) { return toNumpy(r.accel_mps2); })
      .def_prop_ro("torque_Nm", [](const SrpResult& r) { return toNumpy(r.torque_Nm); })
      .def_ro("intercepted_area_m2", &SrpResult::interceptedArea_m2)
      .def_ro("pixels", &SrpResult::pixels)
      .def_ro("primary_rays", &SrpResult::primaryRays)
      .def_ro("samples", &SrpResult::samples)
      .def_ro("rays", &SrpResult::rays)
      .def_ro("adaptive", &SrpResult::adaptive)
      .def_prop_ro("hits_per_bounce",
                   [](const SrpResult& r) { return scalarColumn(r.hitsPerBounce, [](std::uint64_t n) { return n; }); })
      .def_ro("incident_power_W", &SrpResult::incidentPower_W)
      .def_ro("absorbed_power_W", &SrpResult::absorbedPower_W)
      .def_ro("escaped_power_W", &SrpResult::escapedPower_W)
      .def_ro("untraced_power_W", &SrpResult::untracedPower_W)
      .def_ro("emitted_power_W", &SrpResult::emittedPower_W)
      .def_prop_ro("effects",
                   [](const SrpResult& r) {
                     std::vector<std::string> e{"reflection"};
                     if (r.thermal) e.push_back("thermal");
                     if (r.emitters) e.push_back("emitters");
                     return e;
                   })
      .def_prop_ro(
          "parts",
          [](const SrpResult& r) {
            nb::dict d;
            for (const auto& [name, p] : {std::pair{"reflection", &r.parts.reflection}, std::pair{"thermal", &r.parts.thermal},
                                          std::pair{"emitters", &r.parts.emitters}}) {
              nb::dict part;
              part["force_N"] = toNumpy(p->force_N);
              part["torque_Nm"] = toNumpy(p->torque_Nm);
              d[name] = part;
            }
            return d;
          },
          "{'reflection' | 'thermal' | 'emitters': {'force_N', 'torque_Nm'}}, summing to the totals")
      .def_prop_ro(
          "partials",
          [](const SrpResult& r) {
            nb::dict d;
            for (const ParameterPartials& p : r.partials) {
              nb::dict entry;
              entry["force_N"] = toNumpy(p.force_N);
              entry["accel_mps2"] = toNumpy(p.accel_mps2);
              entry["torque_Nm"] = toNumpy(p.torque_Nm);
              d[p.parameter.c_str()] = entry;
            }
            return d;
          },
          "With partials: {'MATERIAL.PARAM': {'force_N', 'accel_mps2', 'torque_Nm'}}, the derivatives (docs/partials.md); else {}")
      .def_ro("seconds", &SrpResult::seconds)
      .def_ro("pitch_m", &SrpResult::pitch_m)
      .def_ro("bounces", &SrpResult::bounces)
      .def_prop_ro("component_names",
                   [](const SrpResult& r) {
                     std::vector<std::string> names;
                     for (const auto& c : r.components) names.push_back(c.name);
                     return names;
                   })
      .def_prop_ro("component_force_N",
                   [](const SrpResult& r) { return vectorColumn(r.components, [](const ComponentResult& c) { return c.force_N; }); })
      .def_prop_ro("component_torque_Nm",
                   [](const SrpResult& r) { return vectorColumn(r.components, [](const ComponentResult& c) { return c.torque_Nm; }); })
      .def_prop_ro("component_thermal_force_N",
                   [](const SrpResult& r) { return vectorColumn(r.components, [](const ComponentResult& c) { return c.thermalForce_N; }); })
      .def_prop_ro("hit_points_B",
                   [](const SrpResult& r) { return vectorColumn(r.hits, [](const HitRecord& h) { return h.point_B; }); })
      .def_prop_ro("hit_normals_B",
                   [](const SrpResult& r) { return vectorColumn(r.hits, [](const HitRecord& h) { return h.normal_B; }); })
      .def_prop_ro("hit_forces_N",
                   [](const SrpResult& r) { return vectorColumn(r.hits, [](const HitRecord& h) { return h.force_N; }); })
      .def_prop_ro("hit_bounces",
                   [](const SrpResult& r) { return scalarColumn(r.hits, [](const HitRecord& h) { return std::int32_t{h.bounce}; }); })
      .def_prop_ro("hit_components",
                   [](const SrpResult& r) { return scalarColumn(r.hits, [](const HitRecord& h) { return std::int32_t{h.component}; }); })
      .def("report_json", &forceReportJson, "The JSON object `pixsrp force --json` prints")
      .def(
          "write_hits_ply",
          [](const SrpResult& r, const std::filesystem::path& path) {
            writeFileAtomically(path, [&](std::ostream& out) { writeHitCloudPly(out, r.hits); }, true);
          },
          nb::arg("path"), "The hit point cloud as a binary PLY file (see docs/tables.md)");

  // The library's own conversions, so that Python gives the command line's directions and pitch
  // to the bit.
  m.def("parse_length_m", &parseLength_m, nb::arg("text"), "A length such as '2mm', '0.5cm', '3um' or '0.01' [m], as --pitch reads it");
  m.def("sun_from_latlon", [](double lat_deg, double lon_deg) { return toNumpy(sunFromLatLon(lat_deg, lon_deg)); }, nb::arg("lat_deg"),
        nb::arg("lon_deg"));
  m.def("sun_from_eps", [](double eps_deg, double perturb_deg) { return toNumpy(sunFromEpsPerturbed(eps_deg, perturb_deg)); },
        nb::arg("eps_deg"), nb::arg("perturb_deg"));
  m.def("direction_from_sun", [](const Vectors& sun) { return toNumpy(listDirection(vectorsOf(sun, "sun").at(0)).sun_B); }, nb::arg("sun"),
        "The Sun vector normalised, as --sun and `pixsrp dirs` take it (not zero)");
  m.def("direction_from_latlon", [](double lat_deg, double lon_deg) { return toNumpy(listDirection(lat_deg, lon_deg).sun_B); },
        nb::arg("lat_deg"), nb::arg("lon_deg"), "The Sun at a latitude and longitude [deg], as --latlon takes it (|lat| <= 90)");

  nb::class_<Model>(m, "Model", "A spacecraft file, checked and made ready to trace")
      .def_static("load", &loadModel, nb::arg("path"), nb::arg("threads") = 0, nb::arg("strict") = false)
      .def_static("parse", &parseModel, nb::arg("yaml"), nb::arg("file_name"), nb::arg("base_dir"), nb::arg("threads") = 0,
                  nb::arg("strict") = false)
      .def_prop_ro("name", [](const Model& s) { return s.model->spacecraft().name; })
      .def_prop_ro("mass_kg", [](const Model& s) { return s.model->spacecraft().mass_kg; })
      .def_prop_ro("center_of_mass_m", [](const Model& s) { return toNumpy(s.model->spacecraft().centerOfMass_m); })
      .def_prop_ro("source_file", [](const Model& s) { return s.model->spacecraft().sourceFile; })
      .def_prop_ro("component_names",
                   [](const Model& s) {
                     std::vector<std::string> names;
                     for (const auto& c : s.model->spacecraft().components) names.push_back(c.name);
                     return names;
                   })
      .def_prop_ro("parameters",
                   [](const Model& s) {
                     nb::dict d;  // in order (Python dicts keep it)
                     for (const OpticalParameter& p : opticalParameters(s.model->spacecraft())) d[p.name.c_str()] = p.value;
                     return d;
                   })
      .def(
          "with_parameters",
          [](const Model& s, const std::map<std::string, double>& values, int threads) {
            Spacecraft craft = s.model->spacecraft();
            const auto parameters = opticalParameters(craft);
            for (const auto& [name, value] : values) {
              const auto it = std::find_if(parameters.begin(), parameters.end(), [&](const OpticalParameter& p) { return p.name == name; });
              if (it == parameters.end()) throw std::invalid_argument("the model has no optical parameter '" + name + "'");
              if (!std::isfinite(value)) throw std::invalid_argument("'" + name + "' must be finite");
              craft = withParameter(std::move(craft), *it, value);
            }
            return Model{std::make_unique<SrpModel>(std::move(craft), threads)};
          },
          nb::arg("values"), nb::arg("threads") = 0)
      .def(
          "force",
          [](const Model& s, const Vectors& sun, const Vectors& articulationSun, const PyTraceSettings& settings, bool hits) {
            const Vec3 sun_B = vectorsOf(sun, "sun").at(0), art_B = vectorsOf(articulationSun, "articulation_sun").at(0);
            TraceExecution execution;
            execution.threads = settings.threads;
            execution.recordHits = hits;
            execution.cancel = &gCancel;
            nb::gil_scoped_release release;
            InterruptScope interrupt;
            return s.model->compute(sun_B, art_B, settings, execution);
          },
          nb::arg("sun"), nb::arg("articulation_sun"), nb::arg("settings"), nb::arg("hits") = false)
      .def(
          "sweep",
          [](const Model& s, const std::string& kind, double step_deg, double perturb_deg, std::optional<Vectors> suns,
             std::optional<Vectors> latlon, const PyTraceSettings& settings, std::optional<std::string> checkpoint, bool resume) {
            SweepKind k = SweepKind::List;
            std::vector<SweepDirection> directions;
            if (kind == "grid") {
              k = SweepKind::LatLonGrid;
              directions = latLonGrid(step_deg);
            } else if (kind == "eps") {
              k = SweepKind::Eps;
              directions = epsSweep(step_deg, perturb_deg);
            } else if (kind == "dirs") {
              // As `pixsrp dirs` reads its CSV rows: the same directions, to the bit.
              if (suns.has_value() == latlon.has_value()) throw std::invalid_argument("a list of directions needs Sun vectors or lat/lon");
              if (suns)
                for (const Vec3& v : vectorsOf(*suns, "suns")) directions.push_back(listDirection(v));
              else
                for (const auto& [lat, lon] : latLonPairsOf(*latlon)) directions.push_back(listDirection(lat, lon));
            } else {
              throw std::invalid_argument("the sweep must be 'grid', 'eps' or 'dirs'");
            }
            RunControl control = controlOf(checkpoint, resume);
            control.threads = settings.threads;
            nb::gil_scoped_release release;
            InterruptScope interrupt;
            return runSweep(*s.model, k, step_deg, directions, settings, {}, control);
          },
          nb::arg("kind"), nb::arg("step_deg"), nb::arg("perturb_deg"), nb::arg("suns").none(), nb::arg("latlon").none(),
          nb::arg("settings"), nb::arg("checkpoint").none(), nb::arg("resume"))
      .def(
          "spin",
          [](const Model& s, const Vectors& axis, int phases, double gammaStep_deg, const PyTraceSettings& settings,
             std::optional<std::string> checkpoint, bool resume) {
            SpinSettings spin;
            spin.axis_B = vectorsOf(axis, "axis").at(0);
            spin.phases = phases;
            spin.gammaStep_deg = gammaStep_deg;
            RunControl control = controlOf(checkpoint, resume);
            control.threads = settings.threads;
            nb::gil_scoped_release release;
            InterruptScope interrupt;
            return runSpinSweep(*s.model, spin, settings, {}, control);
          },
          nb::arg("axis"), nb::arg("phases"), nb::arg("gamma_step_deg"), nb::arg("settings"), nb::arg("checkpoint").none(),
          nb::arg("resume"))
      .def(
          "erp",
          [](const Model& s, double altitude_m, const Vectors& sun, const std::string& earthName, double albedo, double exitance_Wpm2,
             double knockeDaysSinceReference, const Vectors& north, double solar_Wpm2, int rings, int azimuths, const PyTraceSettings& settings) {
            ErpGeometry g;
            g.altitude_m = altitude_m;
            g.sun_B = vectorsOf(sun, "sun").at(0).normalized();
            g.north_B = vectorsOf(north, "north_B").at(0);
            g.solar_Wpm2 = solar_Wpm2;
            const EarthModel earth = earthName == "knocke" ? EarthModel::knocke(knockeDaysSinceReference) : EarthModel::uniform(albedo, exitance_Wpm2);
            ErpResult r;
            {
              nb::gil_scoped_release release;
              r = computeEarthRadiation(*s.model, g, earth, settings, {rings, azimuths}, settings.threads);
            }
            const auto part = [](const ErpPart& p) {
              nb::dict d;
              d["force_N"] = toNumpy(p.force_N), d["accel_mps2"] = toNumpy(p.accel_mps2), d["torque_Nm"] = toNumpy(p.torque_Nm);
              return d;
            };
            nb::dict d = part(r.total);
            nb::dict parts;
            parts["albedo"] = part(r.albedo), parts["ir"] = part(r.ir);
            d["parts"] = parts;
            d["directions"] = r.nodes, d["estimated_error_N"] = r.estimatedError_N, d["cap_half_angle_deg"] = r.capHalfAngle_deg;
            d["rays"] = r.rays, d["seconds"] = r.seconds;
            return d;
          },
          nb::arg("altitude_m"), nb::arg("sun"), nb::arg("earth"), nb::arg("albedo"), nb::arg("ir_exitance_Wpm2"), nb::arg("knocke_days"),
          nb::arg("north_B"), nb::arg("solar_Wpm2"), nb::arg("cap_rings"), nb::arg("cap_azimuths"), nb::arg("settings"))
      .def(
          "erp_response",
          [](const Model& s, const std::string& path, double minAltitude_m, int rings, int azimuths, double arrayStep_deg, double edgeOnStep_deg,
             int capRings, int capAzimuths, const PyTraceSettings& settings) {
            ErpResponseTable t;
            {
              nb::gil_scoped_release release;
              t = buildErpResponse(*s.model, settings, minAltitude_m, {rings, azimuths, arrayStep_deg, edgeOnStep_deg}, {capRings, capAzimuths},
                                   settings.threads);
            }
            writeFileAtomically(path, [&](std::ostream& out) { writeErpResponseCsv(out, t); });
            return t.articulation_deg.size() * static_cast<std::size_t>(rings * azimuths);
          },
          nb::arg("path"), nb::arg("min_altitude_m"), nb::arg("rings"), nb::arg("azimuths"), nb::arg("array_step_deg"),
          nb::arg("edge_on_step_deg"), nb::arg("cap_rings"), nb::arg("cap_azimuths"), nb::arg("settings"));

  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const RunStopped& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const TraceCancelled& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, "the trace was interrupted");
    }
  });
}

}  // namespace pixsrp::py
