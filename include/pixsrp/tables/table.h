#pragma once
// The one table model (see docs/tables.md): what every sweep writes, every writer formats and
// every reader returns, for pixsrp and pixsrp::eval alike. Eigen only.
#include <string>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp {

/// What a table is a table of: an EPS sweep, a lat/lon grid, a list of directions, or the spin
/// averages of a spinning spacecraft against the solar aspect angle.
enum class SweepKind { Eps, LatLonGrid, List, Spin };

/// "eps", "latlon_grid", "directions" or "spin": the `table` metadata key.
const char* tableKindName(SweepKind kind);

/// One Sun direction of a sweep, with the labels its table row carries.
struct SweepDirection {
  Vec3 sun_B = Vec3::UnitZ();              // light from here
  Vec3 articulationSun_B = Vec3::UnitZ();  // arrays set for this Sun (the nominal one in an EPS sweep)
  double lat_deg = 0.0, lon_deg = 0.0;     // of sun_B
  double eps_deg = 0.0, perturb_deg = 0.0; // EPS sweeps only
};

/// The spin axis and the reference axis that turns with the body (van der Ha & Lappas 2007,
/// Eq. 8): `reference_B` is the body x, the B axis least aligned with the spin axis made
/// perpendicular to it, and `third_B` = axis x reference.
struct SpinAxes {
  Vec3 axis_B = Vec3::UnitZ(), reference_B = Vec3::UnitX(), third_B = Vec3::UnitY();
};

/// What a table file records about how it was made: the `# key: value` lines every pixsrp
/// table starts with.
struct TableMetadata {
  std::string version;
  std::string modelFile;
  std::string modelSha256;
  double mass_kg = 0.0;                 // 0 when the file does not say (SPAD)
  Vec3 centerOfMass_m = Vec3::Zero();
  double flux_Wpm2 = 0.0;               // irradiance at 1 AU the forces are for
  double pitch_m = 0.0;
  int bounces = 0;
  int diffuseRays = 0;
  std::string commandLine;
  std::string utcTime;                  // ISO 8601
};

/// One part of a row's values (docs/thermal.md): the force, acceleration and torque of one kind
/// of photons, in the row's frame.
struct PartValues {
  Vec3 force_N = Vec3::Zero();
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();
};

/// The values of a row. A new column is a member here and one line of the column list in
/// table_csv.cpp.
struct RowValues {
  Vec3 force_N = Vec3::Zero();    // the total, at 1 AU; spin tables in the sun-spin-axis frame x_s, y_s, z_s
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();  // about the centre of mass
  PartValues thermal;             // of the total, thermal re-radiation (TableEffects::thermal)
  PartValues emitters;            // of the total, the emitters (TableEffects::emitters)
};

/// One row: its direction (or, in a spin table, its solar aspect angle) and the values there.
struct SweepRow : RowValues {
  SweepDirection direction;
  double gamma_deg = 0.0;            // spin tables: the solar aspect angle
  /// With partials (SrpTable::parameters): d/dp of the values, one per parameter, in that order.
  std::vector<RowValues> partials;
};

/// Which effects a table's totals include, besides reflected and absorbed sunlight.
struct TableEffects {
  bool thermal = false;   // thermal re-radiation: its part has columns of its own
  bool emitters = false;  // power the spacecraft emits: likewise
  int thermalRays = 0;    // infrared rays per emitting side (0: the heat's recoil, untraced)

  bool any() const { return thermal || emitters; }
};

struct SrpTable {
  SweepKind kind = SweepKind::List;
  /// Grids: the latitude step (and the longitude step, unless lonStep_deg says otherwise, as a
  /// SPAD file may); EPS sweeps: the EPS step; spin tables: the gamma step. 0 for lists.
  double step_deg = 0.0;
  double lonStep_deg = 0.0;
  TableMetadata metadata;
  SpinAxes spinAxes;              // spin tables
  int phases = 0;                 // spin tables: spin phases averaged per gamma
  bool hasTorque = true;          // false for a SPAD file without torque columns
  TableEffects effects;           // the `effects` metadata and the part columns
  /// The optical parameters of the rows' partials ("MATERIAL.PARAM", docs/partials.md), in their
  /// order; empty for a table without partials (every row's `partials` is then empty).
  std::vector<std::string> parameters;
  std::vector<SweepRow> rows;

  double lonStep() const { return lonStep_deg > 0.0 ? lonStep_deg : step_deg; }
};

/// The table with the thermal part (`thermal`) and/or the emitters' part (`emitters`) taken out
/// of its totals and its columns, for a user who models those effects elsewhere (`--exclude`).
/// Throws std::invalid_argument when the table does not include an effect asked to be excluded.
SrpTable excludeParts(SrpTable table, bool thermal, bool emitters);

}  // namespace pixsrp
