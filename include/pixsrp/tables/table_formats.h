#pragma once
// The table formats other tools load (see docs/tables.md-4.5). Each writer takes a lat/lon grid table.
#include <ostream>
#include <string>

#include "pixsrp/tables/table.h"

namespace pixsrp {

/// docs/tables.md: NASA SPAD "Tabulated Area Vector" file for GMAT's SPADFileReader and STK: header
/// (Analysis Type : Area, Pressure : 1, Reflections, Pixel Size, Center of Mass), two Motion
/// blocks (Azimuth -180..180, Elevation -90..90, Method : Step), Record count, then Azimuth,
/// Elevation, Force(X..Z) in m^2 = F / P and Torque(X..Z) in m^3 = T / P (about the centre of
/// mass), azimuth-major with elevation ascending. GMAT reads the step as a whole number of
/// degrees, so the grid's step must be one; throws std::invalid_argument otherwise.
void writeSpad(std::ostream& out, const SrpTable& grid, const std::string& systemName);

/// docs/tables.md: Basilisk's lookup XML: <srp_values> with <sHatBValues>, <forceBValues> and
/// <torqueBValues>, entries <sHat_B index="i">, <force_B ...>, <torque_B ...> of <value_1..3>:
/// the Sun unit vector in B, the force in N at 1 AU, and the torque in N m about the body-frame
/// origin (Basilisk's convention; the table's torque is about the centre of mass).
void writeBasiliskXml(std::ostream& out, const SrpTable& table);

/// docs/tables.md: one Surfer DSAA text grid of acceleration component `axis` (0 = x) in m/s^2:
/// x = longitude -180..180, y = latitude -90..90, rows from the southernmost up.
void writeSurferGrid(std::ostream& out, const SrpTable& grid, int axis);

/// `base.grd` -> `base_x.grd` (axis 0), `base_y.grd`, `base_z.grd`.
std::string surferPathFor(const std::string& base, int axis);

}  // namespace pixsrp
