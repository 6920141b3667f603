// A model of some two million triangles: a sphere tessellated into a mesh, loaded and
// traced; time and memory. Usage: pixsrp_bench_mesh [TRIANGLES] [PITCH]. Prints figures.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

#include "pixsrp/geometry/spacecraft.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/sun.h"
#include "pixsrp/units.h"

namespace {

/// Peak resident memory of this process [MiB] (VmHWM of /proc/self/status).
double peakMiB() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(4096, '\n');
  }
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pixsrp;
  using Clock = std::chrono::steady_clock;
  const double triangles = argc > 1 ? std::stod(argv[1]) : 2e6;
  const double pitch_m = argc > 2 ? parseLength_m(argv[2]) : 1e-3;
  const int segments = static_cast<int>(std::lround(std::sqrt(triangles)));  // a sphere's tessellation: about segments^2 triangles

  auto t0 = Clock::now();
  Spacecraft craft;
  craft.name = "large mesh";
  craft.mass_kg = 1000.0;
  craft.materials.push_back({"paint", Optics{0.5, 0.4}, {}, 0});
  Component c;
  c.name = "mesh_sphere";
  c.kind = "mesh";
  c.shape = tessellate(Shape(Sphere{Vec3::Zero(), 1.0, Facing::Outward}), segments);
  c.frontMaterial = c.backMaterial = 0;
  const std::size_t count = std::get<TriangleMesh>(c.shape).size();
  craft.components.push_back(std::move(c));
  const double tMesh = std::chrono::duration<double>(Clock::now() - t0).count();
  const double memMesh = peakMiB();
  t0 = Clock::now();
  const SrpModel model(std::move(craft));
  const double tBuild = std::chrono::duration<double>(Clock::now() - t0).count();
  const double memBuilt = peakMiB();
  fmt::print("mesh: {} triangles ({} segments), made in {:.2f} s; peak memory {:.0f} MiB\n", count, segments, tMesh, memMesh);
  fmt::print("model ready (Embree scene, outline) in {:.2f} s; peak memory {:.0f} MiB\n", tBuild, memBuilt);
  for (bool adaptive : {false, true}) {
    double seconds = 0, rays = 0;
    Vec3 force = Vec3::Zero();
    const Vec3 suns[] = {sunFromLatLon(20.0, 30.0), sunFromLatLon(-50.0, 100.0), sunFromLatLon(75.0, -140.0)};
    for (const Vec3& sun : suns) {
      TraceSettings s;
      s.pitch_m = pitch_m;
      s.adaptive = adaptive;
      const SrpResult r = model.compute(sun, s);
      seconds += r.seconds, rays += static_cast<double>(r.rays), force = r.force_N;
    }
    fmt::print("{:>8} at {} m, 3 bounces: {:.2f} s and {:.2e} rays per direction; last force {:.6e} N; peak memory {:.0f} MiB\n",
               adaptive ? "adaptive" : "uniform", pitch_m, seconds / 3, rays / 3, force.norm(), peakMiB());
  }
  return 0;
}
