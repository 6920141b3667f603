#pragma once
// Force and torque sums of a part of the pixel array (internal). Partial sums are combined in a
// fixed order so that results do not depend on the thread count.
#include <cstdint>
#include <vector>

#include "pixsrp/trace/srp_result.h"
#include "trace/path_partials.h"

namespace pixsrp::detail {

/// One hit as the path tracer books it into a sink (Accumulator, PathRecorder): the surface it
/// struck and what it did there.
struct PathStep {
  unsigned instID, geomID, surfaceID;  // surfaceID: flat facet or smooth surface of a mesh, or part of a curved shape
  unsigned primID;                     // the triangle (or part) itself
  bool front;                          // the front side was lit
  bool curved;                         // a curved shape's part, or a smooth surface of a mesh
  int bounce;                          // 0 = primary
  Vec3 force_N, torque_Nm;             // of the light's momentum; torque about the centre of mass
  double incident_W, absorbed_W;       // power arriving, and absorbed here
  Vec3 thermalForce_N = Vec3::Zero();  // of the heat re-emitted here, or of an infrared ray's momentum
  Vec3 thermalTorque_Nm = Vec3::Zero();
  double emitted_W = 0.0;              // re-emitted because of this hit (thermal models)
  double pooled_W = 0.0;               // of which to the component's one temperature (isothermal)
  bool thermal = false;                // the thermal fields are set: a re-radiating hit, or infrared
  bool emitterRay = false;             // infrared of an emitter: its momentum is the emitters' part
  bool smoothMesh = false;             // a smooth surface of a mesh (curved too)
  /// Where a recorded step's InfraredHit is in its recorder's pool (PathRecorder), else kNoInfrared.
  std::uint32_t infrared = kNoInfrared;
  static constexpr std::uint32_t kNoInfrared = ~std::uint32_t{0};
};

/// The infrared response of one hit (TraceSettings::infraredResponse): the same hit of infrared
/// light of the same power, the side's infrared optics in the kernel; its momentum and the recoil
/// of the heat it leaves, and the heat an isothermal component pools of it. Booked beside its
/// PathStep (sink.infrared() right after sink.hit()), and only when the response is traced, so
/// that a step stays small on the ordinary trace's hot path.
struct InfraredHit {
  unsigned geomID;
  Vec3 force_N, torque_Nm;
  double pooled_W;
};

/// Aligned to a cache line so that threads filling neighbouring partial sums do not share one.
struct alignas(64) Accumulator {
  struct PerComponent {
    Vec3 force_N = Vec3::Zero();
    Vec3 torque_Nm = Vec3::Zero();
    std::uint64_t hits = 0;
    double incident_W = 0.0;
    double absorbed_W = 0.0;
    Vec3 thermalForce_N = Vec3::Zero();  // thermal re-radiation (the totals are summed from these)
    Vec3 thermalTorque_Nm = Vec3::Zero();
    double emitted_W = 0.0;
    double pooled_W = 0.0;  // absorbed sunlight an isothermal component radiates from all of it
    Vec3 emitterForce_N = Vec3::Zero();  // of emitters' rays that strike it (thermal rays on)
    Vec3 emitterTorque_Nm = Vec3::Zero();
    double infraredPooled_W = 0.0;  // of the infrared response, pooled by an isothermal component
  };

  Vec3 force_N = Vec3::Zero();  // reflection: the momentum of the sunlight
  Vec3 torque_Nm = Vec3::Zero();
  Vec3 infraredForce_N = Vec3::Zero();  // the infrared response (TraceSettings::infraredResponse)
  Vec3 infraredTorque_Nm = Vec3::Zero();
  std::uint64_t rays = 0;
  std::uint64_t primaryRays = 0;
  std::uint64_t samples = 0;  // primary rays of adaptive samples (the rest are pixels)
  std::vector<std::uint64_t> hitsPerBounce;
  std::vector<PerComponent> components;
  std::vector<HitRecord> hits;
  double absorbed_W = 0.0;
  double escaped_W = 0.0;
  double untraced_W = 0.0;
  // Estimation partials (TraceSettings::partials): per parameter, and the power pooled in each
  // component [component x parameters + parameter].
  std::vector<PartialSums> partials;
  std::vector<double> pooledPartials_W;

  void reset(std::size_t componentCount, int bounces, std::size_t parameters = 0) {
    force_N.setZero();
    torque_Nm.setZero();
    infraredForce_N.setZero();
    infraredTorque_Nm.setZero();
    rays = 0;
    primaryRays = 0;
    samples = 0;
    absorbed_W = escaped_W = untraced_W = 0.0;
    hitsPerBounce.assign(static_cast<std::size_t>(bounces) + 1, 0);
    components.assign(componentCount, {});
    hits.clear();
    partials.assign(parameters, {});
    pooledPartials_W.assign(parameters > 0 ? componentCount * parameters : 0, 0.0);
  }

  /// One derivative term, with the weight of the sample it belongs to.
  void addPartial(const PartialTerm& t, double weight) {
    PartialSums& p = partials[t.param];
    p.reflectionForce_N += weight * t.reflectionForce_N;
    p.reflectionTorque_Nm += weight * t.reflectionTorque_Nm;
    if (t.thermal) {
      p.thermalForce_N += weight * t.thermalForce_N;
      p.thermalTorque_Nm += weight * t.thermalTorque_Nm;
    }
    if (t.pooled_W != 0.0) pooledPartials_W[t.component * partials.size() + t.param] += weight * t.pooled_W;
  }
  /// The same, unweighted (the uniform array).
  void partial(const PartialTerm& t) {
    PartialSums& p = partials[t.param];
    p.reflectionForce_N += t.reflectionForce_N;
    p.reflectionTorque_Nm += t.reflectionTorque_Nm;
    if (t.thermal) {
      p.thermalForce_N += t.thermalForce_N;
      p.thermalTorque_Nm += t.thermalTorque_Nm;
    }
    if (t.pooled_W != 0.0) pooledPartials_W[t.component * partials.size() + t.param] += t.pooled_W;
  }

  /// One hit, summed straight in (the uniform array's hot path: no weights to multiply by).
  void addHit(const PathStep& s) {
    force_N += s.force_N;
    torque_Nm += s.torque_Nm;
    absorbed_W += s.absorbed_W;
    ++hitsPerBounce[s.bounce];
    auto& c = components[s.geomID];
    c.force_N += s.force_N;
    c.torque_Nm += s.torque_Nm;
    c.incident_W += s.incident_W;
    c.absorbed_W += s.absorbed_W;
    ++c.hits;
    if (s.thermal) addThermal(c, s, 1.0);
  }

  /// `count` pixels' worth of the same hit, when an adaptive block adds a sample in with `weight`.
  void addHit(const PathStep& s, double weight, std::uint64_t count) {
    force_N += weight * s.force_N;
    torque_Nm += weight * s.torque_Nm;
    absorbed_W += weight * s.absorbed_W;
    hitsPerBounce[s.bounce] += count;
    auto& c = components[s.geomID];
    c.force_N += weight * s.force_N;
    c.torque_Nm += weight * s.torque_Nm;
    c.incident_W += weight * s.incident_W;
    c.absorbed_W += weight * s.absorbed_W;
    c.hits += count;
    if (s.thermal) addThermal(c, s, weight);
  }

  /// The infrared response of a hit, `weight` pixels' worth (1 on the uniform array).
  void addInfrared(const InfraredHit& h, double weight) {
    infraredForce_N += weight * h.force_N;
    infraredTorque_Nm += weight * h.torque_Nm;
    components[h.geomID].infraredPooled_W += weight * h.pooled_W;
  }

  // The sink interface of the path tracer (as PathRecorder): hits summed straight in.
  static constexpr bool kRecordsHits = true;
  void hit(const PathStep& s) { addHit(s); }
  void infrared(const InfraredHit& h) { addInfrared(h, 1.0); }
  void escaped(double w) { escaped_W += w; }
  void untraced(double w) { untraced_W += w; }
  void ray(bool primary) {
    ++rays;
    if (primary) ++primaryRays;
  }
  /// The same as `n` calls of ray(true).
  void countPrimaryRays(std::uint64_t n) {
    rays += n;
    primaryRays += n;
  }

  /// Becomes a copy of `o`'s sums and takes its hit records without copying them.
  void takeFrom(Accumulator& o) {
    std::vector<HitRecord> records = std::move(o.hits);
    o.hits.clear();
    *this = o;
    hits = std::move(records);
  }

  static void addThermal(PerComponent& c, const PathStep& s, double weight) {
    if (s.emitterRay) {
      c.emitterForce_N += weight * s.thermalForce_N;
      c.emitterTorque_Nm += weight * s.thermalTorque_Nm;
      return;
    }
    c.thermalForce_N += weight * s.thermalForce_N;
    c.thermalTorque_Nm += weight * s.thermalTorque_Nm;
    c.emitted_W += weight * s.emitted_W;
    c.pooled_W += weight * s.pooled_W;
  }

  void add(const Accumulator& o) {
    force_N += o.force_N;
    torque_Nm += o.torque_Nm;
    infraredForce_N += o.infraredForce_N;
    infraredTorque_Nm += o.infraredTorque_Nm;
    rays += o.rays;
    primaryRays += o.primaryRays;
    samples += o.samples;
    absorbed_W += o.absorbed_W;
    escaped_W += o.escaped_W;
    untraced_W += o.untraced_W;
    for (std::size_t i = 0; i < hitsPerBounce.size(); ++i) hitsPerBounce[i] += o.hitsPerBounce[i];
    for (std::size_t i = 0; i < components.size(); ++i) {
      components[i].force_N += o.components[i].force_N;
      components[i].torque_Nm += o.components[i].torque_Nm;
      components[i].hits += o.components[i].hits;
      components[i].incident_W += o.components[i].incident_W;
      components[i].absorbed_W += o.components[i].absorbed_W;
      components[i].thermalForce_N += o.components[i].thermalForce_N;
      components[i].thermalTorque_Nm += o.components[i].thermalTorque_Nm;
      components[i].emitted_W += o.components[i].emitted_W;
      components[i].pooled_W += o.components[i].pooled_W;
      components[i].emitterForce_N += o.components[i].emitterForce_N;
      components[i].emitterTorque_Nm += o.components[i].emitterTorque_Nm;
      components[i].infraredPooled_W += o.components[i].infraredPooled_W;
    }
    hits.insert(hits.end(), o.hits.begin(), o.hits.end());
    for (std::size_t i = 0; i < partials.size(); ++i) {
      partials[i].reflectionForce_N += o.partials[i].reflectionForce_N;
      partials[i].reflectionTorque_Nm += o.partials[i].reflectionTorque_Nm;
      partials[i].thermalForce_N += o.partials[i].thermalForce_N;
      partials[i].thermalTorque_Nm += o.partials[i].thermalTorque_Nm;
    }
    for (std::size_t i = 0; i < pooledPartials_W.size(); ++i) pooledPartials_W[i] += o.pooledPartials_W[i];
  }
};

}  // namespace pixsrp::detail
