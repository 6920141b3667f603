// pixsrp partials bench: what --partials costs a sweep. The same directions (every k-th of the
// 2.5 deg grid) are swept with and without partials, interleaved `rounds` times so that the
// machine's drifting speed falls on both alike; prints the fastest of each, their ratio, and the
// memory a row of partials takes beside a row of values. Prints figures; asserts nothing.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/units.h"

int main(int argc, char** argv) {
  using namespace pixsrp;
  const std::string modelPath = argc > 1 ? argv[1] : PIXSRP_MODELS "/gnss_boxwing.yaml";
  const double pitch_m = argc > 2 ? parseLength_m(argv[2]) : 5e-3;
  const std::size_t every = argc > 3 ? std::stoul(argv[3]) : 50;
  const int rounds = argc > 4 ? std::stoi(argv[4]) : 3;
  const bool uniform = argc > 5 && std::string(argv[5]) == "uniform";
  const SrpModel model(loadSpacecraft(modelPath));
  const std::vector<SweepDirection> grid = latLonGrid(2.5);
  std::vector<SweepDirection> sample;
  for (std::size_t i = 0; i < grid.size(); i += every)
    if (std::abs(grid[i].lat_deg) != 90.0) sample.push_back(grid[i]);
  double fastest[2] = {1e300, 1e300};
  std::size_t parameters = 0;
  for (int round = 0; round < rounds; ++round)
    for (const bool partials : {false, true}) {
      TraceSettings s;
      s.pitch_m = pitch_m;
      s.partials = partials;
      s.adaptive = !uniform;
      const auto t0 = std::chrono::steady_clock::now();
      const SrpTable t = runSweep(model, SweepKind::List, 0.0, sample, s);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fastest[partials] = std::min(fastest[partials], seconds);
      parameters = t.parameters.size();
    }
  fmt::print("model: {}  pitch: {} m  threads: {}  array: {}  directions: {} (every {}th of the 2.5 deg grid)\n", modelPath, pitch_m,
             omp_get_max_threads(), uniform ? "uniform" : "adaptive", sample.size(), every);
  fmt::print("fastest of {}: without partials {:.2f} s, with {:.2f} s ({} parameters): ratio {:.2f}\n", rounds, fastest[0], fastest[1],
             parameters, fastest[1] / fastest[0]);
  fmt::print("memory per row: values {} B, partials {} x {} B = {} B\n", sizeof(SweepRow), parameters, sizeof(RowValues),
             parameters * sizeof(RowValues));
  return 0;
}
