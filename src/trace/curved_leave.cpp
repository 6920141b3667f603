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
/// Least angle, radians, by which every reflected direction climbs away from a separating plane.
constexpr double kGraze = 1e-3;

/// v's part across the unit axis a.
Vec3 across(const Vec3& v, const Vec3& a) { return v - v.dot(a) * a; }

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
    const Vec3 rho = across(r, q.axis);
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
  balls_ = SmoothLeaveProof::PosedBalls(outlines, posed, &fixed);
  // Slack: above Embree's float error at the model's size; the launch offset is added to it.
  slack_m_ = 1e-5 * (balls_.size_m() + 1e-9);
  const double start_m = scene.launchOffset_m() + slack_m_;
  const Vec3 sun = sun_B.normalized(), d = -sun;
  for (std::size_t c = 0; c < patches.size(); ++c) {
    if (patches[c].empty()) continue;
    const Shape& shape = components[c].shape;
    const bool loneDisc = std::holds_alternative<Disc>(shape);
    const bool dish = std::holds_alternative<Paraboloid>(shape);
    const Vec3 inside = balls_[c].whole.centre_B;  // (the middle of the convex solid the shape bounds)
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
        // (a face that reflects no sunlight specularly casts no first reflection to spare)
        const int material = components[c].materialOf(0, face == 0);
        if (material >= 0 && !(scene.craft().materials[static_cast<std::size_t>(material)].optics.specular() > 0.0)) continue;
        const AxialQuadric* cylinder = side && outer && side->c1 == 0.0 && side->c2 == 0.0 && side->c0 > 0.0 ? side : nullptr;
        bool proven = true;
        for (const CurvedPatch& p : patches[c][k]) {
          const Vec3 normal = faceSign * p.frontNormal;
          if (normal.dot(sun) <= -p.sinSpread) continue;  // (unlit everywhere: a quarter turn and the spread from the Sun)
          if (!(p.spread < 0.25 * std::numbers::pi)) {  // (a fan of half a turn or more proves nothing)
            proven = false;
            break;
          }
          // (the fan's half-angle, twice the normals': its cosine and sine by the double angle)
          Fan fan{p.centre_m,
                  p.radius_m + start_m,
                  (d - 2.0 * d.dot(normal) * normal).normalized(),
                  2.0 * p.spread,
                  p.cosSpread * p.cosSpread - p.sinSpread * p.sinSpread,
                  2.0 * p.sinSpread * p.cosSpread,
                  &p,
                  p.step_m + start_m,
                  cylinder};
          if (cylinder) alongTheAxis(fan);
          if ((rimTest && !crossesInsideRim(*side, p, p.step_m + start_m, fan.axis, fan.spread, slack_m_)) || !othersClear(c, fan)) {
            proven = false;
            break;
          }
        }
        leave_[c][k][static_cast<std::size_t>(face)] = proven ? 1 : 0;
      }
  }
}

void CurvedLeaveProof::alongTheAxis(Fan& fan) {
  const Vec3& a = fan.cylinder->axis;
  const double da = fan.axis.dot(a);
  if (!(std::abs(da) > std::sin(kGraze) && std::abs(da) < std::cos(kGraze))) return;  // (along stays zero)
  fan.along = da > 0.0 ? a : Vec3(-a);
}

void CurvedLeaveProof::findStarts(const Fan& fan) {
  fan.startsFound = true;
  const Vec3& a = fan.cylinder->axis;
  Vec3 centre = Vec3::Zero();
  for (const Vec3& point : fan.patch->points_m) centre += across(point, a);
  fan.acrossCentre_m = centre / static_cast<double>(fan.patch->points_m.size());
  fan.alongLo_m = INFINITY, fan.alongHi_m = -INFINITY;
  for (const Vec3& point : fan.patch->points_m) {
    fan.acrossRadius_m = std::max(fan.acrossRadius_m, (across(point, a) - fan.acrossCentre_m).norm());
    fan.alongLo_m = std::min(fan.alongLo_m, point.dot(a)), fan.alongHi_m = std::max(fan.alongHi_m, point.dot(a));
  }
  fan.acrossRadius_m += fan.near_m, fan.alongLo_m -= fan.near_m, fan.alongHi_m += fan.near_m;
}

bool CurvedLeaveProof::ballClear(const SmoothLeaveProof::Ball& b, const Fan& fan) const {
  // A ray from a point of the fan's sphere meets b only if the parallel ray from its centre meets
  // b widened by the fan's radius: within asin(reach / distance) of the direction to b's centre.
  const Vec3 v = b.centre_B - fan.centre_m;
  const double distance = v.norm(), reach = b.radius_m + fan.radius_m;
  if (!(distance > reach)) return false;
  return angleBeyondReach(v / distance, fan.axis, fan.spread, fan.cosSpread, fan.sinSpread, reach / distance, 0.0);
}

bool CurvedLeaveProof::planeClear(const SmoothLeaveProof::Ball* chunks, std::size_t count, const Bounds3& box, const Vec3& centre_B,
                                  const Fan& fan) const {
  // A plane separates them: every reflected direction d has d . m > 0, and the part (held by
  // `box` and by each of `count` spheres `chunks`, around the component's outline, its margin in)
  // lies below every start along m, so a ray only climbs away from it. m within `lean` of the
  // fan's axis (m . axis >= cos lean) makes d . m >= sin kGraze for every d of the fan.
  if (box.empty()) return false;  // (nothing is known of where it lies)
  const double lean = 0.5 * std::numbers::pi - fan.spread - kGraze;
  if (!(lean > 0.0)) return false;
  const double cosLean = std::cos(lean);
  // m: the direction from the part to the fan's centre where within `lean`, else the axis leaned
  // towards it as far as that; the axis itself; and the body's axes (spacecraft are mostly built
  // along them). Off a cylinder's side every reflection keeps the sunlight's share along its axis
  // a (the normals are across it): each climbs along a sign(d . a) at |d . a|, however wide the
  // fan, so that m is taken whenever the share is above grazing.
  const Vec3 from = fan.centre_m - centre_B;
  const Vec3 sideways = across(from, fan.axis);
  Vec3 toward = fan.axis;
  if (from.norm() > 0.0 && from.normalized().dot(fan.axis) >= cosLean)
    toward = from.normalized();
  else if (sideways.norm() > 0.0)
    toward = cosLean * fan.axis + std::sin(lean) * sideways.normalized();
  const auto separates = [&](const Vec3& m, double lowest) {
    double highest = m.dot(box.center()) + 0.5 * m.cwiseAbs().dot(box.diagonal());
    if (count > 0) {
      double spheres = -INFINITY;
      for (std::size_t k = 0; k < count; ++k) spheres = std::max(spheres, m.dot(chunks[k].centre_B) + chunks[k].radius_m);
      highest = std::min(highest, spheres);
    }
    return highest + slack_m_ < lowest - fan.near_m;
  };
  const auto lowestAlong = [&](const Vec3& m) {
    double lowest = INFINITY;
    for (const Vec3& point : fan.patch->points_m) lowest = std::min(lowest, m.dot(point));
    return lowest;
  };
  if (separates(toward, lowestAlong(toward)) || separates(fan.axis, lowestAlong(fan.axis))) return true;
  if (!fan.along.isZero() && separates(fan.along, lowestAlong(fan.along))) return true;
  // (the body's axes: the patch's lowest along each is its grid's box, less the step)
  const Bounds3& grid = fan.patch->box_m;
  for (int axis = 0; axis < 3; ++axis)
    for (const double sign : {1.0, -1.0}) {
      if (!(sign * fan.axis[axis] >= cosLean)) continue;
      const Vec3 m = sign * Vec3::Unit(axis);
      if (separates(m, sign > 0.0 ? grid.lo[axis] : -grid.hi[axis])) return true;
    }
  return false;
}

bool CurvedLeaveProof::insideCylinder(const SmoothLeaveProof::Ball& b, const Fan& fan) const {
  // A reflection leaves the outer face of a cylinder's side with r . n > 0 (n: the outward radial
  // direction, r: its direction); its squared distance from the axis, R^2 + 2 t R (r . n) +
  // t^2 |r_perp|^2 at t along it, never falls below R^2. What lies nearer the axis is never met.
  if (!fan.cylinder) return false;
  const AxialQuadric& q = *fan.cylinder;
  const Vec3 r = b.centre_B - q.origin;
  return across(r, q.axis).norm() + b.radius_m + slack_m_ < std::sqrt(q.c0);
}

bool CurvedLeaveProof::slopeClear(const SmoothLeaveProof::Ball& b, const Fan& fan) const {
  // Off a cylinder's side every reflection has the sunlight's share d_a along the axis and so the
  // same slope k = d_a / w (w = sqrt(1 - d_a^2)): from its start s, at a distance tau from s across
  // the axis, it is k tau along it. It meets b (centre c, radius r) only where it is within r of
  // c across the axis, tau in [H - r, H + r] (H: c's distance from s across the axis), and within
  // r along it. Both are taken at their widest over every start: within the fan's `acrossRadius`
  // of `acrossCentre` across the axis, between `alongLo` and `alongHi` along it.
  if (fan.along.isZero()) return false;
  if (!fan.startsFound) findStarts(fan);
  const Vec3& a = fan.cylinder->axis;
  const double da = fan.axis.dot(a), k = da / std::sqrt(std::max(0.0, 1.0 - da * da));
  const double h = (across(b.centre_B, a) - fan.acrossCentre_m).norm();
  const double reach = b.radius_m + slack_m_;
  const double tauLo = std::max(0.0, h - fan.acrossRadius_m - reach), tauHi = h + fan.acrossRadius_m + reach;
  const double lo = fan.alongLo_m + std::min(k * tauLo, k * tauHi), hi = fan.alongHi_m + std::max(k * tauLo, k * tauHi);
  const double cAlong = b.centre_B.dot(a);
  return hi < cAlong - reach || lo > cAlong + reach;
}

bool CurvedLeaveProof::partClear(const SmoothLeaveProof::Ball& ball, const SmoothLeaveProof::Ball* chunks, std::size_t count, const Bounds3& box,
                                 const Fan& fan) const {
  return ballClear(ball, fan) || insideCylinder(ball, fan) || slopeClear(ball, fan) || planeClear(chunks, count, box, ball.centre_B, fan);
}

bool CurvedLeaveProof::othersClear(std::size_t c, const Fan& fan) const {
  constexpr std::size_t kChunk = SmoothLeaveProof::kChunk;
  for (std::size_t c2 = 0; c2 < balls_.size(); ++c2) {
    if (c2 == c) continue;
    const SmoothLeaveProof::Balls& b = balls_[c2];
    if (partClear(b.whole, nullptr, 0, b.wholeBox, fan)) continue;
    if (b.groups.empty()) return false;
    for (std::size_t g = 0; g < b.groups.size(); ++g) {
      const std::size_t k0 = std::min(g * kChunk, b.chunks.size()), k1 = std::min(k0 + kChunk, b.chunks.size());
      if (!partClear(b.groups[g], b.chunks.data() + k0, k1 - k0, b.groupBoxes[g], fan)) return false;
    }
  }
  return true;
}

}  // namespace pixsrp::detail
