#include "geometry/shapes/quadric_lanes.h"

#include <cmath>

#include "support/lane_clones.h"

namespace pixsrp::detail {

PIXSRP_LANE_CLONES
void refineQuadricLanes(int n, QuadricHitLanes& L) {
  for (int k = 0; k < n; ++k) {
    const double ax = L.axisX[k], ay = L.axisY[k], az = L.axisZ[k];
    const double dx = L.dirX[k], dy = L.dirY[k], dz = L.dirZ[k];
    const double c0 = L.c0[k], c1 = L.c1[k], c2 = L.c2[k];
    // AxialQuadric::along: the ray split along and across the axis (axial()).
    const double rx = L.originX[k] - L.baseX[k], ry = L.originY[k] - L.baseY[k], rz = L.originZ[k] - L.baseZ[k];
    const double oa = (rx * ax + ry * ay) + rz * az;
    const double da = (dx * ax + dy * ay) + dz * az;
    const double opx = rx - oa * ax, opy = ry - oa * ay, opz = rz - oa * az;
    const double dpx = dx - da * ax, dpy = dy - da * ay, dpz = dz - da * az;
    const double a = ((dpx * dpx + dpy * dpy) + dpz * dpz) - c2 * da * da;
    const double b = (2.0 * ((opx * dpx + opy * dpy) + opz * dpz) - c1 * da) - 2.0 * c2 * oa * da;
    const double c = ((((opx * opx + opy * opy) + opz * opz) - c0) - c1 * oa) - c2 * oa * oa;
    // nearestRoot: the discriminant clamped at zero (std::max keeps a NaN), every candidate
    // computed and taken only where nearestRoot would consider it (no branch: the lanes go together).
    const double hint = L.tHint[k];
    const double raw = b * b - 4.0 * a * c;
    const double disc = raw < 0.0 ? 0.0 : raw;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    const bool qNonZero = q != 0.0, aNonZero = a != 0.0;
    const double tA = q / a, tB = c / q, tC = -0.5 * b / a;
    double best = hint, bestGap = INFINITY;
    const double gapA = std::abs(tA - hint);
    const bool takeA = qNonZero & aNonZero & (std::abs(tA) < INFINITY) & (gapA < bestGap);
    best = takeA ? tA : best, bestGap = takeA ? gapA : bestGap;
    const double gapB = std::abs(tB - hint);
    const bool takeB = qNonZero & (std::abs(tB) < INFINITY) & (gapB < bestGap);
    best = takeB ? tB : best, bestGap = takeB ? gapB : bestGap;
    const double gapC = std::abs(tC - hint);
    const bool takeC = !qNonZero & aNonZero & (std::abs(tC) < INFINITY) & (gapC < bestGap);
    best = takeC ? tC : best;
    L.t[k] = best;
    // outwardNormal at origin + t dir, signed to the front.
    const double px = L.originX[k] + best * dx, py = L.originY[k] + best * dy, pz = L.originZ[k] + best * dz;
    const double sx = px - L.baseX[k], sy = py - L.baseY[k], sz = pz - L.baseZ[k];
    const double z = (sx * ax + sy * ay) + sz * az;
    const double slope = c1 + 2.0 * c2 * z;
    const double gx = 2.0 * (sx - z * ax) - slope * ax, gy = 2.0 * (sy - z * ay) - slope * ay, gz = 2.0 * (sz - z * az) - slope * az;
    const double len = std::sqrt((gx * gx + gy * gy) + gz * gz);
    const bool degenerate = !(len > 0.0);  // a cone's apex: the axis
    const double sign = L.frontSign[k];
    L.normalX[k] = sign * (degenerate ? ax : gx / len);
    L.normalY[k] = sign * (degenerate ? ay : gy / len);
    L.normalZ[k] = sign * (degenerate ? az : gz / len);
  }
}

}  // namespace pixsrp::detail
