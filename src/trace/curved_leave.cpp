#include "trace/curved_leave.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "geometry/shapes/axial_quadric.h"
#include "trace/angle_below.h"
#include "pixsrp/geometry/shapes/disc.h"

namespace pixsrp::detail {

namespace {

/// Least elevation above a dish's rim plane its reflections must have, radians.
constexpr double kLeastRise = 0.01;

/// Whether every reflection off patch `p` of the inner face of paraboloid side `q` (c1 > 0, its
/// rim at its greatest height H = zMax, of radius R) whose directions are within `spread` of
/// `axis` leaves it: each crosses the rim's plane inside the rim. A ray leaving a point of the
/// dish at height H - w (rho^2 <= c1 (H - w): on it, or a launch offset inside) with slope
/// u = r_perp / (r . a) across the plane crosses it at x, |x|^2 <= R^2 + w g with
/// g = 2 rho . u + w |u|^2 - c1: inside when g < 0. g is bounded over the patch from its grid
/// (a start within `near_m` of a grid point) and over the fan (|u - u_a| <= spread / sin^2 of the
/// least elevation, the gnomonic map's largest stretch) by its derivatives.
bool crossesInsideRim(const AxialQuadric& q, const CurvedPatch& p, double near_m, const Vec3& axis, double spread, double slack_m) {
  const double rise = axis.dot(q.axis);
  const double leastElevation = std::asin(std::clamp(rise, -1.0, 1.0)) - spread;
  if (!(leastElevation > kLeastRise)) return false;
  const double height = q.zMax, rim = std::sqrt(q.c0 + q.c1 * height);
  const Vec3 slope = (axis - rise * q.axis) / rise;
  const double slopeSpread = spread / (std::sin(leastElevation) * std::sin(leastElevation));
  const double slopeMost = slope.norm() + slopeSpread;
  double gMost = -INFINITY, wMost = 0.0;
  for (const Vec3& point : p.points_m) {
    const Vec3 r = point - q.origin;
    const double w = height - r.dot(q.axis);
    const Vec3 rho = r - r.dot(q.axis) * q.axis;
    gMost = std::max(gMost, 2.0 * rho.dot(slope) + w * slope.squaredNorm() - q.c1);
    wMost = std::max(wMost, std::abs(w));
  }
  wMost += near_m;
  const double bound = gMost + near_m * (2.0 * slopeMost + slopeMost * slopeMost) + slopeSpread * (2.0 * (rim + near_m) + 2.0 * wMost * slopeMost) +
                       wMost * slopeSpread * slopeSpread;
  // (inside by slack: |x| <= R - slack wherever w g <= -2 R slack; near the rim, where w is
  // small, the launch offset keeps the start inside)
  return bound < -slack_m;
}

}  // namespace

CurvedLeaveProof::Patches CurvedLeaveProof::patchesFor(const RayScene& scene) {
  const auto& components = scene.craft().components;
  Patches patches(components.size());
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (std::holds_alternative<TriangleMesh>(components[c].shape) || components[c].articulation >= 0) continue;
    for (const SurfacePart& part : scene.parts(static_cast<unsigned>(c))) patches[c].push_back(patchesOf(part));
  }
  return patches;
}

CurvedLeaveProof::CurvedLeaveProof(const RayScene& scene, const std::vector<OutlineMesh>& outlines, const std::vector<std::vector<Vec3>>& posed,
                                   const std::vector<std::optional<SmoothLeaveProof::Balls>>& fixed, const Patches& patches,
                                   const Vec3& sun_B, bool reflectionsFollowed) {
  const auto& components = scene.craft().components;
  leave_.resize(components.size());
  const bool any = std::any_of(patches.begin(), patches.end(), [](const auto& p) { return !p.empty(); });
  if (!reflectionsFollowed || !any) return;
  own_.resize(outlines.size());  // (balls_ points into it: never resized again)
  balls_.resize(outlines.size());
  double size_m = 0.0;
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    if (c < fixed.size() && fixed[c]) {
      balls_[c] = &*fixed[c];
    } else {
      own_[c] = SmoothLeaveProof::ballsOf(outlines[c], posed[c]);
      balls_[c] = &own_[c];
    }
    if (!posed[c].empty()) size_m = std::max(size_m, balls_[c]->whole.centre_B.norm() + balls_[c]->whole.radius_m);
  }
  // Slack: above Embree's float error at the model's size; the launch offset is added to it.
  slack_m_ = 1e-5 * (size_m + 1e-9);
  const double start_m = scene.launchOffset_m() + slack_m_;
  const Vec3 sun = sun_B.normalized(), d = -sun;
  for (std::size_t c = 0; c < patches.size(); ++c) {
    if (patches[c].empty()) continue;
    const Shape& shape = components[c].shape;
    const bool loneDisc = std::holds_alternative<Disc>(shape);
    const bool dish = std::holds_alternative<Paraboloid>(shape);
    const Vec3 inside = balls_[c]->whole.centre_B;  // (the middle of the convex solid the shape bounds)
    const auto& parts = scene.parts(static_cast<unsigned>(c));
    leave_[c].assign(parts.size(), {0, 0});
    for (std::size_t k = 0; k < parts.size(); ++k)
      for (int face = 0; face < 2; ++face) {
        const double faceSign = face == 0 ? 1.0 : -1.0;
        // Which faces cannot send their reflections back onto their own shape, and the dish's
        // inner face, which may.
        const auto* side = std::get_if<AxialQuadric>(&parts[k].surface);
        const auto* disc = std::get_if<Disc>(&parts[k].surface);
        bool outer = false;
        if (side) outer = faceSign * parts[k].frontSign > 0.0;
        else outer = loneDisc || faceSign * disc->normal.dot(disc->center_m - inside) > 0.0;
        const bool rimTest = side && dish && !outer && side->c1 > 0.0;
        if (!outer && !rimTest) continue;
        bool proven = true;
        for (const CurvedPatch& p : patches[c][k]) {
          const Vec3 normal = faceSign * p.frontNormal;
          if (normal.dot(sun) <= -p.sinSpread) continue;  // (unlit everywhere: a quarter turn and the spread from the Sun)
          if (!(p.spread < 0.25 * std::numbers::pi)) {  // (a fan of half a turn or more proves nothing)
            proven = false;
            break;
          }
          // (the fan's half-angle, twice the normals': its cosine and sine by the double angle)
          const Fan fan{p.centre_m, p.radius_m + start_m, (d - 2.0 * d.dot(normal) * normal).normalized(), 2.0 * p.spread,
                        p.cosSpread * p.cosSpread - p.sinSpread * p.sinSpread, 2.0 * p.sinSpread * p.cosSpread};
          if ((rimTest && !crossesInsideRim(*side, p, p.step_m + start_m, fan.axis, fan.spread, slack_m_)) || !othersClear(c, fan)) {
            proven = false;
            break;
          }
        }
        leave_[c][k][static_cast<std::size_t>(face)] = proven ? 1 : 0;
      }
  }
}

bool CurvedLeaveProof::ballClear(const SmoothLeaveProof::Ball& b, const Fan& fan) const {
  // A ray from a point of the fan's sphere meets b only if the parallel ray from its centre meets
  // b widened by the fan's radius: within asin(reach / distance) of the direction to b's centre.
  const Vec3 v = b.centre_B - fan.centre_m;
  const double distance = v.norm(), reach = b.radius_m + fan.radius_m;
  if (!(distance > reach)) return false;
  return angleBeyondReach(v / distance, fan.axis, fan.spread, fan.cosSpread, fan.sinSpread, reach / distance, 0.0);
}

bool CurvedLeaveProof::othersClear(std::size_t c, const Fan& fan) const {
  for (std::size_t c2 = 0; c2 < balls_.size(); ++c2) {
    if (c2 == c || ballClear(balls_[c2]->whole, fan)) continue;
    const auto& groups = balls_[c2]->groups;
    if (groups.empty()) return false;
    for (const auto& g : groups)
      if (!ballClear(g, fan)) return false;
  }
  return true;
}

}  // namespace pixsrp::detail
