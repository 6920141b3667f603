// Torque of a plate offset from the centre of mass. Under uniform pressure the resultant of a
// fully lit flat plate acts at its centroid c, so T = (c - com) x F with F the flat-plate force.
#include <fmt/format.h>

#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

TEST(Torque, OffsetPlateIsRCrossF) {
  const Vec3 centroid(2.0, 1.0, 0.5), com(0.1, -0.3, 0.2);
  const Vec3 n = Vec3(0.3, 0.2, 1.0).normalized();
  const Vec3 sun = Vec3(-0.2, 0.4, 1.0).normalized();
  const Optics o{0.6, 0.5};
  const SrpModel model(craftOf({squarePlate(centroid, n, 1.0, Vec3(1, 0.5, 0))}, {o}, {{0, 0}}, 50.0, com));
  const Vec3 force = flatPlateForce(1.0, n, sun, o);
  const Vec3 want = (centroid - com).cross(force);
  std::vector<double> errors;
  for (double pitch : {8e-3, 2e-3, 1e-3}) {
    TraceSettings s;
    s.pitch_m = pitch;
    const SrpResult r = model.compute(sun, s);
    errors.push_back(relErr(r.torque_Nm, want));
    EXPECT_LT(relErr(r.components[0].torque_Nm, r.torque_Nm), 1e-12);
    EXPECT_LT(relErr(r.accel_mps2 * 50.0, r.force_N), 1e-12);
  }
  SCOPED_TRACE(fmt::format("torque errors {:.2e} {:.2e} {:.2e}", errors[0], errors[1], errors[2]));
  EXPECT_LT(errors[2], 1e-3);
  EXPECT_LT(errors[2], 0.5 * errors[0]);
}

}  // namespace
}  // namespace pixsrp::test
