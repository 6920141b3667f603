#pragma once
// A light path recorded instead of summed (internal): what the adaptive pixel array traces at a
// sample point, to compare with its neighbours' paths and to add in with a weight.
#include <cstdint>
#include <vector>

#include "trace/accumulator.h"

namespace pixsrp::detail {

/// Where one sample's path lies in the pool of steps, and what left it.
struct SamplePath {
  std::uint32_t first = 0, count = 0;
  double escaped_W = 0.0, untraced_W = 0.0;
  std::uint32_t rays = 0;
  Vec3 force_N = Vec3::Zero(), torque_Nm = Vec3::Zero();
  bool curved = false;  // some step struck a curved surface
  bool smoothMesh = false;  // some step struck a smooth surface of a mesh (interpolated normals)
  std::uint32_t termFirst = 0, termCount = 0;  // its derivative terms (partials on), in their pool
};

/// The sink the path tracer writes a sample into: steps go to a run of slots the tracer sets
/// aside for the path (as many as it can have hits).
class PathRecorder {
 public:
  PathRecorder() = default;
  /// `terms`: where the path's derivative terms go (partials on), or null; `infrared`: where its
  /// steps' infrared responses go (TraceSettings::infraredResponse), or null.
  PathRecorder(PathStep* slots, SamplePath& path, std::vector<PartialTerm>* terms = nullptr, std::vector<InfraredHit>* infrared = nullptr)
      : slots_(slots), path_(&path), terms_(terms), infrared_(infrared) {}
  void hit(const PathStep& step) {
    slots_[path_->count++] = step;
    path_->force_N += step.force_N;
    path_->torque_Nm += step.torque_Nm;
    if (step.thermal) {
      path_->force_N += step.thermalForce_N;
      path_->torque_Nm += step.thermalTorque_Nm;
    }
    path_->curved = path_->curved || step.curved;
    path_->smoothMesh = path_->smoothMesh || step.smoothMesh;
  }
  /// The infrared response of the step just recorded. Refinement follows it too.
  void infrared(const InfraredHit& h) {
    slots_[path_->count - 1].infrared = static_cast<std::uint32_t>(infrared_->size());
    infrared_->push_back(h);
    path_->force_N += h.force_N;
    path_->torque_Nm += h.torque_Nm;
  }
  void escaped(double w) { path_->escaped_W += w; }
  void untraced(double w) { path_->untraced_W += w; }
  void ray(bool) { ++path_->rays; }
  void partial(const PartialTerm& t) {
    terms_->push_back(t);
    ++path_->termCount;
  }
  static constexpr bool kRecordsHits = false;

 private:
  PathStep* slots_ = nullptr;
  SamplePath* path_ = nullptr;
  std::vector<PartialTerm>* terms_ = nullptr;
  std::vector<InfraredHit>* infrared_ = nullptr;
};

/// Whether two paths strike the same surfaces, on the same sides, in the same order, and end
/// the same way.
inline bool sameSurfaces(const std::vector<PathStep>& pool, const SamplePath& a, const SamplePath& b) {
  if (a.count != b.count || (a.escaped_W > 0.0) != (b.escaped_W > 0.0) || (a.untraced_W > 0.0) != (b.untraced_W > 0.0)) return false;
  for (std::uint32_t k = 0; k < a.count; ++k) {
    const PathStep& x = pool[a.first + k];
    const PathStep& y = pool[b.first + k];
    if (x.instID != y.instID || x.geomID != y.geomID || x.surfaceID != y.surfaceID || x.front != y.front) return false;
  }
  return true;
}

/// Adds a recorded path into the sums, its force, torque and power scaled by `weight` (in pixels)
/// and its hits counted `count` times.
/// Its derivative terms (partials on) come from `terms`, and its steps' infrared responses from
/// `infrared`, with the same weight.
inline void addPath(const std::vector<PathStep>& pool, const std::vector<PartialTerm>& terms, const std::vector<InfraredHit>& infrared,
                    const SamplePath& p, double weight, std::uint64_t count, Accumulator& acc) {
  for (std::uint32_t k = 0; k < p.count; ++k) {
    const PathStep& step = pool[p.first + k];
    acc.addHit(step, weight, count);
    if (step.infrared != PathStep::kNoInfrared) acc.addInfrared(infrared[step.infrared], weight);
  }
  for (std::uint32_t k = 0; k < p.termCount; ++k) acc.addPartial(terms[p.termFirst + k], weight);
  acc.escaped_W += weight * p.escaped_W;
  acc.untraced_W += weight * p.untraced_W;
}

}  // namespace pixsrp::detail
