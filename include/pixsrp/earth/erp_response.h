#pragma once
// The Earth radiation response of a nadir-pointing spacecraft, tabulated once and evaluated as an
// orbit-determination code does (docs/earth-radiation.md): the traced force and torque per unit
// irradiance of light arriving from each direction of the nadir cone, both kinds of light, for
// each angle of its sun-tracking arrays. pixsrp::eval: Eigen only; thread-safe (every evaluation
// is const) and without allocating.
#include <string>
#include <vector>

#include "pixsrp/earth/cap_quadrature.h"
#include "pixsrp/earth/earth_model.h"
#include "pixsrp/tables/table.h"
#include "pixsrp/vec.h"

namespace pixsrp {

/// The directions and array angles of a response table: `rings` nadir angles from 0 to
/// alphaMax_deg (the cap's half-angle at the lowest altitude it serves), `azimuths` equally spaced
/// azimuths, and the angles of the sun-tracking arrays over a turn: every `arrayStep_deg`, and
/// every `edgeOnStep_deg` where some direction of the cone sees the arrays edge-on (their
/// response has a kink there, lit side to lit side). One angle for a spacecraft without them.
struct ErpResponseGrid {
  int rings = 15;
  int azimuths = 48;
  double arrayStep_deg = 10.0;
  double edgeOnStep_deg = 2.0;
};

/// Force and torque per W/m^2 of light from one direction, for one array angle.
struct ErpResponseEntry {
  Vec3 visibleForce_N = Vec3::Zero(), visibleTorque_Nm = Vec3::Zero();  // reflected sunlight (the materials' optics)
  Vec3 irForce_N = Vec3::Zero(), irTorque_Nm = Vec3::Zero();            // infrared (their infrared optics)
};

struct ErpResponseTable {
  TableMetadata metadata;      // of the traces (flux_Wpm2: the Sun's at 1 AU the lookup scales by)
  double minAltitude_m = 0.0;  // the lowest altitude it serves
  double alphaMax_deg = 0.0;
  ErpResponseGrid grid;
  CapRule rule;                // the cap's rule the lookup sums with (that of the direct trace)
  /// The arrays' axis and their normal at angle 0, in B: the angle for a Sun is
  /// atan2((n x s).a, n.s) of the Sun's part s across the axis. Unused with one angle.
  Vec3 articulationAxis_B = Vec3::UnitY(), articulationNormal_B = Vec3::UnitX();
  std::vector<double> articulation_deg{0.0};  // the array angles, ascending in [0, 360)
  /// [(angle * rings + ring) * azimuths + azimuth]
  std::vector<ErpResponseEntry> entries;
};

/// The CSV file (table: erp_response): the metadata of every pixsrp table and the response's, then
/// a row an entry: articulation_deg, alpha_deg, phi_deg, u_x, u_y, u_z (the light's direction),
/// then fx_visible_N .. tz_visible_Nm, fx_ir_N .. tz_ir_Nm per W/m^2.
void writeErpResponseCsv(std::ostream& out, const ErpResponseTable& table);
/// Throws pixsrp::InputError naming the file and the line of what is wrong.
ErpResponseTable readErpResponseCsv(const std::string& text, const std::string& fileName);

/// One evaluated value: the total and its parts.
struct ErpValue {
  Vec3 accel_mps2 = Vec3::Zero(), force_N = Vec3::Zero(), torque_Nm = Vec3::Zero();
  Vec3 albedoAccel_mps2 = Vec3::Zero(), albedoForce_N = Vec3::Zero(), albedoTorque_Nm = Vec3::Zero();
  Vec3 irAccel_mps2 = Vec3::Zero(), irForce_N = Vec3::Zero(), irTorque_Nm = Vec3::Zero();
};

class ErpLookup {
 public:
  static ErpLookup load(const std::string& path);
  explicit ErpLookup(ErpResponseTable table);

  const ErpResponseTable& table() const { return table_; }

  /// The Earth's radiation at a nadir-pointing geometry given in B: the Sun's unit direction,
  /// the altitude (at least the table's lowest), the Earth model, the Earth's north pole in B (a
  /// unit vector; the Knocke Earth's latitudes, unused by the uniform one) and the Sun's irradiance
  /// at the Earth. The cap's nodes are those of the direct trace (computeEarthRadiation with the
  /// table's rule); the response at each is interpolated: bilinear in nadir angle and azimuth,
  /// cubic (four-point Lagrange on the periodic angles) in the array angle. `mass_kg` 0: the table's. Throws pixsrp::InputError on arguments
  /// out of range.
  ErpValue atBody(const Vec3& sun_B, double altitude_m, const EarthModel& earth, const Vec3& north_B, double solar_Wpm2,
                  double mass_kg = 0.0) const;

  /// The same from an orbit-determination code's state: the spacecraft's and the Sun's positions
  /// [m] in an Earth-centred inertial frame whose Z is the Earth's axis (GCRF, EME2000: the
  /// Knocke latitudes), the yaw [rad] about +Z_B from yaw steering (0: the Sun in the X-Z
  /// half-plane with x >= 0), and the date (days since 1970-01-01 UTC, unixDays) for the Knocke
  /// Earth's season. The Sun's irradiance at the Earth is the table's flux scaled to the Sun's
  /// distance. The Knocke Earth built anew for the date makes no allocation either.
  ErpValue atState(const Vec3& position_m, const Vec3& sunPosition_m, double yaw_rad, double unixDays, EarthModel::Kind earth,
                   double mass_kg = 0.0, double uniformAlbedo = 0.3, double uniformExitance_Wpm2 = 239.0) const;

  /// The body frame of atState: rows x_B, y_B, z_B in the inertial frame.
  static Mat3 bodyFromInertial(const Vec3& position_m, const Vec3& sunPosition_m, double yaw_rad);

  /// The response to light from unit `u_B` (within the table's cone) with the arrays at
  /// `articulation_rad`: the traced entry at a node of the grid, interpolated between.
  ErpResponseEntry response(const Vec3& u_B, double articulation_rad) const;

 private:
  ErpResponseTable table_;
};

}  // namespace pixsrp
