#pragma once
// Force and torque sums of a part of the pixel array (internal). Partial sums are combined in a
// fixed order so that results do not depend on the thread count.
#include <cstdint>
#include <vector>

#include "pixsrp/trace/srp_result.h"

namespace pixsrp::detail {

/// One hit as the path tracer books it into a sink (Accumulator, PathRecorder): the surface it
/// struck and what it did there.
struct PathStep {
  unsigned instID, geomID, surfaceID;  // surfaceID: flat facet of a mesh, or part of a curved shape
  bool front;                          // the front side was lit
  bool curved;                         // a curved shape's part
  int bounce;                          // 0 = primary
  Vec3 force_N, torque_Nm;             // torque about the centre of mass
  double incident_W, absorbed_W;       // power arriving, and absorbed here
};

/// Aligned to a cache line so that threads filling neighbouring partial sums do not share one.
struct alignas(64) Accumulator {
  struct PerComponent {
    Vec3 force_N = Vec3::Zero();
    Vec3 torque_Nm = Vec3::Zero();
    std::uint64_t hits = 0;
    double incident_W = 0.0;
    double absorbed_W = 0.0;
  };

  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
  std::uint64_t rays = 0;
  std::uint64_t primaryRays = 0;
  std::uint64_t samples = 0;  // primary rays of adaptive samples (the rest are pixels)
  std::vector<std::uint64_t> hitsPerBounce;
  std::vector<PerComponent> components;
  std::vector<HitRecord> hits;
  double absorbed_W = 0.0;
  double escaped_W = 0.0;
  double untraced_W = 0.0;

  void reset(std::size_t componentCount, int bounces) {
    force_N.setZero();
    torque_Nm.setZero();
    rays = 0;
    primaryRays = 0;
    samples = 0;
    absorbed_W = escaped_W = untraced_W = 0.0;
    hitsPerBounce.assign(static_cast<std::size_t>(bounces) + 1, 0);
    components.assign(componentCount, {});
    hits.clear();
  }

  /// One hit, or `count` pixels' worth of the same hit when an adaptive block adds a sample in.
  void addHit(int component, int bounce, const Vec3& force, const Vec3& torque, double incident_W, double absorbedHere_W,
              std::uint64_t count = 1) {
    force_N += force;
    torque_Nm += torque;
    absorbed_W += absorbedHere_W;
    hitsPerBounce[bounce] += count;
    auto& c = components[component];
    c.force_N += force;
    c.torque_Nm += torque;
    c.incident_W += incident_W;
    c.absorbed_W += absorbedHere_W;
    c.hits += count;
  }

  // The sink interface of the path tracer (as PathRecorder): hits summed straight in.
  static constexpr bool kRecordsHits = true;
  void hit(const PathStep& s) { addHit(static_cast<int>(s.geomID), s.bounce, s.force_N, s.torque_Nm, s.incident_W, s.absorbed_W); }
  void escaped(double w) { escaped_W += w; }
  void untraced(double w) { untraced_W += w; }
  void ray(bool primary) {
    ++rays;
    if (primary) ++primaryRays;
  }

  /// Becomes a copy of `o`'s sums and takes its hit records without copying them.
  void takeFrom(Accumulator& o) {
    std::vector<HitRecord> records = std::move(o.hits);
    o.hits.clear();
    *this = o;
    hits = std::move(records);
  }

  void add(const Accumulator& o) {
    force_N += o.force_N;
    torque_Nm += o.torque_Nm;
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
    }
    hits.insert(hits.end(), o.hits.begin(), o.hits.end());
  }
};

}  // namespace pixsrp::detail
