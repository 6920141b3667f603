// pixsrp bench: ray rates of the pixel-array tracer on a bundled model, against bare Embree on the
// same scene (same rays, coherent rtcIntersect16, no force kernel), so the kernel's cost is a ratio.
// Prints figures; asserts nothing.
#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "../src/embree_scene.h"
#include "../src/primary_packet.h"
#include "pixsrp/articulation.h"
#include "pixsrp/pixel_array.h"
#include "pixsrp/spacecraft_loader.h"
#include "pixsrp/srp_model.h"
#include "pixsrp/sun.h"
#include "pixsrp/units.h"

namespace {

using namespace pixsrp;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// The primary pass with nothing but Embree: the same pixel array, in the same 4 x 4 packets.
std::uint64_t bareEmbreeHits(const detail::RayScene& scene, const PixelArray& pa, int threads) {
  const int packetsU = (pa.countU + 3) / 4, packetsV = (pa.countV + 3) / 4;
  std::uint64_t hits = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : hits) num_threads(threads)
  for (int pv = 0; pv < packetsV; ++pv) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    for (int pu = 0; pu < packetsU; ++pu) {
      detail::fillPrimaryPacket(pa, 4 * pu, 4 * pv, pa.countU, pa.countV, valid, rh);
      rtcIntersect16(valid, scene.top(), &context, &rh);
      for (int lane = 0; lane < 16; ++lane) hits += valid[lane] && rh.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
    }
  }
  return hits;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string modelPath = argc > 1 ? argv[1] : PIXSRP_MODELS "/gnss_boxwing.yaml";
  const double pitch_m = argc > 2 ? parseLength_m(argv[2]) : 1e-3;
  const int threads = omp_get_max_threads();
  const Spacecraft craft = loadSpacecraft(modelPath);
  const SrpModel model{Spacecraft(craft)};
  detail::RayScene bare(craft, 0);

  std::vector<Vec3> suns;
  for (double eps = 0.0; eps <= 180.0; eps += 30.0) suns.push_back(sunFromEps(eps));
  suns.push_back(sunFromLatLon(35.0, 60.0));

  fmt::print("model: {}  pitch: {} m  threads: {}  directions: {}\n", modelPath, pitch_m, threads, suns.size());
  double tPrimary = 0, tFull = 0, tBare = 0;
  std::uint64_t primaryRays = 0, fullRays = 0, bareRays = 0, hitsKernel = 0, hitsBare = 0;
  for (const Vec3& sun : suns) {
    TraceSettings s;
    s.pitch_m = pitch_m;
    s.bounces = 0;
    auto t0 = Clock::now();
    const SrpResult r0 = model.compute(sun, s);
    tPrimary += seconds(t0);
    primaryRays += r0.primaryRays;
    hitsKernel += r0.hitsPerBounce[0];

    s.bounces = 3;
    t0 = Clock::now();
    const SrpResult r3 = model.compute(sun, s);
    tFull += seconds(t0);
    fullRays += r3.rays;

    bare.setPose(poseFor(craft, sun));
    const PixelArray pa = makePixelArray(bare.posedBounds(), sun, pitch_m);
    t0 = Clock::now();
    hitsBare += bareEmbreeHits(bare, pa, threads);
    tBare += seconds(t0);
    bareRays += pa.size();
  }
  const double n = static_cast<double>(suns.size());
  const double ratePrimary = static_cast<double>(primaryRays) / tPrimary, rateFull = static_cast<double>(fullRays) / tFull,
               rateBare = static_cast<double>(bareRays) / tBare;
  fmt::print("primary pass (force kernel, 0 bounces): {:8.2f} Mrays/s  ({:.3f} s per direction)\n", ratePrimary * 1e-6,
             tPrimary / n);
  fmt::print("full computation, 3 bounces:            {:8.2f} Mrays/s all rays, {:.2f} M primary rays/s  ({:.3f} s per direction)\n",
             rateFull * 1e-6, static_cast<double>(primaryRays) / tFull * 1e-6, tFull / n);
  fmt::print("bare Embree, same primary rays:         {:8.2f} Mrays/s  ({:.3f} s per direction)\n", rateBare * 1e-6,
             tBare / n);
  fmt::print("primary pass / bare Embree:             {:8.3f}  (target >= 0.7)\n", ratePrimary / rateBare);
  fmt::print("hits, kernel vs bare (must agree):      {} vs {}\n", hitsKernel, hitsBare);
  return hitsKernel == hitsBare ? 0 : 1;
}
