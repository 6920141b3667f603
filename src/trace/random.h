#pragma once
// Reproducible random numbers for diffuse secondaries (internal).
#include <cmath>
#include <cstdint>
#include <numbers>

#include "pixsrp/vec.h"

namespace pixsrp::detail {

/// SplitMix64 (Steele, Lea and Flood 2014): 8 bytes of state, so every pixel can own a stream
/// seeded from (run seed, pixel index). Results then depend on neither the thread count nor the
/// order in which tiles are traced.
class PixelRng {
 public:
  /// A stream that must be seeded (assigned) before use: costs nothing to make.
  PixelRng() = default;
  PixelRng(std::uint64_t seed, std::uint64_t pixel) : state_(mix(seed ^ mix(pixel + 0x632BE59BD9B4E019ull))) {}

  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix(state_);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_ = 0;
};

/// A direction on the hemisphere about unit `n` with density cos(theta) / pi (Lambert's law):
/// Malley's method, a uniform point on the unit disc lifted to the hemisphere, in the
/// branch-free orthonormal frame of Duff et al. (2017).
inline Vec3 cosineDirection(const Vec3& n, double u1, double u2) {
  const double s = std::copysign(1.0, n.z());
  const double a = -1.0 / (s + n.z());
  const double b = n.x() * n.y() * a;
  const Vec3 t(1.0 + s * n.x() * n.x() * a, s * b, -s * n.x());
  const Vec3 bt(b, s + n.y() * n.y() * a, -n.y());
  const double r = std::sqrt(u1), phi = 2.0 * std::numbers::pi * u2;
  return r * std::cos(phi) * t + r * std::sin(phi) * bt + std::sqrt(std::max(0.0, 1.0 - u1)) * n;
}

}  // namespace pixsrp::detail
