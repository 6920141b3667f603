#pragma once
// The plain-Embree yardstick of the benches (as ../shared/tools/embree-probe): the model's own
// geometry posed for one Sun direction in one flat scene (articulated meshes baked where they
// stand, no instance level), without Embree's robust mode, cast in coherent rtcIntersect16
// packets of 4 x 4 pixels with no force kernel; and incoherent packets of mirror reflections or
// of the tracer's own secondary rays (recordSecondaries).
#include <embree3/rtcore.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "trace/embree_scene.h"
#include "trace/footprint.h"
#include "trace/outline.h"
#include "trace/primary_cast.h"
#include "trace/primary_packet.h"
#include "trace/ray_log.h"
#include "pixsrp/geometry/articulation.h"
#include "pixsrp/trace/pixel_array.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/sun.h"

namespace pixsrp::bench {

/// The benches' Sun directions: EPS 0 to 180 deg every 30 deg, and lat 35, lon 60 deg (where the
/// box-wing's arrays reflect onto its bus).
inline std::vector<Vec3> benchDirections() {
  std::vector<Vec3> suns;
  for (double eps = 0.0; eps <= 180.0; eps += 30.0) suns.push_back(sunFromEps(eps));
  suns.push_back(sunFromLatLon(35.0, 60.0));
  return suns;
}

/// `craft` with every articulated group turned to its pose for `sun_B` and fixed to the body.
inline Spacecraft posedFlat(const Spacecraft& craft, const Vec3& sun_B) {
  const std::vector<Rigid3> pose = poseFor(craft, sun_B);
  Spacecraft flat = craft;
  for (Component& c : flat.components) {
    if (c.articulation < 0) continue;
    auto* mesh = std::get_if<TriangleMesh>(&c.shape);
    if (!mesh) throw std::runtime_error("posedFlat: an articulated curved primitive (bake meshes only)");
    for (Vec3& v : mesh->vertices_m) v = pose[static_cast<std::size_t>(c.articulation)] * v;
    c.articulation = -1;
  }
  flat.articulations.clear();
  return flat;
}

/// Cast counts of castPrimary.
struct PrimaryCast {
  std::uint64_t rays = 0, hits = 0;
};

/// The pixel array's primary rays in coherent rtcIntersect16 packets of 4 x 4 pixels, block by
/// 64 x 64-pixel block over the threads: every block, or (`tight`) only those the footprint marks
/// occupied, as the tracer's uniform array casts them. `onHit(thread, rh, lane)` sees each hit.
/// With `asTracer`, the packets are filled and cast as the tracer does (primary_lanes.h: as two
/// 8-wide packets where the scene casts halves, primary_cast.h), else one lane after the other as
/// ../shared/tools/embree-probe does.
template <class OnHit>
PrimaryCast castPrimary(const detail::RayScene& scene, const PixelArray& pa, const detail::Footprint* tight, int threads, bool asTracer,
                        OnHit&& onHit) {
  constexpr int kBlock = detail::Footprint::kBlock;
  const int blocksU = (pa.countU + kBlock - 1) / kBlock, blocksV = (pa.countV + kBlock - 1) / kBlock;
  std::vector<PrimaryCast> perThread(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  {
    const int thread = omp_get_thread_num();
    PrimaryCast& mine = perThread[static_cast<std::size_t>(thread)];
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) int valid[16];
    detail::PrimaryHits hits;  // (rh: the packet's hits either way)
    RTCRayHit16& rh = hits.rh;
#pragma omp for schedule(dynamic, 1)
    for (int b = 0; b < blocksU * blocksV; ++b) {
      const int bu = b % blocksU, bv = b / blocksU;
      if (tight && !tight->occupied(bu, bv)) continue;
      const int u0 = bu * kBlock, v0 = bv * kBlock;
      const int u1 = std::min(u0 + kBlock, pa.countU), v1 = std::min(v0 + kBlock, pa.countV);
      for (int pv = v0; pv < v1; pv += 4)
        for (int pu = u0; pu < u1; pu += 4) {
          if (asTracer) {
            Vec3 origin[16];
            detail::fillAndCastPrimary(scene.castsHalves(), scene.top(), &context, pa, pu, pv, u1, v1, scene.sceneOrigin_B(), valid, hits, origin);
          } else {
            detail::fillPrimaryPacketLaneByLane(pa, pu, pv, u1, v1, scene.sceneOrigin_B(), valid, rh);
            rtcIntersect16(valid, scene.top(), &context, &rh);
          }
          for (int lane = 0; lane < 16; ++lane) {
            if (!valid[lane]) continue;
            ++mine.rays;
            if (rh.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
            ++mine.hits;
            onHit(thread, rh, lane);
          }
        }
    }
  }
  PrimaryCast all;
  for (const PrimaryCast& c : perThread) all.rays += c.rays, all.hits += c.hits;
  return all;
}

/// Casts `rays` (origin and direction in the frame `scene` traverses, 6 floats a ray) as
/// incoherent rtcIntersect16 packets of 16 over the threads; hits. `onRay(k, rh, lane)` sees ray
/// k's answer, in lane `lane` of `rh`.
template <class OnRay>
std::uint64_t castIncoherent(const detail::RayScene& scene, const std::vector<float>& rays, int threads, OnRay&& onRay) {
  const std::size_t n = rays.size() / 6;
  std::uint64_t hits = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : hits) num_threads(threads)
  for (std::size_t first = 0; first < n; first += 16) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    for (int lane = 0; lane < 16; ++lane) {
      const std::size_t k = first + static_cast<std::size_t>(lane);
      if (k >= n) {
        detail::disableLane(rh, lane);
        valid[lane] = 0;
        continue;
      }
      const float* r = &rays[6 * k];
      detail::setLane(rh, lane, Vec3(r[0], r[1], r[2]), Vec3(r[3], r[4], r[5]));
      valid[lane] = -1;
    }
    rtcIntersect16(valid, scene.top(), &context, &rh);
    for (int lane = 0; lane < 16; ++lane) {
      if (!valid[lane]) continue;
      hits += rh.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
      onRay(first + static_cast<std::size_t>(lane), rh, lane);
    }
  }
  return hits;
}

inline std::uint64_t castIncoherent(const detail::RayScene& scene, const std::vector<float>& rays, int threads) {
  return castIncoherent(scene, rays, threads, [](std::size_t, const RTCRayHit16&, int) {});
}

/// The secondary rays `model` casts for `sun` (uniform array, 3 bounces, one thread), recorded
/// as the tracer casts them (trace/ray_log.h): origin and direction in B, 6 numbers a ray.
inline std::vector<double> recordSecondaries(const SrpModel& model, const Vec3& sun, double pitch_m) {
  detail::SecondaryRayLog log;
  log.perThread.resize(1);
  TraceSettings s;
  s.pitch_m = pitch_m;
  s.bounces = 3;
  s.adaptive = false;
  TraceExecution one;
  one.threads = 1;
  detail::secondaryRayLog.store(&log);
  (void)model.compute(sun, s, one);
  detail::secondaryRayLog.store(nullptr);
  return std::move(log.perThread[0]);
}

/// Rays in B (6 numbers a ray) in the frame a scene centred on `sceneOrigin_B` traverses, as floats.
inline std::vector<float> inFrame(const std::vector<double>& r, const Vec3& sceneOrigin_B) {
  std::vector<float> rays;
  rays.reserve(r.size());
  for (std::size_t i = 0; i < r.size(); i += 6)
    rays.insert(rays.end(), {static_cast<float>(r[i] - sceneOrigin_B.x()), static_cast<float>(r[i + 1] - sceneOrigin_B.y()),
                             static_cast<float>(r[i + 2] - sceneOrigin_B.z()), static_cast<float>(r[i + 3]), static_cast<float>(r[i + 4]),
                             static_cast<float>(r[i + 5])});
  return rays;
}

/// A plain scene of the model for one Sun direction, and what the tracer's uniform array casts.
class PlainScene {
 public:
  /// The pixel array and its blocks are the tracer's (from the model's own posed scene).
  PlainScene(const Spacecraft& craft, const Vec3& sun_B, double pitch_m)
      : flat_(posedFlat(craft, sun_B)), scene_(flat_, 0, nullptr, false) {
    detail::RayScene tracers(craft, 0);
    tracers.setPose(poseFor(craft, sun_B));
    std::vector<Optics> optics;
    for (const auto& m : craft.materials) optics.push_back(m.optics);
    for (const auto& c : craft.components) outlines_.push_back(detail::outlineOf(c, optics));
    pa_ = makePixelArray(tracers.posedBounds(), sun_B, pitch_m);
    const auto posed = detail::posedVertices(outlines_, tracers.bodyFromComponent());
    footprint_ = std::make_unique<detail::Footprint>(outlines_, tracers.bodyFromComponent(), posed, pa_, false);
  }
  const PixelArray& pixelArray() const { return pa_; }
  /// The 64 x 64-pixel blocks the tracer's uniform array casts.
  const detail::Footprint& footprint() const { return *footprint_; }
  const detail::RayScene& scene() const { return scene_; }

  struct Cast {
    std::uint64_t rays = 0, hits = 0;
    std::vector<float> reflected;  // origin and direction of each mirror reflection (recentred frame), when asked
  };

  /// The pixels of the whole rectangle of the projected bounds (`tight` = false), or only of the
  /// 64 x 64 blocks the uniform array casts (`tight`: the same rays as the tracer's primary pass).
  Cast primary(bool tight, int threads, bool keepReflections = false) const {
    std::vector<std::vector<float>> reflected(static_cast<std::size_t>(threads));
    const PrimaryCast counts = castPrimary(scene_, pa_, tight ? footprint_.get() : nullptr, threads, false, [&](int thread, const RTCRayHit16& rh, int lane) {
      if (keepReflections) reflect(rh, lane, reflected[static_cast<std::size_t>(thread)]);
    });
    Cast all;
    all.rays = counts.rays, all.hits = counts.hits;
    for (const auto& r : reflected) all.reflected.insert(all.reflected.end(), r.begin(), r.end());
    return all;
  }

  /// Casts the given reflections as incoherent packets of 16; hits.
  std::uint64_t secondary(const std::vector<float>& rays, int threads) const { return castIncoherent(scene_, rays, threads); }

 private:
  /// The mirror reflection of a hit off a side that reflects specularly, from just off the
  /// surface (Embree's float hit and normal: a yardstick, not the tracer's reflection).
  void reflect(const RTCRayHit16& rh, int lane, std::vector<float>& out) const {
    const Component& c = flat_.components[rh.hit.geomID[lane]];
    const Vec3 d(rh.ray.dir_x[lane], rh.ray.dir_y[lane], rh.ray.dir_z[lane]);
    Vec3 n(rh.hit.Ng_x[lane], rh.hit.Ng_y[lane], rh.hit.Ng_z[lane]);
    if (std::holds_alternative<TriangleMesh>(c.shape) ? false : true) return;  // user geometry's Ng is a placeholder
    n.normalize();
    const bool front = d.dot(n) < 0.0;
    if (flat_.materials[static_cast<std::size_t>(c.materialOf(rh.hit.primID[lane], front))].optics.specular() <= 0.0) return;
    if (!front) n = -n;
    const Vec3 o = Vec3(rh.ray.org_x[lane], rh.ray.org_y[lane], rh.ray.org_z[lane]) + rh.ray.tfar[lane] * d + scene_.launchOffset_m() * n;
    const Vec3 r = d - 2.0 * d.dot(n) * n;
    out.insert(out.end(), {static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z()), static_cast<float>(r.x()),
                           static_cast<float>(r.y()), static_cast<float>(r.z())});
  }

  Spacecraft flat_;
  detail::RayScene scene_;
  std::vector<detail::OutlineMesh> outlines_;
  PixelArray pa_;
  std::unique_ptr<detail::Footprint> footprint_;
};

}  // namespace pixsrp::bench
