#pragma once
// The options every tracing sub-command shares (see docs/commands.md): pitch, bounces, diffuse and thermal rays, seed, flux,
// threads, quiet, uniform.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "pixsrp/error.h"
#include "pixsrp/geometry/model_check.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/units.h"

namespace pixsrp::app {

struct CommonOptions {
  std::string pitch = "5mm";
  int bounces = kDefaultBounces;
  int diffuseRays = 0;
  int thermalRays = 0;
  std::uint64_t seed = kDefaultSeed;
  double flux = kDefaultFlux_Wpm2;
  int threads = 0;
  bool quiet = false;
  bool uniform = false;
  bool strict = false;
  bool partials = false;

  void addTo(CLI::App& cmd) {
    cmd.add_option("--pitch", pitch, "Pixel spacing: 2mm, 0.5cm or metres")->capture_default_str();
    cmd.add_option("--bounces", bounces, "Specular bounces after the first hit")->capture_default_str()->check(CLI::NonNegativeNumber);
    cmd.add_option("--diffuse-rays", diffuseRays,
                   "Cosine-distributed rays sent from each diffuse reflection of a pixel's light path (0 = off)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--thermal-rays", thermalRays,
                   "Infrared rays sent from each side that re-emits heat at a hit of a pixel's light path (0 = its recoil only)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--seed", seed, "Seed of the diffuse and thermal rays")->capture_default_str();
    cmd.add_option("--flux", flux, "Solar irradiance E [W/m^2]")->capture_default_str();
    cmd.add_option("--threads", threads, "Threads (0 = every core)")->capture_default_str()->check(CLI::NonNegativeNumber);
    cmd.add_flag("--quiet", quiet, "No progress bar");
    cmd.add_flag("--uniform", uniform,
                 "Trace every pixel of the array (Ziebart's uniform array) instead of refining adaptively");
    cmd.add_flag("--strict", strict, "Refuse a model with any warning of pixsrp check's fast checks, not only errors");
    cmd.add_flag("--partials", partials,
                 "Also the exact derivatives with respect to every material's specular, diffuse (and emissivity, electrical "
                 "efficiency where a thermal model uses them): docs/partials.md");
  }

  /// The spacecraft file, read and passed through the fast model checks (refused with an
  /// InputError on an error, or on a warning with --strict).
  Spacecraft loadForTracing(const std::string& path) const {
    Spacecraft craft = loadSpacecraft(path);
    requireTraceable(craft, strict);
    if (thermalRays > 0 && craft.hasParts()) requireInfrared(craft);
    return craft;
  }

  /// How to run: the thread count (the rest the command sets).
  TraceExecution execution() const {
    TraceExecution e;
    e.threads = threads;
    return e;
  }

  TraceSettings settings() const {
    TraceSettings s;
    try {
      s.pitch_m = parseLength_m(pitch);
    } catch (const std::invalid_argument& e) {
      throw InputError("--pitch", 0, e.what());
    }
    if (!(flux > 0.0) || !std::isfinite(flux)) throw InputError("--flux", 0, "the irradiance must be a positive number");
    s.bounces = bounces;
    s.diffuseRays = diffuseRays;
    s.thermalRays = thermalRays;
    s.seed = seed;
    s.flux_Wpm2 = flux;
    s.adaptive = !uniform;
    s.partials = partials;
    if (partials && (diffuseRays > 0 || thermalRays > 0))
      throw InputError("--partials", 0,
                       "partials are not carried along diffuse or thermal rays (a Monte Carlo estimate's derivative would need "
                       "its random streams differentiated): use --partials with --diffuse-rays 0 and --thermal-rays 0");
    return s;
  }
};

}  // namespace pixsrp::app
