// An orbit-determination-style user of pixsrp::eval alone: load a table once, evaluate it.
#include <cstdio>

#include "pixsrp/eval/srp_lookup.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const pixsrp::eval::SrpLookup table = pixsrp::eval::SrpLookup::load(argv[1]);
  const pixsrp::eval::SrpValue v = table.atSun(pixsrp::Vec3(0.6, 0.0, 0.8), 1.02 * pixsrp::kAstronomicalUnit_m);
  std::printf("accel_mps2 %.6e %.6e %.6e\n", v.accel_mps2.x(), v.accel_mps2.y(), v.accel_mps2.z());
  return v.accel_mps2.norm() > 0.0 ? 0 : 1;
}
