#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/spacecraft.h"
#include "pixsrp/srp_result.h"

namespace pixsrp {

struct TraceSettings {
  double pitch_m = kDefaultPitch_m;     // pixel spacing
  int bounces = kDefaultBounces;        // reflections followed after the first hit
  /// Cosine-distributed rays sent from each diffuse reflection on a pixel's own light path (its
  /// primary hit and specular chain), sharing its diffusely reflected power. Each such ray then
  /// goes on as one ray carrying all the light reflected where it strikes, specularly with
  /// probability mu, diffusely otherwise. 0 = diffuse light is not traced (it is still counted in
  /// the (2/3) term where it leaves). SPEC 1.
  int diffuseRays = 0;
  std::uint64_t seed = kDefaultSeed;    // of the diffuse rays: one stream per pixel
  double flux_Wpm2 = kDefaultFlux_Wpm2; // irradiance E
  int threads = 0;                      // 0 = every core
  bool recordHits = false;              // fill SrpResult::hits
  /// Adaptive refinement of the pixel array (block_tracer.h): the uniform array's result where
  /// anything changes inside a square, five samples where nothing does. Off = Ziebart's uniform
  /// array. Used only with diffuse rays off, no hit cloud, and fewer outline edges than one per 32
  /// pixels of the array (not a dense mesh); otherwise the array is uniform.
  bool adaptive = true;
  /// Called from the calling thread with the primary rays done and in all; may be empty.
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
  /// When it turns true, a direction being traced is given up between blocks (TraceCancelled).
  const std::atomic<bool>* cancel = nullptr;
};

/// Thrown by SrpModel::compute when TraceSettings::cancel turned true before it finished.
struct TraceCancelled : std::runtime_error {
  TraceCancelled() : std::runtime_error("the trace was cancelled") {}
};

/// A spacecraft made ready to trace: its Embree scene is built once and posed per Sun direction.
/// One direction is traced in parallel; calls on one SrpModel must not overlap.
class SrpModel {
 public:
  /// `threads` caps Embree's build threads (0 = every core).
  explicit SrpModel(Spacecraft craft, int threads = 0);
  ~SrpModel();
  SrpModel(const SrpModel&) = delete;
  SrpModel& operator=(const SrpModel&) = delete;

  const Spacecraft& spacecraft() const { return craft_; }

  /// Force and torque for the Sun direction `sun_B`, articulations set for that same Sun.
  SrpResult compute(const Vec3& sun_B, const TraceSettings& settings) const;

  /// Articulations set for `articulationSun_B`, light from `sun_B`: Ziebart's non-nominal
  /// attitude, where arrays track the nominal Sun while the body is perturbed (SPEC 1).
  SrpResult compute(const Vec3& sun_B, const Vec3& articulationSun_B, const TraceSettings& settings) const;

  /// Many directions (Sun, articulation Sun) at once, results in the same order; with many
  /// directions each thread traces whole directions on a posed scene of its own (built once, kept).
  /// Results are those of compute(), whatever the thread count. `progress(done, total)` is called
  /// after each direction, one call at a time; `settings.progress` is not used.
  std::vector<SrpResult> computeAll(const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
                                    const std::function<void(std::size_t done, std::size_t total)>& progress = nullptr) const;

  /// The directions that `next()` hands out, until it returns none: with `wholeDirections` each
  /// thread traces whole directions on a scene of its own, otherwise every thread traces each one
  /// in turn. `done(index, result)` follows each, one call at a time, with a null result for a
  /// direction given up on `settings.cancel`. `next()` may wait for work; it is called one call at
  /// a time. The first exception of a trace stops the handing out and is rethrown at the end;
  /// `failed()` is called at once then, so that a `next()` that waits can be woken (to return none).
  void computeEach(const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
                   const std::function<std::optional<std::size_t>()>& next,
                   const std::function<void(std::size_t index, const SrpResult* result)>& done, bool wholeDirections,
                   const std::function<void()>& failed = {}) const;

 private:
  SrpResult computeOn(std::size_t sceneIndex, const Vec3& sun_B, const Vec3& articulationSun_B, const TraceSettings& settings) const;

  struct Impl;
  Spacecraft craft_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pixsrp
