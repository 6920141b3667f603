#include "pixsrp/trace/pixel_array.h"

#include <cmath>
#include <stdexcept>

namespace pixsrp {

PixelArray makePixelArray(const Bounds3& bounds, const Vec3& sun_B, double pitch_m) {
  PixelArray pa;
  pa.dir = -sun_B;
  pa.pitch_m = pitch_m;
  // Base axis: the body axis least aligned with the Sun, made perpendicular to it (first axis on
  // ties). The grid is then turned about the Sun line by alpha, tan(alpha) = (sqrt 5 - 1)/2: body-
  // aligned edges then run at a golden-ratio slope across the grid instead of along its rows,
  // where one misplaced row costs up to pitch/L of the area (a lattice-point counting error that
  // is smallest for badly approximable slopes; 45 deg edges get slope phi^-3, also golden).
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(sun_B[i]) < std::abs(sun_B[k])) k = i;
  const Vec3 axis = Vec3::Unit(k);
  const Vec3 base = (axis - axis.dot(sun_B) * sun_B).normalized();
  const Vec3 baseV = sun_B.cross(base);
  const double alpha = std::atan(0.5 * (std::sqrt(5.0) - 1.0));
  pa.u = std::cos(alpha) * base + std::sin(alpha) * baseV;
  pa.v = sun_B.cross(pa.u);

  double uLo = INFINITY, uHi = -INFINITY, vLo = INFINITY, vHi = -INFINITY, depth = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p = bounds.corner(c);
    uLo = std::min(uLo, p.dot(pa.u)), uHi = std::max(uHi, p.dot(pa.u));
    vLo = std::min(vLo, p.dot(pa.v)), vHi = std::max(vHi, p.dot(pa.v));
    depth = std::max(depth, p.dot(sun_B));
  }
  // An extent that is a whole number of pitches, up to rounding, gets exactly that many pixels.
  const double cells = std::ceil((uHi - uLo) / pitch_m * (1.0 - 1e-12)), cellsV = std::ceil((vHi - vLo) / pitch_m * (1.0 - 1e-12));
  if (!(cells * cellsV < 4e12)) throw std::invalid_argument("pixel array too large for this pitch");
  pa.countU = std::max(1, static_cast<int>(cells));
  pa.countV = std::max(1, static_cast<int>(cellsV));
  const double margin = 1e-3 * (bounds.diagonal().norm() + 1.0);  // launch plane clear of the model
  const double u0 = 0.5 * (uLo + uHi) - 0.5 * (pa.countU - 1) * pitch_m;
  const double v0 = 0.5 * (vLo + vHi) - 0.5 * (pa.countV - 1) * pitch_m;
  pa.firstCenter_m = u0 * pa.u + v0 * pa.v + (depth + margin) * sun_B;
  return pa;
}

}  // namespace pixsrp
