#pragma once
// SPAD "Tabulated Area Vector" files (see docs/tables.md), as NASA's SPAD tool and pixsrp write them.
#include <map>
#include <string>
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/tables/table.h"
#include "pixsrp/vec.h"

namespace pixsrp::eval {

struct SpadFile {
  struct Record {
    double azimuth_deg = 0.0, elevation_deg = 0.0;
    Vec3 area_m2 = Vec3::Zero();  // force / pressure
    Vec3 arm_m3 = Vec3::Zero();   // torque / pressure, when the file has Torque columns
  };
  std::map<std::string, std::string> header;  // Version, System, Pixel Size, Center of Mass, ...
  int azimuthStep_deg = 0, elevationStep_deg = 0;
  std::size_t recordCount = 0;
  bool hasTorque = false;
  std::vector<Record> records;  // azimuth-major, elevation ascending
};

/// Parses a SPAD file with every check GMAT's SPADFileReader makes (header keys, Analysis Type
/// Area, two Motion blocks Azimuth -180..180 and Elevation -90..90 with Method Step and a whole
/// step, Record count after ': END', degrees for the angles, an area unit GMAT knows, as many
/// records as the count and the grid say, both ends) plus the order of the records. Throws
/// pixsrp::InputError naming `fileName` and, where it can, the line.
SpadFile parseSpad(const std::string& text, const std::string& fileName);

/// A SPAD file as pixsrp's table (a lat/lon grid, elevation = latitude, azimuth = longitude): the
/// forces P x area and torques P x arm at P = flux / c, the irradiance at 1 AU of the caller's
/// force model (SPAD files hold F / P), recorded as the table's flux; no mass; the reflections,
/// pixel size and centre of mass of its header where they are numbers.
SrpTable spadTable(const SpadFile& file, double flux_Wpm2 = kDefaultFlux_Wpm2);

}  // namespace pixsrp::eval
