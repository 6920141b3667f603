#pragma once
// pixsrp::eval (SPEC 5): load an SRP table once, then evaluate it as an orbit-determination code
// does: for a Sun direction in the body frame (or an EPS angle) and a Sun distance, thread-safe
// (every evaluation is const) and without allocating.
#include <string>
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/vec.h"

namespace pixsrp::eval {

struct SrpValue {
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
  bool hasTorque = false;
};

class SrpLookup {
 public:
  enum class Kind { LatLonGrid, Eps, Fourier };

  /// Reads a CSV table (`pixsrp grid` or `pixsrp eps`) or a Fourier model (JSON), by content.
  /// Throws pixsrp::InputError on a file it cannot use.
  static SrpLookup load(const std::string& path);
  static SrpLookup fromCsv(const std::string& text, const std::string& fileName);
  static SrpLookup fromFourierJson(const std::string& text, const std::string& fileName);
  /// A SPAD file holds area vectors F / P; forces are taken at 1 AU with P = 1361 W/m^2 / c, and
  /// the mass must be given at evaluation (SPAD files hold none).
  static SrpLookup fromSpad(const std::string& text, const std::string& fileName);

  Kind kind() const { return kind_; }
  /// The table's own mass [kg], 0 if it has none.
  double mass_kg() const { return mass_kg_; }

  /// Grids: bilinear in (lon, lat) between the four nodes around the Sun's direction, continuous
  /// across lon +-180 and at the poles (a pole row is one direction). Equal to the node value at a
  /// node, as GMAT's SPAD interpolation is. `mass_kg` = 0 uses the table's mass. Forces scale as
  /// (AU / r)^2.
  SrpValue atSun(const Vec3& sun_B, double distance_m = kAstronomicalUnit_m, double mass_kg = 0.0) const;
  SrpValue atLatLon(double lat_deg, double lon_deg, double distance_m = kAstronomicalUnit_m, double mass_kg = 0.0) const;

  /// EPS tables (linear in eps between rows) and Fourier models.
  SrpValue atEps(double eps_deg, double distance_m = kAstronomicalUnit_m, double mass_kg = 0.0) const;

 private:
  SrpValue finish(const Vec3& force_N, const Vec3& torque_Nm, bool hasTorque, double distance_m, double mass_kg) const;
  Kind kind_ = Kind::LatLonGrid;
  double mass_kg_ = 0.0;
  double lonStep_deg_ = 0.0, latStep_deg_ = 0.0;
  int nLat_ = 0, nLon_ = 0;              // grid cells: nodes are (nLon_ + 1) x (nLat_ + 1)
  bool hasTorque_ = true;
  std::vector<Vec3> force_N_, torque_Nm_;  // grid nodes lon-major, or EPS rows
  std::vector<double> eps_deg_;
  // Fourier (accelerations at 1 AU; force = accel x table mass)
  int order_ = 0;
  std::vector<Vec3> fourier_;  // a0, a1, b1, a2, b2, ...
  std::string source_;
};

}  // namespace pixsrp::eval
