// The proof that first reflections off a smooth surface of a mesh leave the spacecraft
// (trace/smooth_leave.h), on which the tracer relies to book them as escaped without casting them
// and the adaptive array to let a square larger than 4 x 4 stand where the samples reflect.
//
// Each proof is checked against brute force where it claims something: from points spread over
// the proven triangle or patch, the reflection the force kernel would make there (off the
// interpolated normal, or the triangle's own near a contour) is cast against every triangle of the
// spacecraft, and none may be struck.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "pixsrp/geometry/shape.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "lane_test_util.h"
#include "escape_checks.h"
#include "test_util.h"
#include "trace/angle_below.h"
#include "trace/embree_scene.h"
#include "trace/outline.h"
#include "trace/smooth_leave.h"

namespace pixsrp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::outlinesOf;  // (a loaded spacecraft's, escape_checks.h; beside the one below)

/// The outlines of a spacecraft of `shapes` (all of one material), at rest (B = each frame).
std::vector<detail::OutlineMesh> outlinesOf(const std::vector<Shape>& shapes) {
  const std::vector<Optics> optics{{0.7, 0.5}};
  return outlinesOf(craftOf(shapes, optics, std::vector<std::pair<int, int>>(shapes.size(), {0, 0})));
}

/// Whether the ray from `origin` along `d` strikes triangle (a, b, c) beyond 1e-9 m.
bool strikes(const Vec3& origin, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-15) return false;
  const Vec3 s = origin - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) / det > 1e-9;
}

/// The first reflection of sunlight (arriving along -sun) at the point of barycentric weights w of
/// triangle t of outline o, at rest, as the force kernel makes it (PathTracer::strike): the point,
/// the triangle's lit side's own normal and the reflected direction.
struct KernelReflection {
  Vec3 point, litFlat, reflected;
};
KernelReflection kernelReflection(const detail::OutlineMesh& o, std::size_t t, const std::array<double, 3>& w, const Vec3& sun) {
  const Vec3 d = -sun;
  const double side = d.dot(o.normals[t]) < 0.0 ? 1.0 : -1.0;
  KernelReflection r{Vec3::Zero(), side * o.normals[t], Vec3::Zero()};
  Vec3 shading = Vec3::Zero();
  for (std::size_t k = 0; k < 3; ++k) {
    r.point += w[k] * o.vertices_m[o.triangles[t][k]];
    shading += w[k] * side * o.shadingNormals[o.cornerNormalOf[t][k]];
  }
  shading.normalize();
  // The force kernel's normal: the interpolated one where the light meets it from the front and
  // its reflection leaves the triangle, else the triangle's own.
  const double cosine = d.dot(shading);
  const Vec3 n = cosine < 0.0 && (d - 2.0 * cosine * shading).dot(r.litFlat) > 0.0 ? shading : r.litFlat;
  r.reflected = (d - 2.0 * d.dot(n) * n).normalized();
  return r;
}

/// Whether sunlight (arriving along -sun) reaches triangle t of component c at the point of
/// barycentric weights w and its first reflection there strikes any other triangle (brute force,
/// at rest).
bool reflectionStrikes(const std::vector<detail::OutlineMesh>& outlines, std::size_t c, std::size_t t, const std::array<double, 3>& w,
                       const Vec3& sun) {
  const detail::OutlineMesh& o = outlines[c];
  const KernelReflection kr = kernelReflection(o, t, w, sun);
  const auto anyStruck = [&](const Vec3& from, const Vec3& direction) {
    for (std::size_t c2 = 0; c2 < outlines.size(); ++c2)
      for (std::size_t t2 = 0; t2 < outlines[c2].triangles.size(); ++t2) {
        if (c2 == c && t2 == t) continue;
        const auto& tri = outlines[c2].triangles[t2];
        if (strikes(from, direction, outlines[c2].vertices_m[tri[0]], outlines[c2].vertices_m[tri[1]], outlines[c2].vertices_m[tri[2]])) return true;
      }
    return false;
  };
  // No reflection where no sunlight arrives (the far side of a closed mesh), judged from a point
  // nudged into the triangle, off the contour.
  const Vec3 centroid = (o.vertices_m[o.triangles[t][0]] + o.vertices_m[o.triangles[t][1]] + o.vertices_m[o.triangles[t][2]]) / 3.0;
  return !anyStruck(kr.point + 1e-6 * (centroid - kr.point), sun) && anyStruck(kr.point, kr.reflected);
}

/// Barycentric weights spread over the polygon of the given corners' weights: its corners, the
/// midpoints of its sides, and points between those and its centre.
std::vector<std::array<double, 3>> spreadOver(const std::vector<std::array<double, 3>>& corners) {
  std::array<double, 3> centre{0.0, 0.0, 0.0};
  for (const auto& w : corners)
    for (std::size_t k = 0; k < 3; ++k) centre[k] += w[k] / static_cast<double>(corners.size());
  const auto mix = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double f) {
    return std::array<double, 3>{(1 - f) * a[0] + f * b[0], (1 - f) * a[1] + f * b[1], (1 - f) * a[2] + f * b[2]};
  };
  std::vector<std::array<double, 3>> points{centre};
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto side = mix(corners[i], corners[(i + 1) % corners.size()], 0.5);
    for (const auto& p : {corners[i], side}) {
      points.push_back(p);
      points.push_back(mix(p, centre, 0.5));
    }
  }
  return points;
}

/// The bundled probe's dish and bus (models/probe_curved.yaml).
Paraboloid probeDish() {
  Paraboloid dish;
  dish.vertex_m = Vec3(0.0, 0.0, 0.95);
  dish.rimCenter_m = Vec3(0.0, 0.0, 1.35);
  dish.radius_m = 1.2;
  return dish;
}

Cylinder probeBus() {
  Cylinder bus;
  bus.base_m = Vec3(0.0, 0.0, -0.8);
  bus.top_m = Vec3(0.0, 0.0, 0.8);
  bus.radius_m = 0.9;
  bus.caps = true;
  return bus;
}

const std::vector<std::array<double, 3>> kCorners{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};

/// The smooth triangles of component 0 the proof claims for this Sun, after checking each claim
/// (every `stride`-th, to keep the checking build's run short) by brute force.
std::size_t provenAndChecked(const std::vector<detail::OutlineMesh>& outlines, const Vec3& sun, std::size_t* smooth = nullptr,
                             std::size_t stride = 1) {
  const std::vector<Rigid3> pose(outlines.size(), Rigid3::Identity());
  const auto leave = detail::smoothReflectionsLeave(outlines, pose, detail::posedVertices(outlines, pose), sun);
  std::size_t proven = 0, count = 0;
  for (std::size_t t = 0; t < outlines[0].triangles.size(); ++t) {
    if (outlines[0].smoothOf[t] < 0) continue;
    ++count;
    if (!leave[0][t]) continue;
    if (proven++ % stride != 0) continue;
    for (const auto& w : spreadOver(kCorners)) EXPECT_FALSE(reflectionStrikes(outlines, 0, t, w, sun)) << "triangle " << t;
  }
  if (smooth) *smooth = count;
  return proven;
}

TEST(SmoothReflections, ALoneConvexSphereReflectsEverythingAway) {
  Sphere s;
  s.radius_m = 0.5;
  const auto outlines = outlinesOf({tessellate(Shape(s), 32)});
  ASSERT_TRUE(outlines[0].convex);
  std::size_t smooth = 0;
  EXPECT_EQ(provenAndChecked(outlines, Vec3(0.3, -0.2, 0.9).normalized(), &smooth), smooth);
  EXPECT_GT(smooth, 0u);
}

TEST(SmoothReflections, ProvenWhenAskedIsProvenUpFront) {
  // Where the work limit cannot be reached, each triangle is proven when first asked for; the
  // verdicts must be those of every triangle proven up front, in order, and asking in another
  // order must not change them. The CAD model at rest (B = each component's frame: its meshes hold
  // no articulation), from 60 directions over the sphere.
  const Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/cad_orbiter.yaml");
  const auto outlines = outlinesOf(craft);
  const std::vector<Rigid3> pose(outlines.size(), Rigid3::Identity());
  const auto posed = detail::posedVertices(outlines, pose);
  std::mt19937_64 rng(7);
  std::size_t proven = 0, smooth = 0;
  for (int k = 0; k < 60; ++k) {
    const Vec3 sun = randomUnit(rng);
    const detail::SmoothLeaveProof asked(outlines, pose, posed, sun), upFront(outlines, pose, posed, sun, true, false);
    // Asked for from the last component's last triangle back, every other one first.
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t c = outlines.size(); c-- > 0;)
        for (std::size_t t = outlines[c].triangles.size(); t-- > 0;)
          if (t % 2 == static_cast<std::size_t>(pass)) asked.leaves(c, t);
    ASSERT_EQ(asked.triangles(), upFront.triangles()) << "direction " << k;
    const auto plain = upFront.triangles();
    for (const auto& c : plain) smooth += c.size(), proven += static_cast<std::size_t>(std::count(c.begin(), c.end(), 1));
  }
  // Both verdicts were given often.
  EXPECT_GT(proven, smooth / 10);
  EXPECT_LT(proven, smooth - smooth / 10);
}

TEST(SmoothReflections, SpheresFoundOnceForFixedComponentsAreThoseOfEachPose) {
  // A model finds the spheres of its components fixed to the body once (fixedBalls), and each
  // direction's proof takes them instead of finding them again from its pose: they must be the
  // very numbers ballsOf finds from the posed vertices, and the verdicts those of a proof that
  // finds every sphere itself. The CAD model, its array (the last component) turned as an
  // articulated one would be and left to be found from its pose, from 20 directions; with
  // patches of triangles the whole-triangle proof did not prove.
  const Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/cad_orbiter.yaml");
  const auto outlines = outlinesOf(craft);
  auto fixed = detail::SmoothLeaveProof::fixedBalls(outlines, craft.components);
  ASSERT_EQ(fixed.size(), outlines.size());
  const std::size_t array = outlines.size() - 1;
  ASSERT_TRUE(fixed[array].has_value());
  fixed[array].reset();
  std::vector<Rigid3> pose(outlines.size(), Rigid3::Identity());
  pose[array] = Rigid3(Eigen::AngleAxisd(0.7, Vec3::UnitY()));
  pose[array].translation() = Vec3(0.0, 0.1, 0.0);
  const auto posed = detail::posedVertices(outlines, pose);
  for (std::size_t c = 0; c < array; ++c) {
    const auto again = detail::SmoothLeaveProof::ballsOf(outlines[c], posed[c]);
    const auto same = [](const detail::SmoothLeaveProof::Ball& a, const detail::SmoothLeaveProof::Ball& b) {
      return a.centre_B == b.centre_B && a.radius_m == b.radius_m;
    };
    ASSERT_TRUE(same(fixed[c]->whole, again.whole)) << "component " << c;
    ASSERT_EQ(fixed[c]->chunks.size(), again.chunks.size());
    ASSERT_EQ(fixed[c]->groups.size(), again.groups.size());
    for (std::size_t k = 0; k < again.chunks.size(); ++k) ASSERT_TRUE(same(fixed[c]->chunks[k], again.chunks[k])) << c << " chunk " << k;
    for (std::size_t k = 0; k < again.groups.size(); ++k) ASSERT_TRUE(same(fixed[c]->groups[k], again.groups[k])) << c << " group " << k;
  }
  std::mt19937_64 rng(11);
  std::size_t proven = 0, patches = 0;
  const std::array<std::array<double, 3>, 3> nearCorner0{{{1.0, 0.0, 0.0}, {0.9, 0.1, 0.0}, {0.9, 0.0, 0.1}}};
  for (int k = 0; k < 20; ++k) {
    const Vec3 sun = randomUnit(rng);
    const detail::SmoothLeaveProof cached(outlines, pose, posed, sun, true, true, &fixed), found(outlines, pose, posed, sun);
    const auto verdicts = found.triangles();
    ASSERT_EQ(cached.triangles(), verdicts) << "direction " << k;
    for (std::size_t c = 0; c < outlines.size(); ++c)
      for (std::size_t t = 0; t < verdicts[c].size(); ++t) {
        proven += static_cast<std::size_t>(verdicts[c][t]);
        if (verdicts[c][t] || outlines[c].smoothOf[t] < 0) continue;
        const bool leaves = found.patchLeaves(c, t, nearCorner0.data(), nearCorner0.size());
        ASSERT_EQ(cached.patchLeaves(c, t, nearCorner0.data(), nearCorner0.size()), leaves) << "direction " << k << ", " << c << " " << t;
        patches += static_cast<std::size_t>(leaves);
      }
  }
  EXPECT_GT(proven, 0u);
  EXPECT_GT(patches, 0u);
}

TEST(SmoothReflections, NothingIsProvenWhenNoReflectionIsFollowed) {
  // Without a bounce the tracer follows no reflection and asks no proof: none is made, and the
  // proof answers as one past its work limit does (nothing leaves), for triangles and patches.
  Sphere s;
  s.radius_m = 0.5;
  const auto outlines = outlinesOf({tessellate(Shape(s), 32)});
  const std::vector<Rigid3> pose(1, Rigid3::Identity());
  const auto posed = detail::posedVertices(outlines, pose);
  const Vec3 sun = Vec3(0.3, -0.2, 0.9).normalized();
  const detail::SmoothLeaveProof made(outlines, pose, posed, sun), skipped(outlines, pose, posed, sun, false);
  ASSERT_EQ(skipped.triangles().size(), 1u);
  EXPECT_TRUE(skipped.triangles()[0].empty());
  std::size_t t = 0;
  while (t < outlines[0].triangles.size() && !made.triangles()[0][t]) ++t;
  ASSERT_LT(t, outlines[0].triangles.size());  // (the lone sphere proves every smooth triangle)
  EXPECT_TRUE(made.patchLeaves(0, t, kCorners.data(), 3));
  EXPECT_FALSE(skipped.patchLeaves(0, t, kCorners.data(), 3));
}

TEST(SmoothReflections, TheCosineTestOfAnAngleIsTheArcCosinesBitForBit) {
  // AngleBelow decides angle(x, y) + spread < limit from a cosine; it must give the arc cosine's
  // answer everywhere, also where y lies on the bound to the last bit, at grazing and at pi.
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> turn(0.0, kPi);
  std::size_t onTheBound = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 x = randomUnit(rng);
    const double spread = k % 5 == 0 ? 0.0 : 0.5 * turn(rng), limit = k % 7 == 0 ? kPi / 2 - 1e-3 : turn(rng);
    const detail::AngleBelow below(x, spread, limit);
    // A perpendicular of x to turn y about it: y at the bound, then a few bits to either side.
    const Vec3 side = x.unitOrthogonal();
    const double bound = limit - spread;
    for (int step = -4; step <= 4; ++step) {
      const double a = std::clamp(bound, 0.0, kPi) + step * 2e-16;
      const Vec3 y = std::cos(a) * x + std::sin(a) * side;
      ASSERT_EQ(below(y), detail::angle(x, y) + spread < limit) << k << " step " << step;
      onTheBound += std::abs(x.dot(y) - std::cos(bound)) < 1e-12;
    }
    for (int r = 0; r < 8; ++r) {
      const Vec3 y = randomUnit(rng);
      ASSERT_EQ(below(y), detail::angle(x, y) + spread < limit) << k;
    }
    for (const Vec3& y : {x, Vec3(-x), side}) ASSERT_EQ(below(y), detail::angle(x, y) + spread < limit) << k;
  }
  EXPECT_GT(onTheBound, 10000u);  // the margin's fallback was exercised
}

TEST(SmoothReflections, TheCosineTestOfABallsReachIsTheArcSinesBitForBit) {
  // angleBeyondReach decides angle(x, y) > (cone + asin a + asin b)(1 + 1e-9) + 1e-12 from the
  // cosine of the sum; it must give the arc sines' and cosine's answer everywhere: with y on that
  // bound to the last bit, on the edges of the cosine's margin, at a or b of 0 or 1 (or a a few
  // bits below 1, where 1 - a^2 is mostly rounding), and where the reach passes pi (where only
  // the arc sines can answer).
  const auto exact = [](const Vec3& x, const Vec3& y, double cone, double a, double b) {
    const double reach = cone + std::asin(a) + std::asin(b);
    return detail::angle(x, y) > reach * (1.0 + 1e-9) + 1e-12;
  };
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  std::size_t onTheBound = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 x = randomUnit(rng);
    const double cone = k % 5 == 0 ? 0.0 : 1.5 * fraction(rng);
    const double a = k % 7 == 0    ? 0.0
                     : k % 11 == 0 ? 1.0
                     : k % 19 == 0 ? std::nextafter(1.0, 0.0) - (k % 4) * 0x1p-53
                     : k % 3 == 0  ? 1e-4 * fraction(rng)
                                   : fraction(rng);
    const double b = k % 13 == 0 ? 0.0 : k % 17 == 0 ? 1.0 : 0.3 * fraction(rng);
    const double cosCone = std::cos(cone), sinCone = std::sin(cone);
    const double reach = cone + std::asin(a) + std::asin(b), bound = reach * (1.0 + 1e-9) + 1e-12;
    const Vec3 side = x.unitOrthogonal();
    const auto check = [&](const Vec3& y) {
      ASSERT_EQ(detail::angleBeyondReach(x, y, cone, cosCone, sinCone, a, b), exact(x, y, cone, a, b)) << k;
    };
    // y at the bound and a few bits to either side; at the edges of the margin in cos(reach).
    for (const double at : {bound, reach}) {
      for (int step = -4; step <= 4; ++step) {
        const double turn = std::clamp(at, 0.0, kPi) + step * 2e-16;
        check(std::cos(turn) * x + std::sin(turn) * side);
        onTheBound += std::abs(std::cos(turn) - std::cos(bound)) < 1e-12;
      }
    }
    for (const double offset : {-1.1e-8, -1e-8, -0.9e-8, 0.9e-8, 1e-8, 1.1e-8}) {
      const double c = std::clamp(std::cos(reach) + offset, -1.0, 1.0);
      check(c * x + std::sqrt(std::max(0.0, 1.0 - c * c)) * side);
    }
    for (int r = 0; r < 8; ++r) check(randomUnit(rng));
    for (const Vec3& y : {x, Vec3(-x), side}) check(y);
  }
  EXPECT_GT(onTheBound, 10000u);  // the margin's fallback was exercised
}

TEST(SmoothReflections, APartInTheReflectedLightIsNotProvenAway) {
  // The Sun along +Z, a sphere at the origin, and a small ball 3 m out along the mirror
  // reflection of sunlight off one of the sphere's triangles, the one facing most nearly 45 deg up
  // toward +X (it sends the light off roughly horizontally). That triangle is not proven away; the
  // sphere's top (normals near +Z, reflecting straight back to the Sun) is.
  const std::vector<Optics> optics{{0.7, 0.5}};
  Sphere big;
  big.radius_m = 0.5;
  const Shape bigMesh = tessellate(Shape(big), 32);
  const Spacecraft alone = craftOf({bigMesh}, optics, {{0, 0}});
  const detail::OutlineMesh o = detail::outlineOf(alone.components[0], optics);
  std::size_t aimed = 0;
  double best = -1.0;
  for (std::size_t t = 0; t < o.triangles.size(); ++t) {
    const double facing = (o.outwardSign * o.normals[t]).dot(Vec3(1.0, 0.0, 1.0).normalized());
    if (o.smoothOf[t] >= 0 && facing > best) best = facing, aimed = t;
  }
  const Vec3 n = o.outwardSign * o.normals[aimed];
  const Vec3 down = -Vec3::UnitZ();
  const Vec3 reflected = down - 2.0 * down.dot(n) * n;
  const Vec3 centre = (o.vertices_m[o.triangles[aimed][0]] + o.vertices_m[o.triangles[aimed][1]] + o.vertices_m[o.triangles[aimed][2]]) / 3.0;
  Sphere small;
  small.center_m = centre + 3.0 * reflected;
  small.radius_m = 0.05;
  const Spacecraft craft = craftOf({bigMesh, tessellate(Shape(small), 16)}, optics, {{0, 0}, {0, 0}});
  const std::vector<detail::OutlineMesh> outlines{detail::outlineOf(craft.components[0], optics), detail::outlineOf(craft.components[1], optics)};
  const std::vector<Rigid3> pose{Rigid3::Identity(), Rigid3::Identity()};
  const auto posed = detail::posedVertices(outlines, pose);
  const auto leave = detail::smoothReflectionsLeave(outlines, pose, posed, Vec3::UnitZ());
  EXPECT_FALSE(leave[0][aimed]);
  std::size_t top = 0, topAway = 0;
  for (std::size_t t = 0; t < o.triangles.size(); ++t)
    if (o.smoothOf[t] >= 0 && (o.outwardSign * o.normals[t]).z() > 0.95) ++top, topAway += leave[0][t];
  ASSERT_GT(top, 0u);
  EXPECT_EQ(topAway, top);
}

TEST(SmoothReflections, ADishReflectsItsOwnLightAway) {
  // A paraboloid dish (rim radius 1 m, depth 0.25 m: its rim climbs at atan 0.5 = 26.6 deg) lit
  // down its axis from the front: a height field, so its own inside is set aside where the light
  // it reflects climbs more steeply than that, which it does everywhere here (at the rim the light
  // heads for the focus, 53 deg from the axis). Alone, every triangle is proven away. A strut below
  // the dish, along its back from the bus up to 6 cm under the rim, lies below nearly every
  // triangle along a plane leaning away from it (the triangles just above its top end are left
  // to be cast). A closed bus under the dish lies behind the plane of its own top, which every
  // reflection leaves. A ball at the focus blocks them all.
  const std::vector<Optics> optics{{0.7, 0.5}};
  Paraboloid dish;
  dish.vertex_m = Vec3(0.0, 0.0, 1.1);
  dish.rimCenter_m = Vec3(0.0, 0.0, 1.35);
  dish.radius_m = 1.0;
  const Shape dishMesh = tessellate(Shape(dish), 32);
  Cylinder strut;
  strut.base_m = Vec3(0.3, 0.0, 0.2);
  strut.top_m = Vec3(0.95, 0.0, 1.25);
  strut.radius_m = 0.02;
  Cylinder bus;  // closed and convex, its top 10 cm under the dish's vertex: behind the top's plane
  bus.base_m = Vec3(0.0, 0.0, -0.8);
  bus.top_m = Vec3(0.0, 0.0, 1.0);
  bus.radius_m = 0.9;
  bus.caps = true;
  Sphere feed;
  feed.center_m = Vec3(0.0, 0.0, 2.1);
  feed.radius_m = 0.05;
  const auto fractionAway = [&](const std::vector<Shape>& others) {
    std::vector<Shape> shapes{dishMesh};
    for (const Shape& s : others) shapes.push_back(tessellate(s, 16));
    const auto outlines = outlinesOf(shapes);
    EXPECT_TRUE(outlines[0].heightField.valid);
    EXPECT_FALSE(outlines[0].convex);
    EXPECT_NEAR(outlines[0].heightField.slope, 0.5, 0.05);
    std::size_t smooth = 0;
    const std::size_t away = provenAndChecked(outlines, Vec3::UnitZ(), &smooth);
    EXPECT_GT(smooth, 0u);
    return static_cast<double>(away) / static_cast<double>(smooth);
  };
  EXPECT_EQ(fractionAway({}), 1.0);
  EXPECT_GT(fractionAway({Shape(strut)}), 0.95);
  EXPECT_EQ(fractionAway({Shape(bus)}), 1.0);
  EXPECT_EQ(fractionAway({Shape(feed)}), 0.0);
}

TEST(SmoothReflections, ABowlDeeperThanItsLightIsNotProvenWhereItStrikesItself) {
  // Lit from 80 deg off its axis, a dish's far side sends light low across its own inside, into
  // its near side: those triangles are not proven away. Every triangle that is, is checked.
  Paraboloid dish;
  dish.vertex_m = Vec3::Zero();
  dish.rimCenter_m = Vec3(0.0, 0.0, 0.5);
  dish.radius_m = 1.0;
  const auto outlines = outlinesOf({tessellate(Shape(dish), 32)});
  ASSERT_TRUE(outlines[0].heightField.valid);
  ASSERT_NE(outlines[0].heightField.bowl, 0);
  ASSERT_FALSE(outlines[0].convex);
  const double tilt = 80.0 * kPi / 180.0;
  std::size_t smooth = 0;
  const std::size_t proven = provenAndChecked(outlines, Vec3(std::sin(tilt), 0.0, std::cos(tilt)), &smooth);
  std::printf("80 deg off the axis: %zu of %zu smooth triangles proven away\n", proven, smooth);
  EXPECT_GT(proven, 0u);
  EXPECT_LT(proven, smooth);
}

TEST(SmoothReflections, ADishLitOffAxisIsProvenByItsRim) {
  // The probe's dish (rim radius 1.2 m, depth 0.4 m: its rim climbs at atan(2/3) = 33.7 deg), lit
  // 36 deg off its axis. Near the rim much of the light it reflects climbs less steeply than
  // that, so the height-field test (faster than the steepest slope anywhere) cannot prove it; it
  // still passes above the rim where it crosses it, and a bowl's inside is then left for good
  // (the surface being convex, its height less the ray's is convex along the ray, zero at the
  // start and below zero at the rim). Every fourth triangle proven is checked by brute force.
  const Paraboloid dish = probeDish();
  const auto outlines = outlinesOf({tessellate(Shape(dish), 64)});
  const auto& field = outlines[0].heightField;
  ASSERT_TRUE(field.valid);
  ASSERT_NE(field.bowl, 0);
  EXPECT_NEAR(field.slope, 2.0 / 3.0, 0.03);
  const double tilt = 36.0 * kPi / 180.0;
  const Vec3 sun(std::sin(tilt), 0.0, std::cos(tilt));
  std::size_t smooth = 0;
  const std::size_t proven = provenAndChecked(outlines, sun, &smooth, 4);
  // Those the slope test cannot prove: their own normal's reflection climbs less steeply than the
  // rim rises.
  const auto leave = detail::smoothReflectionsLeave(outlines, {Rigid3::Identity()}, {outlines[0].vertices_m}, sun);
  std::size_t shallow = 0, shallowProven = 0;
  for (std::size_t t = 0; t < outlines[0].triangles.size(); ++t) {
    if (outlines[0].smoothOf[t] < 0) continue;
    const Vec3 n = outlines[0].normals[t].dot(sun) > 0.0 ? outlines[0].normals[t] : Vec3(-outlines[0].normals[t]);
    const Vec3 reflected = -sun + 2.0 * sun.dot(n) * n;
    if (std::asin(std::abs(reflected.z())) < std::atan(field.slope)) ++shallow, shallowProven += leave[0][t];
  }
  std::printf("36 deg off the axis: %zu of %zu smooth triangles proven away; of the %zu reflecting less steeply than the rim "
              "rises, %zu\n", proven, smooth, shallow, shallowProven);
  ASSERT_GT(shallow, 100u);
  EXPECT_GT(static_cast<double>(shallowProven), 0.5 * static_cast<double>(shallow));
  EXPECT_GT(static_cast<double>(proven), 0.8 * static_cast<double>(smooth));
}

TEST(SmoothReflections, APatchProvesWhatItsTriangleCannot) {
  // A capped cylindrical bus (radius 0.9 m, 1.6 m tall, 32 segments: each side triangle spans its
  // height) under a dish that overhangs it (rim radius 1.2 m), lit from below, 25 deg off the
  // axis. The side facing the Sun sends its light up and out: from the top of a side triangle
  // into the dish's back, from its bottom past the rim. The triangle as a whole is not proven away;
  // a patch at its bottom is, and one at its top is not. The patch proven is checked by brute force.
  const Cylinder bus = probeBus();
  const Paraboloid dish = probeDish();
  const auto outlines = outlinesOf({tessellate(Shape(bus), 32), tessellate(Shape(dish), 32)});
  const double tilt = 25.0 * kPi / 180.0;
  const Vec3 sun(std::sin(tilt), 0.0, -std::cos(tilt));
  const std::vector<Rigid3> pose(outlines.size(), Rigid3::Identity());
  const auto posed = detail::posedVertices(outlines, pose);
  const detail::SmoothLeaveProof proof(outlines, pose, posed, sun);
  // The side triangle facing the Sun most squarely.
  const detail::OutlineMesh& o = outlines[0];
  std::size_t facing = 0;
  double best = -1.0;
  for (std::size_t t = 0; t < o.triangles.size(); ++t) {
    const double along = (o.outwardSign * o.normals[t]).x();
    if (o.smoothOf[t] >= 0 && along > best) best = along, facing = t;
  }
  ASSERT_GT(best, 0.99);
  EXPECT_FALSE(proof.triangles()[0][facing]);
  // Its corners at the bottom and at the top; the patches are the tenth of it nearest each end.
  std::vector<std::size_t> low, high;
  for (std::size_t k = 0; k < 3; ++k) (o.vertices_m[o.triangles[facing][k]].z() < 0.0 ? low : high).push_back(k);
  const auto patchNear = [&](const std::vector<std::size_t>& end, const std::vector<std::size_t>& other) {
    std::vector<std::array<double, 3>> patch;
    const auto corner = [](std::size_t k) {
      std::array<double, 3> w{0.0, 0.0, 0.0};
      w[k] = 1.0;
      return w;
    };
    for (std::size_t k : end) patch.push_back(corner(k));
    for (std::size_t j = end.size(); j-- > 0;)
      for (std::size_t k : other) {
        std::array<double, 3> w = corner(end[j]);
        w[end[j]] -= 0.1, w[k] += 0.1;
        if (end.size() == 2 || patch.size() < 3) patch.push_back(w);
      }
    return patch;
  };
  const auto bottom = patchNear(low, high), top = patchNear(high, low);
  ASSERT_GE(bottom.size(), 3u);
  ASSERT_GE(top.size(), 3u);
  EXPECT_TRUE(proof.patchLeaves(0, facing, bottom.data(), bottom.size()));
  EXPECT_FALSE(proof.patchLeaves(0, facing, top.data(), top.size()));
  for (const auto& w : spreadOver(bottom)) EXPECT_FALSE(reflectionStrikes(outlines, 0, facing, w, sun));
  // And the top does strike the dish somewhere.
  bool struck = false;
  for (const auto& w : spreadOver(top)) struck = struck || reflectionStrikes(outlines, 0, facing, w, sun);
  EXPECT_TRUE(struck);
}

// A smooth tessellated sphere and a native ball (its true surface Embree user geometry), the ball
// put beside the reflection of the light off one lit triangle's centre, from just touching that
// ray to clear of it by half its radius, and lit again from three random directions: every
// triangle of the sphere the proof claims is checked by brute force in the tracer's own scene, its
// reflections cast as the tracer casts them (off the kernel's normal, launched one launch offset
// off the triangle), where sunlight arrives.
TEST(SmoothReflections, ProvenTrianglesMissATrueCurvedSurface) {
  const std::vector<Optics> optics{{0.7, 0.5}};
  Sphere big;
  big.radius_m = 0.5;
  const Shape bigMesh = tessellate(Shape(big), 32);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto randomUnit = [&] {
    for (;;) {
      const Vec3 v(u(rng), u(rng), u(rng));
      if (v.norm() > 0.1 && v.norm() < 1.0) return Vec3(v.normalized());
    }
  };
  const detail::OutlineMesh alone = detail::outlineOf(craftOf({bigMesh}, optics, {{0, 0}}).components[0], optics);
  const std::array<double, 3> centre{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
  std::size_t claims = 0;
  for (int config = 0; config < 20; ++config) {
    const Vec3 aimSun = randomUnit();
    std::size_t t0 = 0;
    do t0 = static_cast<std::size_t>((u(rng) + 1.0) * 0.5 * static_cast<double>(alone.triangles.size() - 1));
    while (alone.smoothOf[t0] < 0 || (alone.outwardSign * alone.normals[t0]).dot(aimSun) < 0.3);
    const KernelReflection aim = kernelReflection(alone, t0, centre, aimSun);
    Sphere ball;
    ball.radius_m = 0.05 + 0.05 * (u(rng) + 1.0);
    const Vec3 sideways = aim.reflected.unitOrthogonal();
    ball.center_m = aim.point + (0.6 + 0.4 * (u(rng) + 1.0)) * aim.reflected + ball.radius_m * (1.0 + 0.25 * (u(rng) + 1.0)) * sideways;
    const Spacecraft craft = craftOf({bigMesh, ball}, optics, {{0, 0}, {0, 0}});
    std::vector<detail::OutlineMesh> outlines;
    for (const auto& c : craft.components) outlines.push_back(detail::outlineOf(c, optics));
    const std::vector<Rigid3> pose(outlines.size(), Rigid3::Identity());
    const detail::RayScene scene(craft, 1, &outlines);
    for (int s = 0; s < 4; ++s) {
      const Vec3 sun = s == 0 ? aimSun : randomUnit();
      const auto leave = detail::smoothReflectionsLeave(outlines, pose, detail::posedVertices(outlines, pose), sun);
      const detail::OutlineMesh& o = outlines[0];
      for (std::size_t t = 0; t < o.triangles.size(); ++t) {
        if (o.smoothOf[t] < 0 || !leave[0][t]) continue;
        ++claims;
        const Vec3 centroid = (o.vertices_m[o.triangles[t][0]] + o.vertices_m[o.triangles[t][1]] + o.vertices_m[o.triangles[t][2]]) / 3.0;
        for (const auto& w : spreadOver(kCorners)) {
          const KernelReflection kr = kernelReflection(o, t, w, sun);
          const Vec3 start = kr.point + scene.launchOffset_m() * kr.litFlat;
          if (strikesScene(scene, start + 1e-3 * (centroid - kr.point), sun)) continue;  // no sunlight there
          EXPECT_FALSE(strikesScene(scene, start, kr.reflected)) << "config " << config << " triangle " << t;
        }
      }
    }
  }
  std::printf("%zu claims checked\n", claims);
  EXPECT_GT(claims, 0u);
}

}  // namespace
}  // namespace pixsrp::test
