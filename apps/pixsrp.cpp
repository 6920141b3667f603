// pixsrp: the command line over the library (see docs/commands.md). Parses arguments, calls the library, prints.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "support/atomic_file.h"
#include "pixsrp/error.h"
#include "pixsrp/tables/hit_cloud.h"
#include "pixsrp/geometry/model_check.h"
#include "pixsrp/tables/report.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/geometry/silhouette.h"
#include "pixsrp/sun.h"
#include "pixsrp/eval/srp_lookup.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/sweep/fourier.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/tables/table_csv.h"
#include "pixsrp/tables/table_formats.h"
#include "pixsrp/units.h"
#include "pixsrp/version.h"
#include "common_options.h"
#include "cluster.h"
#include "progress_bar.h"
#include "spin_commands.h"
#include "erp_command.h"
#include "support/number_list.h"

namespace {

using namespace pixsrp;
using app::CommonOptions;

int runForce(const std::string& modelPath, const CommonOptions& common, const std::optional<std::string>& sunText,
             const std::optional<std::string>& latlonText, const std::optional<double>& eps,
             const std::optional<double>& perturb, bool json, const std::string& hitsPath) {
  TraceSettings settings = common.settings();
  if ((sunText ? 1 : 0) + (latlonText ? 1 : 0) + (eps ? 1 : 0) != 1)
    throw InputError("force", 0, "give exactly one of --sun, --latlon and --eps");
  if (perturb && !eps) throw InputError("--perturb-deg", 0, "--perturb-deg goes with --eps");
  Vec3 sun_B, articulationSun_B;
  if (sunText) {
    const auto v = parseNumberList(*sunText, 3, "--sun");
    sun_B = Vec3(v[0], v[1], v[2]);
    if (sun_B.norm() < 1e-12) throw InputError("--sun", 0, "the Sun vector must not be zero");
    sun_B.normalize();
    articulationSun_B = sun_B;
  } else if (latlonText) {
    const auto v = parseNumberList(*latlonText, 2, "--latlon");
    if (std::abs(v[0]) > 90.0) throw InputError("--latlon", 0, "latitude must lie in [-90, 90]");
    sun_B = articulationSun_B = sunFromLatLon(v[0], v[1]);
  } else {
    if (*eps < 0.0 || *eps > 180.0) throw InputError("--eps", 0, "the EPS angle must lie in [0, 180] deg");
    articulationSun_B = sunFromEps(*eps);
    sun_B = sunFromEpsPerturbed(*eps, perturb.value_or(0.0));
  }

  const SrpModel model(common.loadForTracing(modelPath), common.threads);
  app::ProgressBar bar(common.quiet);
  TraceExecution execution = common.execution();
  execution.recordHits = !hitsPath.empty();
  execution.progress = [&bar](std::uint64_t done, std::uint64_t total) { bar.update(done, total); };
  const SrpResult result = model.compute(sun_B, articulationSun_B, settings, execution);
  bar.finish();
  if (!hitsPath.empty()) writeFileAtomically(hitsPath, [&](std::ostream& out) { writeHitCloudPly(out, result.hits); }, true);
  std::cout << (json ? forceReportJson(result) : forceReportText(result));
  return 0;
}

/// What the sweep commands share: the table file and its format.
struct TableOptions {
  std::string output;
  std::string format = "csv";
  std::vector<std::string> exclude;
  void addTo(CLI::App& cmd) {
    cmd.add_option("-o,--output", output, "Table file to write")->required();
    cmd.add_option("--format", format, "Table format: csv, spad (GMAT/STK), basilisk (XML) or surfer (three DSAA grids)")
        ->capture_default_str();
    cmd.add_option("--exclude", exclude,
                   "Leave a part out of the totals: emitters (for a code that applies antenna thrust itself) or thermal")
        ->check(CLI::IsMember({"emitters", "thermal"}));
  }
  bool excludes(const char* part) const { return std::find(exclude.begin(), exclude.end(), part) != exclude.end(); }
};

/// `TABLE.csv` -> `TABLE.fourier.json`: where `pixsrp eps` puts its fit.
std::string fourierPathFor(const std::string& tablePath) {
  const std::string stem = tablePath.size() > 4 && tablePath.ends_with(".csv") ? tablePath.substr(0, tablePath.size() - 4) : tablePath;
  return stem + ".fourier.json";
}

void writeFit(const FourierModel& fit, const std::string& path, bool quiet) {
  writeFileAtomically(path, [&](std::ostream& out) { writeFourierJson(out, fit); });
  if (!quiet)
    std::cerr << fmt::format("pixsrp: Fourier order {} fitted to {} EPS angles: RMS [{:.3e}, {:.3e}, {:.3e}] m/s^2, largest residual "
                             "[{:.3e}, {:.3e}, {:.3e}] m/s^2; wrote {}\n",
                             fit.order, fit.points, fit.rms_mps2.x(), fit.rms_mps2.y(), fit.rms_mps2.z(), fit.maxResidual_mps2.x(),
                             fit.maxResidual_mps2.y(), fit.maxResidual_mps2.z(), path);
}

/// What a sweep command reads and checks before tracing, on every rank.
struct PreparedSweep {
  std::vector<SweepDirection> directions;
  TraceSettings settings;
  std::unique_ptr<SrpModel> model;
  RunControl control;
};

int runSweepCommand(app::Cluster& cluster, const std::string& modelPath, const CommonOptions& common, const TableOptions& table,
                    const app::RunOptions& run, SweepKind kind, double step_deg,
                    const std::function<std::vector<SweepDirection>()>& directionsOf, const std::string& commandLine,
                    std::optional<int> fourierOrder = std::nullopt) {
  const std::string& format = table.format;
  PreparedSweep p = cluster.agree([&] {
    PreparedSweep q;
    try {
      q.directions = directionsOf();
    } catch (const std::invalid_argument& e) {
      throw InputError("--step", 0, e.what());
    }
    if (fourierOrder && 2 * static_cast<std::size_t>(*fourierOrder) + 1 > q.directions.size())
      throw InputError("--fourier-order", 0,
                       fmt::format("order {} needs at least {} EPS angles; this sweep has {}", *fourierOrder, 2 * *fourierOrder + 1,
                                   q.directions.size()));
    if (format != "csv" && format != "spad" && format != "basilisk" && format != "surfer")
      throw InputError("--format", 0, fmt::format("unknown table format '{}' (csv, spad, basilisk or surfer)", format));
    if ((format == "spad" || format == "surfer") && kind != SweepKind::LatLonGrid)
      throw InputError("--format", 0, fmt::format("{} files hold lat/lon grids: use pixsrp grid", format));
    if (format == "spad" && std::abs(step_deg - std::round(step_deg)) > 1e-12)
      throw InputError("--step", 0, fmt::format("SPAD files need a whole-degree step (GMAT reads it as an integer), not {}", step_deg));
    q.control = cluster.control(run, table.output, common.quiet);
    q.control.threads = common.threads;
    q.settings = common.settings();
    q.model = std::make_unique<SrpModel>(common.loadForTracing(modelPath), common.threads);
    const Spacecraft& craft = q.model->spacecraft();
    if (table.excludes("emitters") && craft.emitters.empty())
      throw InputError("--exclude", 0, fmt::format("{} has no emitters to exclude", modelPath));
    if (table.excludes("thermal") && !craft.hasThermal())
      throw InputError("--exclude", 0, fmt::format("{} has no thermal model to exclude", modelPath));
    return q;
  });
  app::ProgressBar bar(common.quiet || !cluster.isRoot(), "dirs/s", 1.0);
  SrpTable result = runSweep(*p.model, kind, step_deg, p.directions, p.settings,
                             [&bar](std::size_t done, std::size_t total) { bar.update(done, total); }, p.control);
  bar.finish();
  if (!cluster.isRoot()) return 0;  // rank 0 writes the table
  result.metadata.commandLine = commandLine;
  if (!table.exclude.empty()) result = excludeParts(std::move(result), table.excludes("thermal"), table.excludes("emitters"));
  if (format == "csv") writeFileAtomically(table.output, [&](std::ostream& out) { writeTableCsv(out, result); });
  if (!result.parameters.empty())  // beside the table, whatever its format
    writeFileAtomically(partialsPathFor(table.output), [&](std::ostream& out) { writePartialsCsv(out, result); });
  if (format == "spad")
    writeFileAtomically(table.output, [&](std::ostream& out) { writeSpad(out, result, p.model->spacecraft().name); });
  if (format == "basilisk") writeFileAtomically(table.output, [&](std::ostream& out) { writeBasiliskXml(out, result); });
  if (format == "surfer")
    for (int axis = 0; axis < 3; ++axis)
      writeFileAtomically(surferPathFor(table.output, axis), [&](std::ostream& out) { writeSurferGrid(out, result, axis); });
  if (!common.quiet) std::cerr << fmt::format("pixsrp: wrote {} rows to {} ({})\n", result.rows.size(), table.output, format);
  if (kind == SweepKind::Eps)
    writeFit(fitFourier(result, fourierOrder.value_or(defaultFourierOrder(result.rows.size()))), fourierPathFor(table.output), common.quiet);
  app::removeFinishedCheckpoint(run.checkpoint);
  return 0;
}

/// `pixsrp fit`: the Fourier fit of an EPS table read back from its CSV.
int runFit(const std::string& tablePath, int order, const std::string& output, bool quiet) {
  const SrpTable t = readTableCsv(eval::readFile(tablePath), tablePath);
  if (t.kind != SweepKind::Eps)
    throw InputError(tablePath, 0, fmt::format("a Fourier fit needs an eps table, not a '{}' table", tableKindName(t.kind)));
  FourierModel fit;
  try {
    fit = fitFourier(t, order);
  } catch (const std::invalid_argument& e) {
    throw InputError(tablePath, 0, e.what());
  }
  writeFit(fit, output, quiet);
  return 0;
}

/// `pixsrp eval`: a table evaluated as an orbit-determination code would.
int runEval(const std::string& tablePath, const std::optional<std::string>& sunText, const std::optional<double>& eps,
            double distance_au, const std::optional<double>& mass, const std::optional<double>& flux, bool json, bool withPartials) {
  if ((sunText ? 1 : 0) + (eps ? 1 : 0) != 1) throw InputError("eval", 0, "give exactly one of --sun and --eps");
  if (!(distance_au > 0.0) || !std::isfinite(distance_au)) throw InputError("--distance-au", 0, "the Sun distance must be positive");
  if (mass && !(*mass > 0.0)) throw InputError("--mass", 0, "the mass must be positive");
  if (flux && (!(*flux > 0.0) || !std::isfinite(*flux))) throw InputError("--flux", 0, "the irradiance must be a positive number");
  const eval::SrpLookup lookup = eval::SrpLookup::load(tablePath, flux.value_or(0.0));
  const double r_m = distance_au * kAstronomicalUnit_m, m = mass.value_or(0.0);
  if (withPartials && !lookup.hasPartials())
    throw InputError(tablePath, 0, fmt::format("no partials beside the table ({}): trace it with --partials", partialsPathFor(tablePath)));
  eval::SrpValue v;
  eval::SrpPartials jacobian = lookup.partialsStorage();
  if (sunText) {
    const auto s = parseNumberList(*sunText, 3, "--sun");
    const Vec3 sun(s[0], s[1], s[2]);
    if (sun.norm() < 1e-12) throw InputError("--sun", 0, "the Sun vector must not be zero");
    v = withPartials ? lookup.atSun(sun, r_m, m, jacobian) : lookup.atSun(sun, r_m, m);
  } else {
    v = withPartials ? lookup.atEps(*eps, r_m, m, jacobian) : lookup.atEps(*eps, r_m, m);
  }
  const auto column = [&](const Eigen::Matrix3Xd& j, std::size_t i) { return Vec3(j.col(static_cast<Eigen::Index>(i))); };
  auto three = [](const Vec3& x) { return fmt::format("[{:.9e}, {:.9e}, {:.9e}]", x.x(), x.y(), x.z()); };
  // The parts, when the table has them: the same keys for each.
  std::vector<std::pair<const char*, const eval::SrpPart*>> parts;
  if (v.hasThermal) parts.emplace_back("thermal", &v.thermal);
  if (v.hasEmitters) parts.emplace_back("emitters", &v.emitters);
  if (json) {
    std::cout << "{\"accel_mps2\": " << three(v.accel_mps2) << ", \"force_N\": " << three(v.force_N);
    if (v.hasTorque) std::cout << ", \"torque_Nm\": " << three(v.torque_Nm);
    if (!parts.empty()) {
      std::cout << ", \"parts\": {";
      for (std::size_t k = 0; k < parts.size(); ++k)
        std::cout << (k ? ", " : "") << "\"" << parts[k].first << "\": {\"accel_mps2\": " << three(parts[k].second->accel_mps2)
                  << ", \"force_N\": " << three(parts[k].second->force_N) << ", \"torque_Nm\": " << three(parts[k].second->torque_Nm) << "}";
      std::cout << "}";
    }
    if (withPartials) {
      std::cout << ", \"partials\": {";
      for (std::size_t i = 0; i < lookup.parameters().size(); ++i)
        std::cout << (i ? ", " : "") << "\"" << lookup.parameters()[i] << "\": {\"accel_mps2\": " << three(column(jacobian.accel_mps2, i))
                  << ", \"force_N\": " << three(column(jacobian.force_N, i)) << ", \"torque_Nm\": " << three(column(jacobian.torque_Nm, i))
                  << "}";
      std::cout << "}";
    }
    std::cout << "}\n";
  } else {
    std::cout << "accel_mps2: " << three(v.accel_mps2) << "\nforce_N: " << three(v.force_N) << "\n";
    if (v.hasTorque) std::cout << "torque_Nm: " << three(v.torque_Nm) << "\n";
    for (const auto& [name, part] : parts)
      std::cout << name << "_accel_mps2: " << three(part->accel_mps2) << "\n" << name << "_force_N: " << three(part->force_N) << "\n"
                << name << "_torque_Nm: " << three(part->torque_Nm) << "\n";
    if (withPartials)
      for (std::size_t i = 0; i < lookup.parameters().size(); ++i)
        std::cout << "d_accel_mps2/d" << lookup.parameters()[i] << ": " << three(column(jacobian.accel_mps2, i)) << "\n";
  }
  return 0;
}


/// `pixsrp check`: the report on stdout; exit status 2, with one line on stderr, when it finds
/// errors. With --silhouette, the oracle's area for --sun.
int runCheck(const std::string& modelPath, bool strict, bool silhouette, const std::optional<std::string>& sunText) {
  if (silhouette != sunText.has_value()) throw InputError("check", 0, "--silhouette and --sun go together");
  const Spacecraft craft = loadSpacecraft(modelPath);
  CheckOptions options;
  options.strict = strict;
  const ModelSummary summary = checkSpacecraft(craft, options);
  std::cout << checkReportText(summary);
  if (silhouette) {
    const auto s = parseNumberList(*sunText, 3, "--sun");
    try {
      const double area = silhouetteArea_m2(craft, Vec3(s[0], s[1], s[2]));
      std::cout << fmt::format("silhouette_area_m2: {:.9f}\n", area);
    } catch (const std::invalid_argument& e) {
      throw InputError(modelPath, 0, e.what());
    }
  }
  if (const std::size_t errors = errorCount(summary))
    throw InputError(modelPath, 0, fmt::format("{} error{} in the model (see the report above)", errors, errors > 1 ? "s" : ""));
  return 0;
}

/// The command line on this rank: parses, then runs the sub-command. Sweeps run on every rank of
/// a distributed run; the other sub-commands on rank 0 alone.
int run(app::Cluster& cluster, int argc, char** argv) {
  CLI::App app{"pixsrp: solar radiation pressure of spacecraft by pixel-array ray tracing"};
  app.set_version_flag("--version", std::string("pixsrp ") + kVersion);
  app.require_subcommand(1);

  CommonOptions common;
  std::string modelPath;

  CLI::App* force = app.add_subcommand("force", "Force, acceleration and torque for one Sun direction");
  std::optional<std::string> sunText, latlonText;
  std::optional<double> eps, perturb;
  bool json = false;
  std::string hitsPath;
  force->add_option("MODEL", modelPath, "Spacecraft file (YAML)")->required();
  force->add_option("--sun", sunText, "Sun direction in B: X,Y,Z");
  force->add_option("--latlon", latlonText, "Sun latitude,longitude in B [deg]");
  force->add_option("--eps", eps, "EPS angle [deg] of a yaw-steered spacecraft");
  force->add_option("--perturb-deg", perturb, "Non-nominal attitude: perturbation angle [deg] (with --eps)");
  force->add_flag("--json", json, "Print one JSON object");
  force->add_option("--hits", hitsPath, "Write the hit point cloud (PLY)");
  common.addTo(*force);

  TableOptions table;
  double step = 1.0;
  CLI::App* epsCmd = app.add_subcommand("eps", "EPS sweep 0..180 deg of a yaw-steered spacecraft, sun-tracking arrays");
  epsCmd->add_option("MODEL", modelPath, "Spacecraft file (YAML)")->required();
  epsCmd->add_option("--step", step, "EPS step [deg]; must divide 180")->capture_default_str();
  epsCmd->add_option("--perturb-deg", perturb, "Non-nominal attitude: perturbation angle [deg]");
  std::optional<int> fourierOrder;
  epsCmd->add_option("--fourier-order", fourierOrder, "Order of the Fourier fit written beside the table (default: 8, or what the sweep supports)")
      ->check(CLI::NonNegativeNumber);
  table.addTo(*epsCmd);
  common.addTo(*epsCmd);

  double gridStep = 2.5;
  CLI::App* gridCmd = app.add_subcommand("grid", "Lat/lon grid of Sun directions: lon -180..180, lat -90..90, ends included");
  gridCmd->add_option("MODEL", modelPath, "Spacecraft file (YAML)")->required();
  gridCmd->add_option("--step", gridStep, "Grid step [deg]; must divide 180")->capture_default_str();
  table.addTo(*gridCmd);
  common.addTo(*gridCmd);

  std::string dirsInput;
  CLI::App* dirsCmd = app.add_subcommand("dirs", "Any list of Sun directions from a CSV file");
  dirsCmd->add_option("MODEL", modelPath, "Spacecraft file (YAML)")->required();
  dirsCmd->add_option("--input", dirsInput, "CSV of directions: header lat_deg,lon_deg or sun_x,sun_y,sun_z")->required();
  table.addTo(*dirsCmd);
  common.addTo(*dirsCmd);

  std::string tablePath, fitOutput;
  int fitOrder = 8;
  CLI::App* fitCmd = app.add_subcommand("fit", "Least-squares Fourier fit of an existing eps table");
  fitCmd->add_option("TABLE", tablePath, "EPS table (CSV) written by pixsrp eps")->required();
  fitCmd->add_option("--fourier-order", fitOrder, "Order N of the series")->capture_default_str()->check(CLI::NonNegativeNumber);
  fitCmd->add_option("-o,--output", fitOutput, "Fourier model to write (JSON)")->required();
  bool fitQuiet = false;
  fitCmd->add_flag("--quiet", fitQuiet, "No report on stderr");

  std::optional<std::string> evalSun;
  std::optional<double> evalEps, evalMass, evalFlux;
  double distanceAu = 1.0;
  bool evalJson = false;
  CLI::App* evalCmd = app.add_subcommand("eval", "Evaluate a table or Fourier model as an orbit-determination code would");
  evalCmd->add_option("TABLE", tablePath, "Grid or eps table (CSV), or Fourier model (JSON)")->required();
  evalCmd->add_option("--sun", evalSun, "Sun direction in B: X,Y,Z (grids)");
  evalCmd->add_option("--eps", evalEps, "EPS angle [deg] (eps tables and Fourier models)");
  evalCmd->add_option("--distance-au", distanceAu, "Sun distance [AU]")->capture_default_str();
  evalCmd->add_option("--mass", evalMass, "Spacecraft mass [kg] (default: the table's)");
  evalCmd->add_option("--flux", evalFlux,
                      "Solar irradiance at 1 AU [W/m^2] of your force model (default: a SPAD file's area vectors at 1361, a pixsrp "
                      "table's forces as traced)");
  evalCmd->add_flag("--json", evalJson, "Print one JSON object");
  bool evalPartials = false;
  evalCmd->add_flag("--partials", evalPartials, "Also the partials (TABLE.partials.csv beside the table): the Jacobian of the value");

  CLI::App* check = app.add_subcommand("check", "Validate a spacecraft file and print its summary");
  check->add_option("MODEL", modelPath, "Spacecraft file (YAML)")->required();
  bool checkStrict = false, silhouette = false;
  std::optional<std::string> checkSun;
  check->add_flag("--strict", checkStrict, "Every warning is an error (exit status 2)");
  check->add_flag("--silhouette", silhouette, "Print the exact silhouette area seen from --sun (polyhedral models)");
  check->add_option("--sun", checkSun, "Sun direction in B for --silhouette: X,Y,Z");

  app::RunOptions runOptions;
  for (CLI::App* sweep : {epsCmd, gridCmd, dirsCmd}) runOptions.addTo(*sweep);
  app::SpinCommands spinCommands;
  spinCommands.addTo(app, common, runOptions);
  app::ErpCommand erpCommand;
  erpCommand.addTo(app, common);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (!cluster.isRoot()) return e.get_exit_code() == 0 ? 0 : 2;
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "pixsrp: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  std::string commandLine;
  for (int i = 0; i < argc; ++i) commandLine += (i ? " " : "") + std::string(argv[i]);
  if (epsCmd->parsed())
    return runSweepCommand(cluster, modelPath, common, table, runOptions, SweepKind::Eps, step,
                           [&] { return epsSweep(step, perturb.value_or(0.0)); }, commandLine, fourierOrder);
  if (gridCmd->parsed())
    return runSweepCommand(cluster, modelPath, common, table, runOptions, SweepKind::LatLonGrid, gridStep,
                           [&] { return latLonGrid(gridStep); }, commandLine);
  if (dirsCmd->parsed())
    return runSweepCommand(cluster, modelPath, common, table, runOptions, SweepKind::List, 0.0,
                           [&] { return directionsFromCsv(eval::readFile(dirsInput), dirsInput); }, commandLine);
  if (const auto status = spinCommands.run(cluster, commandLine)) return *status;
  if (!cluster.isRoot()) return 0;
  if (force->parsed()) return runForce(modelPath, common, sunText, latlonText, eps, perturb, json, hitsPath);
  if (fitCmd->parsed()) return runFit(tablePath, fitOrder, fitOutput, fitQuiet);
  if (evalCmd->parsed()) return runEval(tablePath, evalSun, evalEps, distanceAu, evalMass, evalFlux, evalJson, evalPartials);
  if (check->parsed()) return runCheck(modelPath, checkStrict, silhouette, checkSun);
  if (erpCommand.parsed()) return erpCommand.run(commandLine);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::unique_ptr<app::Cluster> cluster;
  try {
    cluster = std::make_unique<app::Cluster>(argc, argv);
  } catch (const std::exception& e) {
    const auto launched = app::launcherRankAndSize();
    if (!launched || launched->first == 0) std::cerr << e.what() << "\n";
    return 2;
  }
  try {
    return run(*cluster, argc, argv);
  } catch (const RunStopped& e) {
    if (cluster->isRoot()) std::cerr << "pixsrp: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const PeerFailed&) {
    return 2;  // the rank that failed said why
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    cluster->abortOthers(1);
    return 1;
  }
}
