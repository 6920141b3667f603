// Loads the bundled model and computes one direction through the installed library.
#include <cstdio>

#include "pixsrp/spacecraft_loader.h"
#include "pixsrp/srp_model.h"
#include "pixsrp/sun.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const pixsrp::SrpModel model(pixsrp::loadSpacecraft(argv[1]));
  pixsrp::TraceSettings settings;
  settings.pitch_m = 0.02;
  const pixsrp::SrpResult r = model.compute(pixsrp::sunFromEps(45.0), settings);
  std::printf("force_N %.6e %.6e %.6e\n", r.force_N.x(), r.force_N.y(), r.force_N.z());
  return r.force_N.norm() > 0.0 ? 0 : 1;
}
