#include "trace/ray_log.h"

#include <omp.h>

namespace pixsrp::detail {

std::atomic<SecondaryRayLog*> secondaryRayLog{nullptr};

void SecondaryRayLog::add(const Vec3& origin_B, const Vec3& dir_B) {
  std::vector<double>& mine = perThread.at(static_cast<std::size_t>(omp_get_thread_num()));
  mine.insert(mine.end(), {origin_B.x(), origin_B.y(), origin_B.z(), dir_B.x(), dir_B.y(), dir_B.z()});
}

}  // namespace pixsrp::detail
