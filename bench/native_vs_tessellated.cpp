// pixsrp native-vs-tessellated bench: ray rates through the curved primitives in their
// native geometry and through the same shapes tessellated ever finer, until the tessellated force
// agrees with the native one within 1e-4 in every direction. Prints figures; asserts nothing.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/sun.h"
#include "pixsrp/units.h"

namespace {

using namespace pixsrp;
using Clock = std::chrono::steady_clock;

struct Run {
  std::vector<Vec3> force_N;
  double seconds = 0.0;
  std::uint64_t rays = 0, primaryRays = 0;
};

Run traceAll(const Spacecraft& craft, const std::vector<Vec3>& suns, double pitch_m) {
  const SrpModel model{Spacecraft(craft)};
  Run run;
  for (const Vec3& sun : suns) {
    TraceSettings s;
    s.pitch_m = pitch_m;
    const auto t0 = Clock::now();
    const SrpResult r = model.compute(sun, s);
    run.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    run.force_N.push_back(r.force_N);
    run.rays += r.rays;
    run.primaryRays += r.primaryRays;
  }
  return run;
}

Spacecraft tessellated(const Spacecraft& craft, int segments, std::size_t& triangles) {
  Spacecraft out = craft;
  triangles = 0;
  for (auto& c : out.components) {
    if (!std::holds_alternative<TriangleMesh>(c.shape)) {
      c.shape = tessellate(c.shape, segments);
      c.tessellation = segments;
    }
    triangles += primitiveCount(c.shape);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string modelPath = argc > 1 ? argv[1] : PIXSRP_MODELS "/probe_curved.yaml";
  const double pitch_m = argc > 2 ? parseLength_m(argv[2]) : 1e-3;
  const Spacecraft craft = loadSpacecraft(modelPath);
  const std::vector<Vec3> suns = {sunFromLatLon(60.0, 20.0), sunFromLatLon(5.0, -70.0), sunFromLatLon(-40.0, 150.0)};
  fmt::print("model: {}  pitch: {} m  threads: {}  directions: {}  bounces: 3\n", modelPath, pitch_m, omp_get_max_threads(),
             suns.size());

  const Run native = traceAll(craft, suns, pitch_m);
  const double n = static_cast<double>(suns.size());
  fmt::print("{:>10} {:>10} {:>12} {:>14} {:>16} {:>14}\n", "segments", "triangles", "max rel err", "Mrays/s (all)",
             "M primary/s", "s/direction");
  fmt::print("{:>10} {:>10} {:>12} {:>14.2f} {:>16.2f} {:>14.3f}\n", "native", 0, "-", static_cast<double>(native.rays) / native.seconds * 1e-6,
             static_cast<double>(native.primaryRays) / native.seconds * 1e-6, native.seconds / n);
  for (int segments = 32; segments <= 2048; segments *= 2) {
    std::size_t triangles = 0;
    const Run tess = traceAll(tessellated(craft, segments, triangles), suns, pitch_m);
    double worst = 0.0;
    for (std::size_t i = 0; i < suns.size(); ++i)
      worst = std::max(worst, (tess.force_N[i] - native.force_N[i]).norm() / native.force_N[i].norm());
    fmt::print("{:>10} {:>10} {:>12.2e} {:>14.2f} {:>16.2f} {:>14.3f}\n", segments, triangles, worst, static_cast<double>(tess.rays) / tess.seconds * 1e-6,
               static_cast<double>(tess.primaryRays) / tess.seconds * 1e-6, tess.seconds / n);
    if (worst < 1e-4) {
      fmt::print("first tessellation within 1e-4 of native: {} segments; native is {:.2f}x its speed per direction\n", segments,
                 tess.seconds / native.seconds);
      break;
    }
  }
  return 0;
}
