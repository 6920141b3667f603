#pragma once
// The light paths of the pixel array (internal): a primary ray from the array, the force kernel
// at each hit, and the chain of reflections it starts. Everything a path contributes goes to a
// sink: the sums themselves (Accumulator) or a recorded sample (PathRecorder).
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "accumulator.h"
#include "embree_scene.h"
#include "outline.h"
#include "primary_packet.h"
#include "random.h"
#include "sample_path.h"
#include "pixsrp/optics.h"
#include "pixsrp/pixel_array.h"
#include "pixsrp/srp_model.h"

namespace pixsrp::detail {

class PathTracer {
 public:
  /// `outlines[c]`: component c's flat facets and mirrors (OutlineMesh::facetOf, mirrorOf);
  /// `escapes[c][m]`: whether mirror m's first reflections of this direction's sunlight all leave
  /// (mirror_escape.h).
  PathTracer(const RayScene& scene, const std::vector<Optics>& optics, const std::vector<OutlineMesh>& outlines,
             const std::vector<std::vector<char>>& escapes, const PixelArray& pa, const TraceSettings& settings)
      : scene_(scene), craft_(scene.craft()), optics_(optics), outlines_(outlines), escapes_(escapes), pa_(pa),
        settings_(settings), pixelPower_W_(settings.flux_Wpm2 * pa.pixelArea_m2()) {}

  const PixelArray& pixelArray() const { return pa_; }

  /// The pixels (pu .. pu+3, pv .. pv+3) of the array as one coherent packet; pixels at or beyond
  /// (u1, v1) are not cast.
  template <class Sink>
  void tracePacket(int pu, int pv, int u1, int v1, Sink& sink) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    fillPrimaryPacket(pa_, pu, pv, u1, v1, valid, rh);
    rtcIntersect16(valid, scene_.top(), &context, &rh);
    for (int lane = 0; lane < 16; ++lane) {
      if (!valid[lane]) continue;
      sink.ray(true);
      if (rh.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
      const int u = pu + lane % kPacketSide, v = pv + lane / kPacketSide;
      PixelRng rng(settings_.seed, static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>(pa_.countU) + static_cast<std::uint64_t>(u));
      followRay({rh.hit.instID[0][lane], rh.hit.geomID[lane], rh.hit.primID[lane], rh.ray.tfar[lane]}, pa_.center_m(u, v), pa_.dir,
                pixelPower_W_, rng, sink);
    }
  }

  /// Primary rays from up to 16 points (x[k], y[k]) of the array (PixelArray::at_m), as one packet, each carrying one pixel's power; path
  /// k is recorded into paths[k], its steps appended to `pool` in lane order. Samples scatter no
  /// diffuse rays: refinement is used with diffuse rays off.
  void traceSamples(const double* x, const double* y, int n, std::vector<PathStep>& pool, SamplePath* paths) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    Vec3 origin[16];
    for (int lane = 0; lane < 16; ++lane) {
      const int k = std::min(lane, n - 1);
      origin[lane] = pa_.at_m(x[k], y[k]);
      valid[lane] = lane < n ? -1 : 0;
    }
    fillParallelPacket(pa_, origin, rh);
    rtcIntersect16(valid, scene_.top(), &context, &rh);
    PixelRng rng(settings_.seed, 0);  // unused: no diffuse rays
    for (int lane = 0; lane < n; ++lane) {
      PathRecorder recorder(pool, paths[lane]);
      recorder.ray(true);
      if (rh.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
      followRay({rh.hit.instID[0][lane], rh.hit.geomID[lane], rh.hit.primID[lane], rh.ray.tfar[lane]}, origin[lane], pa_.dir,
                pixelPower_W_, rng, recorder);
    }
  }

 private:
  /// What Embree reports of a hit: which surface, and the float ray parameter.
  struct EmbreeHit {
    unsigned instID, geomID, primID;
    float t;
  };

  /// What the force kernel did at one hit, for the caller to follow the reflected light.
  struct Struck {
    Vec3 launch_B;     // just off the surface on the lit side
    Vec3 normalLit_B;
    const Optics* optics;
    Interaction out;
  };

  /// Refines the hit in double, applies the force kernel of SPEC 1 and books force, torque, power.
  template <class Sink>
  Struck strike(const EmbreeHit& hit, const Vec3& origin, const Vec3& dir, double power_W, int bounce, Sink& sink) const {
    const SurfaceHit h = scene_.refine(hit.instID, hit.geomID, hit.primID, hit.t, origin, dir);
    const Component& component = craft_.components[hit.geomID];
    const bool front = dir.dot(h.frontNormal_B) < 0.0;
    const Vec3 normalLit = front ? h.frontNormal_B : Vec3(-h.frontNormal_B);
    const Optics& optics = optics_[component.materialOf(hit.primID, front)];
    const Interaction out = interact(optics, normalLit, dir, power_W);
    const Vec3 torque = (h.point_B - craft_.centerOfMass_m).cross(out.force_N);
    const auto& facets = outlines_[hit.geomID].facetOf;
    const bool curved = facets.empty();
    sink.hit(hit.instID, hit.geomID, curved ? hit.primID : facets[hit.primID], front, curved, bounce, out.force_N, torque, power_W,
             power_W * optics.absorbed());
    if constexpr (Sink::kRecordsHits)
      if (settings_.recordHits) sink.hits.push_back({h.point_B, normalLit, out.force_N, bounce, static_cast<int>(hit.geomID)});
    return {h.point_B + scene_.launchOffset_m() * normalLit, normalLit, &optics, out};
  }

  /// A pixel's own light path: its primary hit and the chain of specular reflections, up to the
  /// bounce limit. With diffuse rays on, each hit's diffuse light leaves as `diffuseRays`
  /// cosine-distributed rays (scatter).
  template <class Sink>
  void followRay(EmbreeHit hit, Vec3 origin, Vec3 dir, double power_W, PixelRng& rng, Sink& acc) const {
    for (int bounce = 0;; ++bounce) {
      const Struck s = strike(hit, origin, dir, power_W, bounce, acc);
      const bool last = bounce >= settings_.bounces;
      const double diffuse_W = power_W * s.optics->diffuse();
      if (diffuse_W > 0.0) {
        if (last || settings_.diffuseRays == 0) acc.untraced(diffuse_W);
        else scatter(s.launch_B, s.normalLit_B, diffuse_W, bounce, rng, acc);
      }
      power_W = s.out.reflectedPower_W;
      if (power_W <= 0.0) return;
      if (last) {
        acc.untraced(power_W);  // its momentum is already counted as leaving
        return;
      }
      if (bounce == 0 && firstReflectionEscapes(hit)) {
        acc.escaped(power_W);
        return;
      }
      origin = s.launch_B;
      dir = s.out.reflectedDir.normalized();
      const auto next = cast(origin, dir, acc);
      if (!next) {
        acc.escaped(power_W);
        return;
      }
      hit = *next;
    }
  }

  bool firstReflectionEscapes(const EmbreeHit& hit) const {
    const auto& mirrors = outlines_[hit.geomID].mirrorOf;
    if (mirrors.empty()) return false;
    const std::int32_t m = mirrors[hit.primID];
    return m >= 0 && escapes_[hit.geomID][static_cast<std::size_t>(m)] != 0;
  }

  /// The diffuse light of a hit on a pixel path as `diffuseRays` rays sharing its power. A
  /// scattered ray does not branch again: at each hit it goes on as one ray with all the
  /// reflected power nu W, specular with probability mu and diffuse otherwise. The cost stays
  /// linear in the ray count, the expected force and power are exact, and each ray's own power
  /// ledger closes exactly.
  template <class Sink>
  void scatter(const Vec3& launch, const Vec3& normalLit, double diffuse_W, int fromBounce, PixelRng& rng, Sink& acc) const {
    const double share_W = diffuse_W / settings_.diffuseRays;
    for (int k = 0; k < settings_.diffuseRays; ++k) {
      Vec3 origin = launch;
      const double u1 = rng.uniform(), u2 = rng.uniform();
      Vec3 dir = detail::cosineDirection(normalLit, u1, u2);
      double power_W = share_W;
      for (int bounce = fromBounce + 1;; ++bounce) {
        const auto next = cast(origin, dir, acc);
        if (!next) {
          acc.escaped(power_W);
          break;
        }
        const Struck s = strike(*next, origin, dir, power_W, bounce, acc);
        power_W *= s.optics->reflectivity;
        if (power_W <= 0.0) break;
        if (bounce >= settings_.bounces) {
          acc.untraced(power_W);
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
  template <class Sink>
  std::optional<EmbreeHit> cast(const Vec3& origin, const Vec3& dir, Sink& acc) const {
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
    acc.ray(false);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return EmbreeHit{rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.ray.tfar};
  }

  const RayScene& scene_;
  const Spacecraft& craft_;
  const std::vector<Optics>& optics_;
  const std::vector<OutlineMesh>& outlines_;
  const std::vector<std::vector<char>>& escapes_;
  const PixelArray& pa_;
  const TraceSettings& settings_;
  double pixelPower_W_;
};

}  // namespace pixsrp::detail
