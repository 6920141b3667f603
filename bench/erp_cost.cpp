// pixsrp ERP bench (issue 20's targets, docs/earth-radiation.md): one Earth radiation geometry of
// a model against one SRP direction at the same pitch (the SRP directions of the same EPS angles,
// interleaved so that the machine's drifting speed falls on both alike), the accuracy of the
// cap's rules against a fine one, and the yaw-steered EPS table at 1 deg. Prints figures; asserts
// nothing. Arguments: [MODEL] [PITCH] [ALTITUDE_KM] [TABLE_STEP_DEG] (0 = no table).
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "pixsrp/earth/earth_radiation.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sun.h"
#include "pixsrp/units.h"

int main(int argc, char** argv) {
  using namespace pixsrp;
  using Clock = std::chrono::steady_clock;
  const std::string modelPath = argc > 1 ? argv[1] : PIXSRP_MODELS "/gnss_boxwing.yaml";
  const double pitch_m = argc > 2 ? parseLength_m(argv[2]) : 5e-3;
  const double altitude_km = argc > 3 ? std::stod(argv[3]) : 20200.0;
  const double tableStep = argc > 4 ? std::stod(argv[4]) : 1.0;
  const SrpModel model(loadSpacecraft(modelPath));
  TraceSettings s;
  s.pitch_m = pitch_m;
  const EarthModel earth = EarthModel::uniform();
  fmt::print("model: {}  pitch: {} m  altitude: {} km  threads: {}\n", modelPath, pitch_m, altitude_km, omp_get_max_threads());

  // One geometry against one SRP direction, over seven EPS angles.
  double srp = 0.0, erp = 0.0;
  std::size_t directions = 0;
  const std::vector<double> angles{10, 40, 70, 90, 110, 140, 170};
  for (double eps : angles) {
    const Vec3 sun = sunFromEps(eps);
    auto t0 = Clock::now();
    (void)model.compute(sun, s);
    srp += std::chrono::duration<double>(Clock::now() - t0).count();
    ErpGeometry g;
    g.altitude_m = altitude_km * 1e3;
    g.sun_B = sun;
    t0 = Clock::now();
    const ErpResult r = computeEarthRadiation(model, g, earth, s);
    erp += std::chrono::duration<double>(Clock::now() - t0).count();
    directions += r.nodes;
  }
  const double n = static_cast<double>(angles.size());
  fmt::print("one SRP direction {:.4f} s; one ERP geometry (7 x 8 rule, {:.0f} directions) {:.3f} s: {:.1f}x (target < 20x)\n", srp / n,
             static_cast<double>(directions) / n, erp / n, erp / srp);

  // The rules against a fine one, at one EPS angle.
  ErpGeometry g;
  g.altitude_m = altitude_km * 1e3;
  g.sun_B = sunFromEps(70.0);
  const ErpResult fine = computeEarthRadiation(model, g, earth, s, {56, 64});
  for (const CapRule rule : {CapRule{7, 4}, CapRule{7, 8}, CapRule{14, 16}, CapRule{28, 32}}) {
    const ErpResult r = computeEarthRadiation(model, g, earth, s, rule);
    fmt::print("rule {:2d} x {:2d}: {:4d} directions {:7.3f} s, error {:.2e} (estimate {:.2e}) against 56 x 64\n", rule.rings,
               rule.azimuths, r.nodes, r.seconds, (r.total.force_N - fine.total.force_N).norm() / fine.total.force_N.norm(),
               r.estimatedError_N / r.total.force_N.norm());
  }

  // pixsrp::eval's lookup of a response table (traced at 8 cm: the evaluation's cost does not
  // depend on the pitch), one geometry at a time.
  {
    TraceSettings coarse = s;
    coarse.pitch_m = 8e-2;
    const ErpLookup lookup(buildErpResponse(model, coarse, altitude_km * 1e3, {}));
    const int evaluations = 20000;
    Vec3 sum = Vec3::Zero();
    const auto t0 = Clock::now();
    for (int i = 0; i < evaluations; ++i)
      sum += lookup.atBody(sunFromEps(180.0 * i / evaluations), altitude_km * 1e3 * (1.0 + 0.1 * i / evaluations), earth, Vec3::UnitY(), 1361.0).accel_mps2;
    const double us = std::chrono::duration<double>(Clock::now() - t0).count() / evaluations * 1e6;
    fmt::print("ErpLookup::atBody: {:.1f} us per geometry ({} array angles x {} directions in the table; checksum {:.3e})\n", us,
               lookup.table().articulation_deg.size(), lookup.table().grid.rings * lookup.table().grid.azimuths, sum.norm());
  }

  if (tableStep > 0.0) {
    const auto t0 = Clock::now();
    const auto rows = earthRadiationEpsTable(model, altitude_km * 1e3, tableStep, earth, s);
    fmt::print("EPS table at {} deg: {} rows in {:.1f} s (target < 300 s)\n", tableStep, rows.size(),
               std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return 0;
}
