#pragma once
// Primary hits of the uniform array on triangles, tallied instead of booked one by one
// (internal). On a flat triangle the force kernel is the same for every pixel that strikes it
// (one normal, one incidence, one pixel power), and the torque is affine in the hit point, which
// is affine in the pixel: N pixels give N times the force and the torque about their mean hit
// point, which is where the ray through their mean pixel strikes the triangle's plane. So a block
// counts its hits per triangle with the exact integer sums of their pixel indices, and
// books each triangle once, at its mean pixel with N pixels' power (PathTracer::bookTally). The
// sums are the per-pixel ones re-associated: equal to rounding, not bit for bit. What each
// pixel's mirror reflection does is the same for the whole triangle too, and is kept here so that
// the reflections are cast exactly as before.
//
// A triangle of a smooth surface has a normal of its own at each pixel (interpolated from its
// corners), so its pixels cannot be counted: each is struck in double as before, with the
// triangle's refinement data and optics kept in its entry instead of looked up again (a packet's
// pixels on one triangle together, lane against lane: smooth_strikes.h), and the entry sums the
// pixels' forces and torques themselves. Its power ledger (incident, absorbed,
// diffuse, the specular light that leaves untraced or escaping) is the same for every pixel and is
// booked once, with N pixels' power. Each pixel's force and reflection are the bits it had when
// booked alone; only the sums are re-associated.
//
// The parts of curved primitives fixed to the body are tallied too. A disc or ring is flat: it
// is counted as a flat triangle is. A side (cylinder, cone, paraboloid, sphere) has a normal of
// its own at each pixel, like a smooth triangle: its hits, refined lane against lane
// (quadric_lanes.h), are struck lane against lane (curved_strikes.h) and summed into an entry of
// the side and the face the light arrives on (both faces of a dish or a nozzle can be lit by the
// same array), whose power ledger is booked once.
#include <cstdint>
#include <vector>

#include "pixsrp/vec.h"
#include "trace/embree_scene.h"

namespace pixsrp::detail {

class FacetTally {
 public:
  struct Entry {
    unsigned instID = 0, geomID = 0, primID = 0;
    bool back = false;  // a curved side's entry of its back face (the key's fourth part; else false)
    std::uint64_t count = 0;
    std::int64_t sumU = 0, sumV = 0;  // pixel indices
    bool castsReflection = false;     // each pixel's reflection is followed as a ray
    RayScene::FlatRefinement flat;    // a flat entry's refinement of its pixels' hits (castsReflection)
    Vec3 normalLit_B, reflectedDir_B;
    double reflectedPower_W = 0.0;    // of one pixel
    double specular = 0.0;            // rho_s of the lit side
    std::uint32_t specularParam = 0;  // its specular reflectance's parameter (partials on)
    // A triangle of a smooth surface, or a curved side (above): struck pixel by pixel, the sums
    // kept here.
    bool smooth = false;
    bool curvedSide = false;
    bool front = true;  // the front side is lit
    int material = 0, otherMaterial = 0;  // of the lit side and of the other
    SmoothTriangle triangle;
    Vec3 force_N = Vec3::Zero(), torque_Nm = Vec3::Zero();
  };

  /// The entry of triangle or part (instID, geomID, primID), of its back face when `back` (a
  /// curved side's), or null if it is not there yet. (One side of a triangle or a disc is lit by
  /// the parallel rays of the array.)
  Entry* find(unsigned instID, unsigned geomID, unsigned primID, bool back = false) {
    if (last_ < entries_.size() && matches(entries_[last_], instID, geomID, primID, back)) return &entries_[last_];
    for (std::size_t slot = hash(instID, geomID, primID, back) & kMask;; slot = (slot + 1) & kMask) {
      const std::int32_t k = table_[slot];
      if (k < 0) return nullptr;
      if (matches(entries_[static_cast<std::size_t>(k)], instID, geomID, primID, back)) {
        last_ = static_cast<std::size_t>(k);
        return &entries_[last_];
      }
    }
  }
  /// Adds a new entry (find gave null); full() says when to book and clear.
  Entry& add(const Entry& e) {
    std::size_t slot = hash(e.instID, e.geomID, e.primID, e.back) & kMask;
    while (table_[slot] >= 0) slot = (slot + 1) & kMask;
    table_[slot] = static_cast<std::int32_t>(entries_.size());
    used_.push_back(slot);
    last_ = entries_.size();
    entries_.push_back(e);
    return entries_.back();
  }
  bool full() const { return entries_.size() >= kMaxEntries; }
  const std::vector<Entry>& entries() const { return entries_; }
  Entry& entry(std::size_t k) { return entries_[k]; }
  std::size_t indexOf(const Entry& e) const { return static_cast<std::size_t>(&e - entries_.data()); }
  void clear() {
    for (std::size_t slot : used_) table_[slot] = -1;
    used_.clear();
    entries_.clear();
    last_ = SIZE_MAX;
  }

 private:
  static constexpr std::size_t kSlots = 1024, kMask = kSlots - 1, kMaxEntries = kSlots / 2;
  static bool matches(const Entry& e, unsigned instID, unsigned geomID, unsigned primID, bool back) {
    return e.primID == primID && e.geomID == geomID && e.instID == instID && e.back == back;
  }
  static std::size_t hash(unsigned instID, unsigned geomID, unsigned primID, bool back) {
    std::uint64_t h = (2 * static_cast<std::uint64_t>(primID) + (back ? 1 : 0)) * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<std::uint64_t>(geomID) * 0xBF58476D1CE4E5B9ull) ^ (static_cast<std::uint64_t>(instID) * 0x94D049BB133111EBull);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
  std::vector<Entry> entries_;
  std::vector<std::int32_t> table_ = std::vector<std::int32_t>(kSlots, -1);
  std::vector<std::size_t> used_;  // slots of table_ in use
  std::size_t last_ = SIZE_MAX;
};

}  // namespace pixsrp::detail
