#include "trace/curved_strikes.h"

#include "pixsrp/constants.h"
#include "support/lane_clones.h"
#include "trace/kernel_lanes.h"

namespace pixsrp::detail {

namespace {

/// Lane k's own side and optics (strikeCurvedLanes).
struct EachLanesSide {
  const CurvedStrikeLanes& lanes;
  PIXSRP_LANE_INLINE QuadricSideLane side(int k) const { return sideLane(lanes.hits, k); }
  PIXSRP_LANE_INLINE double specularFront(int k) const { return lanes.specularFront[k]; }
  PIXSRP_LANE_INLINE double diffuseFront(int k) const { return lanes.diffuseFront[k]; }
  PIXSRP_LANE_INLINE double specularBack(int k) const { return lanes.specularBack[k]; }
  PIXSRP_LANE_INLINE double diffuseBack(int k) const { return lanes.diffuseBack[k]; }
};
/// One side and its optics for every lane (strikeCurvedSideLanes).
struct OneSide {
  QuadricSideLane s;
  CurvedSide all;
  PIXSRP_LANE_INLINE const QuadricSideLane& side(int) const { return s; }
  PIXSRP_LANE_INLINE double specularFront(int) const { return all.specularFront; }
  PIXSRP_LANE_INLINE double diffuseFront(int) const { return all.diffuseFront; }
  PIXSRP_LANE_INLINE double specularBack(int) const { return all.specularBack; }
  PIXSRP_LANE_INLINE double diffuseBack(int) const { return all.diffuseBack; }
};

/// kOwnRays: each lane's own direction (in its side's lane) and power (rayPower_W), else the
/// set-up's for every lane.
template <bool kReflects, bool kOwnRays, class Sides>
PIXSRP_LANE_INLINE void strike(const CurvedStrikeSetup& setup, const Sides& sides, int n, CurvedStrikeLanes& lanes) {
  const double sdx = setup.dir_B.x(), sdy = setup.dir_B.y(), sdz = setup.dir_B.z(), sharedPower_W = setup.power_W;
  const double sharedMomentum = sharedPower_W / kSpeedOfLight_mps;  // [N]
  const double cx = setup.centerOfMass_m.x(), cy = setup.centerOfMass_m.y(), cz = setup.centerOfMass_m.z();
  QuadricHitLanes& h = lanes.hits;
  // Every lane refined first, then every lane struck: each pass's chain of square roots and
  // divisions is short, and the lanes' chains run side by side (the same bits as lane by lane).
  refineQuadricLanesIn(h, n, [&](int k) { return sides.side(k); });
  for (int k = 0; k < n; ++k) {
    const QuadricSideLane side = sides.side(k);
    const double dx = kOwnRays ? side.dirX : sdx, dy = kOwnRays ? side.dirY : sdy, dz = kOwnRays ? side.dirZ : sdz;
    const double power_W = kOwnRays ? lanes.rayPower_W[k] : sharedPower_W;
    const double momentum = kOwnRays ? power_W / kSpeedOfLight_mps : sharedMomentum;  // (interact()'s)
    // RayScene::refineAll's hit point, and PathTracer::strike's lit face (exact: a sign).
    const double t = h.t[k];
    const double px = h.originX[k] + t * side.dirX, py = h.originY[k] + t * side.dirY, pz = h.originZ[k] + t * side.dirZ;
    const double nx = h.normalX[k], ny = h.normalY[k], nz = h.normalZ[k];
    const bool front = ((dx * nx + dy * ny) + dz * nz) < 0.0;
    const double sign = front ? 1.0 : -1.0;
    const double specular = front ? sides.specularFront(k) : sides.specularBack(k);
    const double diffuse = front ? sides.diffuseFront(k) : sides.diffuseBack(k);
    lanes.front[k] = front ? 1.0 : 0.0;
    lanes.reflectedPower_W[k] = power_W * specular;
    strikeLane<kReflects>(k, px, py, pz, sign * nx, sign * ny, sign * nz, dx, dy, dz, momentum, 1.0 - specular, 2.0 * specular,
                          (2.0 / 3.0) * diffuse, cx, cy, cz, lanes);
  }
}

}  // namespace

PIXSRP_LANE_CLONES
void strikeCurvedLanes(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes) {
  const EachLanesSide sides{lanes};
  if (setup.reflects)
    strike<true, false>(setup, sides, n, lanes);
  else
    strike<false, false>(setup, sides, n, lanes);
}

PIXSRP_LANE_CLONES
void strikeCurvedSideLanes(const CurvedStrikeSetup& setup, const CurvedSide& side, int n, CurvedStrikeLanes& lanes) {
  const OneSide sides{sideLane(*side.side, side.frontSign, setup.dir_B), side};
  if (setup.reflects)
    strike<true, false>(setup, sides, n, lanes);
  else
    strike<false, false>(setup, sides, n, lanes);
}

PIXSRP_LANE_CLONES
void strikeCurvedRayLanes(const CurvedStrikeSetup& setup, int n, CurvedStrikeLanes& lanes) {
  const EachLanesSide sides{lanes};
  strike<true, true>(setup, sides, n, lanes);
}

PIXSRP_LANE_CLONES
void strikeDiscRayLanes(const CurvedStrikeSetup& setup, int n, const DiscRayLanes& d, CurvedStrikeLanes& lanes) {
  const double cx = setup.centerOfMass_m.x(), cy = setup.centerOfMass_m.y(), cz = setup.centerOfMass_m.z();
  for (int k = 0; k < n; ++k) {
    const double dx = d.dirX[k], dy = d.dirY[k], dz = d.dirZ[k];
    const double nx = d.normalX[k], ny = d.normalY[k], nz = d.normalZ[k];
    // refineHit(Disc): the plane's t, or Embree's where the ray runs in the plane; the hit point
    // as RayScene::refine takes it. The same dot product gives PathTracer::strike's lit face.
    const double denom = (nx * dx + ny * dy) + nz * dz;
    const double t = discPlaneT(nx, ny, nz, d.centerX[k], d.centerY[k], d.centerZ[k], d.originX[k], d.originY[k], d.originZ[k], denom, d.tHint[k]);
    lanes.hits.t[k] = t;
    const double px = d.originX[k] + t * dx, py = d.originY[k] + t * dy, pz = d.originZ[k] + t * dz;
    const bool front = denom < 0.0;
    const double sign = front ? 1.0 : -1.0;
    const double specular = front ? lanes.specularFront[k] : lanes.specularBack[k];
    const double diffuse = front ? lanes.diffuseFront[k] : lanes.diffuseBack[k];
    const double power_W = lanes.rayPower_W[k];
    lanes.front[k] = front ? 1.0 : 0.0;
    lanes.reflectedPower_W[k] = power_W * specular;
    strikeLane<true>(k, px, py, pz, sign * nx, sign * ny, sign * nz, dx, dy, dz, power_W / kSpeedOfLight_mps, 1.0 - specular, 2.0 * specular,
                     (2.0 / 3.0) * diffuse, cx, cy, cz, lanes);
  }
}

}  // namespace pixsrp::detail
