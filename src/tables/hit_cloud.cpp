#include "pixsrp/tables/hit_cloud.h"

#include <bit>
#include <cstring>

namespace pixsrp {

static_assert(std::endian::native == std::endian::little, "the PLY writer assumes a little-endian machine");

void writeHitCloudPly(std::ostream& out, const std::vector<HitRecord>& hits) {
  out << "ply\nformat binary_little_endian 1.0\ncomment pixsrp hit point cloud: bounce 0 = primary\n"
      << "element vertex " << hits.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property float nx\nproperty float ny\nproperty float nz\n"
      << "property uchar bounce\nproperty int component\n"
      << "property float fx\nproperty float fy\nproperty float fz\nend_header\n";
  constexpr std::size_t kRecord = 6 * 4 + 1 + 4 + 3 * 4;
  char record[kRecord];
  for (const auto& h : hits) {
    float head[6] = {static_cast<float>(h.point_B.x()),  static_cast<float>(h.point_B.y()),
                     static_cast<float>(h.point_B.z()),  static_cast<float>(h.normal_B.x()),
                     static_cast<float>(h.normal_B.y()), static_cast<float>(h.normal_B.z())};
    const unsigned char bounce = static_cast<unsigned char>(h.bounce);
    const std::int32_t component = h.component;
    float force[3] = {static_cast<float>(h.force_N.x()), static_cast<float>(h.force_N.y()), static_cast<float>(h.force_N.z())};
    std::memcpy(record, head, sizeof head);
    std::memcpy(record + 24, &bounce, 1);
    std::memcpy(record + 25, &component, 4);
    std::memcpy(record + 29, force, sizeof force);
    out.write(record, kRecord);
  }
}

}  // namespace pixsrp
