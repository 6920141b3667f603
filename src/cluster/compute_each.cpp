#include "cluster/compute_each.h"

#include <omp.h>

#include <atomic>
#include <exception>
#include <mutex>

namespace pixsrp::detail {

void computeEach(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
                 const TraceExecution& execution, const std::function<std::optional<std::size_t>()>& next,
                 const std::function<void(std::size_t, const SrpResult*)>& done, bool wholeDirections,
                 const std::function<void()>& onFailure) {
  for (const auto& [sun_B, articulationSun_B] : directions) validateTrace(sun_B, articulationSun_B, settings);
  const int threads = execution.threads > 0 ? execution.threads : omp_get_max_threads();
  TraceExecution each = execution;
  each.progress = nullptr;
  each.recordHits = false;
  if (wholeDirections) each.threads = 1;
  std::exception_ptr failure;
  std::atomic<bool> failed = false;
  std::mutex handOut, report, failing;
  const auto work = [&] {
    for (;;) {
      std::optional<std::size_t> i;
      {
        std::lock_guard<std::mutex> lock(handOut);
        if (!failed) i = next();
      }
      if (!i) return;
      std::optional<SrpResult> r;
      try {
        r = model.compute(directions.at(*i).first, directions[*i].second, settings, each);
      } catch (const TraceCancelled&) {
      } catch (...) {
        std::lock_guard<std::mutex> lock(failing);
        if (!failure) {
          failure = std::current_exception();
          failed = true;
          if (onFailure) onFailure();
        }
        continue;
      }
      std::lock_guard<std::mutex> lock(report);
      done(*i, r ? &*r : nullptr);
    }
  };
  if (wholeDirections) {
#pragma omp parallel num_threads(threads)
    work();
  } else {
    work();  // each direction in parallel over its blocks
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace pixsrp::detail
