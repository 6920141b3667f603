#include "pixsrp/srp_model.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "accumulator.h"
#include "embree_scene.h"
#include "primary_packet.h"
#include "random.h"
#include "pixsrp/articulation.h"
#include "pixsrp/pixel_array.h"

namespace pixsrp {

using detail::Accumulator;
using detail::RayScene;
using detail::PixelRng;
using detail::SurfaceHit;

struct SrpModel::Impl {
  Impl(const Spacecraft& craft, int threads) : scene(craft, threads) {
    for (const auto& m : craft.materials) optics.push_back(m.optics);
  }
  RayScene scene;
  std::vector<Optics> optics;
};

namespace {

constexpr int kPacket = detail::kPacketSide;
constexpr int kTile = 32;   // 32 x 32 pixels = one unit of parallel work
constexpr std::size_t kTilesPerBatch = 512;

/// Traces one tile of the pixel array: primary packets, then each hit's chain of reflections.
class TileTracer {
 public:
  TileTracer(const RayScene& scene, const std::vector<Optics>& optics, const PixelArray& pa, const TraceSettings& settings)
      : scene_(scene), craft_(scene.craft()), optics_(optics), pa_(pa), settings_(settings),
        pixelPower_W_(settings.flux_Wpm2 * pa.pixelArea_m2()) {}

  void trace(int tileU, int tileV, Accumulator& acc) const {
    const int u0 = tileU * kTile, v0 = tileV * kTile;
    const int u1 = std::min(u0 + kTile, pa_.countU), v1 = std::min(v0 + kTile, pa_.countV);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int pv = v0; pv < v1; pv += kPacket)
      for (int pu = u0; pu < u1; pu += kPacket) tracePacket(pu, pv, u1, v1, context, acc);
  }

 private:
  /// What Embree reports of a hit: which surface, and the float ray parameter.
  struct EmbreeHit {
    unsigned instID, geomID, primID;
    float t;
  };

  void tracePacket(int pu, int pv, int u1, int v1, RTCIntersectContext& context, Accumulator& acc) const {
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    detail::fillPrimaryPacket(pa_, pu, pv, u1, v1, valid, rh);
    rtcIntersect16(valid, scene_.top(), &context, &rh);
    for (int lane = 0; lane < 16; ++lane) {
      if (!valid[lane]) continue;
      ++acc.rays;
      if (rh.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
      const int u = pu + lane % kPacket, v = pv + lane / kPacket;
      PixelRng rng(settings_.seed, static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>(pa_.countU) + static_cast<std::uint64_t>(u));
      followRay({rh.hit.instID[0][lane], rh.hit.geomID[lane], rh.hit.primID[lane], rh.ray.tfar[lane]}, pa_.center_m(u, v),
                pa_.dir, pixelPower_W_, rng, acc);
    }
  }

  /// What the force kernel did at one hit, for the caller to follow the reflected light.
  struct Struck {
    Vec3 launch_B;     // just off the surface on the lit side
    Vec3 normalLit_B;
    const Optics* optics;
    Interaction out;
  };

  /// Refines the hit in double, applies the force kernel of SPEC 1 and books force, torque, power.
  Struck strike(const EmbreeHit& hit, const Vec3& origin, const Vec3& dir, double power_W, int bounce, Accumulator& acc) const {
    const SurfaceHit h = scene_.refine(hit.instID, hit.geomID, hit.primID, hit.t, origin, dir);
    const Component& component = craft_.components[hit.geomID];
    const bool front = dir.dot(h.frontNormal_B) < 0.0;
    const Vec3 normalLit = front ? h.frontNormal_B : Vec3(-h.frontNormal_B);
    const Optics& optics = optics_[component.materialOf(hit.primID, front)];
    const Interaction out = interact(optics, normalLit, dir, power_W);
    const Vec3 torque = (h.point_B - craft_.centerOfMass_m).cross(out.force_N);
    acc.addHit(static_cast<int>(hit.geomID), bounce, out.force_N, torque, power_W, power_W * optics.absorbed());
    if (settings_.recordHits) acc.hits.push_back({h.point_B, normalLit, out.force_N, bounce, static_cast<int>(hit.geomID)});
    return {h.point_B + scene_.launchOffset_m() * normalLit, normalLit, &optics, out};
  }

  /// A pixel's own light path: its primary hit and the chain of specular reflections, up to the
  /// bounce limit. With diffuse rays on, each hit's diffuse light leaves as `diffuseRays`
  /// cosine-distributed rays (scatter).
  void followRay(EmbreeHit hit, Vec3 origin, Vec3 dir, double power_W, PixelRng& rng, Accumulator& acc) const {
    for (int bounce = 0;; ++bounce) {
      const Struck s = strike(hit, origin, dir, power_W, bounce, acc);
      const bool last = bounce >= settings_.bounces;
      const double diffuse_W = power_W * s.optics->diffuse();
      if (diffuse_W > 0.0) {
        if (last || settings_.diffuseRays == 0) acc.untraced_W += diffuse_W;
        else scatter(s.launch_B, s.normalLit_B, diffuse_W, bounce, rng, acc);
      }
      power_W = s.out.reflectedPower_W;
      if (power_W <= 0.0) return;
      if (last) {
        acc.untraced_W += power_W;  // its momentum is already counted as leaving
        return;
      }
      origin = s.launch_B;
      dir = s.out.reflectedDir.normalized();
      const auto next = cast(origin, dir, acc);
      if (!next) {
        acc.escaped_W += power_W;
        return;
      }
      hit = *next;
    }
  }

  /// The diffuse light of a hit on a pixel path as `diffuseRays` rays sharing its power. A
  /// scattered ray does not branch again: at each hit it goes on as one ray with all the
  /// reflected power nu W, specular with probability mu and diffuse otherwise. The cost stays
  /// linear in the ray count, the expected force and power are exact, and each ray's own power
  /// ledger closes exactly.
  void scatter(const Vec3& launch, const Vec3& normalLit, double diffuse_W, int fromBounce, PixelRng& rng, Accumulator& acc) const {
    const double share_W = diffuse_W / settings_.diffuseRays;
    for (int k = 0; k < settings_.diffuseRays; ++k) {
      Vec3 origin = launch;
      const double u1 = rng.uniform(), u2 = rng.uniform();
      Vec3 dir = detail::cosineDirection(normalLit, u1, u2);
      double power_W = share_W;
      for (int bounce = fromBounce + 1;; ++bounce) {
        const auto next = cast(origin, dir, acc);
        if (!next) {
          acc.escaped_W += power_W;
          break;
        }
        const Struck s = strike(*next, origin, dir, power_W, bounce, acc);
        power_W *= s.optics->reflectivity;
        if (power_W <= 0.0) break;
        if (bounce >= settings_.bounces) {
          acc.untraced_W += power_W;
          break;
        }
        origin = s.launch_B;
        if (rng.uniform() < s.optics->specularity) dir = s.out.reflectedDir.normalized();
        else {
          const double v1 = rng.uniform(), v2 = rng.uniform();
          dir = detail::cosineDirection(s.normalLit_B, v1, v2);
        }
      }
    }
  }

  /// One incoherent ray from a surface; nothing when it leaves the spacecraft.
  std::optional<EmbreeHit> cast(const Vec3& origin, const Vec3& dir, Accumulator& acc) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(origin.x()), rh.ray.org_y = static_cast<float>(origin.y());
    rh.ray.org_z = static_cast<float>(origin.z());
    rh.ray.dir_x = static_cast<float>(dir.x()), rh.ray.dir_y = static_cast<float>(dir.y());
    rh.ray.dir_z = static_cast<float>(dir.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = INFINITY;
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_.top(), &context, &rh);
    ++acc.rays;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return EmbreeHit{rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.ray.tfar};
  }

  const RayScene& scene_;
  const Spacecraft& craft_;
  const std::vector<Optics>& optics_;
  const PixelArray& pa_;
  const TraceSettings& settings_;
  double pixelPower_W_;
};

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
  const TileTracer tracer(scene, impl_->optics, pa, settings);

  const int tilesU = (pa.countU + kTile - 1) / kTile, tilesV = (pa.countV + kTile - 1) / kTile;
  const std::size_t tileCount = static_cast<std::size_t>(tilesU) * static_cast<std::size_t>(tilesV);
  const std::size_t nComponents = craft_.components.size();
  Accumulator total;
  total.reset(nComponents, settings.bounces);
  std::vector<Accumulator> partial(std::min(tileCount, kTilesPerBatch));
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();

  for (std::size_t first = 0; first < tileCount; first += kTilesPerBatch) {
    const std::size_t count = std::min(kTilesPerBatch, tileCount - first);
#pragma omp parallel num_threads(threads)
    {
      // Each thread sums a tile into its own accumulator and hands the result over once: the
      // per-hit updates never touch memory another thread is writing (no false sharing).
      Accumulator local;
#pragma omp for schedule(dynamic, 1)
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t tile = first + k;
        local.reset(nComponents, settings.bounces);
        tracer.trace(static_cast<int>(tile % tilesU), static_cast<int>(tile / tilesU), local);
        partial[k].takeFrom(local);
      }
    }
    for (std::size_t k = 0; k < count; ++k) total.add(partial[k]);  // fixed order: thread-count independent
    if (settings.progress) settings.progress(pa.size() * (first + count) / tileCount, pa.size());
  }

  SrpResult r;
  r.sun_B = sun_B;
  r.force_N = total.force_N;
  r.torque_Nm = total.torque_Nm;
  r.accel_mps2 = total.force_N / craft_.mass_kg;
  r.hitsPerBounce = total.hitsPerBounce;
  r.interceptedArea_m2 = static_cast<double>(total.hitsPerBounce[0]) * pa.pixelArea_m2();
  r.primaryRays = pa.size();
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
