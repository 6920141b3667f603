#include "pixsrp/trace/srp_model.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "trace/accumulator.h"
#include "trace/block_tracer.h"
#include "trace/curved_leave.h"
#include "trace/embree_scene.h"
#include "trace/emitted_parts.h"
#include "trace/footprint.h"
#include "trace/mirror_escape.h"
#include "trace/smooth_leave.h"
#include "trace/outline.h"
#include "trace/path_tracer.h"
#include "trace/reemission.h"
#include "pixsrp/geometry/articulation.h"
#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/trace/pixel_array.h"
#include "cluster/compute_each.h"

namespace pixsrp {

using detail::Accumulator;
using detail::BlockTracer;
using detail::Footprint;
using detail::PathTracer;
using detail::RayScene;

struct SrpModel::Impl {
  Impl(const Spacecraft& model, int buildThreads)
      : craft(model), threads(buildThreads), infrared(model.materials), surfaceEmitters(model), parameters(opticalParameters(model)),
        parameterIndex(parameters, model.materials.size(), model.components.size()) {
    for (const auto& m : craft.materials) optics.push_back(m.optics);
    for (const auto& c : craft.components) {
      outlines.push_back(detail::outlineOf(c, optics));
      // Edges the footprint may mark: a mesh's sharp creases and boundaries; a curved shape's
      // rims and creases, and a contour of some two loops of its tessellation; a smooth surface's
      // contour, some 4 sqrt(n) of its n smooth creases (a tessellated sphere's two loops).
      const auto& o = outlines.back();
      outlineEdges += static_cast<std::size_t>(std::count_if(o.edges.begin(), o.edges.end(), [](const auto& e) { return e.always; }));
      if (o.curved) outlineEdges += 4 * detail::kOutlineSegments;
      const auto smooth = std::count_if(o.edges.begin(), o.edges.end(), [](const auto& e) { return e.smooth; });
      outlineEdges += static_cast<std::size_t>(4.0 * std::sqrt(static_cast<double>(smooth)));
    }
    fixedBalls = detail::SmoothLeaveProof::fixedBalls(outlines, craft.components);
    all.push_back(std::make_unique<RayScene>(craft, threads, &outlines));
    idle.push_back(all.back().get());
    curvedPatches = detail::CurvedLeaveProof::patchesFor(*all.back());
  }

  /// A scene no other call is posing, for the length of one compute(): an idle one of the pool,
  /// or a new one (built outside the lock, then kept).
  class Lease {
   public:
    explicit Lease(Impl& impl) : impl_(impl) {
      {
        std::lock_guard<std::mutex> lock(impl_.mutex);
        if (!impl_.idle.empty()) {
          scene_ = impl_.idle.back();
          impl_.idle.pop_back();
          return;
        }
      }
      auto built = std::make_unique<RayScene>(impl_.craft, impl_.threads, &impl_.outlines);
      scene_ = built.get();
      std::lock_guard<std::mutex> lock(impl_.mutex);
      impl_.all.push_back(std::move(built));
    }
    ~Lease() {
      std::lock_guard<std::mutex> lock(impl_.mutex);
      impl_.idle.push_back(scene_);
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    RayScene& scene() const { return *scene_; }

   private:
    Impl& impl_;
    RayScene* scene_ = nullptr;
  };

  const Spacecraft& craft;
  int threads;
  mutable std::mutex mutex;
  std::vector<std::unique_ptr<RayScene>> all;  // every scene built
  std::vector<RayScene*> idle;                 // those no call is using
  std::vector<Optics> optics;
  detail::InfraredTables infrared;
  detail::SurfaceEmitters surfaceEmitters;
  std::vector<OpticalParameter> parameters;  // of the partials
  ParameterIndex parameterIndex;
  std::vector<detail::OutlineMesh> outlines;
  std::size_t outlineEdges = 0;
  /// The spheres of the components fixed to the body, the same for every direction, for the
  /// escape proofs of smooth triangles and curved shapes: found once here, not again for each.
  std::vector<std::optional<detail::SmoothLeaveProof::Balls>> fixedBalls;
  /// The patches of the curved shapes fixed to the body, for their escape proofs.
  detail::CurvedLeaveProof::Patches curvedPatches;

  /// With partials: the outlines with every flat facet taken as a mirror, for the first
  /// reflections of zero power that carry only a derivative (their escape test); their geometry
  /// is the outlines', so they pose to the same vertices. Made once, when first asked for.
  const std::vector<detail::OutlineMesh>& derivativeOutlines() {
    std::call_once(derivativeOnce, [this] {
      const std::vector<Optics> mirrors(craft.materials.size(), Optics{1.0, 1.0});
      for (std::size_t c = 0; c < craft.components.size(); ++c)
        derivativeOutlinesOf.push_back(detail::withMirrorsFor(outlines[c], craft.components[c], mirrors));
    });
    return derivativeOutlinesOf;
  }
  std::once_flag derivativeOnce;
  std::vector<detail::OutlineMesh> derivativeOutlinesOf;
};

namespace {

constexpr std::size_t kBlocksPerBatch = 4096;  // blocks of 64 x 64 pixels between progress reports

}  // namespace

void detail::validateTrace(const Vec3& sun_B, const Vec3& articulationSun_B, const TraceSettings& s) {
  if (!sun_B.allFinite() || std::abs(sun_B.norm() - 1.0) > 1e-9) throw std::invalid_argument("the Sun direction must be a unit vector");
  if (!articulationSun_B.allFinite() || std::abs(articulationSun_B.norm() - 1.0) > 1e-9)
    throw std::invalid_argument("the articulation Sun direction must be a unit vector");
  if (!(s.pitch_m > 0.0) || !std::isfinite(s.pitch_m)) throw std::invalid_argument("the pitch must be positive");
  if (s.bounces < 0) throw std::invalid_argument("the bounce count must not be negative");
  if (s.diffuseRays < 0) throw std::invalid_argument("the diffuse ray count must not be negative");
  if (s.thermalRays < 0) throw std::invalid_argument("the thermal ray count must not be negative");
  if (!(s.flux_Wpm2 > 0.0) || !std::isfinite(s.flux_Wpm2)) throw std::invalid_argument("the flux must be positive");
  if (s.infraredResponse && (s.diffuseRays > 0 || s.thermalRays > 0 || s.partials))
    throw std::invalid_argument(
        "the infrared response is traced on the pixels' own specular paths only: trace it with diffuse_rays 0, thermal_rays 0 and "
        "no partials");
  if (s.partials && (s.diffuseRays > 0 || s.thermalRays > 0))
    throw std::invalid_argument(
        "partials are not carried along diffuse or thermal rays (their Monte Carlo estimate would need its own random streams "
        "differentiated): trace with diffuse_rays 0 and thermal_rays 0 for partials");
}

SrpModel::SrpModel(Spacecraft craft, int threads) : craft_(std::move(craft)), impl_(std::make_unique<Impl>(craft_, threads)) {}

SrpModel::~SrpModel() = default;

std::size_t SrpModel::sceneCount() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->all.size();
}

SrpResult SrpModel::compute(const Vec3& sun_B, const TraceSettings& settings, const TraceExecution& execution) const {
  return compute(sun_B, sun_B, settings, execution);
}

std::vector<SrpResult> SrpModel::computeAll(const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
                                            int threadCount, const std::function<void(std::size_t, std::size_t)>& progress) const {
  const int threads = threadCount > 0 ? threadCount : omp_get_max_threads();
  std::vector<SrpResult> results(directions.size());
  std::size_t handedOut = 0, done = 0;
  bool cancelled = false;
  // Few directions: each is traced by every thread in turn. Many: each thread traces whole
  // directions on a scene of its own, and nothing runs serially between them. A direction's
  // result is the same either way (its blocks are summed in a fixed order).
  const bool whole = directions.size() >= 4 * static_cast<std::size_t>(threads) && threads > 1;
  TraceExecution execution;
  execution.threads = threads;
  detail::computeEach(
      *this, directions, settings, execution,
      [&]() -> std::optional<std::size_t> {
        if (handedOut == directions.size()) return std::nullopt;
        return handedOut++;
      },
      [&](std::size_t i, const SrpResult* r) {
        if (!r) {
          cancelled = true;
          return;
        }
        results[i] = *r;
        if (progress) progress(++done, directions.size());
      },
      whole);
  if (cancelled) throw TraceCancelled();
  return results;
}

SrpResult SrpModel::compute(const Vec3& sun_B, const Vec3& articulationSun_B, const TraceSettings& settings,
                            const TraceExecution& execution) const {
  detail::validateTrace(sun_B, articulationSun_B, settings);
  if (settings.thermalRays > 0 && craft_.hasParts()) requireInfrared(craft_);
  if (settings.infraredResponse) requireInfrared(craft_, "infrared light is absorbed with the emissivity of the side it strikes");
  const auto start = std::chrono::steady_clock::now();
  const Impl::Lease lease(*impl_);
  RayScene& scene = lease.scene();
  const std::vector<Rigid3> bodyFromGroup = poseFor(craft_, articulationSun_B);
  scene.setPose(bodyFromGroup);
  const PixelArray pa = makePixelArray(scene.posedBounds(), sun_B, settings.pitch_m);
  // Refinement traces sample paths, which neither scatter diffuse rays nor make a uniform cloud.
  // A mesh with more outline edges than one per 32 pixels (a dense mesh, whose every edge is a
  // crease) is refined nearly everywhere, and the edge mask costs more than sampling saves.
  const bool adaptive = settings.adaptive && settings.diffuseRays == 0 && settings.thermalRays == 0 && !execution.recordHits &&
                        32.0 * static_cast<double>(impl_->outlineEdges) < static_cast<double>(pa.size());
  const auto posed = detail::posedVertices(impl_->outlines, scene.bodyFromComponent());
  const Footprint footprint(impl_->outlines, scene.bodyFromComponent(), posed, pa, adaptive);
  const auto escapes = detail::firstReflectionsEscape(impl_->outlines, scene.bodyFromComponent(), posed, sun_B, scene.launchOffset_m());
  // (Without a bounce no reflection is followed, and neither the tracer nor refinement asks
  // whether one leaves: the smooth triangles' proofs, most of this set-up, are not made.)
  const detail::SmoothLeaveProof smoothLeave(impl_->outlines, scene.bodyFromComponent(), posed, sun_B, settings.bounces > 0, true,
                                             &impl_->fixedBalls);
  const detail::SmoothSurfaces smooth{impl_->outlines, posed, smoothLeave};
  const detail::CurvedLeaveProof curvedLeave(scene, impl_->outlines, posed, impl_->fixedBalls, impl_->curvedPatches, sun_B, settings.bounces > 0);
  std::optional<detail::DerivativeEscapes> derivativeEscapes;
  if (settings.partials) {
    const auto& outlines = impl_->derivativeOutlines();
    derivativeEscapes = detail::DerivativeEscapes{
        &outlines, detail::firstReflectionsEscape(outlines, scene.bodyFromComponent(), posed, sun_B, scene.launchOffset_m())};
  }
  const PathTracer tracer(scene, impl_->optics, impl_->infrared, impl_->outlines, escapes, smoothLeave, pa, settings, execution.recordHits, execution.tallyFacets,
                          settings.partials ? &impl_->parameterIndex : nullptr, derivativeEscapes ? &*derivativeEscapes : nullptr, &curvedLeave);
  const std::size_t nParameters = settings.partials ? impl_->parameters.size() : 0;
  const double torqueScale_m = scene.posedBounds().diagonal().norm();

  const std::size_t blockCount = footprint.blockCount();
  const std::size_t nComponents = craft_.components.size();
  Accumulator total;
  total.reset(nComponents, settings.bounces, nParameters);
  std::vector<Accumulator> partial(std::min(blockCount, kBlocksPerBatch));
  std::vector<char> used(partial.size());
  const int threads = execution.threads > 0 ? execution.threads : omp_get_max_threads();

  for (std::size_t first = 0; first < blockCount; first += kBlocksPerBatch) {
    const std::size_t count = std::min(kBlocksPerBatch, blockCount - first);
#pragma omp parallel num_threads(threads)
    {
      // Each thread sums a block into its own accumulator and hands the result over once: the
      // per-hit updates never touch memory another thread is writing (no false sharing).
      Accumulator local;
      BlockTracer blocks(tracer, footprint, torqueScale_m, adaptive ? &smooth : nullptr, execution.edgeSides);
#pragma omp for schedule(dynamic, 1)
      for (std::size_t k = 0; k < count; ++k) {
        if (execution.cancel && execution.cancel->load(std::memory_order_relaxed)) continue;
        const std::size_t block = first + k;
        const int bu = static_cast<int>(block % static_cast<std::size_t>(footprint.blocksU()));
        const int bv = static_cast<int>(block / static_cast<std::size_t>(footprint.blocksU()));
        used[k] = footprint.occupied(bu, bv);  // a block nothing projects onto is never cast
        if (!used[k]) continue;
        local.reset(nComponents, settings.bounces, nParameters);
        if (adaptive) blocks.traceAdaptive(bu, bv, local);
        else blocks.traceUniform(bu, bv, local);
        partial[k].takeFrom(local);
      }
    }
    if (execution.cancel && execution.cancel->load()) throw TraceCancelled();
    for (std::size_t k = 0; k < count; ++k)
      if (used[k]) total.add(partial[k]);  // fixed order: thread-count independent
    if (execution.progress) execution.progress(pa.size() * (first + count) / blockCount, pa.size());
  }

  // With thermal rays, the emission of whole surfaces (isothermal components, radiators, beams)
  // is traced too: its rays in chunks over the threads, summed in chunk order.
  const bool emissionTraced = PathTracer::tracesSurfaces(settings) && craft_.hasParts();
  if (emissionTraced) {
    const auto rays = impl_->surfaceEmitters.emissionRays(total, scene.bodyFromComponent(), bodyFromGroup, settings.thermalRays,
                                                          settings.pitch_m, settings.seed, scene.launchOffset_m());
    constexpr std::size_t kChunk = 4096;
    const std::size_t chunks = (rays.size() + kChunk - 1) / kChunk;
    std::vector<Accumulator> parts(chunks);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::size_t k = 0; k < chunks; ++k) {
      if (execution.cancel && execution.cancel->load(std::memory_order_relaxed)) continue;
      parts[k].reset(nComponents, settings.bounces, nParameters);
      tracer.traceEmission(rays.data() + k * kChunk, std::min(kChunk, rays.size() - k * kChunk), parts[k]);
    }
    if (execution.cancel && execution.cancel->load()) throw TraceCancelled();
    for (const Accumulator& a : parts) total.add(a);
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
  r.samples = total.samples;
  r.adaptive = adaptive;
  r.rays = total.rays;
  for (std::size_t c = 0; c < nComponents; ++c) {
    const auto& a = total.components[c];
    r.components.push_back({craft_.components[c].name, a.force_N, a.torque_Nm, a.thermalForce_N, a.thermalTorque_Nm, a.hits, a.incident_W,
                            a.absorbed_W});
  }
  r.hits = std::move(total.hits);
  r.incidentPower_W = static_cast<double>(total.hitsPerBounce[0]) * settings.flux_Wpm2 * pa.pixelArea_m2();
  r.absorbedPower_W = total.absorbed_W;
  r.escapedPower_W = total.escaped_W;
  r.untracedPower_W = total.untraced_W;
  r.parts.reflection = {total.force_N, total.torque_Nm};
  if (settings.infraredResponse) {
    r.infrared = {total.infraredForce_N, total.infraredTorque_Nm};
    impl_->surfaceEmitters.addInfraredPooled(total, scene.bodyFromComponent(), r.infrared);
  }
  if (craft_.hasParts()) {
    // Thermal models and emitters add parts; without them the total is the reflection, bit for bit.
    r.thermal = craft_.hasThermal();
    r.emitters = !craft_.emitters.empty();
    for (const auto& c : total.components) {  // in component order: thread-count independent
      r.parts.thermal.force_N += c.thermalForce_N;
      r.parts.thermal.torque_Nm += c.thermalTorque_Nm;
      r.emittedPower_W += c.emitted_W;
    }
    impl_->surfaceEmitters.add(total, scene.bodyFromComponent(), bodyFromGroup, emissionTraced, r);
    for (std::size_t c = 0; c < nComponents; ++c) {
      auto& out = r.components[c];
      out.force_N += out.thermalForce_N + total.components[c].emitterForce_N;
      out.torque_Nm += out.thermalTorque_Nm + total.components[c].emitterTorque_Nm;
      r.parts.emitters.force_N += total.components[c].emitterForce_N;  // emitters' rays that strike it
      r.parts.emitters.torque_Nm += total.components[c].emitterTorque_Nm;
    }
    r.force_N = r.parts.reflection.force_N + r.parts.thermal.force_N + r.parts.emitters.force_N;
    r.torque_Nm = r.parts.reflection.torque_Nm + r.parts.thermal.torque_Nm + r.parts.emitters.torque_Nm;
    r.accel_mps2 = r.force_N / craft_.mass_kg;
  }
  if (settings.partials) {
    r.partials.resize(nParameters);
    for (std::size_t i = 0; i < nParameters; ++i) {
      const auto& s = total.partials[i];
      r.partials[i].parameter = impl_->parameters[i].name;
      r.partials[i].parts.reflection = {s.reflectionForce_N, s.reflectionTorque_Nm};
      r.partials[i].parts.thermal = {s.thermalForce_N, s.thermalTorque_Nm};
    }
    impl_->surfaceEmitters.addPartials(total, scene.bodyFromComponent(), impl_->parameterIndex, r.partials);
    for (ParameterPartials& p : r.partials) {  // emitters radiate what they are given: no optical parameter changes it
      p.force_N = p.parts.reflection.force_N + p.parts.thermal.force_N + p.parts.emitters.force_N;
      p.torque_Nm = p.parts.reflection.torque_Nm + p.parts.thermal.torque_Nm + p.parts.emitters.torque_Nm;
      p.accel_mps2 = p.force_N / craft_.mass_kg;
    }
  }
  r.pitch_m = settings.pitch_m;
  r.bounces = settings.bounces;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace pixsrp
