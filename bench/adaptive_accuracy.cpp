// Adaptive refinement against the uniform array: on N Sun directions (a Fibonacci
// lattice of the sphere), the force of the adaptive array at a target pitch and of the uniform array
// at that pitch, both against a uniform reference at a quarter of it; errors and rays cast, and
// how far the adaptive force is from the uniform one (refinement's own error, without the pixels'),
// component by component in the direction where it is largest.
// Prints figures; asserts nothing. Usage: pixsrp_bench_adaptive [MODEL] [PITCH] [DIRECTIONS] [TESSELLATE]
// TESSELLATE N > 0 turns every curved component into N-segment triangles first (smooth surfaces).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/units.h"

int main(int argc, char** argv) {
  using namespace pixsrp;
  const std::string path = argc > 1 ? argv[1] : PIXSRP_MODELS "/gnss_boxwing.yaml";
  const double pitch_m = argc > 2 ? parseLength_m(argv[2]) : 1e-3;
  const int n = argc > 3 ? std::stoi(argv[3]) : 50;
  const int segments = argc > 4 ? std::stoi(argv[4]) : 0;
  Spacecraft craft = loadSpacecraft(path);
  if (segments > 0)
    for (Component& c : craft.components)
      if (!std::holds_alternative<TriangleMesh>(c.shape)) c.shape = tessellate(c.shape, segments), c.tessellation = segments;
  const SrpModel model(std::move(craft));
  fmt::print("model: {}  tessellate: {}  target pitch: {} m  reference: uniform at {} m  directions: {}  bounces: 3\n", path,
             segments, pitch_m, pitch_m / 4, n);
  std::string worstParts;  // adaptive - uniform per component, in the direction where it is largest
  double sumAU = 0, maxAU = 0, sumU = 0, sumA = 0, maxU = 0, maxA = 0, raysU = 0, raysA = 0, raysRef = 0, tU = 0, tA = 0, tRef = 0;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
    const Vec3 sun(r * std::cos(phi), r * std::sin(phi), z);
    TraceSettings s;
    s.adaptive = false;
    s.pitch_m = pitch_m / 4;
    const SrpResult ref = model.compute(sun, s);
    s.pitch_m = pitch_m;
    const SrpResult uni = model.compute(sun, s);
    s.adaptive = true;
    const SrpResult ada = model.compute(sun, s);
    const double eU = (uni.force_N - ref.force_N).norm() / ref.force_N.norm(), eA = (ada.force_N - ref.force_N).norm() / ref.force_N.norm();
    const double eAU = (ada.force_N - uni.force_N).norm() / ref.force_N.norm();
    sumAU += eAU * eAU;
    if (eAU >= maxAU) {
      maxAU = eAU;
      worstParts = fmt::format("  in direction {}:", i);
      for (std::size_t c = 0; c < ada.components.size(); ++c)
        worstParts += fmt::format(" {} {:.2e}", ada.components[c].name,
                                  (ada.components[c].force_N - uni.components[c].force_N).norm() / ref.force_N.norm());
    }
    sumU += eU * eU, sumA += eA * eA, maxU = std::max(maxU, eU), maxA = std::max(maxA, eA);
    raysU += static_cast<double>(uni.rays), raysA += static_cast<double>(ada.rays), raysRef += static_cast<double>(ref.rays);
    tU += uni.seconds, tA += ada.seconds, tRef += ref.seconds;
    fmt::print("{:3d} sun ({:+.3f} {:+.3f} {:+.3f})  uniform err {:.2e}  adaptive err {:.2e}  rays {} / {}\n", i, sun.x(), sun.y(), sun.z(), eU, eA,
               uni.rays, ada.rays);
  }
  fmt::print("uniform  {}: RMS error {:.3e}, largest {:.3e}, {:.0f} rays and {:.3f} s per direction\n", pitch_m, std::sqrt(sumU / n), maxU,
             raysU / n, tU / n);
  fmt::print("adaptive {}: RMS error {:.3e}, largest {:.3e}, {:.0f} rays and {:.3f} s per direction\n", pitch_m, std::sqrt(sumA / n), maxA,
             raysA / n, tA / n);
  fmt::print("adaptive - uniform: RMS {:.3e}, largest {:.3e}\n{}\n", std::sqrt(sumAU / n), maxAU, worstParts);
  fmt::print("reference {}: {:.0f} rays and {:.2f} s per direction\n", pitch_m / 4, raysRef / n, tRef / n);
  fmt::print("adaptive casts {:.1f}x fewer rays than uniform, and is {:.1f}x faster\n", raysU / raysA, tU / tA);
  return 0;
}
