#pragma once
// `pixsrp spin`, `drift` and `spinrate` (see docs/commands.md): spinning spacecraft after van der Ha & Lappas
// (2007) and Fedor (1963). Options in, library calls, results out.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "cluster.h"
#include "common_options.h"

namespace pixsrp::app {

class SpinCommands {
 public:
  /// Adds the three sub-commands to `app`; `common` and `run` hold the tracing and running
  /// options of `spin`.
  void addTo(CLI::App& app, CommonOptions& common, RunOptions& run);
  /// Runs whichever of them was parsed; nothing when none was. `spin` runs on every rank of a
  /// distributed run, `drift` and `spinrate` on rank 0 alone.
  std::optional<int> run(Cluster& cluster, const std::string& commandLine) const;

 private:
  int runSpin(Cluster& cluster, const std::string& commandLine) const;
  int runDrift(const std::string& commandLine) const;
  int runSpinRate(const std::string& commandLine) const;

  CommonOptions* common_ = nullptr;
  RunOptions* run_ = nullptr;
  CLI::App* spin_ = nullptr;
  CLI::App* drift_ = nullptr;
  CLI::App* spinrate_ = nullptr;

  std::string model_, axis_ = "0,0,1", output_;
  int phases_ = 72;
  double gammaStep_deg_ = 1.0;

  std::string table_;
  double inertia_kgm2_ = 0.0, spin_rpm_ = 0.0, days_ = 365.25, step_day_ = 0.05, outputStep_day_ = 1.0;
  std::optional<std::string> axisRaDec_, eclipticPole_;
  double startDay_ = 0.0, distance_au_ = 1.0;
  std::optional<double> sunAngle_deg_;
  std::optional<std::string> sunAngleFile_;
  double eccentricity_ = 0.01674, aphelionDay_ = 0.0;
  bool json_ = false, quiet_ = false;
};

}  // namespace pixsrp::app
