#pragma once
// The light paths of the pixel array (internal): a primary ray from the array, the force kernel
// at each hit, and the chain of reflections it starts. Everything a path contributes goes to a
// sink: the sums themselves (Accumulator) or a recorded sample (PathRecorder).
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "trace/accumulator.h"
#include "trace/embree_scene.h"
#include "trace/facet_tally.h"
#include "trace/outline.h"
#include "trace/path_partials.h"
#include "trace/primary_cast.h"
#include "trace/primary_packet.h"
#include "trace/random.h"
#include "trace/ray_log.h"
#include "trace/reemission.h"
#include "trace/sample_path.h"
#include "trace/curved_leave.h"
#include "trace/curved_strikes.h"
#include "trace/smooth_leave.h"
#include "trace/smooth_strikes.h"
#include "pixsrp/trace/optics.h"
#include "pixsrp/trace/pixel_array.h"
#include "pixsrp/trace/srp_model.h"

namespace pixsrp::detail {

/// With partials: which first reflections of each flat facet leave the spacecraft, every facet
/// taken as a mirror (mirror_escape.h). A reflection of zero power that only carries a derivative
/// is not cast where it would leave at once: it could book nothing.
struct DerivativeEscapes {
  const std::vector<OutlineMesh>* outlines;
  std::vector<std::vector<char>> escapes;  // [component][mirror of `outlines`]
};

class PathTracer {
 public:
  /// `outlines[c]`: component c's flat facets and mirrors (OutlineMesh::facetOf, mirrorOf);
  /// `escapes[c][m]`: whether mirror m's first reflections of this direction's sunlight all leave
  /// (mirror_escape.h); `smoothEscapes.leaves(c, t)`: the same for triangle t of a smooth surface
  /// (SmoothLeaveProof); `curvedEscapes.leaves(c, part, front)`: the same for a face of a part of
  /// a curved shape (CurvedLeaveProof; null: none proven); `partials`: the model's parameters
  /// when their partials are carried (TraceSettings::partials; path_partials.h), else null.
  PathTracer(const RayScene& scene, const std::vector<Optics>& optics, const InfraredTables& infrared,
             const std::vector<OutlineMesh>& outlines, const std::vector<std::vector<char>>& escapes,
             const SmoothLeaveProof& smoothEscapes, const PixelArray& pa,
             const TraceSettings& settings, bool recordHits, bool tallyFacets, const ParameterIndex* partials = nullptr,
             const DerivativeEscapes* derivativeEscapes = nullptr, const CurvedLeaveProof* curvedEscapes = nullptr)
      : scene_(scene), craft_(scene.craft()), optics_(optics), infrared_(infrared), outlines_(outlines), escapes_(escapes), smoothEscapes_(smoothEscapes), pa_(pa),
        settings_(settings), recordHits_(recordHits), tallyFacets_(tallyFacets), pixelPower_W_(settings.flux_Wpm2 * pa.pixelArea_m2()),
        infraredPixelPower_W_(settings.infraredResponse ? pixelPower_W_ : 0.0), partials_(partials),
        derivativeEscapes_(derivativeEscapes), curvedEscapes_(curvedEscapes),
        partialRoom_(static_cast<std::size_t>(settings.bounces) + 1) {
    for (const OutlineMesh& o : outlines) curvedOf_.push_back(o.facetOf.empty() ? 1 : 0);
    anyCurved_ = std::find(curvedOf_.begin(), curvedOf_.end(), 1) != curvedOf_.end();
    instanced_ = scene_.instances();
    settlesTies_ = scene_.settlesTies();
    for (int i = 0; i < 3; ++i) dirF_[i] = static_cast<float>(pa_.dir[i]);
    // The curved sides the tally takes (tallySideOf): those of components fixed to the body
    // without a thermal model; and their discs and rings, for the secondary rays (tallyDiscOf).
    sides_.resize(outlines.size());
    discs_.resize(outlines.size());
    for (std::size_t c = 0; c < outlines.size(); ++c) {
      const Component& component = craft_.components[c];
      if (!curvedOf_[c] || component.thermal.on() || component.articulation >= 0) continue;
      const auto& parts = scene_.parts(static_cast<unsigned>(c));
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const Optics& front = optics_[static_cast<std::size_t>(component.materialOf(static_cast<unsigned>(k), true))];
        const Optics& back = optics_[static_cast<std::size_t>(component.materialOf(static_cast<unsigned>(k), false))];
        const auto* side = std::get_if<AxialQuadric>(&parts[k].surface);
        sides_[c].push_back(side ? TalliedSide{side, parts[k].frontSign, front.specular(), front.diffuse(), back.specular(), back.diffuse()}
                                 : TalliedSide{});
        const auto* disc = std::get_if<Disc>(&parts[k].surface);
        discs_[c].push_back(disc ? TalliedDisc{disc, front.specular(), front.diffuse(), back.specular(), back.diffuse()} : TalliedDisc{});
      }
    }
  }

  const PixelArray& pixelArray() const { return pa_; }

  /// Whether emission from whole surfaces is traced as rays: thermal rays on and a bounce to
  /// book their hits at (they are secondaries).
  static bool tracesSurfaces(const TraceSettings& s) { return s.thermalRays > 0 && s.bounces > 0; }

  /// An infrared ray of emission from a whole surface (surface_sampler.h) or an emitter.
  struct EmissionRay {
    Vec3 launch_B;      // just off the emitting side
    Vec3 direction_B;   // the side's normal (cosine-distributed about it), or a beam's direction
    double power_W;
    std::uint64_t seed;
    bool beam;          // leaves along direction_B itself
    bool emitter;       // its momentum is the emitters' part (else thermal)
  };

  /// Traces emission rays to their ends, booking where they strike into `sink`: absorbed with the
  /// struck side's emissivity, reflected with its ir_specular and the rest diffusely. Their hits
  /// count from bounce 1, as secondaries.
  template <class Sink>
  void traceEmission(const EmissionRay* rays, std::size_t n, Sink& sink) const {
    Packet packet;
    packet.sources.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const EmissionRay& r = rays[i];
      packet.sources.push_back({r.launch_B, r.direction_B, r.power_W, 0, 0, r.seed, 1, true, r.beam, r.emitter});
    }
    follow(packet, [&](int) -> Sink& { return sink; });
  }

  /// Whether the pixels traced one by one (the uniform array, the adaptive array's 4 x 4 squares)
  /// may tally their primary hits on triangles (facet_tally.h): no diffuse or thermal rays,
  /// hit cloud or infrared response, which need each pixel's own hit. (Partials are tallied too,
  /// so that carrying them changes no bit of the force.)
  bool tallies() const {
    return tallyFacets_ && settings_.diffuseRays == 0 && settings_.thermalRays == 0 && !recordHits_ && !settings_.infraredResponse;
  }

  /// The pixels (pu .. pu+3, pv .. pv+3) of the array as one coherent packet; pixels at or beyond
  /// (u1, v1) are not cast. Their reflections, and any diffuse rays, follow as packets too. With
  /// `tally` (tallies() only), primary hits on triangles are tallied there instead of booked
  /// (bookTally books them).
  template <class Sink>
  void tracePacket(int pu, int pv, int u1, int v1, Sink& sink, FacetTally* tally = nullptr) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) int valid[16];
    PrimaryHits hits;
    RTCRayHit16& rh = hits.rh;
    Vec3 origin[16];
    fillAndCastPrimary(scene_.castsHalves(), scene_.top(), &context, pa_, pu, pv, u1, v1, scene_.sceneOrigin_B(), valid, hits, origin);
    PacketScan scan = scanPacket(rh, valid);
    if (scan.hitMask != 0 && settlesTies_) {
      // (lanes on one triangle share its Ng: one lane tells; an instance's Ng is in its own frame)
      const unsigned along = tieSuspects(rh, scan.oneSurface ? (facesAlong(hits, scan.first, dirF_) ? scan.hitMask : 0u) : lanesFacingAlong(hits, dirF_)) & scan.hitMask;
      if (along != 0) settlePrimaryTies(hits, valid, origin, along, scan);
    }
    if (scan.hitMask == 0) {  // all missed: counted, and nothing else (a missed primary ray books no power)
      for (int k = 0; k < scan.cast; ++k) sink.ray(true);
      return;
    }
    Packet packet;
    if (partials_) packet.dW.resize(16 * partialRoom_);
    SmoothPending pending;  // (tallied hits on smooth triangles, struck after the loop)
    bool tallied = false;  // (the whole packet at once)
    if constexpr (std::is_same_v<Sink, Accumulator>)
      if (tally && scan.oneSurface) tallied = tallyWholePacket(*tally, rh, scan, origin, pu, pv, sink, packet, pending);
    if (!tallied) traceLanes(pu, pv, rh, valid, origin, sink, packet, pending, tally);
    if (pending.count > 0) strikePending(*tally, pending, origin, packet);
    // Which lanes go on is read once all are set up (a tallied lane's reflection may be set up
    // after the loop, or by a full tally striking its pending lanes).
    if (packet.live != 0 || !packet.sources.empty()) follow(packet, [&](int) -> Sink& { return sink; });
  }

  /// Books every triangle of `tally` as its pixels' hits: a flat one by arrive() once, at the mean
  /// pixel, with their summed power, which books the kernel and what leaves untraced or escaping;
  /// a smooth one or a curved side by its summed force and torque and the same ledger (bookSummed). Reflections
  /// it would follow are not followed here: each pixel's was cast from its own hit (tallyHit).
  /// The tally is left empty.
  void bookTally(FacetTally& tally, Accumulator& acc) const {
    std::vector<ScatterSource> none;  // (no diffuse or thermal rays when tallying)
    for (const FacetTally::Entry& e : tally.entries()) {
      if (e.smooth || e.curvedSide) {
        bookSummed(e, acc);
        continue;
      }
      const double n = static_cast<double>(e.count);
      CountedSink sink{acc, e.count};
      const Vec3 mean = pa_.firstCenter_m + (static_cast<double>(e.sumU) / n * pa_.pitch_m) * pa_.u +
                        (static_cast<double>(e.sumV) / n * pa_.pitch_m) * pa_.v;
      Flight f = pixelFlight(mean, pa_.dir, n * pixelPower_W_, 0);
      const EmbreeHit hit{e.instID, e.geomID, e.primID, 0.0f};
      (void)arrive(f, hit, refineOne(hit, f), sink, none, nullptr);
    }
    tally.clear();
  }

  /// Primary rays from up to 16 points (x[k], y[k]) of the array (PixelArray::at_m), as one packet, each carrying one pixel's power; path
  /// k is recorded into paths[k], its steps appended to `pool` in lane order, its derivative
  /// terms (partials on) to `termPool`, by way of `laneTerms`, and its steps' infrared responses
  /// (TraceSettings::infraredResponse) to `infraredPool`. `slots` is the caller's scratch room
  /// for the paths while they are traced (grown once, never cleared). Samples scatter no diffuse
  /// rays: refinement is used with diffuse rays off.
  void traceSamples(const double* x, const double* y, int n, std::vector<PathStep>& pool, SamplePath* paths,
                    std::vector<PartialTerm>& termPool, std::array<std::vector<PartialTerm>, 16>& laneTerms,
                    std::vector<InfraredHit>& infraredPool, std::vector<PathStep>& slots) const {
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
    fillParallelPacket(pa_, origin, scene_.sceneOrigin_B(), rh);
    for (int lane = n; lane < 16; ++lane) disableLane(rh, lane);
    rtcIntersect16(valid, scene_.top(), &context, &rh);
    if (settlesTies_) settleTies(rh, (1u << n) - 1u, tieSuspects(rh, lanesFacingAlong<16>(rh.hit, dirF_)), [&](int lane) { return std::pair<const Vec3&, const Vec3&>(origin[lane], pa_.dir); });
    // Lane k records into its own run of bounces + 1 slots (a sample path has no more steps),
    // and the steps it took are appended to the pool in lane order afterwards. (The slots are
    // scratch: setting aside and zeroing runs of the pool itself was half of this function's time.)
    const std::size_t run = static_cast<std::size_t>(settings_.bounces) + 1;
    if (slots.size() < 16 * run) slots.resize(16 * run);
    std::array<PathRecorder, 16> recorders;
    for (int lane = 0; lane < n; ++lane) {
      laneTerms[static_cast<std::size_t>(lane)].clear();
      recorders[static_cast<std::size_t>(lane)] =
          PathRecorder(&slots[run * static_cast<std::size_t>(lane)], paths[lane], &laneTerms[static_cast<std::size_t>(lane)], &infraredPool);
    }
    Packet packet;
    if (partials_) packet.dW.resize(16 * partialRoom_);
    Refined refined;  // (the hits on curved shapes together, the rest as they are booked)
    refineCurved(rh, n, refined, [&](int lane) { return std::pair<const Vec3&, const Vec3&>(origin[lane], pa_.dir); }, [](int) { return false; });
    for (int lane = 0; lane < n; ++lane) {
      recorders[static_cast<std::size_t>(lane)].ray(true);
      if (rh.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
      Flight& f = packet.lanes[lane];
      f = {origin[lane], pa_.dir, pixelPower_W_, 0, false, false, false, static_cast<std::uint16_t>(lane), PixelRng(settings_.seed, 0)};
      f.powerIR_W = infraredPixelPower_W_;
      const EmbreeHit hit = hitOf(rh, lane);
      if (arrive(f, hit, refined.of(lane, *this, hit, f), recorders[static_cast<std::size_t>(lane)], packet.sources, laneDW(packet, lane)))
        packet.live |= 1u << lane;
    }
    follow(packet, [&](int k) -> PathRecorder& { return recorders[static_cast<std::size_t>(k)]; });
    for (int lane = 0; lane < n; ++lane) {
      SamplePath& p = paths[lane];
      p.first = static_cast<std::uint32_t>(pool.size());
      const auto from = slots.begin() + static_cast<std::ptrdiff_t>(run * static_cast<std::size_t>(lane));
      pool.insert(pool.end(), from, from + p.count);
      p.termFirst = static_cast<std::uint32_t>(termPool.size());
      termPool.insert(termPool.end(), laneTerms[static_cast<std::size_t>(lane)].begin(), laneTerms[static_cast<std::size_t>(lane)].end());
    }
  }

 private:
  /// What Embree reports of a hit: which surface, and the float ray parameter.
  struct EmbreeHit {
    unsigned instID, geomID, primID;
    float t;
  };

  /// Books a tallied triangle's step as `count` pixels' hits.
  struct CountedSink {
    Accumulator& acc;
    std::uint64_t count;
    static constexpr bool kRecordsHits = false;
    void hit(const PathStep& s) { acc.addHit(s, 1.0, count); }
    void infrared(const InfraredHit& h) { acc.addInfrared(h, 1.0); }  // (tallies() is off with the response: never called)
    void partial(const PartialTerm& t) { acc.partial(t); }  // a term of the summed power: already N pixels' worth
    void escaped(double w) { acc.escaped(w); }              // the summed power too
    void untraced(double w) { acc.untraced(w); }
  };

  /// What the force kernel did at one hit, for the caller to follow the reflected light.
  struct Struck {
    Vec3 launch_B;     // just off the surface on the lit side
    Vec3 normalLit_B;
    const Optics* optics;
    Interaction out;
    double reflectedIR_W;  // the infrared response's specular reflection (0 without it)
    Reemission heat;   // what the hit re-emits (sunlight only)
    int material;      // of the lit side
  };

  /// Applies to the hit, refined in double (`h`, RayScene::refine), the force kernel of
  /// docs/conventions.md (with the optics of the infrared for an infrared ray) and the component's
  /// thermal model, and books force, torque, power. Infrared that a side absorbs is not re-emitted again; its momentum is thermal.
  ///
  /// With partials on, `dW` (count `nDW`) is the derivative of power_W, and the hit's derivative
  /// terms are booked too. A hit of zero power (derivative only) books nothing else.
  template <class Sink>
  Struck strike(const EmbreeHit& hit, const SurfaceHit& h, const Vec3& dir, double power_W, double powerIR_W, int bounce, bool infrared,
                bool emitter, const PowerPartial* dW, std::uint32_t nDW, Sink& sink) const {
    const Component& component = craft_.components[hit.geomID];
    const bool front = dir.dot(h.frontNormal_B) < 0.0;
    const Vec3 normalLit = front ? h.frontNormal_B : Vec3(-h.frontNormal_B);
    const int material = component.materialOf(hit.primID, front);
    const Optics& optics = infrared ? infrared_.optics[material] : optics_[material];
    // The force kernel's normal: on a smooth surface of a mesh the interpolated one, wherever the
    // light arrives on its lit side and its mirror reflection leaves the triangle; the triangle's
    // own elsewhere (within a facet's angle of the contour).
    Vec3 kernelNormal = normalLit;
    if (h.smooth) {
      const Vec3 shading = front ? h.shadingNormal_B : Vec3(-h.shadingNormal_B);
      const double c = dir.dot(shading);
      if (c < 0.0 && (dir - 2.0 * c * shading).dot(normalLit) > 0.0) kernelNormal = shading;
    }
    const Interaction out = interact(optics, kernelNormal, dir, power_W);
    const Vec3 arm = h.point_B - craft_.centerOfMass_m;
    Interaction outIR{Vec3::Zero(), out.reflectedDir, 0.0};
    Vec3 forceIR_N = Vec3::Zero();
    double pooledIR_W = 0.0;
    if (powerIR_W != 0.0) {
      // The infrared response: the same ray, of infrared light, in the side's infrared optics;
      // the heat it leaves is re-emitted under the thermal model, none turned into electricity.
      const Optics& ir = infrared_.optics[static_cast<std::size_t>(material)];
      outIR = interact(ir, kernelNormal, dir, powerIR_W);
      forceIR_N = outIR.force_N;
      if (component.thermal.on()) {
        ThermalModel heatOnly = component.thermal;
        heatOnly.electricalEfficiency = 0.0;
        const double litShare = heatOnly.kind == ThermalModel::Kind::TwoSided ? infrared_.share(material, component.materialOf(hit.primID, !front)) : 1.0;
        const Reemission heat = reemission(heatOnly, powerIR_W, powerIR_W * ir.absorbed(), litShare);
        forceIR_N += heat.recoil_N(kernelNormal);
        pooledIR_W = heat.pooled_W;
      }
    }
    // Booked right after the hit's own step, so that a recorder knows which step it belongs to.
    const auto bookInfrared = [&]() {
      if (powerIR_W != 0.0) sink.infrared(InfraredHit{hit.geomID, forceIR_N, arm.cross(forceIR_N), pooledIR_W});
    };
    const OutlineMesh& outline = outlines_[hit.geomID];
    const bool curved = outline.facetOf.empty() || h.smooth;
    const double absorbed_W = power_W * optics.absorbed();
    const unsigned surface = outline.facetOf.empty() ? hit.primID
                             : h.smooth             ? static_cast<unsigned>(outline.smoothOf[hit.primID])
                                                    : outline.facetOf[hit.primID];
    if (partials_) {
      const HitForPartials hp{power_W, dW, nDW, &optics, material, component.materialOf(hit.primID, !front), hit.geomID, &component.thermal,
                              dir, kernelNormal, arm};
      bookHitPartials(hp, *partials_, craft_.materials, sink);
      if (power_W == 0.0) return {h.point_B + scene_.launchOffset_m() * normalLit, normalLit, &optics, out, 0.0, Reemission{}, material};
    }
    if (!infrared && !component.thermal.on()) {  // sunlight on a surface that keeps what it absorbs: as ever
      const Vec3 torque = arm.cross(out.force_N);
      PathStep step{hit.instID, hit.geomID, surface, hit.primID, front, curved, bounce, out.force_N, torque, power_W, absorbed_W};
      step.smoothMesh = h.smooth;
      sink.hit(step);
      bookInfrared();
      if constexpr (Sink::kRecordsHits)
        if (recordHits_) sink.hits.push_back({h.point_B, kernelNormal, out.force_N, bounce, static_cast<int>(hit.geomID)});
      return {h.point_B + scene_.launchOffset_m() * normalLit, normalLit, &optics, out, outIR.reflectedPower_W, Reemission{}, material};
    }
    PathStep step{hit.instID, hit.geomID, surface, hit.primID, front, curved, bounce, out.force_N, arm.cross(out.force_N), power_W, absorbed_W};
    step.smoothMesh = h.smooth;
    Reemission heat;
    if (infrared) {
      step.emitterRay = emitter;
      step.thermalForce_N = step.force_N;
      step.thermalTorque_Nm = step.torque_Nm;
      step.force_N.setZero();
      step.torque_Nm.setZero();
    } else {
      const double litShare =
          component.thermal.kind == ThermalModel::Kind::TwoSided ? infrared_.share(material, component.materialOf(hit.primID, !front)) : 1.0;
      heat = reemission(component.thermal, power_W, absorbed_W, litShare);
      step.thermalForce_N = heat.recoil_N(kernelNormal);
      step.thermalTorque_Nm = arm.cross(step.thermalForce_N);
      step.emitted_W = heat.total_W();
      step.pooled_W = heat.pooled_W;
    }
    step.thermal = true;
    sink.hit(step);
    bookInfrared();
    if constexpr (Sink::kRecordsHits)
      if (recordHits_) sink.hits.push_back({h.point_B, kernelNormal, Vec3(step.force_N + step.thermalForce_N), bounce, static_cast<int>(hit.geomID)});
    return {h.point_B + scene_.launchOffset_m() * normalLit, normalLit, &optics, out, outIR.reflectedPower_W, heat, material};
  }

  /// A light path in flight: one lane of the packets the tracer casts. A pixel's own path is its
  /// primary hit and the chain of specular reflections, up to the bounce limit; a scattered ray
  /// is one of the diffuse rays a hit of a pixel path sends out (scatter rules below).
  struct Flight {
    Vec3 origin, dir;
    double power_W;
    int bounce;  // of the hit the next cast finds
    bool scattered;
    bool infrared;  // a thermal ray (scattered too)
    bool emitter;   // an emitter's ray (infrared too)
    std::uint16_t sink;  // which sink books the path
    PixelRng rng;  // a pixel path draws its scattered rays' seeds; a scattered ray its directions
    std::uint32_t partials = 0;  // entries of its power's derivative (partials on; pixel paths only)
    double powerIR_W = 0.0;  // of the infrared response carried on the same path (pixel paths only)
  };

  /// The diffuse light of one hit of a pixel path, leaving as `diffuseRays` rays that share it; or
  /// the heat one side of such a hit re-emits, as `thermalRays` infrared rays.
  struct ScatterSource {
    Vec3 launch_B, normalLit_B;
    double share_W;
    int fromBounce;
    std::uint16_t sink;
    std::uint64_t seed;
    int rays;
    bool infrared;
    bool beam = false;     // one ray along normalLit_B itself, not cosine-distributed
    bool emitter = false;  // an emitter's
    int issued = 0;
  };

  /// Sixteen lanes of paths in flight and the diffuse rays waiting for a free lane.
  struct Packet {
    std::array<Flight, 16> lanes;
    unsigned live = 0;  // bit k: lane k's next ray is to be cast
    std::vector<ScatterSource> sources;
    std::size_t nextSource = 0;
    std::vector<PowerPartial> dW;  // partials on: each lane's power derivative, partialRoom_ entries a lane
  };

  /// A packet's lanes that hit smooth triangles of the tally, in lane order, with their entries:
  /// struck together once the packet's hits are looked up (strikePending).
  struct SmoothPending {
    int count = 0;
    std::array<int, 16> lane;  // (the first `count` set; not cleared for every packet)
    std::array<std::size_t, 16> entry;
  };

  /// A curved side the tally takes (a null side: a disc or ring).
  using TalliedSide = CurvedSide;

  /// The tallied side that lane `lane`'s hit (on a curved shape) is on, or null: a side of a
  /// curved shape fixed to the body, without a thermal model (sides_).
  const TalliedSide* tallySideOf(const RTCRayHit16& rh, int lane) const {
    const std::vector<TalliedSide>& parts = sides_[rh.hit.geomID[lane]];
    if (parts.empty()) return nullptr;
    const TalliedSide& s = parts[rh.hit.primID[lane]];
    return s.side ? &s : nullptr;
  }

  /// A disc or ring of a curved shape fixed to the body, without a thermal model, and both its
  /// faces' optics (rho_s, rho_d): struck lane against lane by the secondary rays that hit it.
  struct TalliedDisc {
    const Disc* disc = nullptr;
    double specularFront = 0.0, diffuseFront = 0.0, specularBack = 0.0, diffuseBack = 0.0;
  };

  /// The tallied disc that lane `lane`'s hit (on a curved shape) is on, or null (discs_).
  const TalliedDisc* tallyDiscOf(const RTCRayHit16& rh, int lane) const {
    const std::vector<TalliedDisc>& parts = discs_[rh.hit.geomID[lane]];
    if (parts.empty()) return nullptr;
    const TalliedDisc& d = parts[rh.hit.primID[lane]];
    return d.disc ? &d : nullptr;
  }

  /// Hits of a packet's lanes refined together before they are booked (RayScene::refineAll): those
  /// on curved shapes, whose refinement goes lane against lane. Nothing in it is set up until a
  /// lane is added (a packet on meshes alone adds none).
  struct Refined {
    std::array<RayScene::HitQuery, 16> queries;
    // Room for the refined hits, left unset until refine() writes them (SurfaceHit is an
    // aggregate: an implicit-lifetime type, which the room's bytes may hold).
    alignas(SurfaceHit) unsigned char room[16 * sizeof(SurfaceHit)];
    std::array<int, 16> slotOf;  // lane -> query, or -1
    int count = 0;
    Refined() { slotOf.fill(-1); }
    void add(int lane, const EmbreeHit& hit, const Vec3& origin_B, const Vec3& dir_B) {
      slotOf[static_cast<std::size_t>(lane)] = count;
      queries[static_cast<std::size_t>(count++)] = {hit.instID, hit.geomID, hit.primID, static_cast<double>(hit.t), origin_B, dir_B};
    }
    void refine(const RayScene& scene) {
      if (count > 0) scene.refineAll(queries.data(), count, hits());
    }
    bool has(int lane) const { return slotOf[static_cast<std::size_t>(lane)] >= 0; }
    /// Lane `lane`'s refined hit (added).
    const SurfaceHit& hit(int lane) const { return hits()[slotOf[static_cast<std::size_t>(lane)]]; }
    SurfaceHit* hits() { return std::launder(reinterpret_cast<SurfaceHit*>(room)); }
    const SurfaceHit* hits() const { return std::launder(reinterpret_cast<const SurfaceHit*>(room)); }
    /// The same, or refined now for flight f if it was not added.
    SurfaceHit of(int lane, const PathTracer& tracer, const EmbreeHit& h, const Flight& f) const {
      return has(lane) ? hit(lane) : tracer.refineOne(h, f);
    }
  };

  /// Whether a lane's hit is on a curved shape (no facets: never tallied); false for a lane that
  /// hit nothing or was not cast (its geomID is RTC_INVALID_GEOMETRY_ID).
  bool curved(unsigned geomID) const { return geomID < curvedOf_.size() && curvedOf_[geomID] != 0; }

  /// Adds to `refined` the lanes among the first n of `rh` whose hits are on curved shapes (lane
  /// k's ray: rayOf(k), origin and direction in B), but for those the caller claims (claim(k),
  /// asked of each such lane in lane order, true when the caller takes it), and refines them
  /// together; nothing for a model without curved shapes.
  template <class RayOf, class Claim>
  void refineCurved(const RTCRayHit16& rh, int n, Refined& refined, RayOf&& rayOf, Claim&& claim) const {
    if (!anyCurved_) return;
    for (int lane = 0; lane < n; ++lane)
      if (curved(rh.hit.geomID[lane]) && !claim(lane)) {
        const auto [origin_B, dir_B] = rayOf(lane);
        refined.add(lane, hitOf(rh, lane), origin_B, dir_B);
      }
    refined.refine(scene_);
  }

  SurfaceHit refineOne(const EmbreeHit& hit, const Flight& f) const {
    return scene_.refine(hit.instID, hit.geomID, hit.primID, hit.t, f.origin, f.dir);
  }

  /// A pixel's own light path (not scattered, sunlight, booked by sink 0, no power derivative or
  /// infrared response yet) about to find the hit of bounce `bounce`.
  static Flight pixelFlight(const Vec3& origin, const Vec3& dir, double power_W, int bounce) {
    Flight f;
    f.origin = origin;
    f.dir = dir;
    f.power_W = power_W;
    f.bounce = bounce;
    f.scattered = f.infrared = f.emitter = false;
    f.sink = 0;
    return f;
  }

  PowerPartial* laneDW(Packet& packet, int lane) const {
    return packet.dW.empty() ? nullptr : packet.dW.data() + static_cast<std::size_t>(lane) * partialRoom_;
  }

  EmbreeHit hitOf(const RTCRayHit16& rh, int lane) const {
    const unsigned geomID = rh.hit.geomID[lane];
    return {scene_.hitInstance(rh.hit.instID[0][lane], geomID), geomID, rh.hit.primID[lane], rh.ray.tfar[lane]};
  }

  /// Books the hit of flight f (`h`: refined from it, refine()) and sets up its next ray; false
  /// when the path ends here.
  ///
  /// A scattered ray does not branch again: at each hit it goes on as one ray with all the
  /// reflected power nu W, specular with probability mu and diffuse otherwise. The cost stays
  /// linear in the ray count, the expected force and power are exact, and each ray's own power
  /// ledger closes exactly.
  ///
  /// With partials on, `dW` holds the path's power derivative (pixel paths only), updated at each
  /// reflection; a path of zero power goes on while it carries a derivative.
  template <class Sink>
  bool arrive(Flight& f, const EmbreeHit& hit, const SurfaceHit& h, Sink& sink, std::vector<ScatterSource>& sources, PowerPartial* dW) const {
    const Struck s = strike(hit, h, f.dir, f.power_W, f.powerIR_W, f.bounce, f.infrared, f.emitter, dW, f.partials, sink);
    const bool last = f.bounce >= settings_.bounces;
    // Re-emitted heat: traced from the hits of a pixel's own path as thermal rays, otherwise
    // counted in its recoil only; isothermal heat leaves the component afterwards (surface_emission.h).
    if (s.heat.lit_W > 0.0 || s.heat.other_W > 0.0) {
      if (f.scattered || last || settings_.thermalRays == 0) sink.untraced(s.heat.lit_W + s.heat.other_W);
      else {
        const double k = settings_.thermalRays;
        if (s.heat.lit_W > 0.0)
          sources.push_back({s.launch_B, s.normalLit_B, s.heat.lit_W / k, f.bounce, f.sink, f.rng.next(), settings_.thermalRays, true});
        if (s.heat.other_W > 0.0) {
          const Vec3 back = s.launch_B - 2.0 * scene_.launchOffset_m() * s.normalLit_B;
          sources.push_back({back, -s.normalLit_B, s.heat.other_W / k, f.bounce, f.sink, f.rng.next(), settings_.thermalRays, true});
        }
      }
    }
    if (s.heat.pooled_W > 0.0 && !tracesSurfaces(settings_)) sink.untraced(s.heat.pooled_W);  // else traced from the surfaces
    if (f.scattered) {
      f.power_W *= s.optics->reflectivity;
      if (f.power_W <= 0.0) return false;
      return sendOn(f, last, s.launch_B, [&]() -> Vec3 {
        if (f.rng.uniform() < s.optics->specularity) return s.out.reflectedDir.normalized();
        const double v1 = f.rng.uniform(), v2 = f.rng.uniform();
        return detail::cosineDirection(s.normalLit_B, v1, v2);
      }, sink);
    }
    bookDiffuse(f, f.power_W * s.optics->diffuse(), last, s.launch_B, s.normalLit_B, sink, sources);
    if (dW && !f.scattered) {
      f.partials = reflectPowerPartials(dW, f.partials, f.power_W, s.optics->specular(),
                                        static_cast<std::uint32_t>(partials_->specular[static_cast<std::size_t>(s.material)]));
      f.power_W = s.out.reflectedPower_W;
      // Zero power (specular 0) goes on for its derivative; negative power (a finite difference
      // below 0) goes on as the same polynomial.
      if (f.power_W == 0.0) {
        if (std::none_of(dW, dW + f.partials, [](const PowerPartial& p) { return p.dW != 0.0; })) return false;
        if (f.bounce == 0 && !last && derivativeReflectionEscapes(hit)) return false;
      }
    } else {
      f.power_W = s.out.reflectedPower_W;
      f.powerIR_W = s.reflectedIR_W;
      // (negative only below specular 0: a finite difference's)
      if (f.power_W == 0.0 && f.powerIR_W == 0.0) return false;
    }
    if (!last && f.bounce == 0 && firstReflectionEscapes(hit, f.dir.dot(h.frontNormal_B) < 0.0)) {
      sink.escaped(f.power_W);
      return false;
    }
    return sendOn(f, last, s.launch_B, [&] { return s.out.reflectedDir.normalized(); }, sink);
  }

  /// The end of a path's hit (arrive, arriveStruck): at the bounce limit (`last`) its
  /// reflected power is left untraced, its momentum already counted as leaving, and the path ends
  /// (false); else the path goes on from `launch_B` along `dir()` (asked for only then) as its
  /// next bounce.
  template <class Sink, class Dir>
  static bool sendOn(Flight& f, bool last, const Vec3& launch_B, Dir&& dir, Sink& sink) {
    if (last) {
      sink.untraced(f.power_W);
      return false;
    }
    f.origin = launch_B;
    f.dir = dir();
    ++f.bounce;
    return true;
  }

  /// The diffuse light `diffuse_W` of a pixel path's hit (flight f, the hit's launch point and
  /// lit normal): left untraced at the bounce limit (`last`) or without diffuse rays, else a
  /// source of diffuse rays drawing its seed from the path's stream (arrive, arriveStruck).
  template <class Sink>
  [[gnu::always_inline]] void bookDiffuse(Flight& f, double diffuse_W, bool last, const Vec3& launch_B, const Vec3& normalLit_B,
                                          Sink& sink, std::vector<ScatterSource>& sources) const {
    if (!(diffuse_W > 0.0)) return;
    if (last || settings_.diffuseRays == 0) sink.untraced(diffuse_W);
    else sources.push_back({launch_B, normalLit_B, diffuse_W / settings_.diffuseRays, f.bounce, f.sink, f.rng.next(), settings_.diffuseRays, false});
  }

  /// Casts the packet's live rays 16 at a time until every path has ended, filling lanes freed
  /// by ended paths with waiting diffuse rays. Each scattered ray owns a random stream seeded by
  /// its source, so results depend on neither the thread count nor the order lanes free up.
  ///
  /// The lanes are kept as masks (bit k: lane k). Those that miss are booked first, then those
  /// that hit, each in lane order: a miss books only the power that escapes, which a hit here
  /// never books (its path is past bounce 0, firstReflectionEscapes), so every sum receives its
  /// additions in the order of a lane-by-lane loop.
  template <class SinkOf>
  void follow(Packet& packet, SinkOf&& sinkOf) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    unsigned live = packet.live;
    unsigned parked = 0;  // lanes whose ray in rh is already disableLane's
    for (;;) {
      if (packet.nextSource < packet.sources.size()) live |= issueScattered(packet, ~live & 0xFFFFu);
      if (live == 0) break;
      for (unsigned rest = live; rest != 0; rest &= rest - 1) {
        const int lane = std::countr_zero(rest);
        setLaneRay(rh, lane, packet.lanes[lane].origin - scene_.sceneOrigin_B(), packet.lanes[lane].dir);
      }
      for (unsigned rest = ~(live | parked) & 0xFFFFu; rest != 0; rest &= rest - 1)
        setLaneRay(rh, std::countr_zero(rest), Vec3::Zero(), Vec3::UnitZ());  // (disableLane's ray)
      parked = ~live & 0xFFFFu;
      validFromMask(live, valid);
      finishLanes(valid, rh);  // (the lanes' other fields, by their valid flags)
      if (SecondaryRayLog* log = secondaryRayLog.load(std::memory_order_relaxed))  // (the benches' yardstick only)
        for (unsigned rest = live; rest != 0; rest &= rest - 1)
          log->add(packet.lanes[std::countr_zero(rest)].origin, packet.lanes[std::countr_zero(rest)].dir);
      rtcIntersect16(valid, scene_.top(), &context, &rh);
      const unsigned missed = live & lanesEqual(rh.hit.geomID, RTC_INVALID_GEOMETRY_ID);
      if (settlesTies_) settleTies(rh, live & ~missed, tieSuspects(rh, lanesFacingAlong<16>(rh.hit, rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z)), [&](int lane) { return std::pair<const Vec3&, const Vec3&>(packet.lanes[lane].origin, packet.lanes[lane].dir); });
      for (unsigned rest = missed; rest != 0; rest &= rest - 1) {
        const Flight& f = packet.lanes[std::countr_zero(rest)];
        auto& sink = sinkOf(f.sink);
        if (f.power_W != 0.0 || f.powerIR_W != 0.0) sink.ray(false);  // a derivative-only ray is not counted
        sink.escaped(f.power_W);
      }
      const unsigned hits = live & ~missed;
      live = 0;
      if (hits == 0) continue;
      // The hits on curved shapes: those strikeStruck takes refined and struck together, on
      // sides (struck) and on discs and rings (onDiscs; discIn their planes), a lane's slot in
      // them struckSlot[lane] (discs from kDiscSlot on); the others refined together (refined);
      // the rest refined as they are booked.
      using Sink = std::remove_reference_t<decltype(sinkOf(0))>;
      constexpr bool kMayStrike = std::is_same_v<Sink, Accumulator>;
      constexpr int kDiscSlot = 16;
      Refined refined;
      CurvedStrikeLanes struck, onDiscs;
      DiscRayLanes discIn;
      std::array<std::int8_t, 16> struckSlot;
      int struckCount = 0, discCount = 0;
      if (anyCurved_) {
        struckSlot.fill(-1);
        const bool mayStrike = kMayStrike && !partials_ && !recordHits_;
        for (unsigned rest = hits; rest != 0; rest &= rest - 1) {
          const int lane = std::countr_zero(rest);
          if (!curved(rh.hit.geomID[lane])) continue;
          const Flight& f = packet.lanes[lane];
          if (mayStrike && strikeStruck(f)) {
            if (const TalliedSide* s = tallySideOf(rh, lane)) {
              struck.hits.set(struckCount, *s->side, s->frontSign, f.origin, f.dir, static_cast<double>(rh.ray.tfar[lane]));
              struck.setOptics(struckCount, s->specularFront, s->diffuseFront, s->specularBack, s->diffuseBack);
              struck.rayPower_W[struckCount] = f.power_W;
              struckSlot[static_cast<std::size_t>(lane)] = static_cast<std::int8_t>(struckCount++);
              continue;
            }
            if (const TalliedDisc* d = tallyDiscOf(rh, lane)) {
              discIn.set(discCount, *d->disc, f.origin, f.dir, static_cast<double>(rh.ray.tfar[lane]));
              onDiscs.setOptics(discCount, d->specularFront, d->diffuseFront, d->specularBack, d->diffuseBack);
              onDiscs.rayPower_W[discCount] = f.power_W;
              struckSlot[static_cast<std::size_t>(lane)] = static_cast<std::int8_t>(kDiscSlot + discCount++);
              continue;
            }
          }
          refined.add(lane, hitOf(rh, lane), f.origin, f.dir);
        }
        refined.refine(scene_);
        if (struckCount > 0) strikeCurvedRayLanes(curvedSetup(), struckCount, struck);
        if (discCount > 0) strikeDiscRayLanes(curvedSetup(), discCount, discIn, onDiscs);
      }
      for (unsigned rest = hits; rest != 0; rest &= rest - 1) {
        const int lane = std::countr_zero(rest);
        Flight& f = packet.lanes[lane];
        auto& sink = sinkOf(f.sink);
        if (f.power_W != 0.0 || f.powerIR_W != 0.0) sink.ray(false);
        const EmbreeHit hit = hitOf(rh, lane);
        if constexpr (kMayStrike)
          if (struckCount + discCount > 0 && struckSlot[static_cast<std::size_t>(lane)] >= 0) {
            const int slot = struckSlot[static_cast<std::size_t>(lane)];
            if (slot < kDiscSlot ? arriveStruck(f, hit, struck, slot, sink, packet.sources)
                                 : arriveStruck(f, hit, onDiscs, slot - kDiscSlot, sink, packet.sources))
              live |= 1u << lane;
            continue;
          }
        if (arrive(f, hit, refined.of(lane, *this, hit, f), sink, packet.sources, f.scattered ? nullptr : laneDW(packet, lane)))
          live |= 1u << lane;
      }
    }
    packet.live = 0;
  }

  /// Whether follow() strikes flight f's hit on a curved side, disc or ring fixed to the body
  /// without a thermal model (tallySideOf, tallyDiscOf) lane against lane (strikeCurvedRayLanes,
  /// strikeDiscRayLanes, arriveStruck): sunlight on a pixel's own path past its primary hit,
  /// without an infrared response (and, the caller's part, partials off and no hit cloud).
  static bool strikeStruck(const Flight& f) { return !f.scattered && !f.infrared && f.powerIR_W == 0.0 && f.bounce > 0; }

  /// arrive() for flight f (strikeStruck) on a curved side, disc or ring, its hit refined and
  /// struck as slot k of `struck` (strikeCurvedRayLanes, strikeDiscRayLanes: the same bits as
  /// refine() and strike()): the same bookings in the same order as strike() and arrive() make
  /// for it. The component keeps what it absorbs (no thermal model), so nothing is re-emitted;
  /// past bounce 0 no reflection is sent off as escaping before it is cast.
  bool arriveStruck(Flight& f, const EmbreeHit& hit, const CurvedStrikeLanes& struck, int k, Accumulator& sink,
                    std::vector<ScatterSource>& sources) const {
    const bool front = struck.front[k] != 0.0;
    const int material = craft_.components[hit.geomID].materialOf(hit.primID, front);
    const Optics& optics = optics_[static_cast<std::size_t>(material)];
    PathStep step{hit.instID, hit.geomID, hit.primID, hit.primID, front, true, f.bounce, struck.force(k), struck.torque(k), f.power_W,
                  f.power_W * optics.absorbed()};
    step.smoothMesh = false;
    sink.hit(step);
    const bool last = f.bounce >= settings_.bounces;
    const Vec3 normalLit_B = struck.kernel(k);
    const Vec3 launch_B = struck.point(k) + scene_.launchOffset_m() * normalLit_B;
    bookDiffuse(f, f.power_W * optics.diffuse(), last, launch_B, normalLit_B, sink, sources);
    f.power_W = struck.reflectedPower_W[k];
    f.powerIR_W = 0.0;
    if (f.power_W == 0.0) return false;
    return sendOn(f, last, launch_B, [&] { return struck.reflected(k); }, sink);
  }

  /// Sets up the next waiting diffuse rays in the lanes of `free` (a mask), lane after lane while
  /// rays wait; the mask of the lanes set up.
  unsigned issueScattered(Packet& packet, unsigned free) const {
    unsigned issued = 0;
    for (; free != 0 && packet.nextSource < packet.sources.size(); free &= free - 1) {
      const int lane = std::countr_zero(free);
      ScatterSource& src = packet.sources[packet.nextSource];
      PixelRng rng(src.seed, static_cast<std::uint64_t>(src.issued));
      const double u1 = rng.uniform(), u2 = rng.uniform();
      const Vec3 dir = src.beam ? src.normalLit_B : detail::cosineDirection(src.normalLit_B, u1, u2);
      packet.lanes[lane] = {src.launch_B, dir, src.share_W, src.fromBounce + 1, true, src.infrared, src.emitter, src.sink, rng};
      issued |= 1u << lane;
      if (++src.issued == src.rays) ++packet.nextSource;
    }
    return issued;
  }

  /// tracePacket's lane loop for a packet (pixels pu .., pv ..; its hits `rh`, lanes not `valid`
  /// not cast, from `origin`) that tallyWholePacket did not take: each lane's hit tallied or
  /// booked in lane order, its reflection or scattered rays set up in `packet`.
  template <class Sink>
  void traceLanes(int pu, int pv, const RTCRayHit16& rh, const int* valid, const Vec3* origin, Sink& sink, Packet& packet,
                  SmoothPending& pending, FacetTally* tally) const {
    // A pixel's own random stream seeds its diffuse and thermal rays: made only when there are any.
    const bool scatters = settings_.diffuseRays > 0 || settings_.thermalRays > 0;
    // The hits on curved shapes, in one pass over the lanes: a tally's on curved sides refined and
    // struck together (sides, sideSlot[lane] a lane's slot there); its discs and rings counted as
    // flat triangles are; the others refined together (refined). The rest as they are booked.
    CurvedStrikeLanes sides;
    std::array<std::int8_t, 16> sideSlot;
    sideSlot.fill(-1);
    int sideCount = 0;
    Refined refined;
    refineCurved(rh, 16, refined, [&](int lane) { return std::pair<const Vec3&, const Vec3&>(origin[lane], pa_.dir); }, [&](int lane) {
      if (!tally) return false;
      if (const TalliedSide* s = tallySideOf(rh, lane)) {
        sides.hits.set(sideCount, *s->side, s->frontSign, origin[lane], pa_.dir, static_cast<double>(rh.ray.tfar[lane]));
        sides.setOptics(sideCount, s->specularFront, s->diffuseFront, s->specularBack, s->diffuseBack);
        sideSlot[static_cast<std::size_t>(lane)] = static_cast<std::int8_t>(sideCount++);
        return true;
      }
      return scene_.flatPart(rh.hit.geomID[lane], rh.hit.primID[lane]);
    });
    if (sideCount > 0) strikeCurvedLanes(curvedSetup(), sideCount, sides);
    for (int lane = 0; lane < 16; ++lane) {
      if (!valid[lane]) continue;
      sink.ray(true);
      if (rh.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
      if constexpr (std::is_same_v<Sink, Accumulator>)
        if (tally) {
          const EmbreeHit hit = hitOf(rh, lane);
          if (sideSlot[lane] >= 0) {
            tallySide(*tally, hit, sides, sideSlot[lane], sink, packet, lane, pending, origin);
            continue;
          }
          if (!refined.has(lane) && tallyHit(*tally, hit, origin, pu + lane % kPacketSide, pv + lane / kPacketSide, sink, packet, lane, pending))
            continue;
        }
      Flight& f = packet.lanes[lane];
      f = pixelFlight(origin[lane], pa_.dir, pixelPower_W_, 0);
      f.powerIR_W = infraredPixelPower_W_;
      if (scatters) {
        const int u = pu + lane % kPacketSide, v = pv + lane / kPacketSide;
        f.rng = PixelRng(settings_.seed, static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>(pa_.countU) + static_cast<std::uint64_t>(u));
      }
      const EmbreeHit hit = hitOf(rh, lane);
      if (arrive(f, hit, refined.of(lane, *this, hit, f), sink, packet.sources, laneDW(packet, lane))) packet.live |= 1u << lane;
    }
  }

  /// The lanes of a cast packet whose ties settleTies() asks about: those whose hit Embree reports
  /// on a triangle's back (`facingAlong`, lanesFacingAlong) and any hit through an instance, whose
  /// Ng is in the instance's frame.
  unsigned tieSuspects(const RTCRayHit16& rh, unsigned facingAlong) const {
    return instanced_ ? facingAlong | ~lanesEqual(rh.hit.instID[0], RTC_INVALID_GEOMETRY_ID) : facingAlong;
  }

  /// Settles the edge ties of a cast packet (edge_ties.h): each lane of `lanes & suspects`
  /// (tieSuspects) whose hit is on a closed mesh's triangle takes the triangle its ray
  /// (rayOf(lane): origin and unit direction in B) enters by. True when one moved.
  template <class RayOf>
  bool settleTies(RTCRayHit16& rh, unsigned lanes, unsigned suspects, RayOf&& rayOf) const {
    bool moved = false;
    for (unsigned rest = lanes & suspects; rest != 0; rest &= rest - 1) {
      const int lane = std::countr_zero(rest);
      const unsigned geomID = rh.hit.geomID[lane];
      if (geomID == RTC_INVALID_GEOMETRY_ID || !scene_.settlesTiesOf(geomID)) continue;
      const auto [origin_B, dir_B] = rayOf(lane);
      const unsigned prim = scene_.settleTie(scene_.hitInstance(rh.hit.instID[0][lane], geomID), geomID, rh.hit.primID[lane], origin_B, dir_B);
      moved = moved || prim != rh.hit.primID[lane];
      rh.hit.primID[lane] = prim;
    }
    return moved;
  }

  /// What a primary packet's curved-side lanes share (strikeCurvedLanes).
  CurvedStrikeSetup curvedSetup() const { return {pa_.dir, pixelPower_W_, craft_.centerOfMass_m, settings_.bounces > 0}; }

  /// What a primary packet's lanes (`rh`; lanes not `valid` were not cast) hold: how many were
  /// cast, a mask of those that hit (bit k: lane k), the first that hit (-1: none), and whether
  /// every hit is on that lane's surface (the same instance, geometry and primitive).
  struct PacketScan {
    int cast = 0;
    unsigned hitMask = 0;
    int first = -1;
    bool oneSurface = true;
  };
  [[gnu::always_inline]] static PacketScan scanPacket(const RTCRayHit16& rh, const int* valid) {
    // Masks of the lanes compared all at once (lanesEqual), then read off.
    const unsigned castMask = ~lanesEqual(reinterpret_cast<const unsigned*>(valid), 0u) & 0xFFFFu;
    PacketScan scan;
    scan.cast = popcount16(castMask);
    scan.hitMask = castMask & ~lanesEqual(rh.hit.geomID, RTC_INVALID_GEOMETRY_ID);
    if (scan.hitMask == 0) return scan;
    scan.first = std::countr_zero(scan.hitMask);
    const unsigned sameMask = lanesEqual(rh.hit.geomID, rh.hit.geomID[scan.first]) & lanesEqual(rh.hit.primID, rh.hit.primID[scan.first]) &
                              lanesEqual(rh.hit.instID[0], rh.hit.instID[0][scan.first]);
    scan.oneSurface = (scan.hitMask & ~sameMask) == 0;
    return scan;
  }

  /// settleTies() for a primary packet (tracePacket) whose lanes `along` hit a triangle's back as
  /// cast (the rare case, out of line), and its scan read again where a lane moved.
  [[gnu::noinline]] void settlePrimaryTies(PrimaryHits& hits, const int* valid, const Vec3* origin, unsigned along, PacketScan& scan) const {
    if (settleTies(hits.rh, scan.hitMask, along, [&](int lane) { return std::pair<const Vec3&, const Vec3&>(origin[lane], pa_.dir); }))
      scan = scanPacket(hits.rh, valid);
  }

  /// Counts a primary hit of lane `lane` (from origins[lane]) into `tally` if it is on a flat
  /// triangle or a curved shape's disc or ring, and sets up its reflection in the lane when it is
  /// followed; if it is on a triangle of a smooth surface (facet_tally.h), leaves it in `pending`
  /// for strikePending (or strikes it at once, partials on): true. Otherwise false (the hit is the
  /// caller's): a curved side (tallySide), or a smooth triangle of an articulated group or
  /// of a component with a thermal model.
  bool tallyHit(FacetTally& tally, const EmbreeHit& hit, const Vec3* origins, int u, int v, Accumulator& acc, Packet& packet, int lane,
                SmoothPending& pending) const {
    FacetTally::Entry* e = tallyEntry(tally, hit, origins[lane], acc, packet, pending, origins);
    if (!e) return false;
    tallyLane(tally, *e, hit, origins[lane], u, v, acc, packet, lane, pending);
    return true;
  }

  /// The entry of the triangle or flat part `hit` is on, added (first struck from `origin`) if it
  /// has none yet, booking the tally first when it is full; null, with nothing done, if the hit
  /// cannot be tallied (tallyHit).
  FacetTally::Entry* tallyEntry(FacetTally& tally, const EmbreeHit& hit, const Vec3& origin, Accumulator& acc, Packet& packet,
                                SmoothPending& pending, const Vec3* origins) const {
    // A triangle with an entry was found tallyable at its first hit; only a new one is looked at.
    if (FacetTally::Entry* e = tally.find(hit.instID, hit.geomID, hit.primID)) return e;
    return addTallyEntry(tally, hit, origin, acc, packet, pending, origins);
  }
  /// tallyEntry for a triangle or part with no entry yet (kept out of line: the lane loops call
  /// tallyEntry for every hit, and most find their entry).
  [[gnu::noinline]] FacetTally::Entry* addTallyEntry(FacetTally& tally, const EmbreeHit& hit, const Vec3& origin, Accumulator& acc,
                                                     Packet& packet, SmoothPending& pending, const Vec3* origins) const {
    const OutlineMesh& outline = outlines_[hit.geomID];
    if (outline.facetOf.empty() && !scene_.flatPart(hit.geomID, hit.primID)) return nullptr;
    const bool smooth = !outline.smoothOf.empty() && outline.smoothOf[hit.primID] >= 0;
    if (smooth && (hit.instID != RTC_INVALID_GEOMETRY_ID || craft_.components[hit.geomID].thermal.on())) return nullptr;
    if (tally.full()) {
      strikePending(tally, pending, origins, packet);  // (their entries are about to be booked)
      bookTally(tally, acc);
    }
    return &tally.add(freshEntry(hit, origin, smooth));
  }

  /// Counts lane `lane`'s primary hit (from `origin`, pixel (u, v)) into its entry `e` (tallyHit).
  void tallyLane(FacetTally& tally, FacetTally::Entry& e, const EmbreeHit& hit, const Vec3& origin, int u, int v, Accumulator& acc,
                 Packet& packet, int lane, SmoothPending& pending) const {
    ++e.count;
    if (e.smooth) {
      if (partials_) {
        strikeSmoothWithPartials(e, hit, origin, acc, packet, lane);
      } else {
        pending.lane[static_cast<std::size_t>(pending.count)] = lane;
        pending.entry[static_cast<std::size_t>(pending.count)] = tally.indexOf(e);
        ++pending.count;
      }
      return;
    }
    e.sumU += u;
    e.sumV += v;
    if (e.castsReflection) {
      const Vec3 point_B = e.flat.form != RayScene::FlatRefinement::Form::None
                               ? e.flat.point_B(origin, pa_.dir, hit.t)
                               : scene_.refine(hit.instID, hit.geomID, hit.primID, hit.t, origin, pa_.dir).point_B;
      castReflection(e, point_B, e.normalLit_B, e.reflectedDir_B, e.reflectedPower_W, packet, lane);
    }
  }

  /// tracePacket's lane loop for a packet whose hits (`rh`, found by `scan`: some, all on one
  /// surface) are on one triangle, flat part or curved side that the tally takes, the usual case
  /// (a 4 x 4-pixel packet is much smaller than a facet of a CAD mesh or a side of a curved
  /// shape): its entry found once (a side's: tallyWholeSide), every cast lane counted, every hit
  /// tallied in lane order as tallyHit would, so the sums are the same bits. False, with nothing
  /// done, if that surface is not tallied.
  bool tallyWholePacket(FacetTally& tally, const RTCRayHit16& rh, const PacketScan& scan, const Vec3* origins, int pu, int pv,
                        Accumulator& acc, Packet& packet, SmoothPending& pending) const {
    const int first = scan.first, cast = scan.cast;
    const unsigned hitMask = scan.hitMask;
    if (curved(rh.hit.geomID[first]))
      if (const TalliedSide* side = tallySideOf(rh, first)) {
        tallyWholeSide(tally, *side, rh, hitMask, origins, acc, packet, pending);
        acc.countPrimaryRays(static_cast<std::uint64_t>(cast));
        return true;
      }
    EmbreeHit hit = hitOf(rh, first);
    FacetTally::Entry* e = tallyEntry(tally, hit, origins[first], acc, packet, pending, origins);
    if (!e) return false;
    acc.countPrimaryRays(static_cast<std::uint64_t>(cast));
    if (e->smooth && !partials_) {
      // Struck here, not left pending: this packet's other hits are all on the same triangle.
      SmoothStrikeLanes lanes;
      std::array<int, 16> members{};
      int m = 0;
      for (unsigned rest = hitMask; rest != 0; rest &= rest - 1) {
        const int lane = std::countr_zero(rest);
        const Vec3& o = origins[lane];
        lanes.originX_B[m] = o.x(), lanes.originY_B[m] = o.y(), lanes.originZ_B[m] = o.z();
        members[static_cast<std::size_t>(m++)] = lane;
      }
      e->count += static_cast<std::uint64_t>(m);
      strikeSmoothGroup(*e, m, lanes, members, packet);
      return true;
    }
    if (!e->smooth && !e->castsReflection) {
      // Counted at once from the mask: the count and the pixel sums are integers, whatever their
      // order. Lane k is pixel (pu + k % 4, pv + k / 4): the lanes of column c (row r) are the
      // bits of 0x1111 << c (0x000F << 4 r).
      static_assert(kPacketSide == 4);
      const auto bits = [hitMask](unsigned lanes) { return static_cast<std::int64_t>(popcount16(hitMask & lanes)); };
      const std::int64_t m = bits(0xFFFF);
      e->count += static_cast<std::uint64_t>(m);
      e->sumU += m * pu + bits(0x2222) + 2 * bits(0x4444) + 3 * bits(0x8888);
      e->sumV += m * pv + bits(0x00F0) + 2 * bits(0x0F00) + 3 * bits(0xF000);
      return true;
    }
    for (unsigned rest = hitMask; rest != 0; rest &= rest - 1) {
      const int lane = std::countr_zero(rest);
      hit.t = rh.ray.tfar[lane];
      tallyLane(tally, *e, hit, origins[lane], pu + lane % kPacketSide, pv + lane / kPacketSide, acc, packet, lane, pending);
    }
    return true;
  }

  /// tallyWholePacket for a packet whose hits (the lanes of `hitMask`, bit k lane k) are all on
  /// curved side `side`: refined and struck together as traceLanes does them (the side and
  /// direction set once for every lane), then tallied lane by lane in lane order (tallySide).
  void tallyWholeSide(FacetTally& tally, const TalliedSide& side, const RTCRayHit16& rh, unsigned hitMask, const Vec3* origins, Accumulator& acc,
                      Packet& packet, SmoothPending& pending) const {
    CurvedStrikeLanes sides;
    std::array<int, 16> members{};
    int m = 0;
    for (unsigned rest = hitMask; rest != 0; rest &= rest - 1) {
      const int lane = std::countr_zero(rest);
      sides.hits.setRay(m, origins[lane], static_cast<double>(rh.ray.tfar[lane]));
      members[static_cast<std::size_t>(m++)] = lane;
    }
    strikeCurvedSideLanes(curvedSetup(), side, m, sides);
    EmbreeHit hit = hitOf(rh, members[0]);
    if (partials_) {  // (each lane's derivative terms booked in lane order)
      for (int k = 0; k < m; ++k) {
        const int lane = members[static_cast<std::size_t>(k)];
        hit.t = rh.ray.tfar[lane];
        tallySide(tally, hit, sides, k, acc, packet, lane, pending, origins);
      }
      return;
    }
    // What tallySide does lane by lane, with the entry of the face lit looked up again only where
    // the next lane lights the other face: each entry's count, and its force and torque summed
    // component by component in lane order (the additions e->force_N += ... makes).
    FacetTally::Entry* e = nullptr;
    double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
    std::uint64_t count = 0;
    const auto settle = [&] {
      e->count += count;
      e->force_N = Vec3(fx, fy, fz);
      e->torque_Nm = Vec3(tx, ty, tz);
    };
    for (int k = 0; k < m; ++k) {
      const int lane = members[static_cast<std::size_t>(k)];
      if (!e || e->back != (sides.front[k] == 0.0)) {
        if (e) settle();  // (before the entry of the other face is looked up, or added)
        hit.t = rh.ray.tfar[lane];
        e = &sideEntry(tally, hit, sides, k, acc, packet, lane, pending, origins);
        fx = e->force_N.x(), fy = e->force_N.y(), fz = e->force_N.z();
        tx = e->torque_Nm.x(), ty = e->torque_Nm.y(), tz = e->torque_Nm.z();
        count = 0;
      }
      ++count;
      fx += sides.forceX_N[k], fy += sides.forceY_N[k], fz += sides.forceZ_N[k];
      tx += sides.torqueX_Nm[k], ty += sides.torqueY_Nm[k], tz += sides.torqueZ_Nm[k];
      if (e->castsReflection) castReflection(*e, sides.point(k), sides.kernel(k), sides.reflected(k), sides.reflectedPower_W[k], packet, lane);
    }
    if (e) settle();
  }

  /// Tallies the primary hit of lane `lane` on a curved side, refined and struck as slot k of
  /// `sides` (tracePacket): into the entry of the side and the face it lights, its force and
  /// torque summed there in lane order and its reflection set up (with partials on, its
  /// derivative terms booked at once).
  void tallySide(FacetTally& tally, const EmbreeHit& hit, const CurvedStrikeLanes& sides, int k, Accumulator& acc, Packet& packet, int lane,
                 SmoothPending& pending, const Vec3* origins) const {
    FacetTally::Entry* e = &sideEntry(tally, hit, sides, k, acc, packet, lane, pending, origins);
    ++e->count;
    e->force_N += sides.force(k);
    e->torque_Nm += sides.torque(k);
    if (partials_) {
      const Optics& optics = optics_[static_cast<std::size_t>(e->material)];
      const HitForPartials hp{pixelPower_W_, nullptr, 0, &optics, e->material, e->otherMaterial, hit.geomID, &craft_.components[hit.geomID].thermal,
                              pa_.dir, sides.kernel(k), Vec3(sides.point(k) - craft_.centerOfMass_m)};
      bookHitPartials(hp, *partials_, craft_.materials, acc);
    }
    if (e->castsReflection) castReflection(*e, sides.point(k), sides.kernel(k), sides.reflected(k), sides.reflectedPower_W[k], packet, lane);
  }

  /// The entry of the curved side of `hit` and of the face that slot k of `sides` (lane `lane`)
  /// lights, added if it has none yet, booking the tally first when it is full (tallySide).
  FacetTally::Entry& sideEntry(FacetTally& tally, const EmbreeHit& hit, const CurvedStrikeLanes& sides, int k, Accumulator& acc, Packet& packet,
                               int lane, SmoothPending& pending, const Vec3* origins) const {
    const bool front = sides.front[k] != 0.0;
    if (FacetTally::Entry* e = tally.find(hit.instID, hit.geomID, hit.primID, !front)) return *e;
    if (tally.full()) {
      strikePending(tally, pending, origins, packet);  // (their entries are about to be booked)
      bookTally(tally, acc);
    }
    const Vec3 frontNormal_B = sides.hits.normal(k);
    return tally.add(freshEntry(hit, origins[lane], false, &frontNormal_B));
  }

  /// The tally's entry for the triangle or part of `hit`, first struck by the pixel at `origin`
  /// (on a curved side, `sideFrontNormal_B` is the side's front normal at that pixel's hit; null
  /// otherwise). Parallel rays all strike a triangle or a disc on the same side: the side is the
  /// triangle's; a curved side's entry is that of the face this pixel lights, whose normal (the lit
  /// one at this pixel) is not the entry's.
  FacetTally::Entry freshEntry(const EmbreeHit& hit, const Vec3& origin, bool smooth, const Vec3* sideFrontNormal_B = nullptr) const {
    FacetTally::Entry fresh;
    fresh.instID = hit.instID, fresh.geomID = hit.geomID, fresh.primID = hit.primID;
    fresh.smooth = smooth;
    fresh.curvedSide = sideFrontNormal_B != nullptr;
    Vec3 frontNormal_B;
    if (sideFrontNormal_B) {
      frontNormal_B = *sideFrontNormal_B;
    } else if (smooth) {
      fresh.triangle = scene_.smoothTriangle(hit.geomID, hit.primID);
      frontNormal_B = fresh.triangle.plane.normal;
    } else {
      frontNormal_B = scene_.refine(hit.instID, hit.geomID, hit.primID, hit.t, origin, pa_.dir).frontNormal_B;
    }
    fresh.front = pa_.dir.dot(frontNormal_B) < 0.0;
    fresh.back = fresh.curvedSide && !fresh.front;
    fresh.normalLit_B = fresh.front ? frontNormal_B : Vec3(-frontNormal_B);
    const Component& component = craft_.components[hit.geomID];
    fresh.material = component.materialOf(hit.primID, fresh.front);
    fresh.otherMaterial = component.materialOf(hit.primID, !fresh.front);
    const Optics& optics = optics_[static_cast<std::size_t>(fresh.material)];
    fresh.specular = optics.specular();
    const Interaction out = interact(optics, fresh.normalLit_B, pa_.dir, pixelPower_W_);
    fresh.reflectedPower_W = out.reflectedPower_W;
    fresh.reflectedDir_B = out.reflectedDir.normalized();
    fresh.specularParam = partials_ ? static_cast<std::uint32_t>(partials_->specular[static_cast<std::size_t>(fresh.material)]) : 0u;
    // As arrive() decides for each pixel: a reflection of zero power goes on (partials on) for
    // the derivative it carries, unless the derivative escapes test sends it off at once.
    bool goesOn = out.reflectedPower_W != 0.0;
    if (!goesOn && partials_) {
      std::array<PowerPartial, 1> dW{};
      const std::uint32_t n = reflectPowerPartials(dW.data(), 0, pixelPower_W_, optics.specular(), fresh.specularParam);
      goesOn = n > 0 && dW[0].dW != 0.0 && settings_.bounces > 0 && !derivativeReflectionEscapes(hit);
    }
    fresh.castsReflection = goesOn && settings_.bounces > 0 && !firstReflectionEscapes(hit, fresh.front);
    if (fresh.castsReflection && !smooth && !sideFrontNormal_B) fresh.flat = scene_.flatRefinement(hit.instID, hit.geomID, hit.primID, pa_.dir);
    return fresh;
  }

  /// What the pixels of a smooth triangle's entry share, for strikeSmoothLanes.
  SmoothStrikeSetup strikeSetup(const FacetTally::Entry& e) const {
    const Optics& optics = optics_[static_cast<std::size_t>(e.material)];
    return {&e.triangle, pa_.dir, e.normalLit_B, e.front, optics.specular(), optics.diffuse(), pixelPower_W_, craft_.centerOfMass_m, e.castsReflection};
  }

  /// Strikes the pending lanes as strike() would strike each pixel (the same refinement, kernel
  /// normal and kernel: smooth_strikes.h), entry by entry; sums each lane's force and torque into
  /// its entry in lane order and sets up its reflection. The entries' power ledgers are booked by
  /// bookTally. Leaves none pending.
  void strikePending(FacetTally& tally, SmoothPending& pending, const Vec3* origins, Packet& packet) const {
    std::array<bool, 16> done{};
    SmoothStrikeLanes lanes;
    std::array<int, 16> members{};
    for (int i = 0; i < pending.count; ++i) {
      if (done[static_cast<std::size_t>(i)]) continue;
      const std::size_t k = pending.entry[static_cast<std::size_t>(i)];
      int m = 0;
      for (int j = i; j < pending.count; ++j) {
        if (done[static_cast<std::size_t>(j)] || pending.entry[static_cast<std::size_t>(j)] != k) continue;
        done[static_cast<std::size_t>(j)] = true;
        const int lane = pending.lane[static_cast<std::size_t>(j)];
        const Vec3& o = origins[lane];
        lanes.originX_B[m] = o.x(), lanes.originY_B[m] = o.y(), lanes.originZ_B[m] = o.z();
        members[static_cast<std::size_t>(m++)] = lane;
      }
      strikeSmoothGroup(tally.entry(k), m, lanes, members, packet);
    }
    pending.count = 0;
  }

  /// Strikes lanes 0 .. m-1 of `lanes` (their origins set; packet lanes members[q]) on the smooth
  /// triangle of entry `e`, sums their forces and torques into it in lane order, component by
  /// component (what e.force_N += ... a lane does), and sets up their reflections.
  void strikeSmoothGroup(FacetTally::Entry& e, int m, SmoothStrikeLanes& lanes, const std::array<int, 16>& members, Packet& packet) const {
    strikeSmoothLanes(strikeSetup(e), m, lanes);
    double fx = e.force_N.x(), fy = e.force_N.y(), fz = e.force_N.z();
    double tx = e.torque_Nm.x(), ty = e.torque_Nm.y(), tz = e.torque_Nm.z();
    for (int q = 0; q < m; ++q) {
      fx += lanes.forceX_N[q], fy += lanes.forceY_N[q], fz += lanes.forceZ_N[q];
      tx += lanes.torqueX_Nm[q], ty += lanes.torqueY_Nm[q], tz += lanes.torqueZ_Nm[q];
    }
    e.force_N = Vec3(fx, fy, fz);
    e.torque_Nm = Vec3(tx, ty, tz);
    if (e.castsReflection)
      for (int q = 0; q < m; ++q)
        castReflection(e, Vec3(lanes.pointX_B[q], lanes.pointY_B[q], lanes.pointZ_B[q]), e.normalLit_B,
                       Vec3(lanes.reflectedX_B[q], lanes.reflectedY_B[q], lanes.reflectedZ_B[q]), lanes.reflectedPower_W, packet,
                       members[static_cast<std::size_t>(q)]);
  }

  /// One pixel's hit on a smooth triangle of the tally with partials on: struck at once (its
  /// derivative terms are booked in the order of the packet's lanes), as one lane of
  /// strikeSmoothLanes, its force and torque summed into the entry.
  void strikeSmoothWithPartials(FacetTally::Entry& e, const EmbreeHit& hit, const Vec3& origin, Accumulator& acc, Packet& packet, int lane) const {
    SmoothStrikeLanes one;
    one.originX_B[0] = origin.x(), one.originY_B[0] = origin.y(), one.originZ_B[0] = origin.z();
    strikeSmoothLanes(strikeSetup(e), 1, one);
    const Vec3 point_B(one.pointX_B[0], one.pointY_B[0], one.pointZ_B[0]);
    e.force_N += Vec3(one.forceX_N[0], one.forceY_N[0], one.forceZ_N[0]);
    e.torque_Nm += Vec3(one.torqueX_Nm[0], one.torqueY_Nm[0], one.torqueZ_Nm[0]);
    const Optics& optics = optics_[static_cast<std::size_t>(e.material)];
    const HitForPartials hp{pixelPower_W_, nullptr, 0, &optics, e.material, e.otherMaterial, hit.geomID, &craft_.components[hit.geomID].thermal,
                            pa_.dir, Vec3(one.kernelX_B[0], one.kernelY_B[0], one.kernelZ_B[0]), Vec3(point_B - craft_.centerOfMass_m)};
    bookHitPartials(hp, *partials_, craft_.materials, acc);
    if (e.castsReflection)
      castReflection(e, point_B, e.normalLit_B, Vec3(one.reflectedX_B[0], one.reflectedY_B[0], one.reflectedZ_B[0]), one.reflectedPower_W,
                     packet, lane);
  }

  /// Sets up lane `lane` of `packet` with the mirror reflection of a tallied pixel's hit at
  /// `point_B`, where the lit normal is `normalLit_B`.
  [[gnu::always_inline]] void castReflection(const FacetTally::Entry& e, const Vec3& point_B, const Vec3& normalLit_B, const Vec3& dir_B,
                                             double power_W, Packet& packet, int lane) const {
    Flight& f = packet.lanes[lane];  // (pixelFlight's fields, written in place)
    f.origin = point_B + scene_.launchOffset_m() * normalLit_B;
    f.dir = dir_B;
    f.power_W = power_W;
    f.bounce = 1;
    f.scattered = f.infrared = f.emitter = false;
    f.sink = 0;
    f.partials = 0;
    f.powerIR_W = 0.0;
    if (PowerPartial* dW = laneDW(packet, lane)) f.partials = reflectPowerPartials(dW, 0, pixelPower_W_, e.specular, e.specularParam);
    packet.live |= 1u << lane;
  }

  /// Books a smooth triangle's or a curved side's tally entry: its pixels' summed force and
  /// torque, and its power ledger with their summed power as arrive() books each pixel's
  /// (incident, absorbed, diffuse light untraced, specular light left untraced at the bounce
  /// limit or escaping).
  void bookSummed(const FacetTally::Entry& e, Accumulator& acc) const {
    const Optics& optics = optics_[static_cast<std::size_t>(e.material)];
    const double power_W = static_cast<double>(e.count) * pixelPower_W_;
    const unsigned surface = e.smooth ? static_cast<unsigned>(outlines_[e.geomID].smoothOf[e.primID]) : e.primID;
    PathStep step{e.instID, e.geomID, surface, e.primID, e.front, true, 0, e.force_N, e.torque_Nm, power_W, power_W * optics.absorbed()};
    step.smoothMesh = e.smooth;
    acc.addHit(step, 1.0, e.count);
    const double diffuse_W = power_W * optics.diffuse();
    if (diffuse_W > 0.0) acc.untraced(diffuse_W);
    const double specular_W = power_W * optics.specular();
    if (specular_W == 0.0) return;
    if (settings_.bounces == 0) acc.untraced(specular_W);
    else if (firstReflectionEscapes(EmbreeHit{e.instID, e.geomID, e.primID, 0.0f}, e.front)) acc.escaped(specular_W);
  }

  bool derivativeReflectionEscapes(const EmbreeHit& hit) const {
    if (!derivativeEscapes_) return false;
    const auto& mirrors = (*derivativeEscapes_->outlines)[hit.geomID].mirrorOf;
    if (mirrors.empty()) return false;
    const std::int32_t m = mirrors[hit.primID];
    return m >= 0 && derivativeEscapes_->escapes[hit.geomID][static_cast<std::size_t>(m)] != 0;
  }

  /// Whether the first reflections off the surface of `hit` all leave, its front face lit (`front`)
  /// or its back.
  bool firstReflectionEscapes(const EmbreeHit& hit, bool front) const {
    if (curvedOf_[hit.geomID]) return curvedEscapes_ && curvedEscapes_->leaves(hit.geomID, hit.primID, front);
    if (smoothEscapes_.leaves(hit.geomID, hit.primID)) return true;
    const auto& mirrors = outlines_[hit.geomID].mirrorOf;
    if (mirrors.empty()) return false;
    const std::int32_t m = mirrors[hit.primID];
    return m >= 0 && escapes_[hit.geomID][static_cast<std::size_t>(m)] != 0;
  }

  const RayScene& scene_;
  const Spacecraft& craft_;
  const std::vector<Optics>& optics_;
  const InfraredTables& infrared_;
  const std::vector<OutlineMesh>& outlines_;
  const std::vector<std::vector<char>>& escapes_;
  const SmoothLeaveProof& smoothEscapes_;
  const PixelArray& pa_;
  const TraceSettings& settings_;
  bool recordHits_;
  bool tallyFacets_;  // TraceExecution::tallyFacets
  double pixelPower_W_;
  double infraredPixelPower_W_;  // of the infrared response's pixel paths (TraceSettings::infraredResponse), else 0
  const ParameterIndex* partials_;
  const DerivativeEscapes* derivativeEscapes_;
  const CurvedLeaveProof* curvedEscapes_;
  std::size_t partialRoom_;  // power-derivative entries a path can have: one per hit (its reflection, or the one the limit cuts)
  std::vector<unsigned char> curvedOf_;  // per component: a curved shape (curved())
  bool anyCurved_ = false;               // any is (Refined)
  bool instanced_ = false;               // some articulation is an instance (settleTies)
  bool settlesTies_ = false;             // RayScene::settlesTies
  float dirF_[3];                        // the array's direction in float, as the primary rays are cast
  std::vector<std::vector<TalliedSide>> sides_;  // per component, per part: the sides the tally takes (tallySideOf)
  std::vector<std::vector<TalliedDisc>> discs_;  // per component, per part: the discs and rings follow() strikes (tallyDiscOf)
};

}  // namespace pixsrp::detail
