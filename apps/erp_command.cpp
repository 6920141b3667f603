#include "erp_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "pixsrp/earth/erp_output.h"
#include "pixsrp/error.h"
#include "pixsrp/sweep/sweep.h"
#include "progress_bar.h"
#include "support/atomic_file.h"
#include "support/number_list.h"

namespace pixsrp::app {

void ErpCommand::addTo(CLI::App& app, CommonOptions& common) {
  common_ = &common;
  cmd_ = app.add_subcommand("erp", "Earth radiation pressure (albedo and infrared) on a nadir-pointing spacecraft, the Earth at +Z_B");
  cmd_->add_option("MODEL", model_, "Spacecraft file (YAML)")->required();
  cmd_->add_option("--altitude-km", altitude_km_, "Altitude above the spherical Earth (R = 6378.137 km) [km]")->required();
  cmd_->add_option("--sun", sun_, "Sun direction in B: X,Y,Z (one geometry)");
  cmd_->add_option("--eps-step", epsStep_deg_, "EPS table of a yaw-steered spacecraft, 0..180 deg in this step (uniform Earth; with -o)");
  cmd_->add_option("-o,--output", output_, "EPS table to write (CSV)");
  cmd_->add_option("--earth", earth_, "Earth model: uniform or knocke (Knocke, Ries & Tapley 1988)")
      ->capture_default_str()
      ->check(CLI::IsMember({"uniform", "knocke"}));
  cmd_->add_option("--albedo", albedo_, "Uniform Earth: albedo (default 0.3)");
  cmd_->add_option("--ir-exitance-Wpm2", exitance_Wpm2_, "Uniform Earth: infrared exitance M [W/m^2] (default 239)");
  cmd_->add_option("--date", date_, "Knocke Earth: UTC date, YYYY-MM-DD[THH:MM[:SS]]");
  cmd_->add_option("--subpoint-latlon", subpoint_, "Knocke Earth: geocentric latitude,longitude of the sub-spacecraft point [deg]");
  cmd_->add_option("--cap-rings", rings_, "Rings of the cap's quadrature (a multiple of 7)")->capture_default_str();
  cmd_->add_option("--cap-azimuths", azimuths_, "Azimuths of the cap's quadrature (even, >= 4)")->capture_default_str();
  cmd_->add_flag("--json", json_, "Print one JSON object (one geometry)");
  cmd_->add_flag("--response", response_,
                 "Write the response table that pixsrp::eval's ErpLookup evaluates at any geometry from --altitude-km up (with -o)");
  cmd_->add_option("--response-rings", responseRings_, "Response table: nadir angles from 0 to the cap's edge")->capture_default_str();
  cmd_->add_option("--response-azimuths", responseAzimuths_, "Response table: azimuths")->capture_default_str();
  cmd_->add_option("--array-step-deg", arrayStep_deg_, "Response table: step of the arrays' angle [deg]")->capture_default_str();
  cmd_->add_option("--edge-on-step-deg", edgeOnStep_deg_, "Response table: the step where the arrays are edge-on to the cap [deg]")
      ->capture_default_str();
  common.addTo(*cmd_);
}

int ErpCommand::run(const std::string& commandLine) const {
  const CommonOptions& common = *common_;
  if ((sun_ ? 1 : 0) + (epsStep_deg_ ? 1 : 0) + (response_ ? 1 : 0) + (earth_ == "knocke" && !sun_ && !epsStep_deg_ && !response_ ? 1 : 0) != 1)
    throw InputError("erp", 0, "give --sun X,Y,Z (one geometry), --eps-step S -o TABLE (the EPS table) or --response -o TABLE (the response)");
  if ((epsStep_deg_ || response_) && output_.empty())
    throw InputError(response_ ? "--response" : "--eps-step", 0, response_ ? "the response table needs -o TABLE.csv" : "the EPS table needs -o TABLE.csv");
  if (!epsStep_deg_ && !response_ && !output_.empty())
    throw InputError("-o", 0, "-o goes with --eps-step or --response (one geometry prints its result)");
  if (response_ && (earth_ != "uniform" || albedo_ || exitance_Wpm2_ || date_ || subpoint_))
    throw InputError("--response", 0, "the response table holds no Earth model: ErpLookup takes one at each evaluation");
  if (!(*altitude_km_ > 0.0) || !std::isfinite(*altitude_km_)) throw InputError("--altitude-km", 0, "the altitude must be positive");
  if (common.diffuseRays > 0 || common.thermalRays > 0 || common.partials)
    throw InputError("erp", 0, "the Earth's light is traced on the pixels' specular paths: no --diffuse-rays, --thermal-rays or --partials");
  const bool knocke = earth_ == "knocke";
  if (knocke && (albedo_ || exitance_Wpm2_)) throw InputError("--earth", 0, "--albedo and --ir-exitance-Wpm2 are the uniform Earth's");
  if (!knocke && (date_ || subpoint_)) throw InputError("--earth", 0, "--date and --subpoint-latlon are the Knocke Earth's (--earth knocke)");
  if (knocke && (!date_ || !subpoint_)) throw InputError("--earth", 0, "the Knocke Earth needs --date and --subpoint-latlon");
  if (knocke && epsStep_deg_) throw InputError("--eps-step", 0, "the EPS table is of a uniform Earth (the Knocke Earth depends on where the spacecraft is)");

  ErpSetup setup;
  setup.altitude_m = *altitude_km_ * 1e3;
  setup.solar_Wpm2 = common.flux;
  ErpGeometry g;
  g.altitude_m = setup.altitude_m;
  g.solar_Wpm2 = common.flux;
  const auto givenSun = [&] {  // --sun, normalised
    const auto v = parseNumberList(*sun_, 3, "--sun");
    const Vec3 sun(v[0], v[1], v[2]);
    if (!(sun.norm() > 1e-12)) throw InputError("--sun", 0, "the Sun vector must not be zero");
    return Vec3(sun.normalized());
  };
  try {
    if (knocke) {
      const double days = unixDays(*date_);
      setup.date = *date_;
      setup.earth = EarthModel::knocke(knockeDays(days));
      const auto ll = parseNumberList(*subpoint_, 2, "--subpoint-latlon");
      const EarthPlace place = earthPlace(days, ll[0], ll[1]);
      g.sun_B = place.sun_B;
      g.north_B = place.north_B;
      if (sun_) {
        g.sun_B = givenSun();
        g.north_B = northForSun(place, g.sun_B);
      }
    } else {
      setup.earth = EarthModel::uniform(albedo_.value_or(0.3), exitance_Wpm2_.value_or(239.0));
      if (sun_) {
        g.sun_B = givenSun();
      }
    }
    (void)capQuadrature(g.altitude_m, kEarthRadius_m, g.sun_B, {rings_, azimuths_});  // the rule checked before the model is read
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    throw InputError(what.starts_with("date") ? "--date" : what.starts_with("the sub-point") ? "--subpoint-latlon" : "erp", 0, what);
  }
  const CapRule rule{rings_, azimuths_};
  TraceSettings settings = common.settings();
  const SrpModel model(common.loadForTracing(model_), common.threads);
  requireInfrared(model.spacecraft(), "the Earth's infrared is absorbed with the emissivity of the side it strikes");
  if (response_) {
    ProgressBar bar(common.quiet, "dirs/s", 1.0);
    ErpResponseTable t;
    try {
      t = buildErpResponse(model, settings, setup.altitude_m, {responseRings_, responseAzimuths_, arrayStep_deg_, edgeOnStep_deg_}, rule,
                           common.threads, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    } catch (const std::invalid_argument& e) {
      throw InputError("--response", 0, e.what());
    }
    bar.finish();
    t.metadata.commandLine = commandLine;
    writeFileAtomically(output_, [&](std::ostream& out) { writeErpResponseCsv(out, t); });
    if (!common.quiet)
      std::cerr << fmt::format("pixsrp: wrote the response ({} directions x {} array angles) to {}\n", t.grid.rings * t.grid.azimuths,
                               t.articulation_deg.size(), output_);
    return 0;
  }
  if (epsStep_deg_) {
    if (!(*epsStep_deg_ > 0.0) || std::abs(180.0 / *epsStep_deg_ - std::round(180.0 / *epsStep_deg_)) > 1e-9)
      throw InputError("--eps-step", 0, fmt::format("the EPS step must divide 180 deg, not {}", *epsStep_deg_));
    ProgressBar bar(common.quiet, "rows/s", 1.0);
    const auto rows = earthRadiationEpsTable(model, setup.altitude_m, *epsStep_deg_, setup.earth, settings, rule, common.threads,
                                             [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    bar.finish();
    TableMetadata metadata = metadataFor(model, settings);
    metadata.commandLine = commandLine;
    writeFileAtomically(output_, [&](std::ostream& out) { writeErpTableCsv(out, metadata, setup, *epsStep_deg_, rows); });
    if (!common.quiet) std::cerr << fmt::format("pixsrp: wrote {} rows to {}\n", rows.size(), output_);
    return 0;
  }
  const ErpResult r = computeEarthRadiation(model, g, setup.earth, settings, rule, common.threads);
  std::cout << (json_ ? erpReportJson(r, g, setup) : erpReportText(r, g, setup));
  return 0;
}

}  // namespace pixsrp::app
