#pragma once
// A record of the secondary rays the tracer casts (internal): the benches' yardstick of
// docs/speed.md casts the very same rays in a plain loop. Off (null) unless a bench sets it;
// PathTracer::follow reads it once for each set of up to 16 rays it casts.
#include <atomic>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp::detail {

struct SecondaryRayLog {
  /// Per OpenMP thread (omp_get_thread_num), sized by whoever sets the log: each ray's origin and
  /// direction in B, 6 numbers a ray.
  std::vector<std::vector<double>> perThread;
  /// Appends one ray to the calling thread's record.
  void add(const Vec3& origin_B, const Vec3& dir_B);
};

/// The log PathTracer::follow appends its rays to, or null (always, outside the benches).
extern std::atomic<SecondaryRayLog*> secondaryRayLog;

}  // namespace pixsrp::detail
