#pragma once
// What `pixsrp erp` writes (docs/earth-radiation.md): the report of one geometry and the
// yaw-steered EPS table.
#include <ostream>
#include <string>
#include <vector>

#include "pixsrp/earth/earth_radiation.h"
#include "pixsrp/tables/table.h"

namespace pixsrp {

/// How a result was made, for its report and its table.
struct ErpSetup {
  double altitude_m = 0.0;
  EarthModel earth = EarthModel::uniform();
  double solar_Wpm2 = kDefaultFlux_Wpm2;
  std::string date;  // the Knocke Earth's, as given
};

/// `pixsrp erp --json`: force_N, accel_mps2, torque_Nm, parts {albedo, ir}, the quadrature and
/// its estimated error, the Earth model, the irradiance on a nadir-facing plate.
std::string erpReportJson(const ErpResult& result, const ErpGeometry& geometry, const ErpSetup& setup);

/// The same as `key: value` lines.
std::string erpReportText(const ErpResult& result, const ErpGeometry& geometry, const ErpSetup& setup);

/// The EPS table: the metadata of every pixsrp table (table: erp_eps; flux_Wpm2 the Sun's
/// irradiance at the Earth) and the Earth's, then a row an EPS angle: eps_deg, sun_x..z, the
/// totals (fx_N .. tz_Nm), the albedo and ir parts (fx_albedo_N .. tz_ir_Nm) and the estimated
/// error of the cap's quadrature (error_N).
void writeErpTableCsv(std::ostream& out, const TableMetadata& metadata, const ErpSetup& setup, double step_deg,
                      const std::vector<ErpResult>& rows);

}  // namespace pixsrp
