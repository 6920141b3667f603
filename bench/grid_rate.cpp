// pixsrp grid bench: directions per second of a lat/lon sweep of bundled models at a pitch, on
// every k-th direction of the 2.5 deg grid, and the time the whole grid would take at that rate;
// then, as a yardstick, the time brute-force primary rays of a plain Embree loop (plain_loop.h:
// the model's geometry posed flat, no robust mode, no kernel) over each direction's whole bounding
// rectangle take for the same directions. Prints figures; asserts nothing.
// Usage: pixsrp_bench_grid [MODEL.yaml ...] [PITCH] [EVERY]   (default: box-wing, probe, CAD-like orbiter)
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "plain_loop.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sun.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/units.h"

namespace {

using namespace pixsrp;

void benchGrid(const std::string& modelPath, double pitch_m, std::size_t every) {
  const Spacecraft craft = loadSpacecraft(modelPath);
  const SrpModel model{Spacecraft(craft)};
  const std::vector<SweepDirection> grid = latLonGrid(2.5);
  std::vector<SweepDirection> sample;
  for (std::size_t i = 0; i < grid.size(); i += every)
    if (std::abs(grid[i].lat_deg) != 90.0) sample.push_back(grid[i]);  // poles are traced once per grid anyway
  TraceSettings s;
  s.pitch_m = pitch_m;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = static_cast<double>(std::clock());
  const SrpTable t = runSweep(model, SweepKind::List, 0.0, sample, s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = (static_cast<double>(std::clock()) - cpu0) / CLOCKS_PER_SEC;
  const std::size_t traced = 145 * 71 + 2;  // a 2.5 deg grid traces each pole once
  const double scale = static_cast<double>(traced) / static_cast<double>(t.rows.size());
  fmt::print("\nmodel: {}  pitch: {} m  threads: {}  bounces: {}\n", modelPath, pitch_m, omp_get_max_threads(), s.bounces);
  fmt::print("directions traced: {} (every {}th of the 2.5 deg grid, poles left out)\n", t.rows.size(), every);
  fmt::print("seconds: {:.1f}  directions/s: {:.2f}  cores busy: {:.2f}\n", seconds, static_cast<double>(t.rows.size()) / seconds,
             cpu / seconds);
  fmt::print("2.5 deg grid ({} directions traced, 10585 rows) at this rate: {:.0f} s = {:.1f} min\n", traced, scale * seconds,
             scale * seconds / 60.0);
  // The yardstick: a plain loop's primary rays over the bounding rectangle, same directions.
  double plainSeconds = 0.0;
  std::uint64_t plainRays = 0;
  for (const SweepDirection& d : sample) {
    const bench::PlainScene plain(craft, sunFromLatLon(d.lat_deg, d.lon_deg), pitch_m);
    const auto p0 = std::chrono::steady_clock::now();
    plainRays += plain.primary(false, omp_get_max_threads()).rays;
    plainSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
  }
  fmt::print("plain loop, primary rays over the bounding rectangle, same directions: {:.1f} s ({:.0f} rays a direction); "
             "the grid takes {:.3f}x that (target < 1/8 = 0.125)\n",
             plainSeconds, static_cast<double>(plainRays) / static_cast<double>(sample.size()), seconds / plainSeconds);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> models;
  double pitch_m = 5e-3;
  std::size_t every = 1;
  int numbers = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.find(".yaml") != std::string::npos || a.find(".yml") != std::string::npos) models.push_back(a);
    else if (numbers++ == 0) pitch_m = parseLength_m(a);
    else every = std::stoul(a);
  }
  if (models.empty()) models = {PIXSRP_MODELS "/gnss_boxwing.yaml", PIXSRP_MODELS "/probe_curved.yaml", PIXSRP_MODELS "/cad_orbiter.yaml"};
  for (const auto& m : models) benchGrid(m, pitch_m, every);
  return 0;
}
