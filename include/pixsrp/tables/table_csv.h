#pragma once
// pixsrp's CSV tables (see docs/tables.md): one writer and one reader for every kind of table.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "pixsrp/tables/table.h"

namespace pixsrp {

/// `# key: value` metadata lines (pixsrp_version, model_file, model_sha256, mass_kg,
/// center_of_mass_m, flux_Wpm2, pitch_m, bounces, diffuse_rays, command_line, utc_time, table,
/// then step_deg, or for a spin table spin_axis_B, phase_reference_B, phases, step_deg and frame),
/// one header row, one row a direction:
///   lat_deg,lon_deg,sun_x,sun_y,sun_z,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,tx_Nm,ty_Nm,tz_Nm
/// with eps_deg,perturb_deg in place of lat_deg,lon_deg for EPS sweeps, and gamma_deg in place of
/// the labels and the Sun for spin tables. Numbers are written in the shortest form that reads
/// back to the same double.
void writeTableCsv(std::ostream& out, const SrpTable& table);

/// The `# key: value` lines a table starts with, in order: its metadata, its kind, and what its
/// kind records (step, spin axes, phases, frame).
std::vector<std::pair<std::string, std::string>> tableMetadataLines(const SrpTable& table);

/// Reads what writeTableCsv writes, any kind, by its header row and `table` key: the rows with
/// their directions (an EPS row's articulation Sun is the nominal one, its lat/lon those of its
/// Sun), the metadata, the step and the spin axes. Throws InputError naming `fileName` and the
/// line: a header that is not a pixsrp table's, a cell or a metadata value that is not a number,
/// a row of the wrong length, no rows, a spin table whose gamma does not ascend from 0 to 180.
SrpTable readTableCsv(const std::string& text, const std::string& fileName);

/// Where a table's partials go: beside it, `TABLE.partials.csv` for a table at `TABLE.EXT`.
std::string partialsPathFor(const std::string& tablePath);

/// The partials of a table with them (SrpTable::parameters): its metadata, a `# partials:` line
/// listing the parameters, the label columns of the table (direction, Sun), then for each
/// parameter in turn the columns `d<column>/d<PARAMETER>` of every value column of the table, one
/// row per row of the table in its order (docs/partials.md). std::invalid_argument without partials.
void writePartialsCsv(std::ostream& out, const SrpTable& table);

/// Reads what writePartialsCsv writes into `table`'s rows (SweepRow::partials) and parameters.
/// Throws InputError naming `fileName` and the line: metadata other than the table's (a partials
/// file left from another run), no `# partials:` line, a header that does not match the table's
/// columns, rows other than the table's (their count, or a direction that differs).
void readPartialsCsv(const std::string& text, const std::string& fileName, SrpTable& table);

}  // namespace pixsrp
