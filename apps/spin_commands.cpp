#include "spin_commands.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "support/atomic_file.h"
#include "pixsrp/error.h"
#include "pixsrp/eval/spin_drift.h"
#include "pixsrp/eval/spin_rate.h"
#include "pixsrp/eval/spin_table.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sweep/spin.h"
#include "pixsrp/tables/table_csv.h"
#include "pixsrp/units.h"
#include "progress_bar.h"
#include "support/number_list.h"

namespace pixsrp::app {
namespace {

using Metadata = std::vector<std::pair<std::string, std::string>>;

/// Prints `values` as one JSON object or as `key: value` lines (see docs/commands.md).
void printValues(const Metadata& values, bool json) {
  if (json) {
    std::cout << "{";
    for (std::size_t i = 0; i < values.size(); ++i) std::cout << (i ? ", " : "") << '"' << values[i].first << "\": " << values[i].second;
    std::cout << "}\n";
  } else {
    for (const auto& [key, value] : values) std::cout << key << ": " << value << "\n";
  }
}

std::string number(double v) { return fmt::format("{:.6g}", v); }

/// Reports a library std::invalid_argument against the option it came from.
template <class F>
auto asInputError(const char* option, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw InputError(option, 0, e.what());
  }
}

}  // namespace

void SpinCommands::addTo(CLI::App& app, CommonOptions& common, RunOptions& run) {
  common_ = &common;
  run_ = &run;
  spin_ = app.add_subcommand("spin", "Spin-averaged force and torque vs solar aspect angle (van der Ha & Lappas 2007)");
  spin_->add_option("MODEL", model_, "Spacecraft file (YAML)")->required();
  spin_->add_option("--axis", axis_, "Spin axis in B: X,Y,Z")->capture_default_str();
  spin_->add_option("--phases", phases_, "Spin phases averaged per solar aspect angle")->capture_default_str()->check(CLI::PositiveNumber);
  spin_->add_option("--gamma-step", gammaStep_deg_, "Solar aspect angle step [deg]; must divide 180")->capture_default_str();
  spin_->add_option("-o,--output", output_, "Spin table to write (CSV)")->required();
  common.addTo(*spin_);
  run.addTo(*spin_);

  drift_ = app.add_subcommand("drift", "Spin-axis drift under the spin-averaged torque of a spin table (van der Ha & Lappas 2007)");
  drift_->add_option("SPIN_TABLE", table_, "Spin table (CSV) written by pixsrp spin")->required();
  drift_->add_option("--inertia", inertia_kgm2_, "Moment of inertia about the spin axis [kg m^2]")->required();
  drift_->add_option("--spin-rpm", spin_rpm_, "Spin rate [rpm]")->required();
  auto* radec = drift_->add_option("--axis-radec", axisRaDec_, "Starting spin axis: right ascension,declination [deg], equatorial");
  auto* pole = drift_->add_option("--ecliptic-pole", eclipticPole_, "Starting spin axis at the ecliptic pole: north or south");
  radec->excludes(pole);
  drift_->add_option("--start-day", startDay_, "Start [days after the vernal equinox]")->capture_default_str();
  drift_->add_option("--days", days_, "Days to integrate")->capture_default_str();
  drift_->add_option("--distance-au", distance_au_, "Sun distance [AU], held fixed")->capture_default_str();
  drift_->add_option("--step-day", step_day_, "Integration step [days]")->capture_default_str();
  drift_->add_option("--output-step-day", outputStep_day_, "Track row spacing [days]")->capture_default_str();
  drift_->add_option("-o,--output", output_, "Track to write (CSV)");
  drift_->add_flag("--json", json_, "Print one JSON object");

  spinrate_ = app.add_subcommand("spinrate", "Spin-rate change under the torque about the spin axis of a spin table (Fedor 1963)");
  spinrate_->add_option("SPIN_TABLE", table_, "Spin table (CSV) written by pixsrp spin")->required();
  spinrate_->add_option("--inertia", inertia_kgm2_, "Moment of inertia about the spin axis [kg m^2]")->required();
  spinrate_->add_option("--spin-rpm", spin_rpm_, "Spin rate at day 0 [rpm], right-handed about the table's axis")->required();
  auto* angle = spinrate_->add_option("--sun-angle-deg", sunAngle_deg_, "Sunline-spin axis angle phi [deg], held fixed");
  auto* angleFile = spinrate_->add_option("--sun-angle-file", sunAngleFile_, "CSV of day,phi_deg (phi linear between rows)");
  angle->excludes(angleFile);
  spinrate_->add_option("--days", days_, "Days to integrate")->required();
  spinrate_->add_option("--eccentricity", eccentricity_, "Eccentricity of the Earth's orbit (0: P held at 1 AU)")->capture_default_str();
  spinrate_->add_option("--aphelion-day", aphelionDay_, "Day of the run at aphelion (Fedor's t = 0)")->capture_default_str();
  spinrate_->add_option("--output-step-day", outputStep_day_, "Row spacing [days]")->capture_default_str();
  spinrate_->add_option("-o,--output", output_, "Spin rate history to write (CSV)");
  spinrate_->add_flag("--json", json_, "Print one JSON object");
}

std::optional<int> SpinCommands::run(Cluster& cluster, const std::string& commandLine) const {
  if (spin_->parsed()) return runSpin(cluster, commandLine);
  if (!cluster.isRoot() && (drift_->parsed() || spinrate_->parsed())) return 0;
  if (drift_->parsed()) return runDrift(commandLine);
  if (spinrate_->parsed()) return runSpinRate(commandLine);
  return std::nullopt;
}

int SpinCommands::runSpin(Cluster& cluster, const std::string& commandLine) const {
  struct Prepared {
    SpinSettings spin;
    TraceSettings settings;
    std::unique_ptr<SrpModel> model;
    RunControl control;
  };
  Prepared p = cluster.agree([&] {
    Prepared q;
    const auto a = parseNumberList(axis_, 3, "--axis");
    q.spin.axis_B = Vec3(a[0], a[1], a[2]);
    q.spin.phases = phases_;
    q.spin.gammaStep_deg = gammaStep_deg_;
    if (q.spin.axis_B.norm() < 1e-12) throw InputError("--axis", 0, "the spin axis must not be zero");
    const double steps = 180.0 / gammaStep_deg_;
    if (!(gammaStep_deg_ > 0.0) || std::abs(steps - std::round(steps)) > 1e-9)
      throw InputError("--gamma-step", 0, fmt::format("the step must divide 180 deg, not {}", gammaStep_deg_));
    q.control = cluster.control(*run_, output_, common_->quiet);
    q.control.threads = common_->threads;
    q.settings = common_->settings();
    q.model = std::make_unique<SrpModel>(common_->loadForTracing(model_), common_->threads);
    return q;
  });
  ProgressBar bar(common_->quiet || !cluster.isRoot(), "dirs/s", 1.0);
  SrpTable table =
      runSpinSweep(*p.model, p.spin, p.settings, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); }, p.control);
  bar.finish();
  if (!cluster.isRoot()) return 0;  // rank 0 writes the table
  table.metadata.commandLine = commandLine;
  writeFileAtomically(output_, [&](std::ostream& out) { writeTableCsv(out, table); });
  if (!table.parameters.empty())
    writeFileAtomically(partialsPathFor(output_), [&](std::ostream& out) { writePartialsCsv(out, table); });
  if (!common_->quiet)
    std::cerr << fmt::format("pixsrp: wrote {} solar aspect angles ({} phases each) to {}\n", table.rows.size(), table.phases, output_);
  removeFinishedCheckpoint(run_->checkpoint);
  return 0;
}

int SpinCommands::runDrift(const std::string& commandLine) const {
  if (!axisRaDec_ && !eclipticPole_) throw InputError("drift", 0, "give the starting spin axis: --axis-radec RA,DEC or --ecliptic-pole north|south");
  eval::DriftSettings s;
  if (axisRaDec_) {
    const auto rd = parseNumberList(*axisRaDec_, 2, "--axis-radec");
    if (std::abs(rd[1]) > 90.0) throw InputError("--axis-radec", 0, fmt::format("the declination must lie in [-90, 90] deg, not {}", rd[1]));
    s.axis0 = eval::fromRaDec(rd[0], rd[1]);
  } else {
    if (*eclipticPole_ != "north" && *eclipticPole_ != "south")
      throw InputError("--ecliptic-pole", 0, fmt::format("expected north or south, not '{}'", *eclipticPole_));
    s.axis0 = eval::eclipticPole(*eclipticPole_ == "north");
  }
  s.inertia_kgm2 = inertia_kgm2_;
  s.spin_radps = spin_rpm_ * eval::kRadpsPerRpm;
  s.startDay = startDay_;
  s.days = days_;
  s.distance_au = distance_au_;
  s.step_day = step_day_;
  s.outputStep_day = outputStep_day_;
  if (!(inertia_kgm2_ > 0.0)) throw InputError("--inertia", 0, "the moment of inertia must be positive");
  if (!(spin_rpm_ > 0.0)) throw InputError("--spin-rpm", 0, "the spin rate must be positive");
  if (!(days_ >= 0.0)) throw InputError("--days", 0, "the number of days must not be negative");
  const eval::SpinLookup table = eval::SpinLookup::load(table_);
  const eval::DriftResult r = asInputError("drift", [&] { return eval::integrateDrift(table, s); });
  if (!output_.empty()) {
    const Metadata meta{{"table", "drift"},
                        {"spin_table", table_},
                        {"inertia_kgm2", number(inertia_kgm2_)},
                        {"spin_rpm", number(spin_rpm_)},
                        {"start_axis_equatorial", fmt::format("[{}, {}, {}]", s.axis0.x(), s.axis0.y(), s.axis0.z())},
                        {"start_day", number(startDay_)},
                        {"distance_au", number(distance_au_)},
                        {"sun_model", "van der Ha & Lappas 2007 Eqs. (2)-(3): lambda = 0.9856 deg/day (d - d_equinox), obliquity 23.439 deg"},
                        {"command_line", commandLine}};
    writeFileAtomically(output_, [&](std::ostream& out) { eval::writeDriftCsv(out, r, meta); });
  }
  printValues({{"max_excursion_deg", number(r.maxExcursion_deg)},
               {"day_of_max", number(r.dayOfMax)},
               {"analytic_max_excursion_deg", number(r.analyticMaxExcursion_deg)},
               {"analytic_day_of_max", number(r.analyticDayOfMax)},
               {"eq60_max_excursion_deg", number(r.eq60MaxExcursion_deg)},
               {"gamma_ave_deg", number(r.gammaAve_deg)},
               {"W", number(r.W)}},
              json_);
  return 0;
}

int SpinCommands::runSpinRate(const std::string& commandLine) const {
  if (!sunAngle_deg_ && !sunAngleFile_) throw InputError("spinrate", 0, "give the sun angle: --sun-angle-deg PHI or --sun-angle-file FILE");
  if (sunAngle_deg_ && !(*sunAngle_deg_ >= 0.0 && *sunAngle_deg_ <= 180.0))
    throw InputError("--sun-angle-deg", 0, fmt::format("the sun angle must lie in [0, 180] deg, not {}", *sunAngle_deg_));
  if (!(inertia_kgm2_ > 0.0)) throw InputError("--inertia", 0, "the moment of inertia must be positive");
  if (!(days_ >= 0.0)) throw InputError("--days", 0, "the number of days must not be negative");
  if (!(eccentricity_ >= 0.0 && eccentricity_ < 1.0)) throw InputError("--eccentricity", 0, "the eccentricity must lie in [0, 1)");
  const eval::SpinLookup table = eval::SpinLookup::load(table_);
  std::optional<eval::SunAngleHistory> history;
  if (sunAngleFile_) history = eval::parseSunAngles(eval::readFile(*sunAngleFile_), *sunAngleFile_);
  const double fixed_rad = sunAngle_deg_.value_or(0.0) * std::numbers::pi / 180.0;
  eval::SpinRateSettings s;
  s.inertia_kgm2 = inertia_kgm2_;
  s.spin0_radps = spin_rpm_ * eval::kRadpsPerRpm;
  s.days = days_;
  s.eccentricity = eccentricity_;
  s.aphelionDay = aphelionDay_;
  s.outputStep_day = outputStep_day_;
  const eval::SpinRateResult r = asInputError("spinrate", [&] {
    return eval::integrateSpinRate(table, s, [&](double day) { return history ? history->at_rad(day) : fixed_rad; });
  });
  if (!output_.empty()) {
    const Metadata meta{{"table", "spinrate"},
                        {"spin_table", table_},
                        {"inertia_kgm2", number(inertia_kgm2_)},
                        {"spin_rpm_start", number(spin_rpm_)},
                        {"sun_angle", sunAngleFile_ ? *sunAngleFile_ : number(*sunAngle_deg_) + " deg"},
                        {"eccentricity", number(eccentricity_)},
                        {"aphelion_day", number(aphelionDay_)},
                        {"command_line", commandLine}};
    writeFileAtomically(output_, [&](std::ostream& out) { eval::writeSpinRateCsv(out, r, meta); });
  }
  Metadata values{{"spin_rpm_start", number(r.spinStart_rpm)}, {"spin_rpm_end", number(r.spinEnd_rpm)}};
  if (r.spinStart_rpm != 0.0) values.emplace_back("change_percent", number(100.0 * (r.spinEnd_rpm - r.spinStart_rpm) / r.spinStart_rpm));
  printValues(values, json_);
  return 0;
}

}  // namespace pixsrp::app
