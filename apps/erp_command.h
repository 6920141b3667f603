#pragma once
// `pixsrp erp` (see docs/commands.md, docs/earth-radiation.md): Earth radiation pressure on a
// nadir-pointing spacecraft, one geometry or the yaw-steered EPS table. Options in, library
// calls, results out.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "common_options.h"

namespace pixsrp::app {

class ErpCommand {
 public:
  void addTo(CLI::App& app, CommonOptions& common);
  bool parsed() const { return cmd_ && cmd_->parsed(); }
  int run(const std::string& commandLine) const;

 private:
  CommonOptions* common_ = nullptr;
  CLI::App* cmd_ = nullptr;
  std::string model_, earth_ = "uniform", output_;
  std::optional<double> altitude_km_, epsStep_deg_, albedo_, exitance_Wpm2_;
  std::optional<std::string> sun_, date_, subpoint_;
  int rings_ = 7, azimuths_ = 8;
  bool json_ = false, response_ = false;
  int responseRings_ = 15, responseAzimuths_ = 48;
  double arrayStep_deg_ = 10.0, edgeOnStep_deg_ = 2.0;
};

}  // namespace pixsrp::app
