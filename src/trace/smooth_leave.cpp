#include "trace/smooth_leave.h"

#include <algorithm>
#include <cmath>

#include "trace/angle_below.h"

namespace pixsrp::detail {

namespace {

/// Most groups of chunks looked at for one direction's triangles; beyond, those left are not
/// proven. A patch has a budget of its own (it is proven only where its triangle was not).
constexpr std::size_t kChunkWork = 1'000'000;
constexpr std::size_t kPatchChunkWork = 4096;
constexpr double kRight = 0.5 * 3.14159265358979323846;
/// How far above grazing its own surface every reflected direction must leave, in radians: the
/// ray then clears the float mesh Embree traces (1e-7 of the model's size off the double one)
/// within 1e-4 of the model's size, and the launch offset covers the start.
constexpr double kGraze = 1e-3;
/// A whole triangle's barycentric weights: its corners.
constexpr std::array<std::array<double, 3>, 3> kCorners{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};

/// f(i) for each corner i of triangles t0 .. t0 + count - 1 of `o`, triangle after triangle: the
/// vertices a chunk's or a group's sphere bounds (ballsOf), and a chunk's plane test (planeClear).
template <class F>
void forCorners(const OutlineMesh& o, std::size_t t0, std::size_t count, F&& f) {
  for (std::size_t t = t0; t < std::min(o.triangles.size(), t0 + count); ++t)
    for (std::uint32_t i : o.triangles[t]) f(i);
}

}  // namespace

bool SmoothLeaveProof::withinWork(const std::vector<OutlineMesh>& outlines) {
  std::size_t smooth = 0;
  for (const auto& o : outlines) smooth += o.smoothOf.size();
  return smooth > 0 && static_cast<double>(smooth) * static_cast<double>(outlines.size()) <= kMirrorEscapeWork;
}

SmoothLeaveProof::Balls SmoothLeaveProof::ballsOf(const OutlineMesh& o, const std::vector<Vec3>& posed_B) {
  Balls balls;
  if (posed_B.empty()) {
    balls.whole = {Vec3::Zero(), INFINITY};
    return balls;
  }
  // (a box, then the greatest distance from its centre, over the vertices `eachVertex` visits;
  // the box, widened by the margin, into `widened` where asked for)
  const auto ballOf = [&](auto&& eachVertex, Bounds3* widened = nullptr) {
    Bounds3 box;
    eachVertex([&](std::uint32_t i) { box.extend(posed_B[i]); });
    // The outline of a curved shape lies within margin_m of its surface.
    Ball b{box.center(), o.margin_m};
    eachVertex([&](std::uint32_t i) { b.radius_m = std::max(b.radius_m, (posed_B[i] - b.centre_B).norm() + o.margin_m); });
    if (widened) *widened = {box.lo - Vec3::Constant(o.margin_m), box.hi + Vec3::Constant(o.margin_m)};
    return b;
  };
  balls.whole = ballOf(
      [&](auto&& f) {
        for (std::uint32_t i = 0; i < posed_B.size(); ++i) f(i);
      },
      &balls.wholeBox);
  const auto corners = [&o](std::size_t t0, std::size_t count) { return [&o, t0, count](auto&& f) { forCorners(o, t0, count, f); }; };
  const std::size_t count = o.triangles.size();
  for (std::size_t t0 = 0; t0 < count; t0 += kChunk) balls.chunks.push_back(ballOf(corners(t0, kChunk)));
  for (std::size_t t0 = 0; t0 < count; t0 += kChunk * kChunk) balls.groups.push_back(ballOf(corners(t0, kChunk * kChunk), &balls.groupBoxes.emplace_back()));
  return balls;
}

SmoothLeaveProof::PosedBalls::PosedBalls(const std::vector<OutlineMesh>& outlines, const std::vector<std::vector<Vec3>>& posed,
                                         const std::vector<std::optional<Balls>>* fixed)
    : own_(outlines.size()), of_(outlines.size()) {  // (of_ points into own_: never resized again)
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    if (fixed && c < fixed->size() && (*fixed)[c]) {
      of_[c] = &*(*fixed)[c];
    } else {
      own_[c] = ballsOf(outlines[c], posed[c]);
      of_[c] = &own_[c];
    }
    if (!posed[c].empty()) size_m_ = std::max(size_m_, of_[c]->whole.centre_B.norm() + of_[c]->whole.radius_m);
  }
}

std::vector<std::optional<SmoothLeaveProof::Balls>> SmoothLeaveProof::fixedBalls(const std::vector<OutlineMesh>& outlines,
                                                                                   const std::vector<Component>& components) {
  // (posedVertices with RayScene's transform of a fixed component, the identity: the same bits
  // as every pose's, -0 turned +0 included)
  const std::vector<Rigid3> identity(outlines.size(), Rigid3::Identity());
  const auto posed = posedVertices(outlines, identity);
  std::vector<std::optional<Balls>> fixed(outlines.size());
  for (std::size_t c = 0; c < outlines.size(); ++c)
    if (components[c].articulation < 0) fixed[c] = ballsOf(outlines[c], posed[c]);
  return fixed;
}

SmoothLeaveProof::SmoothLeaveProof(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                   const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B, bool reflectionsFollowed, bool onDemand,
                                   const std::vector<std::optional<Balls>>* fixed)
    : outlines_(outlines), bodyFromComponent_(bodyFromComponent), posed_(posed), dir_(-sun_B) {
  leave_.resize(outlines.size());
  if (!reflectionsFollowed || !withinWork(outlines)) return;  // none proven
  // Each component's spheres (ballsOf): those of a component fixed to the body as the model found
  // them once, the others' from this pose.
  balls_ = PosedBalls(outlines, posed, fixed);
  const double size_m = balls_.size_m();
  // Slack on the plane tests: above the offset a reflected ray is launched at, and rounding.
  slack_m_ = 1e-5 * (size_m + 1e-9);
  // The outward face planes of each closed convex component, in B: normal and offset (slack in);
  // and each bowl's up and rim, in B.
  faces_.resize(outlines.size());
  bowls_.resize(outlines.size());
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    const OutlineMesh& o = outlines[c];
    const Eigen::Matrix3d R = bodyFromComponent[c].linear();
    if (o.convex) {
      std::vector<ConvexFaces::Plane> planes;
      std::vector<Vec3> pointOn;
      for (std::size_t f = 0; f < o.triangles.size(); ++f) {
        const Vec3 n = R * (o.outwardSign * o.normals[f]);
        const Vec3& corner = posed[c][o.triangles[f][0]];
        planes.push_back({n, n.dot(corner) + o.margin_m + slack_m_});
        pointOn.push_back(corner);
      }
      faces_[c] = ConvexFaces(std::move(planes), pointOn, size_m);
    }
    const auto& field = o.heightField;
    if (field.valid && field.bowl != 0 && !field.rim.empty()) {
      Bowl& bowl = bowls_[c];
      bowl.up_B = R * (static_cast<double>(field.bowl) * field.axis);
      for (const auto& e : field.rim) {
        const Vec3 n = R * e.outward;
        const Vec3 &a = posed[c][e.a], &b = posed[c][e.b];
        bowl.rim.push_back({n, std::max(n.dot(a), n.dot(b)), std::max(bowl.up_B.dot(a), bowl.up_B.dot(b)), std::atan(e.slope)});
      }
    }
  }
  // Where the work limit cannot be reached by every smooth triangle's every group of chunks, a
  // triangle's verdict is the plain AND over the other components, whatever was proven before it:
  // each is then proven when first asked for (leaves), and many never are (the far side of a
  // closed mesh, what lies in shadow). Otherwise every triangle is proven now, in order, the work
  // counted over them all.
  std::size_t groupsAll = 0;
  for (std::size_t c = 0; c < balls_.size(); ++c) groupsAll += balls_[c].groups.size();
  double workMost = 0.0;  // (each smooth triangle looking at every other component's every group)
  for (std::size_t c = 0; c < outlines.size(); ++c)
    workMost += static_cast<double>(std::count_if(outlines[c].smoothOf.begin(), outlines[c].smoothOf.end(), [](auto s) { return s >= 0; })) *
                static_cast<double>(groupsAll - balls_[c].groups.size());
  const bool limitOut = workMost <= static_cast<double>(kChunkWork);
  for (std::size_t c = 0; c < outlines.size(); ++c)
    if (!outlines[c].smoothOf.empty()) leave_[c] = std::vector<std::atomic<std::uint8_t>>(outlines[c].triangles.size());
  if (limitOut && onDemand) return;  // (proven when asked for)
  std::size_t work = 0;
  for (std::size_t c = 0; c < outlines.size(); ++c) {
    const OutlineMesh& o = outlines[c];
    if (o.smoothOf.empty()) continue;
    for (std::size_t t = 0; t < o.triangles.size(); ++t) leave_[c][t].store(verdict(c, t, work) ? kYes : kNo, std::memory_order_relaxed);
  }
}

bool SmoothLeaveProof::verdict(std::size_t c, std::size_t t, std::size_t& work) const {
  Reflections r;
  return outlines_[c].smoothOf[t] >= 0 && reflectionsOf(c, t, kCorners.data(), kCorners.size(), r) && ownAside(c, t, r) &&
         othersClear(c, r, work, kChunkWork);
}

bool SmoothLeaveProof::prove(std::size_t c, std::size_t t) const {
  // (Asked for: the verdict does not depend on what was proven before; threads that prove the same
  // triangle at once store the same verdict.)
  std::size_t work = 0;
  const bool yes = verdict(c, t, work);
  leave_[c][t].store(yes ? kYes : kNo, std::memory_order_relaxed);
  return yes;
}

std::vector<std::vector<char>> SmoothLeaveProof::triangles() const {
  std::vector<std::vector<char>> all(leave_.size());
  for (std::size_t c = 0; c < leave_.size(); ++c)
    for (std::size_t t = 0; t < leave_[c].size(); ++t) all[c].push_back(leaves(c, t) ? 1 : 0);
  return all;
}

bool SmoothLeaveProof::patchLeaves(std::size_t c, std::size_t t, const std::array<double, 3>* weights, std::size_t count) const {
  if (leave_[c].empty() || outlines_[c].smoothOf[t] < 0) return false;
  if (leaves(c, t)) return true;
  Reflections r;
  if (count == 0 || count > r.points.size() || !reflectionsOf(c, t, weights, count, r)) return false;
  std::size_t work = 0;
  return ownAside(c, t, r) && othersClear(c, r, work, kPatchChunkWork);
}

bool SmoothLeaveProof::reflectionsOf(std::size_t c, std::size_t t, const std::array<double, 3>* weights, std::size_t count,
                                     Reflections& r) const {
  const OutlineMesh& o = outlines_[c];
  const Eigen::Matrix3d R = bodyFromComponent_[c].linear();
  const Vec3 flat = R * o.normals[t];
  const double facing = dir_.dot(flat);
  if (facing == 0.0) return false;
  r.side = facing < 0.0 ? 1.0 : -1.0;  // the lit side's normals
  r.litFlat = r.side * flat;
  std::array<Vec3, 3> corner, shading;
  for (std::size_t k = 0; k < 3; ++k) {
    corner[k] = posed_[c][o.triangles[t][k]];
    shading[k] = r.side * (R * o.shadingNormals[o.cornerNormalOf[t][k]]);
  }
  // The interpolated normal is affine in the point before it is normalised: over the patch it lies
  // in the cone of its values at the patch's corners.
  std::array<Vec3, 8> normal;
  Vec3 mean = Vec3::Zero();
  r.count = count;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& w = weights[i];
    r.points[i] = w[0] * corner[0] + w[1] * corner[1] + w[2] * corner[2];
    const Vec3 n = w[0] * shading[0] + w[1] * shading[1] + w[2] * shading[2];
    if (!(n.norm() > 1e-6)) return false;
    normal[i] = n.normalized();
    mean += normal[i];
  }
  if (!(mean.norm() > 1e-6)) return false;
  mean.normalize();
  double spread = 0.0;
  for (std::size_t i = 0; i < count; ++i) spread = std::max(spread, angle(normal[i], mean));
  r.axis = (dir_ - 2.0 * dir_.dot(mean) * mean).normalized();
  // The kernel uses the triangle's own normal where the light would meet the interpolated one from
  // behind or leave below the triangle (near a contour): its reflection counts too unless neither
  // can happen anywhere in the cone.
  const bool interpolatedOnly = angle(-dir_, mean) + spread < kRight && angle(r.axis, r.litFlat) + 2.0 * spread < kRight;
  if (!interpolatedOnly) spread = std::max(spread, angle(r.litFlat, mean));
  r.cone = 2.0 * spread;
  r.cosCone = std::cos(r.cone), r.sinCone = std::sin(r.cone);
  r.centre = Vec3::Zero();
  for (std::size_t i = 0; i < count; ++i) r.centre += r.points[i];
  r.centre /= static_cast<double>(count);
  for (std::size_t i = 0; i < count; ++i) r.radius_m = std::max(r.radius_m, (r.points[i] - r.centre).norm());
  return true;
}

bool SmoothLeaveProof::ownAside(std::size_t c, std::size_t t, const Reflections& r) const {
  // Its own mesh cannot be struck when it is a closed convex one; when it lies wholly behind the
  // lit side's plane and every reflected direction points strictly away from that plane (the
  // outside of a dish or an open tube); when it is a height field and every reflected direction
  // climbs away from it on the lit side more steeply than it does; or when the lit side is a
  // bowl's inside whose rim every reflection passes above (inside a dish).
  const OutlineMesh& o = outlines_[c];
  if (o.convex) return true;
  const std::uint8_t litSide = r.side > 0.0 ? OutlineMesh::kSupportsFront : OutlineMesh::kSupportsBack;
  if (!o.supports.empty() && (o.supports[t] & litSide) && angle(r.axis, r.litFlat) + r.cone < kRight - kGraze) return true;
  if (!o.heightField.valid) return false;
  Vec3 up = bodyFromComponent_[c].linear() * o.heightField.axis;
  if (up.dot(r.litFlat) < 0.0) up = -up;
  if (angle(r.axis, up) + r.cone < kRight - std::atan(o.heightField.slope) - kGraze) return true;
  return bowlAside(c, r);
}

bool SmoothLeaveProof::bowlAside(std::size_t c, const Reflections& r) const {
  // Heights h along the bowl's up: the surface is a convex function over its convex rim polygon.
  // Along a reflected ray x(s) = p + s d from a point p of it, (surface height - ray height) is
  // convex in s and zero at s = 0, so it stays below zero up to where the ray's track crosses the
  // rim if it is below zero there; beyond the rim nothing of the mesh lies. The track leaves through
  // some rim edge e it heads out of (d . n_e > 0). Either the ray is then above e's ends,
  //   h(p) + (gap_e / (d . n_e)) (d . up) >= height_e, gap_e = offset_e - n_e . p,
  // or it climbs faster than e's triangle rises (whose plane lies under the whole bowl). Each bound
  // is taken at its worst over the patch and the cone, for every edge it could leave through.
  const Bowl& bowl = bowls_[c];
  if (bowl.up_B.isZero() || bowl.up_B.dot(r.litFlat) <= 0.0) return false;
  if (!(angle(r.axis, r.litFlat) + r.cone < kRight - kGraze)) return false;  // leaves its own triangle
  const double tilt = angle(r.axis, bowl.up_B) + r.cone;
  if (!(tilt < kRight - kGraze)) return false;
  const double climb = std::cos(tilt);  // least d . up
  const double elevation = kRight - tilt;
  double lowest = INFINITY;
  for (std::size_t i = 0; i < r.count; ++i) lowest = std::min(lowest, bowl.up_B.dot(r.points[i]));
  for (const Rim& e : bowl.rim) {
    const double towards = angle(r.axis, e.outward) - r.cone;
    if (towards >= kRight) continue;  // no reflected track heads out through it
    const double most = towards > 0.0 ? std::cos(towards) : 1.0;  // greatest d . n_e
    if (elevation > e.rise + kGraze) continue;
    double nearest = INFINITY;
    for (std::size_t i = 0; i < r.count; ++i) nearest = std::min(nearest, e.offset_m - e.outward.dot(r.points[i]));
    const double gap = std::max(0.0, nearest);
    if (lowest + gap * (climb / most - kGraze) < e.height_m + slack_m_) return false;
  }
  return true;
}

bool SmoothLeaveProof::ballClear(const Ball& b, const Reflections& r) const {
  // A ray from within `radius` of the centre, within `cone` of the axis, reaches a ball only if
  // the ball's centre is within cone + the ball's angular radius from where the ray starts + the
  // start's parallax, of the axis.
  const Vec3 toBall = b.centre_B - r.centre;
  const double distance = toBall.norm();
  if (distance <= b.radius_m + r.radius_m) return false;
  return angleBeyondReach(toBall / distance, r.axis, r.cone, r.cosCone, r.sinCone, std::min(1.0, b.radius_m / (distance - r.radius_m)),
                          std::min(1.0, r.radius_m / distance));
}

bool SmoothLeaveProof::planeClear(std::size_t c2, std::size_t chunk, const Reflections& r) const {
  const Ball& b = balls_[c2].chunks[chunk];
  // A plane separates them: every reflected direction d has d . m > 0, and every vertex of the
  // chunk lies below the patch's lowest corner along m. m leans from the axis away from the chunk
  // as far as the cone allows.
  const double lean = kRight - r.cone - kGraze;
  if (!(lean > 0.0)) return false;
  Vec3 away = r.centre - b.centre_B;
  away -= away.dot(r.axis) * r.axis;
  const Vec3 leaned = away.norm() > 0.0 ? Vec3(std::cos(lean) * r.axis + std::sin(lean) * away.normalized()) : r.axis;
  for (const Vec3& m : {leaned, r.axis}) {
    double lowest = INFINITY, highest = -INFINITY;
    for (std::size_t i = 0; i < r.count; ++i) lowest = std::min(lowest, r.points[i].dot(m));
    forCorners(outlines_[c2], chunk * kChunk, kChunk, [&](std::uint32_t i) { highest = std::max(highest, posed_[c2][i].dot(m)); });
    if (highest + outlines_[c2].margin_m + slack_m_ < lowest) return true;
  }
  return false;
}

bool SmoothLeaveProof::faceClear(std::size_t c2, const Reflections& r) const {
  // A closed convex component lies wholly behind each of its own faces' planes: one that has the
  // patch ahead, and that every reflected direction points away from, separates them.
  if (faces_[c2].empty()) return false;
  return faces_[c2].anyAhead(AngleBelow(r.axis, r.cone, kRight - kGraze), r.points.data(), r.count);
}

bool SmoothLeaveProof::othersClear(std::size_t c, const Reflections& r, std::size_t& work, std::size_t workLimit) const {
  for (std::size_t c2 = 0; c2 < outlines_.size(); ++c2) {
    const Balls& b = balls_[c2];
    if (c2 == c || ballClear(b.whole, r) || faceClear(c2, r)) continue;
    work += b.groups.size();
    if (work > workLimit) return false;
    for (std::size_t g = 0; g < b.groups.size(); ++g) {
      if (ballClear(b.groups[g], r)) continue;
      for (std::size_t k = g * kChunk; k < std::min(b.chunks.size(), (g + 1) * kChunk); ++k)
        if (!ballClear(b.chunks[k], r) && !planeClear(c2, k, r)) return false;
    }
  }
  return true;
}

std::vector<std::vector<char>> smoothReflectionsLeave(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent,
                                                      const std::vector<std::vector<Vec3>>& posed, const Vec3& sun_B) {
  return SmoothLeaveProof(outlines, bodyFromComponent, posed, sun_B).triangles();
}

}  // namespace pixsrp::detail
