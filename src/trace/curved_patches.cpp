#include "trace/curved_patches.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "geometry/shapes/axial_quadric.h"
#include "trace/angle_below.h"
#include "pixsrp/geometry/shapes/disc.h"

namespace pixsrp::detail {

namespace {

constexpr int kGrid = kPatchGrid;

/// The patch whose grid point (i, j) is at(i, j), with front normal normalAt(i, j).
template <class At, class NormalAt>
CurvedPatch patchFrom(At&& at, NormalAt&& normalAt) {
  std::array<std::array<Vec3, kGrid>, kGrid> p, n;
  Vec3 centre = Vec3::Zero(), mean = Vec3::Zero();
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      p[i][j] = at(i, j), n[i][j] = normalAt(i, j);
      centre += p[i][j], mean += n[i][j];
    }
  centre /= static_cast<double>(kGrid * kGrid);
  mean = mean.squaredNorm() > 0.0 ? Vec3(mean.normalized()) : Vec3(n[0][0]);
  double far = 0.0, step = 0.0, spread = 0.0, turn = 0.0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      far = std::max(far, (p[i][j] - centre).norm());
      spread = std::max(spread, angle(n[i][j], mean));
      if (i + 1 < kGrid) step = std::max(step, (p[i + 1][j] - p[i][j]).norm()), turn = std::max(turn, angle(n[i + 1][j], n[i][j]));
      if (j + 1 < kGrid) step = std::max(step, (p[i][j + 1] - p[i][j]).norm()), turn = std::max(turn, angle(n[i][j + 1], n[i][j]));
    }
  const double cone = std::min(spread + turn, 0.5 * std::numbers::pi);
  CurvedPatch patch{centre, far + step, mean, cone, std::cos(cone), std::sin(cone), {}, step, {}};
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      patch.points_m[static_cast<std::size_t>(i * kGrid + j)] = p[i][j];
      patch.box_m.extend(p[i][j]);
    }
  return patch;
}

}  // namespace

std::vector<CurvedPatch> patchesOf(const SurfacePart& part) {
  std::vector<CurvedPatch> patches;
  const double turnStep = 2.0 * std::numbers::pi / kPatchTurns;
  const auto angleAt = [&](int turn, int i) { return (turn + static_cast<double>(i) / (kGrid - 1)) * turnStep; };
  if (const auto* d = std::get_if<Disc>(&part.surface)) {
    const Vec3 e1 = d->normal.unitOrthogonal(), e2 = d->normal.cross(e1);
    const double radialStep = (d->radius_m - d->innerRadius_m) / kPatchBands;
    for (int turn = 0; turn < kPatchTurns; ++turn)
      for (int band = 0; band < kPatchBands; ++band)
        patches.push_back(patchFrom(
            [&](int i, int j) {
              const double phi = angleAt(turn, i), rho = d->innerRadius_m + (band + static_cast<double>(j) / (kGrid - 1)) * radialStep;
              return Vec3(d->center_m + rho * (std::cos(phi) * e1 + std::sin(phi) * e2));
            },
            [&](int, int) { return d->normal; }));
    return patches;
  }
  const AxialQuadric& q = std::get<AxialQuadric>(part.surface);
  const Vec3 e1 = q.axis.unitOrthogonal(), e2 = q.axis.cross(e1);
  // The side's heights, cut to its bounds (a sphere's range is unbounded).
  double zLo = INFINITY, zHi = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? part.bounds.hi.x() : part.bounds.lo.x(), (i & 2) ? part.bounds.hi.y() : part.bounds.lo.y(),
                      (i & 4) ? part.bounds.hi.z() : part.bounds.lo.z());
    const double z = (corner - q.origin).dot(q.axis);
    zLo = std::min(zLo, z), zHi = std::max(zHi, z);
  }
  zLo = std::max(zLo, q.zMin), zHi = std::min(zHi, q.zMax);
  const auto rhoAt = [&q](double z) { return std::sqrt(std::max(0.0, q.c0 + q.c1 * z + q.c2 * z * z)); };
  // The height at each fraction of the profile's length (rho against z), from a fine polyline:
  // bands of equal length, not of equal height (a dish's or a sphere's near its axis are short).
  constexpr int kFine = 512;
  std::vector<double> length(kFine + 1, 0.0);
  for (int i = 1; i <= kFine; ++i) {
    const double z0 = zLo + (zHi - zLo) * (i - 1) / kFine, z1 = zLo + (zHi - zLo) * i / kFine;
    length[static_cast<std::size_t>(i)] = length[static_cast<std::size_t>(i - 1)] + std::hypot(z1 - z0, rhoAt(z1) - rhoAt(z0));
  }
  const auto heightAt = [&](double fraction) {
    const double want = fraction * length.back();
    const auto it = std::lower_bound(length.begin(), length.end(), want);
    const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - length.begin()), 1, kFine);
    const double a = length[i - 1], b = length[i], w = b > a ? (want - a) / (b - a) : 0.0;
    return zLo + (zHi - zLo) * (static_cast<double>(i - 1) + std::clamp(w, 0.0, 1.0)) / kFine;
  };
  for (int turn = 0; turn < kPatchTurns; ++turn)
    for (int band = 0; band < kPatchBands; ++band) {
      const auto at = [&](int i, int j) {
        const double phi = angleAt(turn, i), z = heightAt((band + static_cast<double>(j) / (kGrid - 1)) / kPatchBands);
        const double rho = rhoAt(z);
        return Vec3(q.origin + z * q.axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2));
      };
      patches.push_back(patchFrom(at, [&](int i, int j) { return Vec3(part.frontSign * outwardNormal(q, at(i, j))); }));
    }
  return patches;
}

}  // namespace pixsrp::detail
