#pragma once
// Random inputs for the lane functions' bit-for-bit tests (quadric, smooth and curved strikes).
#include <random>

#include "geometry/shapes/axial_quadric.h"
#include "pixsrp/vec.h"

namespace pixsrp::test {

inline Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

/// A side of each kind of axial_quadric.h (kind 0 cylinder, 1 cone, 2 dish, 3 sphere), placed at
/// random; a quarter of the cylinders along +Z (so that a test can cast rays along the axis).
inline detail::AxialQuadric randomSide(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> x(-1.0, 1.0), size(0.2, 2.0);
  detail::AxialQuadric q;
  q.origin = Vec3(x(rng), x(rng), x(rng));
  q.axis = kind == 0 && rng() % 4 == 0 ? Vec3::UnitZ() : randomUnit(rng);
  const double r = size(rng), h = size(rng), k = r / h;
  switch (kind) {
    case 0: q.c0 = r * r, q.zMin = 0.0, q.zMax = h; break;                                                 // cylinder
    case 1: q.c0 = k * k * h * h, q.c1 = -2.0 * k * k * h, q.c2 = k * k, q.zMin = 0.0, q.zMax = h; break;  // cone
    case 2: q.c1 = r * r / h, q.zMin = 0.0, q.zMax = h; break;                                             // dish
    default: q.c0 = r * r, q.c2 = -1.0; break;                                                             // sphere
  }
  return q;
}

}  // namespace pixsrp::test
