#include "trace/block_tracer.h"

#include <algorithm>
#include <cmath>

namespace pixsrp::detail {

void BlockTracer::tracePixels(int ou, int ov, int s, Accumulator& acc, FacetTally* tally) const {
  const PixelArray& pa = tracer_.pixelArray();
  const int u0 = bu_ * Footprint::kBlock + ou, v0 = bv_ * Footprint::kBlock + ov;
  const int u1 = std::min(u0 + s, pa.countU), v1 = std::min(v0 + s, pa.countV);
  for (int pv = v0; pv < v1; pv += kPacketSide)
    for (int pu = u0; pu < u1; pu += kPacketSide) tracer_.tracePacket(pu, pv, u1, v1, acc, tally);
}

void BlockTracer::traceUniform(int bu, int bv, Accumulator& acc) {
  bu_ = bu, bv_ = bv;
  FacetTally* tally = tracer_.tallies() ? &tally_ : nullptr;
  tracePixels(0, 0, Footprint::kBlock, acc, tally);
  if (tally) tracer_.bookTally(*tally, acc);
}

void BlockTracer::traceAdaptive(int bu, int bv, Accumulator& acc) {
  bu_ = bu, bv_ = bv;
  pool_.clear();
  terms_.clear();
  infrared_.clear();
  samples_.clear();
  slot_.fill(-1);
  squares_.assign(1, {0, 0, Footprint::kBlock});
  // The 4 x 4 squares traced pixel by pixel tally their primary hits on triangles into the
  // block's tally, booked once at the end, as the uniform array does.
  FacetTally* tally = tracer_.tallies() ? &tally_ : nullptr;
  // Breadth first, one level of the quadtree at a time, so that the sample rays of a level go to
  // Embree in packets of 16: the squares' centres first, then the corners of those whose centre
  // does not decide them alone (centreDecides).
  while (!squares_.empty()) {
    for (Square& q : squares_) {
      q.edge = footprint_.edgeNear(bu_, bv_, q.ou, q.ov, q.s);
      if (!q.edge) request(q.ou + q.s / 2, q.ov + q.s / 2);
    }
    traceRequested(acc);
    for (Square& q : squares_) {
      q.alone = !q.edge && centreDecides(samples_[slotAt(q.ou + q.s / 2, q.ov + q.s / 2)]);
      if (q.edge || q.alone) continue;
      request(q.ou, q.ov), request(q.ou + q.s, q.ov), request(q.ou, q.ov + q.s), request(q.ou + q.s, q.ov + q.s);
    }
    traceRequested(acc);

    next_.clear();
    for (const Square& q : squares_) {
      const int h = q.s / 2;
      const std::uint64_t pixels = static_cast<std::uint64_t>(q.s) * static_cast<std::uint64_t>(q.s);
      const double m = static_cast<double>(pixels);
      if (q.alone) {
        addPath(pool_, terms_, infrared_, samples_[slotAt(q.ou + h, q.ov + h)], m, pixels, acc);
        continue;
      }
      if (!q.edge) {
        const SamplePath& centre = samples_[slotAt(q.ou + h, q.ov + h)];
        const std::array<const SamplePath*, 4> corners{&samples_[slotAt(q.ou, q.ov)], &samples_[slotAt(q.ou + q.s, q.ov)],
                                                       &samples_[slotAt(q.ou, q.ov + q.s)], &samples_[slotAt(q.ou + q.s, q.ov + q.s)]};
        std::optional<KinkRule> kink;
        if (stands(q, centre, corners, kink)) {
          if (kink) {
            addPath(pool_, terms_, infrared_, centre, kink->weights[0] * m, pixels, acc);
            for (std::size_t k = 0; k < 4; ++k) addPath(pool_, terms_, infrared_, *corners[k], kink->weights[k + 1] * m, 0, acc);
          } else {
            addPath(pool_, terms_, infrared_, centre, 2.0 * m / 3.0, pixels, acc);
            for (const SamplePath* p : corners) addPath(pool_, terms_, infrared_, *p, m / 12.0, 0, acc);
          }
          continue;
        }
      }
      if (q.s <= kFinest) {
        if (!(q.edge && requestSides(q))) tracePixels(q.ou, q.ov, q.s, acc, tally);
        continue;
      }
      next_.push_back({q.ou, q.ov, h});
      next_.push_back({q.ou + h, q.ov, h});
      next_.push_back({q.ou, q.ov + h, h});
      next_.push_back({q.ou + h, q.ov + h, h});
    }
    if (!sided_.empty()) traceSides(acc, tally);
    std::swap(squares_, next_);
  }
  if (tally) tracer_.bookTally(*tally, acc);
}

void BlockTracer::traceRequested(Accumulator& acc) {
  const std::size_t firstNew = samples_.size() - pendingX_.size();
  for (std::size_t k = 0; k < pendingX_.size(); k += 16) {
    const int n = static_cast<int>(std::min<std::size_t>(16, pendingX_.size() - k));
    tracer_.traceSamples(&pendingX_[k], &pendingY_[k], n, pool_, &samples_[firstNew + k], terms_, laneTerms_, infrared_, slots_);
  }
  for (std::size_t k = firstNew; k < samples_.size(); ++k) acc.rays += samples_[k].rays, acc.primaryRays += 1, acc.samples += 1;
  pendingX_.clear(), pendingY_.clear();
}

bool BlockTracer::centreDecides(const SamplePath& centre) const {
  if (centre.count == 0) return true;  // nothing there (no edge: nothing anywhere in the square)
  if (centre.count != 1 || centre.curved) return false;
  // Its reflection was not followed (none, or proven to leave: the proofs are per facet), or it
  // was and left, where the footprint marks every edge seen in a flat mirror.
  return centre.rays == 1 || (centre.rays == 2 && centre.escaped_W > 0.0 && footprint_.mirrorImagesMarked());
}

bool BlockTracer::requestSides(const Square& q) {
  static_assert(kFinest == Footprint::kSquare, "soleEdge is kept for the squares traced pixel by pixel");
  if (!edgeSides_) return false;
  const Footprint::Segment* e = footprint_.soleEdge(bu_, bv_, q.ou, q.ov);
  if (!e) return false;
  const PixelArray& pa = tracer_.pixelArray();
  const int u0 = bu_ * Footprint::kBlock + q.ou, v0 = bv_ * Footprint::kBlock + q.ov;
  if (u0 + q.s > pa.countU || v0 + q.s > pa.countV) return false;  // at the array's border
  // The edge crosses the square from side to side: neither end within a pixel of it.
  const auto near = [&](const Vec3& p) { return p.x() > u0 - 1.0 && p.x() < u0 + q.s + 1.0 && p.y() > v0 - 1.0 && p.y() < v0 + q.s + 1.0; };
  if (near(e->a) || near(e->b)) return false;
  const double dx = e->b.x() - e->a.x(), dy = e->b.y() - e->a.y();
  const double guard = edgeGuard_px_ * std::hypot(dx, dy);  // on the cross product below: the distance times the length
  Sided sided{q.ou, q.ov, {0, 0}, {-1, -1}};
  std::array<double, 2> sumX{0.0, 0.0}, sumY{0.0, 0.0};
  for (int j = 0; j < q.s; ++j)
    for (int i = 0; i < q.s; ++i) {
      const double x = u0 + i + 0.5, y = v0 + j + 0.5;  // the pixel's centre (PixelArray::at_m)
      const double d = dx * (y - e->a.y()) - dy * (x - e->a.x());
      if (std::abs(d) <= guard) return false;
      const std::size_t side = d > 0.0 ? 1 : 0;
      ++sided.pixels[side];
      sumX[side] += x, sumY[side] += y;
    }
  for (std::size_t side = 0; side < 2; ++side) {
    if (sided.pixels[side] == 0) continue;
    const double n = static_cast<double>(sided.pixels[side]);
    sided.sample[side] = static_cast<std::int32_t>(sideX_.size());
    sideX_.push_back(sumX[side] / n);
    sideY_.push_back(sumY[side] / n);
  }
  sided_.push_back(sided);
  return true;
}

void BlockTracer::traceSides(Accumulator& acc, FacetTally* tally) {
  sideSamples_.assign(sideX_.size(), SamplePath{});
  for (std::size_t k = 0; k < sideX_.size(); k += 16) {
    const int n = static_cast<int>(std::min<std::size_t>(16, sideX_.size() - k));
    tracer_.traceSamples(&sideX_[k], &sideY_[k], n, pool_, &sideSamples_[k], terms_, laneTerms_, infrared_, slots_);
  }
  for (const SamplePath& p : sideSamples_) acc.rays += p.rays, acc.primaryRays += 1, acc.samples += 1;
  for (const Sided& sd : sided_) {
    bool decided = true;
    for (const std::int32_t k : sd.sample)
      if (k >= 0 && !centreDecides(sideSamples_[static_cast<std::size_t>(k)])) decided = false;
    if (!decided) {
      tracePixels(sd.ou, sd.ov, kFinest, acc, tally);
      continue;
    }
    for (std::size_t side = 0; side < 2; ++side)
      if (sd.sample[side] >= 0)
        addPath(pool_, terms_, infrared_, sideSamples_[static_cast<std::size_t>(sd.sample[side])], static_cast<double>(sd.pixels[side]),
                sd.pixels[side], acc);
  }
  sided_.clear(), sideX_.clear(), sideY_.clear();
}

void BlockTracer::request(int x, int y) {
  int& slot = slot_[slotIndex(x, y)];
  if (slot >= 0) return;
  slot = static_cast<int>(samples_.size());
  samples_.emplace_back();
  pendingX_.push_back(bu_ * Footprint::kBlock + x);
  pendingY_.push_back(bv_ * Footprint::kBlock + y);
}

bool BlockTracer::stands(const Square& q, const SamplePath& centre, const std::array<const SamplePath*, 4>& corners,
                         std::optional<KinkRule>& kink) const {
  kink.reset();
  for (const SamplePath* c : corners)
    if (!sameSurfaces(pool_, centre, *c)) return false;
  if (!centre.curved) return true;
  const std::array<const SamplePath*, 5> paths{&centre, corners[0], corners[1], corners[2], corners[3]};
  if (q.s > kFinest && centre.smoothMesh && reflectionsMayHide(q, paths)) return false;
  Vec3 meanForce = Vec3::Zero(), meanTorque = Vec3::Zero();
  for (const SamplePath* c : corners) meanForce += 0.25 * c->force_N, meanTorque += 0.25 * c->torque_Nm;
  const double f = centre.force_N.norm();
  // On a smooth surface of a mesh the interpolated normal is smooth inside each triangle but only
  // continuous across its edges: where the samples straddle one edge, the kink-corrected rule
  // explains them if it applies; else the plain rule and its test decide.
  bool acrossTriangles = false;
  if (centre.smoothMesh)
    for (const SamplePath* c : corners)
      for (std::uint32_t k = 0; k < centre.count; ++k)
        if (pool_[centre.first + k].smoothMesh && pool_[centre.first + k].primID != pool_[c->first + k].primID) acrossTriangles = true;
  if (acrossTriangles) {
    kink = kinkCorrection(q, centre, corners);
    if (kink) {
      // What the kinked affine model leaves unexplained in the five samples.
      Vec3 missedForce = Vec3::Zero(), missedTorque = Vec3::Zero();
      for (std::size_t k = 0; k < 5; ++k) missedForce += kink->residual[k] * paths[k]->force_N, missedTorque += kink->residual[k] * paths[k]->torque_Nm;
      if (missedForce.norm() <= kSmoothness * f && missedTorque.norm() <= kSmoothness * (centre.torque_Nm.norm() + f * torqueScale_m_)) return true;
      kink.reset();
    }
  }
  return (meanForce - centre.force_N).norm() <= kSmoothness * f &&
         (meanTorque - centre.torque_Nm).norm() <= kSmoothness * (centre.torque_Nm.norm() + f * torqueScale_m_);
}

bool BlockTracer::reflectionsMayHide(const Square& q, const std::array<const SamplePath*, 5>& paths) const {
  bool unproven = false;  // a first reflection its triangle's proof does not cover
  for (const SamplePath* p : paths)
    for (std::uint32_t k = 0; k < p->count; ++k) {
      const PathStep& step = pool_[p->first + k];
      if (!step.smoothMesh) continue;
      // A last step whose path left nothing to escape had no reflection followed.
      if (k + 1 == p->count && !(p->escaped_W > 0.0)) continue;
      if (k > 0 || !smooth_) return true;
      if (!smooth_->leave.leaves(step.geomID, step.primID)) unproven = true;
    }
  return unproven && !squareReflectionsLeave(q, paths);
}

Eigen::Vector2d BlockTracer::inSquare(const Square& q, const Vec3& p_B) const {
  const double width = static_cast<double>(q.s);  // in pixels
  const Eigen::Vector2d middle(bu_ * Footprint::kBlock + q.ou + 0.5 * width, bv_ * Footprint::kBlock + q.ov + 0.5 * width);
  const Vec3 p = footprint_.project(p_B);
  return {(p.x() - middle.x()) / width, (p.y() - middle.y()) / width};
}

bool BlockTracer::squareReflectionsLeave(const Square& q, const std::array<const SamplePath*, 5>& paths) const {
  // One step each (a reflection that struck something did not leave), all on one component's
  // smooth surface, on at most three triangles.
  const PathStep& first = pool_[paths[0]->first];
  std::array<unsigned, 3> struck{};
  std::size_t count = 0;
  for (const SamplePath* p : paths) {
    const PathStep& step = pool_[p->first];
    if (p->count != 1 || !step.smoothMesh || step.geomID != first.geomID) return false;
    if (std::find(struck.begin(), struck.begin() + static_cast<std::ptrdiff_t>(count), step.primID) != struck.begin() + static_cast<std::ptrdiff_t>(count)) continue;
    if (count == struck.size()) return false;
    struck[count++] = step.primID;
  }
  // The square's part in each triangle, as seen along the Sun line (which keeps barycentric
  // weights); together they must cover the square.
  const std::size_t component = first.geomID;
  const OutlineMesh& outline = smooth_->outlines[component];
  const auto& posed = smooth_->posed[component];
  std::array<std::array<std::array<double, 3>, 8>, 3> parts;  // barycentric weights of each part's corners
  std::array<std::size_t, 3> partSize{};
  double covered = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& tri = outline.triangles[struck[i]];
    const std::array<Eigen::Vector2d, 3> corner{inSquare(q, posed[tri[0]]), inSquare(q, posed[tri[1]]), inSquare(q, posed[tri[2]])};
    const SmallPolygon part = squareInTriangle(corner[0], corner[1], corner[2]);
    if (part.empty()) return false;
    covered += polygonArea(part);
    const Eigen::Vector2d e1 = corner[1] - corner[0], e2 = corner[2] - corner[0];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    for (const Eigen::Vector2d& x : part) {
      const Eigen::Vector2d r = x - corner[0];
      const double w1 = (r.x() * e2.y() - r.y() * e2.x()) / det, w2 = (e1.x() * r.y() - e1.y() * r.x()) / det;
      parts[i][partSize[i]++] = {1.0 - w1 - w2, w1, w2};
    }
  }
  if (covered < 1.0 - 1e-9) return false;
  for (std::size_t i = 0; i < count; ++i)
    if (!smooth_->leave.patchLeaves(component, struck[i], parts[i].data(), partSize[i])) return false;
  return true;
}

std::optional<KinkRule> BlockTracer::kinkCorrection(const Square& q, const SamplePath& centre, const std::array<const SamplePath*, 4>& corners) const {
  if (!smooth_) return std::nullopt;
  const std::array<const SamplePath*, 5> paths{&centre, corners[0], corners[1], corners[2], corners[3]};
  // One step each (the rule models the force of one surface), on exactly two triangles of one
  // smooth surface (sameSurfaces held).
  for (const SamplePath* p : paths)
    if (p->count != 1) return std::nullopt;
  const PathStep& first = pool_[centre.first];
  if (!first.smoothMesh) return std::nullopt;
  constexpr unsigned kNone = ~0u;
  const unsigned tA = first.primID;
  unsigned tB = kNone;
  for (const SamplePath* p : paths) {
    const unsigned t = pool_[p->first].primID;
    if (t == tA || t == tB) continue;
    if (tB != kNone) return std::nullopt;
    tB = t;
  }
  if (tB == kNone) return std::nullopt;
  const std::size_t component = first.geomID;
  // Their shared edge, and both triangles, in the square's coordinates.
  const OutlineMesh& outline = smooth_->outlines[component];
  const auto& triA = outline.triangles[tA];
  const auto& triB = outline.triangles[tB];
  std::array<std::uint32_t, 2> edge{};
  int shared = 0;
  for (std::uint32_t i : triA)
    if (std::find(triB.begin(), triB.end(), i) != triB.end()) {
      if (shared < 2) edge[static_cast<std::size_t>(shared)] = i;
      ++shared;
    }
  if (shared != 2) return std::nullopt;
  const auto& posed = smooth_->posed[component];
  const auto inSquareAt = [&](std::uint32_t vertex) { return inSquare(q, posed[vertex]); };
  // The two triangles must cover the square: a third one inside it would bring kinks of its own.
  const double covered = areaInSquare(inSquareAt(triA[0]), inSquareAt(triA[1]), inSquareAt(triA[2])) +
                         areaInSquare(inSquareAt(triB[0]), inSquareAt(triB[1]), inSquareAt(triB[2]));
  if (covered < 1.0 - 1e-9) return std::nullopt;
  std::optional<KinkRule> rule = kinkRule(inSquareAt(edge[0]), inSquareAt(edge[1]));
  if (!rule) return std::nullopt;
  // Each sample on its own triangle's side of the edge.
  double orientation = 0.0;
  for (std::size_t k = 0; k < 5 && orientation == 0.0; ++k)
    if (pool_[paths[k]->first].primID == tB && rule->side[k] != 0.0) orientation = rule->side[k] > 0.0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 5; ++k) {
    const double g = orientation * rule->side[k];
    if (pool_[paths[k]->first].primID == tA ? g > 1e-9 : g < -1e-9) return std::nullopt;
  }
  return rule;
}

}  // namespace pixsrp::detail
