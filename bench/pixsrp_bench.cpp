// pixsrp bench: for each model, the tracer against bare Embree on the same scene
// (coherent rtcIntersect16 over the whole pixel array of the projected bounding box, no force
// kernel) and against a plain loop (plain_loop.h: a flat scene without robust mode) over the
// rectangle, over the uniform array's own rays, over the mirror reflections of those rays and
// over the tracer's own secondary rays (recorded, trace/ray_log.h), incoherent; and bare Embree
// (the tracer's own robust scene) over the uniform array's rays and the tracer's secondary rays,
// the floor under the tracer's ratios: rays cast, primary rays/s, all rays/s with 3 bounces,
// seconds per direction, fill ratio (primary hits / primary rays cast), with 1 and 2 threads; the
// uniform array and the adaptive one; then the ratios of docs/speed.md on 1 thread and on 2 (the
// secondary rays' from the difference of the 3-bounce and 0-bounce runs, with the share of the
// run that difference is).
// Prints figures; asserts nothing but that the tracer on 1 and 2 threads sees the same primary
// hits (the plain loop, without robust mode, may not).
//   pixsrp_bench [MODEL.yaml ...] [PITCH] [--rounds N]
// The lines are timed direction by direction (every line of one direction, then the next), so that
// the lines a ratio compares run seconds apart. With --rounds N that is done N times, and each
// line's figure at each direction is its fastest round's, summed over the directions for the
// print and the ratios: this machine's speed drifts by 2-3x within minutes.
// For a model with thermal models or emitters, also the cost of thermal re-radiation: the same
// directions with it off (a copy of the model without thermal models and emitters), on, and traced
// with 8 infrared rays, interleaved and the fastest of 5 rounds kept, and the Monte Carlo scatter of
// the force with 8 rays over seeds (docs/thermal.md).
#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <cmath>
#include <string>
#include <vector>

#include "plain_loop.h"
#include "trace/embree_scene.h"
#include "pixsrp/geometry/articulation.h"
#include "pixsrp/trace/pixel_array.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/sun.h"
#include "pixsrp/units.h"

namespace {

using namespace pixsrp;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

struct Figures {
  double seconds = 0.0;
  std::uint64_t rays = 0, primaryRays = 0, primaryHits = 0;
};

void print(const char* what, const Figures& f, const Figures& one, double directions) {
  fmt::print("  {:<34} {:>12.0f} {:>12.0f} {:>10.2f} {:>10.2f} {:>9.4f} {:>7.3f} {:>6.2f}x\n", what,
             static_cast<double>(f.rays) / directions, static_cast<double>(f.primaryRays) / directions,
             static_cast<double>(f.primaryRays) / f.seconds * 1e-6, static_cast<double>(f.rays) / f.seconds * 1e-6, f.seconds / directions,
             f.primaryRays ? static_cast<double>(f.primaryHits) / static_cast<double>(f.primaryRays) : 0.0, one.seconds / f.seconds);
}

void benchThermal(const Spacecraft& craft, const std::vector<Vec3>& suns, double pitch_m);

int benchModel(const std::string& path, double pitch_m, int rounds) {
  const Spacecraft craft = loadSpacecraft(path);
  const SrpModel model{Spacecraft(craft)};
  detail::RayScene bare(craft, 0);
  const std::vector<Vec3> suns = bench::benchDirections();
  const double n = static_cast<double>(suns.size());
  std::vector<std::unique_ptr<bench::PlainScene>> plain;
  for (const Vec3& sun : suns) plain.push_back(std::make_unique<bench::PlainScene>(craft, sun, pitch_m));

  fmt::print("\nmodel: {}  pitch: {} m  directions: {}\n", path, pitch_m, suns.size());
  fmt::print("  {:<34} {:>12} {:>12} {:>10} {:>10} {:>9} {:>7} {:>7}\n", "(per direction; threads)", "rays cast", "primary", "Mprim/s",
             "Mrays/s", "s/dir", "fill", "1->2");
  bool agree = true;
  enum class Kind {
    Bare,
    BareTight,
    BareTightAsTracer,
    PlainRectangle,
    PlainTight,
    PlainReflections,
    PlainTracerSecondaries,
    BareTracerSecondaries,
    Tracer
  };
  struct Run {
    const char* name;
    Kind kind;
    bool adaptive;
    int bounces;
  };
  const Run runs[] = {{"bare Embree, rectangle", Kind::Bare, false, 0},
                      {"plain loop, rectangle", Kind::PlainRectangle, false, 0},
                      {"plain loop, uniform array's rays", Kind::PlainTight, false, 0},
                      {"plain loop, reflections (incoh.)", Kind::PlainReflections, false, 0},
                      {"uniform, primary (0 bounces)", Kind::Tracer, false, 0},
                      {"uniform, 3 bounces", Kind::Tracer, false, 3},
                      {"adaptive, primary (0 bounces)", Kind::Tracer, true, 0},
                      {"adaptive, 3 bounces", Kind::Tracer, true, 3},
                      {"plain loop, tracer's secondaries (incoh.)", Kind::PlainTracerSecondaries, false, 0},
                      {"bare Embree, tracer's secondaries (incoh.)", Kind::BareTracerSecondaries, false, 0},
                      {"bare Embree, uniform array's rays", Kind::BareTight, false, 0},
                      {"bare Embree, same, cast as the tracer", Kind::BareTightAsTracer, false, 0}};
  std::vector<std::vector<float>> reflections(suns.size());
  for (std::size_t d = 0; d < suns.size(); ++d) reflections[d] = plain[d]->primary(true, 1, true).reflected;
  // The very rays the tracer casts after the primary ones (uniform array, 3 bounces), recorded
  // for the plain loop to cast (trace/ray_log.h): the yardstick of the secondary rays' rate.
  // They are cast in the plain scene and in the tracer's own (robust, articulations as the
  // tracer has them: "bare Embree"), which tells Embree's part of their cost from the tracer's.
  std::vector<std::vector<float>> tracerSecondaries(suns.size()), tracerSecondariesBare(suns.size());
  for (std::size_t d = 0; d < suns.size(); ++d) {
    const std::vector<double> rays_B = bench::recordSecondaries(model, suns[d], pitch_m);
    tracerSecondaries[d] = bench::inFrame(rays_B, plain[d]->scene().sceneOrigin_B());
    bare.setPose(poseFor(craft, suns[d]));
    tracerSecondariesBare[d] = bench::inFrame(rays_B, bare.sceneOrigin_B());
  }
  // Every line of one direction, then the next direction, round after round; each line's
  // figures at each direction from its fastest round, summed over the directions. This machine's
  // speed drifts by 2-3x within minutes: the lines a ratio compares are timed seconds apart, on the
  // same direction, and the fastest round of each is the one least disturbed.
  constexpr std::size_t kRuns = std::size(runs);
  std::vector<std::array<std::array<Figures, 2>, kRuns>> fastest(suns.size());
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t d = 0; d < suns.size(); ++d) {
      const Vec3& sun = suns[d];
      for (std::size_t r = 0; r < kRuns; ++r) {
        const Run& run = runs[r];
        for (int threads = 1; threads <= 2; ++threads) {
          Figures f;
          const auto t0 = Clock::now();
          if (run.kind == Kind::Bare) {
            bare.setPose(poseFor(craft, sun));
            const PixelArray pa = makePixelArray(bare.posedBounds(), sun, pitch_m);
            const auto t1 = Clock::now();
            f.primaryHits += bench::castPrimary(bare, pa, nullptr, threads, false, [](int, const RTCRayHit16&, int) {}).hits;
            f.seconds += seconds(t1);
            f.rays += pa.size(), f.primaryRays += pa.size();
          } else if (run.kind == Kind::BareTight || run.kind == Kind::BareTightAsTracer) {
            // The plain loop's cast in the tracer's own scene; or the tracer's fill and cast too.
            bare.setPose(poseFor(craft, sun));
            const auto t1 = Clock::now();
            const auto cast = bench::castPrimary(bare, plain[d]->pixelArray(), &plain[d]->footprint(), threads,
                                                 run.kind == Kind::BareTightAsTracer, [](int, const RTCRayHit16&, int) {});
            f.seconds += seconds(t1);
            f.rays += cast.rays, f.primaryRays += cast.rays, f.primaryHits += cast.hits;
          } else if (run.kind == Kind::PlainRectangle || run.kind == Kind::PlainTight) {
            const auto cast = plain[d]->primary(run.kind == Kind::PlainTight, threads);
            f.seconds += seconds(t0);
            f.rays += cast.rays, f.primaryRays += cast.rays, f.primaryHits += cast.hits;
          } else if (run.kind == Kind::BareTracerSecondaries) {
            bare.setPose(poseFor(craft, sun));
            const auto t1 = Clock::now();
            f.primaryHits += bench::castIncoherent(bare, tracerSecondariesBare[d], threads);
            f.seconds += seconds(t1);
            f.rays += tracerSecondariesBare[d].size() / 6;
          } else if (run.kind == Kind::PlainTracerSecondaries) {
            const std::uint64_t hits = plain[d]->secondary(tracerSecondaries[d], threads);
            f.seconds += seconds(t0);
            f.rays += tracerSecondaries[d].size() / 6, f.primaryHits += hits;
          } else if (run.kind == Kind::PlainReflections) {
            const std::uint64_t hits = plain[d]->secondary(reflections[d], threads);
            f.seconds += seconds(t0);
            f.rays += reflections[d].size() / 6, f.primaryHits += hits;
          } else {
            TraceSettings s;
            s.pitch_m = pitch_m;
            s.bounces = run.bounces;
            s.adaptive = run.adaptive;
            TraceExecution execution;
            execution.threads = threads;
            const SrpResult res = model.compute(sun, s, execution);
            f.seconds += seconds(t0);
            f.rays += res.rays, f.primaryRays += res.primaryRays;
            f.primaryHits += run.adaptive ? 0 : res.hitsPerBounce[0];  // adaptive: fill not defined per ray
          }
          Figures& best = fastest[d][r][static_cast<std::size_t>(threads - 1)];
          if (round == 0 || f.seconds < best.seconds) best = f;
        }
      }
    }
  }
  Figures figures[kRuns][2];
  for (std::size_t d = 0; d < suns.size(); ++d)
    for (std::size_t r = 0; r < kRuns; ++r)
      for (std::size_t t = 0; t < 2; ++t) {
        const Figures& f = fastest[d][r][t];
        Figures& sum = figures[r][t];
        sum.seconds += f.seconds, sum.rays += f.rays, sum.primaryRays += f.primaryRays, sum.primaryHits += f.primaryHits;
      }
  for (std::size_t r = 0; r < std::size(runs); ++r)
    for (int threads = 1; threads <= 2; ++threads) {
      const std::string label = fmt::format("{}; {}", runs[r].name, threads);
      print(label.c_str(), figures[r][threads - 1], figures[r][0], n);
    }
  agree = figures[4][0].primaryHits == figures[4][1].primaryHits;  // the plain loop, not robust, may differ by a few
  // The issue-19 ratios, on 1 thread and on 2.
  auto rate = [](const Figures& f, bool primary) {
    return static_cast<double>(primary ? f.primaryRays : f.rays) / f.seconds;
  };
  for (int t = 0; t < 2; ++t) {
    const Figures &plainTight = figures[2][t], &plainRefl = figures[3][t], &uni0 = figures[4][t], &uni3 = figures[5][t],
                  &ada3 = figures[7][t], &bareRect = figures[0][t], &plainSame = figures[8][t], &bareSame = figures[9][t],
                  &bareTight = figures[10][t], &bareAsTracer = figures[11][t];
    const char* on = t == 0 ? "1 thread:  " : "2 threads: ";
    const double secondaryRays = static_cast<double>(uni3.rays - uni0.rays), secondarySeconds = uni3.seconds - uni0.seconds;
    const double secondaryRate = secondarySeconds > 0.0 ? secondaryRays / secondarySeconds : 0.0;
    fmt::print("  {}uniform primary at {:.2f}x the plain loop's rays/s on the same rays (target 0.8); primary hits: tracer {} / "
               "plain loop {}\n",
               on, rate(uni0, true) / rate(plainTight, true), uni0.primaryHits, plainTight.primaryHits);
    // The floor under that ratio: the same rays, filled as the plain loop fills them, in the
    // tracer's own scene (robust mode, articulations as the tracer has them) with no work at a hit.
    fmt::print("  {}the same primary rays cast in the tracer's own scene (robust) at {:.2f}x the plain loop's rays/s; the "
               "uniform primary pass at {:.2f}x that\n",
               on, rate(bareTight, true) / rate(plainTight, true), rate(uni0, true) / rate(bareTight, true));
    // The same, filled and cast as the tracer fills and casts them (two 8-wide packets where this
    // machine's Embree has no 16-wide traversal): the tracer's own floor.
    fmt::print("  {}the same primary rays filled and cast as the tracer does ({}) at {:.2f}x the plain loop's rays/s; the "
               "uniform primary pass at {:.2f}x that\n",
               on, bare.castsHalves() ? "two 8-wide packets" : "one 16-wide packet", rate(bareAsTracer, true) / rate(plainTight, true),
               rate(uni0, true) / rate(bareAsTracer, true));
    // (The plain loop reflects only its hits on triangles: a model of curved shapes alone has none.)
    const std::string onReflections =
        plainRefl.rays ? fmt::format("{:.2f}x", secondaryRate / rate(plainRefl, false)) : std::string("- (none: no hits on triangles)");
    fmt::print("  {}secondary rays ({:.0f} a direction; the plain loop cast {:.0f} of them) at {:.2f}x the plain loop's rays/s "
               "on the same rays, incoherent (target 0.8); against its rays/s on mirror reflections of its own hits: {}\n",
               on, secondaryRays / n, static_cast<double>(plainSame.rays) / n,
               plainSame.rays ? secondaryRate / rate(plainSame, false) : 0.0, onReflections);
    fmt::print("  {}the same rays cast in the tracer's own scene (robust) at {:.2f}x the plain loop's rays/s; the secondary rays "
               "at {:.2f}x that\n",
               on, bareSame.rays ? rate(bareSame, false) / rate(plainSame, false) : 0.0,
               bareSame.rays ? secondaryRate / rate(bareSame, false) : 0.0);
    // The secondary rate is the difference of two runs' times: where the secondary part is a
    // small share of the 3-bounce run, this machine's swings swamp it (the box-wing's, ~1 %).
    const double share = uni3.seconds > 0.0 ? secondarySeconds / uni3.seconds : 0.0;
    fmt::print("  {}the secondary part is {:.1f} % of the uniform 3-bounce run's time{}\n", on, 100.0 * share,
               share < 0.05 ? ": too small a share to time by difference, the two secondary figures above are noise "
                              "(pixsrp_bench_secondary_scene times Embree's part alone)"
                            : "");
    fmt::print("  {}adaptive 3 bounces takes {:.3f}x the time of bare primary rays over the bounding box (target < 0.25)\n", on,
               ada3.seconds / bareRect.seconds);
  }
  benchThermal(craft, suns, pitch_m);
  return agree ? 0 : 1;
}

/// Seconds per direction of `model` over `suns`, the fastest of `rounds` (interleaved by the caller).
double secondsPerDirection(const SrpModel& model, const std::vector<Vec3>& suns, const TraceSettings& s) {
  const auto t0 = Clock::now();
  for (const Vec3& sun : suns) (void)model.compute(sun, s);
  return seconds(t0) / static_cast<double>(suns.size());
}

void benchThermal(const Spacecraft& craft, const std::vector<Vec3>& suns, double pitch_m) {
  if (!craft.hasParts()) return;
  Spacecraft cold = craft;
  for (Component& c : cold.components) c.thermal = {};
  cold.emitters.clear();
  const SrpModel on{Spacecraft(craft)}, off{std::move(cold)};
  struct Case {
    const char* name;
    const SrpModel* model;
    bool adaptive;
    int thermalRays;
    double best = 1e300;
  };
  Case cases[] = {{"thermal off, adaptive", &off, true, 0},   {"thermal on, adaptive", &on, true, 0},
                  {"thermal off, uniform", &off, false, 0},   {"thermal on, uniform", &on, false, 0},
                  {"thermal rays K = 8, uniform", &on, false, 8}};
  for (int round = 0; round < 5; ++round)
    for (Case& c : cases) {
      TraceSettings s;
      s.pitch_m = pitch_m;
      s.adaptive = c.adaptive;
      s.thermalRays = c.thermalRays;
      c.best = std::min(c.best, secondsPerDirection(*c.model, suns, s));
    }
  fmt::print("  thermal re-radiation, 3 bounces, every thread; s/dir, the fastest of 5 interleaved rounds:\n");
  for (const Case& c : cases) fmt::print("    {:<30} {:>9.4f}\n", c.name, c.best);
  fmt::print("    cost of thermal on: adaptive {:+.1f} %, uniform {:+.1f} %; K = 8 rays over uniform on: {:.2f}x\n",
             100.0 * (cases[1].best / cases[0].best - 1.0), 100.0 * (cases[3].best / cases[2].best - 1.0), cases[4].best / cases[3].best);
  // Monte Carlo scatter of K = 8 rays: the force over 8 seeds at one direction.
  const Vec3 sun = sunFromEps(30.0);
  std::vector<SrpResult> runs;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    TraceSettings s;
    s.pitch_m = pitch_m;
    s.thermalRays = 8;
    s.seed = seed;
    runs.push_back(on.compute(sun, s));
  }
  Vec3 mean = Vec3::Zero(), thermalMean = Vec3::Zero();
  for (const auto& r : runs) mean += r.force_N / 8.0, thermalMean += r.parts.thermal.force_N / 8.0;
  double var = 0.0, thermalVar = 0.0;
  for (const auto& r : runs) var += (r.force_N - mean).squaredNorm() / 7.0, thermalVar += (r.parts.thermal.force_N - thermalMean).squaredNorm() / 7.0;
  TraceSettings plain;
  plain.pitch_m = pitch_m;
  plain.adaptive = false;
  const SrpResult untraced = on.compute(sun, plain);
  fmt::print("    K = 8 at EPS 30, 8 seeds: force scatter {:.2e} of |F|, thermal part scatter {:.2e} of its size; traced minus untraced "
             "thermal part {:.2e} of |F|\n",
             std::sqrt(var) / mean.norm(), std::sqrt(thermalVar) / thermalMean.norm(),
             (thermalMean - untraced.parts.thermal.force_N).norm() / mean.norm());
}

}  // namespace

int main(int argc, char** argv) {
  double pitch_m = 1e-3;
  int rounds = 1;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::stoi(argv[++i]));
    else if (a.find(".yaml") != std::string::npos || a.find(".yml") != std::string::npos) models.push_back(a);
    else pitch_m = parseLength_m(a);
  }
  if (models.empty()) models = {PIXSRP_MODELS "/gnss_boxwing.yaml", PIXSRP_MODELS "/probe_curved.yaml", PIXSRP_MODELS "/cad_orbiter.yaml"};
  fmt::print("pixsrp bench: {} hardware threads; {} round(s), each line's fastest at each direction kept; adaptive fill column is blank (its samples "
             "stand for many pixels)\n",
             omp_get_num_procs(), rounds);
  int status = 0;
  for (const auto& m : models) status |= benchModel(m, pitch_m, rounds);
  return status;
}
