#pragma once
#include <cstddef>

#include "pixsrp/vec.h"

namespace pixsrp {

/// Ziebart's pixel array: a grid of parallel rays in a plane perpendicular to the Sun direction,
/// on the Sun side of the spacecraft, sized from its projected bounds (see docs/conventions.md, Ziebart 2004
/// "Modeling of the Photon Flux-Spacecraft Interaction"). Pixel (i, j) launches one ray from its
/// centre along `dir`.
struct PixelArray {
  Vec3 dir = -Vec3::UnitZ();   // direction of travel of sunlight, -sun_B
  Vec3 u = Vec3::UnitX();      // grid axes, orthonormal, perpendicular to dir
  Vec3 v = Vec3::UnitY();
  Vec3 firstCenter_m = Vec3::Zero();  // centre of pixel (0, 0)
  double pitch_m = 0.0;
  int countU = 0;
  int countV = 0;

  Vec3 center_m(int i, int j) const { return firstCenter_m + (i * pitch_m) * u + (j * pitch_m) * v; }
  /// The point (x, y) pixels from the array's corner: pixel (i, j) spans [i, i+1) x [j, j+1).
  Vec3 at_m(double x, double y) const { return firstCenter_m + ((x - 0.5) * pitch_m) * u + ((y - 0.5) * pitch_m) * v; }
  std::size_t size() const { return static_cast<std::size_t>(countU) * static_cast<std::size_t>(countV); }
  double pixelArea_m2() const { return pitch_m * pitch_m; }
};

/// The pixel array for Sun direction `sun_B` (unit) covering `bounds` at spacing `pitch_m`. The grid
/// is centred on the projected bounds; its axes depend only on `sun_B` and are turned so that no
/// body axis runs along a grid row.
PixelArray makePixelArray(const Bounds3& bounds, const Vec3& sun_B, double pitch_m);

}  // namespace pixsrp
