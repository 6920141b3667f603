// pixsrp secondary-scene bench: what a watertight secondary pass without Embree's robust mode
// would cost, measured on the tracer's own secondary rays (trace/ray_log.h) before any of it is
// built into the tracer (docs/speed.md, "a non-robust scene for the secondary rays").
//
// The design measured: a second scene, flat and without robust mode (Embree's fast intersector
// and its spatial-split builder, as the plain loop's), whose triangles are each grown by a margin
// delta about their incentre, so that every edge moves out by delta in the triangle's plane. A
// ray that truly crosses a triangle then crosses its grown copy at least delta inside, more than
// the float test's error (a few ulps of the model's size over the cosine of incidence) unless it
// grazes the triangle. Its hit on a triangle is kept when, in double precision, the ray crosses
// the original triangle at least delta / |cos| inside every edge (there the robust scene hits
// that triangle too); any other hit on a triangle is cast again in the robust scene. Rays near
// edges, where watertightness matters, therefore keep the robust answer; whether any ray the
// robust scene hits slips through the grown one is counted (a leak).
//
// For each direction it casts the rays in the plain scene, in the tracer's robust scene and in the
// grown scene (the fastest of --rounds rounds each), then tells the grown scene's answers ray by
// ray against the robust scene's: kept and the same triangle (or part), kept but different (the
// design's flaw if any), cast again, and missed where the robust scene hits (a leak). Prints
// figures; asserts nothing.
//   pixsrp_bench_secondary_scene [MODEL.yaml ...] [PITCH] [--rounds N] [--margin K] [--shift S]
// K: delta in launch offsets (RayScene::launchOffset_m, eight float ulps of twice the model's
// diagonal); 0.5 unless given. S: the grown scene's rays start S launch offsets behind their
// origins, and a hit there within 2 S of the start is cast again as well (a surface at or behind
// the true origin); 0 unless given.
#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "plain_loop.h"
#include "trace/embree_scene.h"
#include "pixsrp/geometry/articulation.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sun.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/units.h"

namespace {

using namespace pixsrp;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// `flat` with each triangle of each mesh given corners of its own, moved out from its incentre
/// so that each edge lies `delta_m` further out in the triangle's plane (a degenerate triangle is
/// kept as it is). Triangle order, and so primIDs, unchanged.
Spacecraft grown(const Spacecraft& flat, double delta_m) {
  Spacecraft out = flat;
  for (Component& c : out.components) {
    auto* mesh = std::get_if<TriangleMesh>(&c.shape);
    if (!mesh) continue;
    TriangleMesh g = *mesh;
    g.vertices_m.clear();
    for (std::size_t t = 0; t < mesh->size(); ++t) {
      const Vec3 a = mesh->vertex(t, 0), b = mesh->vertex(t, 1), d = mesh->vertex(t, 2);
      const double la = (b - d).norm(), lb = (d - a).norm(), ld = (a - b).norm(), perimeter = la + lb + ld;
      const double area = 0.5 * (b - a).cross(d - a).norm();
      double grow = 1.0;
      Vec3 incentre = a;
      if (area > 0.0 && perimeter > 0.0) {
        incentre = (la * a + lb * b + ld * d) / perimeter;
        grow = 1.0 + delta_m / (2.0 * area / perimeter);  // inradius = 2 area / perimeter
      }
      for (const Vec3* v : {&a, &b, &d}) g.vertices_m.push_back(incentre + grow * (*v - incentre));
      g.triangles[t] = {static_cast<std::uint32_t>(3 * t), static_cast<std::uint32_t>(3 * t + 1), static_cast<std::uint32_t>(3 * t + 2)};
    }
    *mesh = std::move(g);
  }
  return out;
}

struct Answer {
  unsigned geomID, primID;
  float t;
};

/// Casts `rays` (recentred floats) in `scene` as incoherent packets of 16; each ray's answer.
std::vector<Answer> answers(const detail::RayScene& scene, const std::vector<float>& rays, int threads) {
  std::vector<Answer> out(rays.size() / 6);
  (void)bench::castIncoherent(scene, rays, threads, [&](std::size_t k, const RTCRayHit16& rh, int lane) {
    out[k] = {rh.hit.geomID[lane], rh.hit.primID[lane], rh.ray.tfar[lane]};
  });
  return out;
}

/// Whether the ray (B, double, a unit direction) crosses triangle t of `mesh` at least
/// `delta_m` / |cos| inside every edge (cos: of the ray against the triangle's normal).
bool clearlyInside(const TriangleMesh& mesh, std::size_t t, const Vec3& origin, const Vec3& dir, double delta_m) {
  const Vec3 a = mesh.vertex(t, 0), b = mesh.vertex(t, 1), c = mesh.vertex(t, 2);
  const Vec3 n = (b - a).cross(c - a);
  const double nn = n.norm(), denom = n.dot(dir);
  if (nn == 0.0 || denom == 0.0) return false;
  const Vec3 p = origin + (n.dot(a - origin) / denom) * dir;
  const Vec3* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = *v[(i + 1) % 3] - *v[i];
    // (e x (p - v_i)) . n / (|e| |n|): the signed distance of p inside edge i, in the plane,
    // against delta / |cos| = delta |n| / |n . dir|.
    if (e.cross(p - *v[i]).dot(n) * std::abs(denom) < delta_m * e.norm() * nn * nn) return false;
  }
  return true;
}

void benchModel(const std::string& path, double pitch_m, int rounds, double margin, double shift) {
  const Spacecraft craft = loadSpacecraft(path);
  const SrpModel model{Spacecraft(craft)};
  detail::RayScene robust(craft, 0);
  std::vector<Vec3> suns = bench::benchDirections();
  // Two of the 10 deg grid's, where pixel rows meet the CAD model's panel edges.
  suns.push_back(sunFromLatLon(10.0, -180.0));
  suns.push_back(sunFromLatLon(40.0, -180.0));
  const int threads = omp_get_max_threads();
  // The margin, in launch offsets (a launch offset is eight float ulps of twice the model's
  // diagonal).
  const double delta_m = margin * robust.launchOffset_m(), shift_m = shift * robust.launchOffset_m();
  fmt::print("\nmodel: {}  pitch: {} m  directions: {}  threads: {}  margin delta: {:.3g} m\n", path, pitch_m, suns.size(), threads, delta_m);
  double tPlain = 0.0, tRobust = 0.0, tGrown = 0.0, tCheck = 0.0;
  std::uint64_t rays = 0, kept = 0, keptSame = 0, keptOther = 0, keptOtherAtZero = 0, tested = 0, recast = 0, leaks = 0, curved = 0, misses = 0;
  for (const Vec3& sun : suns) {
    const std::vector<double> r_B = bench::recordSecondaries(model, sun, pitch_m);
    const std::size_t n = r_B.size() / 6;
    if (n == 0) continue;
    const Spacecraft flat = bench::posedFlat(craft, sun);
    const detail::RayScene plain(flat, 0, nullptr, false);
    const Spacecraft flatGrown = grown(flat, delta_m);
    const detail::RayScene fast(flatGrown, 0, nullptr, false);
    robust.setPose(poseFor(craft, sun));
    std::vector<double> shifted_B = r_B;  // (origins moved back along the ray by shift_m)
    for (std::size_t i = 0; i < shifted_B.size(); i += 6)
      for (int k = 0; k < 3; ++k) shifted_B[i + k] -= shift_m * shifted_B[i + 3 + k];
    const std::vector<float> inPlain = bench::inFrame(r_B, plain.sceneOrigin_B()), inRobust = bench::inFrame(r_B, robust.sceneOrigin_B()),
                             inFast = bench::inFrame(shifted_B, fast.sceneOrigin_B());
    double best[3] = {1e30, 1e30, 1e30};
    for (int round = 0; round < rounds; ++round) {
      auto t0 = Clock::now();
      (void)bench::castIncoherent(plain, inPlain, threads);
      best[0] = std::min(best[0], seconds(t0));
      t0 = Clock::now();
      (void)bench::castIncoherent(robust, inRobust, threads);
      best[1] = std::min(best[1], seconds(t0));
      t0 = Clock::now();
      (void)bench::castIncoherent(fast, inFast, threads);
      best[2] = std::min(best[2], seconds(t0));
    }
    tPlain += best[0], tRobust += best[1], tGrown += best[2];
    const std::vector<Answer> truth = answers(robust, inRobust, threads), grownAnswer = answers(fast, inFast, threads);
    // The edge test of every hit on a triangle, timed alone; its answers are counted below.
    std::vector<char> stands(n, 1);
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      const Answer& g = grownAnswer[i];
      if (g.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      const auto* mesh = std::get_if<TriangleMesh>(&flat.components[g.geomID].shape);
      if (!mesh) continue;
      const Vec3 o(r_B[6 * i], r_B[6 * i + 1], r_B[6 * i + 2]), d(r_B[6 * i + 3], r_B[6 * i + 4], r_B[6 * i + 5]);
      stands[i] = (shift_m == 0.0 || g.t > 2.0 * shift_m) && clearlyInside(*mesh, g.primID, o, d, delta_m);
      ++tested;
    }
    tCheck += seconds(t0);
    for (std::size_t i = 0; i < n; ++i) {
      const Answer &g = grownAnswer[i], &t = truth[i];
      ++rays;
      if (g.geomID == RTC_INVALID_GEOMETRY_ID) {
        ++misses;
        leaks += t.geomID != RTC_INVALID_GEOMETRY_ID;
        continue;
      }
      curved += !std::holds_alternative<TriangleMesh>(flat.components[g.geomID].shape);
      const bool keep = stands[i] != 0;
      if (!keep) {
        ++recast;
        continue;
      }
      ++kept;
      if (g.geomID == t.geomID && g.primID == t.primID) {
        ++keptSame;
      } else {
        ++keptOther;
        keptOtherAtZero += t.geomID != RTC_INVALID_GEOMETRY_ID && t.t == 0.0f;
      }
    }
  }
  const double perRay = tRobust / static_cast<double>(rays);  // a cast again costs about a robust ray
  const double fastTotal = tGrown + tCheck / threads + static_cast<double>(recast) * perRay;
  fmt::print("  secondary rays: {} ({} missed in the grown scene; {} hit curved parts, kept as they are)\n", rays, misses, curved);
  fmt::print("  rays/s against the plain loop's: robust scene {:.2f}x, grown scene {:.2f}x\n", tPlain / tRobust, tPlain / tGrown);
  fmt::print("  hits on triangles cast again (within delta / |cos| of an edge, or outside): {} = {:.3f} % of the rays\n", recast,
             100.0 * static_cast<double>(recast) / static_cast<double>(rays));
  fmt::print("  kept: {}, the same triangle or part as the robust scene's: {}, another: {} (of them, the robust scene's hit at t = 0: {}); "
             "missed where the robust scene hits: {}\n",
             kept, keptSame, keptOther, keptOtherAtZero, leaks);
  fmt::print("  the edge test, over every ray for {} hits on triangles: {:.1f} ns a ray, {:.0f} ns a hit tested (one thread)\n", tested,
             1e9 * tCheck / static_cast<double>(rays), tested ? 1e9 * tCheck / static_cast<double>(tested) : 0.0);
  fmt::print("  grown scene + edge test + casts again in the robust scene: {:.2f}x the plain loop's rays/s (robust scene alone {:.2f}x)\n",
             tPlain / fastTotal, tPlain / tRobust);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> models;
  double pitch_m = 0.002;
  int rounds = 3;
  double margin = 0.5, shift = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::stoi(argv[++i]));
    else if (a == "--margin" && i + 1 < argc) margin = std::stod(argv[++i]);
    else if (a == "--shift" && i + 1 < argc) shift = std::stod(argv[++i]);
    else if (a.size() > 5 && a.substr(a.size() - 5) == ".yaml") models.push_back(a);
    else pitch_m = parseLength_m(a);
  }
  if (models.empty())
    models = {std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml", std::string(PIXSRP_MODELS) + "/probe_curved.yaml",
              std::string(PIXSRP_MODELS) + "/cad_orbiter.yaml"};
  for (const std::string& m : models) benchModel(m, pitch_m, rounds, margin, shift);
}
