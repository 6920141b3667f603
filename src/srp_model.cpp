#include "pixsrp/srp_model.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "accumulator.h"
#include "block_tracer.h"
#include "embree_scene.h"
#include "footprint.h"
#include "outline.h"
#include "path_tracer.h"
#include "pixsrp/articulation.h"
#include "pixsrp/pixel_array.h"

namespace pixsrp {

using detail::Accumulator;
using detail::BlockTracer;
using detail::Footprint;
using detail::PathTracer;
using detail::RayScene;

struct SrpModel::Impl {
  Impl(const Spacecraft& craft, int threads) : scene(craft, threads) {
    for (const auto& m : craft.materials) optics.push_back(m.optics);
    for (const auto& c : craft.components) {
      outlines.push_back(detail::outlineOf(c, optics));
      facets.push_back(outlines.back().facetOf);
    }
  }
  RayScene scene;
  std::vector<Optics> optics;
  std::vector<detail::OutlineMesh> outlines;
  std::vector<std::vector<std::uint32_t>> facets;
};

namespace {

constexpr std::size_t kBlocksPerBatch = 4096;  // blocks of 32 x 32 pixels between progress reports

void validate(const Vec3& sun_B, const TraceSettings& s) {
  if (!sun_B.allFinite() || std::abs(sun_B.norm() - 1.0) > 1e-9) throw std::invalid_argument("the Sun direction must be a unit vector");
  if (!(s.pitch_m > 0.0) || !std::isfinite(s.pitch_m)) throw std::invalid_argument("the pitch must be positive");
  if (s.bounces < 0) throw std::invalid_argument("the bounce count must not be negative");
  if (s.diffuseRays < 0) throw std::invalid_argument("the diffuse ray count must not be negative");
  if (!(s.flux_Wpm2 > 0.0) || !std::isfinite(s.flux_Wpm2)) throw std::invalid_argument("the flux must be positive");
}

}  // namespace

SrpModel::SrpModel(Spacecraft craft, int threads) : craft_(std::move(craft)), impl_(std::make_unique<Impl>(craft_, threads)) {}

SrpModel::~SrpModel() = default;

SrpResult SrpModel::compute(const Vec3& sun_B, const TraceSettings& settings) const {
  return compute(sun_B, sun_B, settings);
}

SrpResult SrpModel::compute(const Vec3& sun_B, const Vec3& articulationSun_B, const TraceSettings& settings) const {
  validate(sun_B, settings);
  const auto start = std::chrono::steady_clock::now();
  RayScene& scene = impl_->scene;
  scene.setPose(poseFor(craft_, articulationSun_B));
  const PixelArray pa = makePixelArray(scene.posedBounds(), sun_B, settings.pitch_m);
  // Refinement traces sample paths, which neither scatter diffuse rays nor make a uniform cloud.
  const bool adaptive = settings.adaptive && settings.diffuseRays == 0 && !settings.recordHits;
  const Footprint footprint(impl_->outlines, scene.bodyFromComponent(), pa, adaptive);
  const PathTracer tracer(scene, impl_->optics, impl_->facets, pa, settings);
  const double torqueScale_m = scene.posedBounds().diagonal().norm();

  const std::size_t blockCount = footprint.blockCount();
  const std::size_t nComponents = craft_.components.size();
  Accumulator total;
  total.reset(nComponents, settings.bounces);
  std::vector<Accumulator> partial(std::min(blockCount, kBlocksPerBatch));
  std::vector<char> used(partial.size());
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();

  for (std::size_t first = 0; first < blockCount; first += kBlocksPerBatch) {
    const std::size_t count = std::min(kBlocksPerBatch, blockCount - first);
#pragma omp parallel num_threads(threads)
    {
      // Each thread sums a block into its own accumulator and hands the result over once: the
      // per-hit updates never touch memory another thread is writing (no false sharing).
      Accumulator local;
      BlockTracer blocks(tracer, footprint, torqueScale_m);
#pragma omp for schedule(dynamic, 1)
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t block = first + k;
        const int bu = static_cast<int>(block % static_cast<std::size_t>(footprint.blocksU()));
        const int bv = static_cast<int>(block / static_cast<std::size_t>(footprint.blocksU()));
        used[k] = footprint.occupied(bu, bv);  // a block nothing projects onto is never cast
        if (!used[k]) continue;
        local.reset(nComponents, settings.bounces);
        if (adaptive) blocks.traceAdaptive(bu, bv, local);
        else blocks.traceUniform(bu, bv, local);
        partial[k].takeFrom(local);
      }
    }
    for (std::size_t k = 0; k < count; ++k)
      if (used[k]) total.add(partial[k]);  // fixed order: thread-count independent
    if (settings.progress) settings.progress(pa.size() * (first + count) / blockCount, pa.size());
  }

  SrpResult r;
  r.sun_B = sun_B;
  r.force_N = total.force_N;
  r.torque_Nm = total.torque_Nm;
  r.accel_mps2 = total.force_N / craft_.mass_kg;
  r.hitsPerBounce = total.hitsPerBounce;
  r.interceptedArea_m2 = static_cast<double>(total.hitsPerBounce[0]) * pa.pixelArea_m2();
  r.pixels = pa.size();
  r.primaryRays = total.primaryRays;
  r.adaptive = adaptive;
  r.rays = total.rays;
  for (std::size_t c = 0; c < nComponents; ++c)
    r.components.push_back({craft_.components[c].name, total.components[c].force_N, total.components[c].torque_Nm,
                            total.components[c].hits, total.components[c].incident_W, total.components[c].absorbed_W});
  r.hits = std::move(total.hits);
  r.incidentPower_W = static_cast<double>(total.hitsPerBounce[0]) * settings.flux_Wpm2 * pa.pixelArea_m2();
  r.absorbedPower_W = total.absorbed_W;
  r.escapedPower_W = total.escaped_W;
  r.untracedPower_W = total.untraced_W;
  r.pitch_m = settings.pitch_m;
  r.bounces = settings.bounces;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace pixsrp
