#pragma once
#include <ostream>
#include <vector>

#include "pixsrp/trace/srp_result.h"

namespace pixsrp {

/// Binary little-endian PLY point cloud of hits (see docs/tables.md): x y z nx ny nz (float), bounce (uchar),
/// component (int), fx fy fz (float, N). Opens in MeshLab, CloudCompare and ParaView.
void writeHitCloudPly(std::ostream& out, const std::vector<HitRecord>& hits);

}  // namespace pixsrp
