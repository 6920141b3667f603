// The hit point cloud (see docs/tables.md): a binary PLY whose records hold what the tracer recorded.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "pixsrp/tables/hit_cloud.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

TEST(HitCloud, RecordsMatchTheHits) {
  TraceSettings s;
  s.pitch_m = 0.05;
  TraceExecution run;
  run.recordHits = true;
  const SrpModel model(craftOf({makeBox(Vec3::Zero(), Vec3::Ones())}, {Optics{0.5, 1.0}}, {{0, 0}}));
  const SrpResult r = model.compute(Vec3(1, 1, 1).normalized(), s, run);
  ASSERT_EQ(r.hits.size(), r.hitsPerBounce[0]);  // a convex box: primary hits only
  Vec3 sum = Vec3::Zero();
  for (const auto& h : r.hits) sum += h.force_N;
  EXPECT_LT(relErr(sum, r.force_N), 1e-12);

  std::stringstream out;
  writeHitCloudPly(out, r.hits);
  const std::string text = out.str();
  const std::string endHeader = "end_header\n";
  const std::size_t body = text.find(endHeader) + endHeader.size();
  EXPECT_NE(text.find("element vertex " + std::to_string(r.hits.size()) + "\n"), std::string::npos);
  ASSERT_EQ(text.size() - body, r.hits.size() * 41);
  float xyz[3];
  std::int32_t component = -1;
  std::memcpy(xyz, text.data() + body, sizeof xyz);
  std::memcpy(&component, text.data() + body + 25, sizeof component);
  EXPECT_NEAR(xyz[0], r.hits[0].point_B.x(), 1e-6);
  EXPECT_NEAR(xyz[2], r.hits[0].point_B.z(), 1e-6);
  EXPECT_EQ(component, 0);
  EXPECT_EQ(static_cast<int>(text[body + 24]), 0);  // bounce level
}

}  // namespace
}  // namespace pixsrp::test
