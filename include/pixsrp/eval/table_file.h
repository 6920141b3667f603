#pragma once
// Reading the tables pixsrp writes (see docs/tables.md CSV, 4.2 Fourier JSON), for pixsrp::eval. This part
// of pixsrp depends on Eigen alone: no Embree, assimp or CGAL.
#include <map>
#include <string>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp::eval {

/// A CSV table as written by `pixsrp eps`, `grid` or `dirs`.
struct TableFile {
  struct Row {
    double label0 = 0.0, label1 = 0.0;  // lat_deg, lon_deg; or eps_deg, perturb_deg
    Vec3 sun_B = Vec3::Zero();
    Vec3 force_N = Vec3::Zero();
    Vec3 accel_mps2 = Vec3::Zero();
    Vec3 torque_Nm = Vec3::Zero();
  };
  std::string kind;                          // "eps", "latlon_grid" or "directions"
  double step_deg = 0.0;                     // grids and EPS sweeps
  double mass_kg = 0.0;                      // 0 when the file does not say
  std::map<std::string, std::string> metadata;  // every `# key: value` line
  std::vector<Row> rows;
};

/// Parses CSV text; throws pixsrp::InputError naming `fileName` and the line.
TableFile parseCsvTable(const std::string& text, const std::string& fileName);

/// Fourier coefficients of docs/tables.md (acceleration in m/s^2 at 1 AU against eps in radians).
struct FourierFile {
  int order = 0;
  Vec3 a0 = Vec3::Zero();
  std::vector<Vec3> a, b;
  double mass_kg = 0.0;
  double flux_Wpm2 = 0.0;  // of the table it was fitted to; 0 when the file does not say
  double perturb_deg = 0.0;
  Vec3 rms_mps2 = Vec3::Zero(), maxResidual_mps2 = Vec3::Zero();
};

FourierFile parseFourierJson(const std::string& text, const std::string& fileName);

/// The whole of a file; throws pixsrp::InputError if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace pixsrp::eval
