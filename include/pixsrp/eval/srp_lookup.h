#pragma once
// pixsrp::eval: load an SRP table once, then evaluate it as an orbit-determination code does: for
// a Sun direction in the body frame (or an EPS angle) and a Sun distance, thread-safe (every
// evaluation is const) and without allocating. Bad arguments (a Sun vector that is zero, NaN or
// infinite, a distance or mass that is not positive) throw pixsrp::InputError; nothing reaches an
// index unchecked. See docs/library.md.
#include <array>
#include <string>
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/tables/fourier_json.h"
#include "pixsrp/tables/table.h"
#include "pixsrp/vec.h"

namespace pixsrp::eval {

/// One part of an evaluated value (docs/thermal.md).
struct SrpPart {
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
};

struct SrpValue {
  Vec3 accel_mps2 = Vec3::Zero();  // the total: every effect the table includes
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
  bool hasTorque = false;
  SrpPart thermal;                 // of the total, thermal re-radiation, when hasThermal
  SrpPart emitters;                // of the total, the emitters, when hasEmitters
  bool hasThermal = false, hasEmitters = false;
};

/// The derivatives of an evaluated value with respect to the table's optical parameters
/// (SrpLookup::parameters): column i is d/d parameter i. Sized once by SrpLookup::partialsStorage;
/// an evaluation writes into it without allocating.
struct SrpPartials {
  Eigen::Matrix3Xd accel_mps2, force_N, torque_Nm;
};

class SrpLookup {
 public:
  enum class Kind { LatLonGrid, Eps, Fourier };

  /// Reads a CSV table (`pixsrp grid` or `pixsrp eps`), a SPAD file or a Fourier model (JSON), by
  /// content. `flux_Wpm2` is the irradiance at 1 AU the caller's force model assumes: a SPAD file
  /// holds area vectors F / P, whose force is P = flux / c times them (0: 1361 W/m^2); a pixsrp
  /// table or fit holds forces traced at its own `flux_Wpm2`, scaled by flux / that (0: as
  /// traced). Throws pixsrp::InputError on a file it cannot use, or a flux that is negative or not
  /// finite.
  /// A CSV table's partials (TABLE.partials.csv beside it, docs/partials.md) are loaded with it
  /// when the file is there.
  static SrpLookup load(const std::string& path, double flux_Wpm2 = 0.0);
  static SrpLookup fromCsv(const std::string& text, const std::string& fileName, double flux_Wpm2 = 0.0);
  static SrpLookup fromFourierJson(const std::string& text, const std::string& fileName, double flux_Wpm2 = 0.0);
  /// SPAD files hold no mass: it must be given at evaluation.
  static SrpLookup fromSpad(const std::string& text, const std::string& fileName, double flux_Wpm2 = 0.0);
  /// A grid or EPS table already read (readTableCsv, spadTable), its forces at `flux_Wpm2` as
  /// load() says; `fileName` names it in messages.
  static SrpLookup fromTable(const SrpTable& table, const std::string& fileName, double flux_Wpm2 = 0.0);

  Kind kind() const { return kind_; }
  /// The table's own mass [kg], 0 if it has none.
  double mass_kg() const { return mass_kg_; }
  /// The irradiance at 1 AU the forces are for [W/m^2].
  double flux_Wpm2() const { return flux_Wpm2_; }
  /// Which effects the values include and give as parts (a Fourier model: its total only).
  const TableEffects& effects() const { return effects_; }
  /// The optical parameters of the table's partials, in order; empty without partials.
  const std::vector<std::string>& parameters() const { return parameters_; }
  bool hasPartials() const { return !parameters_.empty(); }
  /// Storage for the partials of one evaluation: 3 x parameters().size() each.
  SrpPartials partialsStorage() const;

  /// Grids: bilinear in (lon, lat) between the four nodes around the Sun's direction, continuous
  /// across lon +-180 and at the poles (a pole row is one direction). Equal to the node value at a
  /// node, as GMAT's SPAD interpolation is. `sun_B` need not be a unit vector but must be finite
  /// and not zero; a latitude outside [-90, 90] or a longitude that is not finite is refused, and
  /// a longitude outside [-180, 180] is taken modulo 360. `mass_kg` = 0 uses the table's mass.
  /// Forces scale as (AU / r)^2.
  SrpValue atSun(const Vec3& sun_B, double distance_m = kAstronomicalUnit_m, double mass_kg = 0.0) const;
  SrpValue atLatLon(double lat_deg, double lon_deg, double distance_m = kAstronomicalUnit_m, double mass_kg = 0.0) const;

  /// EPS tables (linear in eps between rows, refused outside them) and Fourier models.
  SrpValue atEps(double eps_deg, double distance_m = kAstronomicalUnit_m, double mass_kg = 0.0) const;

  /// The same, and the value's partials into `partials` (partialsStorage), interpolated exactly
  /// as the value is: the Jacobian of the total's acceleration, force and torque. Throws
  /// InputError for a table without partials, or storage of another size.
  SrpValue atSun(const Vec3& sun_B, double distance_m, double mass_kg, SrpPartials& partials) const;
  SrpValue atLatLon(double lat_deg, double lon_deg, double distance_m, double mass_kg, SrpPartials& partials) const;
  SrpValue atEps(double eps_deg, double distance_m, double mass_kg, SrpPartials& partials) const;

 private:
  /// A node's values: total force and torque, then the thermal and the emitters' force and torque.
  using Node = std::array<Vec3, 6>;
  static Node nodeOf(const RowValues& row, double scale);
  /// The nodes an evaluation blends, and their weights.
  struct Stencil {
    std::array<std::size_t, 4> node{};
    std::array<double, 4> weight{};
    int count = 0;
  };
  Stencil gridStencil(double lat_deg, double lon_deg) const;
  Stencil epsStencil(double eps_deg) const;
  SrpValue valueAt(const Stencil& s, double distance_m, double mass_kg, SrpPartials* partials) const;
  SrpValue finish(const Node& values, bool hasTorque, double distance_m, double mass_kg) const;
  double massFor(double mass_kg) const;
  Kind kind_ = Kind::LatLonGrid;
  double mass_kg_ = 0.0;
  double flux_Wpm2_ = kDefaultFlux_Wpm2;
  double lonStep_deg_ = 0.0, latStep_deg_ = 0.0;
  int nLat_ = 0, nLon_ = 0;              // grid cells: nodes are (nLon_ + 1) x (nLat_ + 1)
  bool hasTorque_ = true;
  TableEffects effects_;
  std::vector<Node> nodes_;              // grid nodes lon-major, or EPS rows
  std::vector<std::string> parameters_;  // of the partials
  /// Per node, per parameter: d(force, torque) of the total [node x parameters + parameter].
  std::vector<std::array<Vec3, 2>> partialNodes_;
  std::vector<double> eps_deg_;
  FourierModel fourier_;  // accelerations at 1 AU, scaled to the flux; force = accel x table mass
  std::string source_;
};

}  // namespace pixsrp::eval
