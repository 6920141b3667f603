#pragma once
#include <map>
#include <ostream>
#include <string>

#include "pixsrp/sweep/sweep.h"

namespace pixsrp {

/// docs/tables.md: `# key: value` metadata lines (pixsrp_version, model_file, model_sha256, mass_kg,
/// center_of_mass_m, flux_Wpm2, pitch_m, bounces, diffuse_rays, command_line, utc_time, table,
/// step_deg), one header row, one row a direction:
///   lat_deg,lon_deg,sun_x,sun_y,sun_z,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,tx_Nm,ty_Nm,tz_Nm
/// with eps_deg,perturb_deg in place of lat_deg,lon_deg for EPS sweeps. Numbers are written in
/// the shortest form that reads back to the same double.
void writeTableCsv(std::ostream& out, const SrpTable& table);

/// The `# key: value` lines of the metadata every pixsrp table starts with (pixsrp_version ..
/// utc_time), without the table kind.
void writeTableMetadata(std::ostream& out, const TableMetadata& metadata);

/// The metadata of a table read back from its `# key: value` lines (the inverse of the header
/// writeTableCsv writes); keys that are missing leave their field at its default.
TableMetadata tableMetadataFrom(const std::map<std::string, std::string>& header);

/// "eps", "latlon_grid" or "directions".
const char* tableKindName(SweepKind kind);

}  // namespace pixsrp
