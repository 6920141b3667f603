// pixsrp grid bench: directions per second of a lat/lon sweep of a bundled model at a
// pitch, on every k-th direction of the 2.5 deg grid, and the time the whole grid would take at
// that rate. Prints figures; asserts nothing.
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <string>
#include <vector>

#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/units.h"

int main(int argc, char** argv) {
  using namespace pixsrp;
  const std::string modelPath = argc > 1 ? argv[1] : PIXSRP_MODELS "/gnss_boxwing.yaml";
  const double pitch_m = argc > 2 ? parseLength_m(argv[2]) : 5e-3;
  const std::size_t every = argc > 3 ? std::stoul(argv[3]) : 1;
  const SrpModel model(loadSpacecraft(modelPath));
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
  fmt::print("model: {}  pitch: {} m  threads: {}  bounces: {}\n", modelPath, pitch_m, omp_get_max_threads(), s.bounces);
  fmt::print("directions traced: {} (every {}th of the 2.5 deg grid, poles left out)\n", t.rows.size(), every);
  fmt::print("seconds: {:.1f}  directions/s: {:.2f}  cores busy: {:.2f}\n", seconds, static_cast<double>(t.rows.size()) / seconds,
             cpu / seconds);
  fmt::print("2.5 deg grid ({} directions traced, 10585 rows) at this rate: {:.0f} s = {:.1f} min\n", traced,
             static_cast<double>(traced) * seconds / static_cast<double>(t.rows.size()),
             static_cast<double>(traced) * seconds / static_cast<double>(t.rows.size()) / 60.0);
  return 0;
}
