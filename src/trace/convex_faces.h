#pragma once
// The outward face planes of a closed convex component, for the escape proofs of smooth_leave.cpp
// (internal): whether one of them has a patch of another component ahead and faces away from
// every reflected direction off it, which separates the patch's reflections from the component.
//
// The answer is the plain loop's over every face (anyAheadEveryFace), bit for bit; the planes
// are looked at in blocks of consecutive faces, and a block is passed over where a bound shows
// that no face of it can pass. A tessellated solid's consecutive faces are neighbours, so a
// block's normals lie close to their mean: with m the block's mean normal, s the largest
// |n_f - m|, and o a point on the block,
//   x . n_f <= x . m + s                               (|x| = 1, Cauchy-Schwarz),
//   n_f . p - offset_f <= m . (p - o) + s |p - o| + max_f (n_f . o - offset_f),
// so the block fails the direction test for every face when the first bound lies below the
// test's cosine by more than its margin (AngleBelow::noneWithin), and fails "p ahead" for every
// face when the second lies below zero by more than the rounding of the dot products (tol_m).
// (A second level, blocks of 64 faces, was tried on the CAD model's bus: its bounds were too
// loose to pass over much, and faceClear cost more.)
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp::detail {

class ConvexFaces {
 public:
  /// A face's plane: outward unit normal and offset (normal . x on the plane, slack included).
  struct Plane {
    Vec3 normal;
    double offset_m;
  };

  ConvexFaces() = default;

  /// `planes[f]`, with `pointOn[f]` a point of face f; `size_m` bounds |x| of every point the
  /// faces are tested against (the model's extent).
  ConvexFaces(std::vector<Plane> planes, const std::vector<Vec3>& pointOn, double size_m) : planes_(std::move(planes)) {
    // Far above the rounding of a dot product of a unit vector with a point within size_m, and of
    // the bound's own terms; far below anything a face's slack decides.
    tol_m_ = 1e-11 * (1.0 + size_m);
    for (std::size_t f0 = 0; f0 < planes_.size(); f0 += kBlock) blocks_.push_back(blockOf(f0, std::min(planes_.size(), f0 + kBlock), pointOn));
  }

  bool empty() const { return planes_.empty(); }
  const std::vector<Plane>& planes() const { return planes_; }

  /// Whether some face passes `away(normal)` with all `count` points strictly ahead of its plane
  /// (normal . p > offset). `away` is an AngleBelow (or has its noneWithin).
  template <class Away>
  bool anyAhead(const Away& away, const Vec3* points, std::size_t count) const {
    for (const Block& b : blocks_) {
      if (skip(b, away, points, count)) continue;
      for (std::size_t f = b.first; f < b.last; ++f)
        if (passes(planes_[f], away, points, count)) return true;
    }
    return false;
  }

  /// anyAhead's answer from every face in turn (for its test).
  template <class Away>
  bool anyAheadEveryFace(const Away& away, const Vec3* points, std::size_t count) const {
    for (const Plane& f : planes_)
      if (passes(f, away, points, count)) return true;
    return false;
  }

 private:
  static constexpr std::size_t kBlock = 8;
  struct Block {
    std::size_t first, last;  // its faces
    Vec3 mean, centre_B;
    double spread, lift_m;
  };

  template <class Away>
  static bool passes(const Plane& f, const Away& away, const Vec3* points, std::size_t count) {
    if (!away(f.normal)) return false;
    for (std::size_t i = 0; i < count; ++i)
      if (!(f.normal.dot(points[i]) > f.offset_m)) return false;
    return true;
  }

  /// The bounds of faces f0 .. f1 - 1.
  Block blockOf(std::size_t f0, std::size_t f1, const std::vector<Vec3>& pointOn) const {
    Block b;
    b.first = f0, b.last = f1;
    Vec3 sum = Vec3::Zero(), centre = Vec3::Zero();
    for (std::size_t f = f0; f < f1; ++f) sum += planes_[f].normal, centre += pointOn[f];
    b.mean = sum.norm() > 1e-9 ? Vec3(sum.normalized()) : planes_[f0].normal;
    b.centre_B = centre / static_cast<double>(f1 - f0);
    b.spread = 0.0;
    b.lift_m = -INFINITY;
    for (std::size_t f = f0; f < f1; ++f) {
      b.spread = std::max(b.spread, (planes_[f].normal - b.mean).norm());
      b.lift_m = std::max(b.lift_m, planes_[f].normal.dot(b.centre_B) - planes_[f].offset_m);
    }
    b.spread = b.spread * (1.0 + 1e-12) + 1e-15;
    return b;
  }

  /// Whether no face of block b can pass: none faces away, or some point surely lies on or behind
  /// every one of its planes.
  template <class Away>
  bool skip(const Block& b, const Away& away, const Vec3* points, std::size_t count) const {
    if (away.noneWithin(b.mean, b.spread)) return true;
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3 d = points[i] - b.centre_B;
      if (b.mean.dot(d) + b.spread * d.norm() + b.lift_m + tol_m_ < 0.0) return true;
    }
    return false;
  }

  std::vector<Plane> planes_;
  std::vector<Block> blocks_;  // kBlock faces each
  double tol_m_ = 0.0;
};

}  // namespace pixsrp::detail
