#pragma once
// Sweeps of the Sun direction (see docs/commands.md): EPS sweeps, lat/lon grids and lists of directions, each
// traced with the articulations set per direction, into a table of force, acceleration and torque.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pixsrp/cluster/direction_run.h"
#include "pixsrp/tables/table.h"
#include "pixsrp/trace/srp_model.h"

namespace pixsrp {

/// lon -180..180 (outer) and lat -90..90 (inner, ascending), both ends included: 145 x 73 rows at
/// 2.5 deg. The step must divide 180 exactly. This is the order of SPAD files (azimuth-major).
std::vector<SweepDirection> latLonGrid(double step_deg);

/// eps 0..180 (both ends) for a yaw-steered spacecraft; with `perturb_deg` the Sun is turned off
/// the nominal plane while the arrays stay set for the nominal Sun (see docs/conventions.md). The step must divide 180.
std::vector<SweepDirection> epsSweep(double step_deg, double perturb_deg = 0.0);

/// One direction of a list (`pixsrp dirs`), arrays set for its Sun: from a latitude and longitude
/// [deg], or from a Sun vector, normalised. Throws std::invalid_argument for a latitude outside
/// [-90, 90], or a vector that is zero or not finite.
SweepDirection listDirection(double lat_deg, double lon_deg);
SweepDirection listDirection(const Vec3& sun_B);

/// Directions from CSV text: a header row, then rows of either `lat_deg,lon_deg` or
/// `sun_x,sun_y,sun_z` (normalised), chosen by the header. Throws InputError naming `fileName`
/// and the line.
std::vector<SweepDirection> directionsFromCsv(const std::string& text, const std::string& fileName);

/// Traces every direction (traceDirections, under `control`: here or across ranks, with a
/// checkpoint). Directions that repeat an earlier Sun and articulation Sun exactly (a grid's pole
/// rows) are traced once and copied. `progress(done, total)` is called after each direction, from
/// the calling thread. On the ranks other than rank 0 the table has no rows.
SrpTable runSweep(const SrpModel& model, SweepKind kind, double step_deg, const std::vector<SweepDirection>& directions,
                  const TraceSettings& settings,
                  const std::function<void(std::size_t done, std::size_t total)>& progress = {}, const RunControl& control = {});

/// Metadata of a table traced from `model` (version, model file and its SHA-256 when the file is
/// there to read, mass, centre of mass, settings, UTC now); the caller fills in the command line.
TableMetadata metadataFor(const SrpModel& model, const TraceSettings& settings);

/// Which effects a table of `model` includes (its thermal models, its emitters, the thermal rays).
TableEffects effectsOf(const SrpModel& model, const TraceSettings& settings);

/// A table row's values from a direction's: the total, and the parts when `parts`, accelerations
/// for `mass_kg`.
RowValues rowValues(const DirectionValues& values, double mass_kg, bool parts);

/// A row of `values` with their partials (rowValues of each).
void setRow(SweepRow& row, const DirectionValues& values, double mass_kg, bool parts);

/// The names of a table's parameters when the settings ask for partials (else none).
std::vector<std::string> tableParameters(const SrpModel& model, const TraceSettings& settings);


}  // namespace pixsrp
