// Loads the bundled model and computes one direction through the installed library.
#include <cstdio>

#include "pixsrp/pixsrp.h"  // the umbrella header, as a user includes it

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const pixsrp::SrpModel model(pixsrp::loadSpacecraft(argv[1]));
  pixsrp::TraceSettings settings;
  settings.pitch_m = 0.02;
  const pixsrp::SrpResult r = model.compute(pixsrp::sunFromEps(45.0), settings);
  std::printf("force_N %.6e %.6e %.6e\n", r.force_N.x(), r.force_N.y(), r.force_N.z());
  return r.force_N.norm() > 0.0 ? 0 : 1;
}
