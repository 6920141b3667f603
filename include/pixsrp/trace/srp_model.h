#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "pixsrp/constants.h"
#include "pixsrp/geometry/spacecraft.h"
#include "pixsrp/trace/srp_result.h"

namespace pixsrp {

/// What changes the answer: two traces with equal settings give the same bits.
struct TraceSettings {
  double pitch_m = kDefaultPitch_m;     // pixel spacing
  int bounces = kDefaultBounces;        // reflections followed after the first hit
  /// Cosine-distributed rays sent from each diffuse reflection on a pixel's own light path (its
  /// primary hit and specular chain), sharing its diffusely reflected power. Each such ray then
  /// goes on as one ray carrying all the light reflected where it strikes, specularly with
  /// probability mu, diffusely otherwise. 0 = diffuse light is not traced (it is still counted in
  /// the (2/3) term where it leaves). See docs/how-it-works.md.
  int diffuseRays = 0;
  /// Infrared rays sent, cosine-distributed, from each side that re-emits heat at a hit of a
  /// pixel's own path (insulated and two_sided components), sharing its power. Where they strike
  /// they are absorbed with the side's emissivity and reflected with its ir_specular and the rest
  /// diffusely, and their momentum is booked there. Isothermal components and Lambertian
  /// radiators then also send `thermalRays` rays per pixel area of their emitting sides, and a
  /// beam with a position its one ray. 0 = the heat is counted in its recoil only. Needs an
  /// emissivity on every material (InputError otherwise). See docs/thermal.md.
  int thermalRays = 0;
  /// Estimation partials: the exact derivatives of the traced force and torque with respect to
  /// every optical parameter of the model (opticalParameters), carried along the same paths
  /// (SrpResult::partials; docs/partials.md). The force itself is unchanged, bit for bit. Not
  /// with diffuse or thermal rays (std::invalid_argument).
  bool partials = false;
  /// Also the response to infrared light of the same irradiance from the same direction, traced on
  /// the same rays with a second kernel: each side's infrared optics (absorbed with its
  /// emissivity, reflected specularly with its ir_specular, the rest diffusely), and the heat it
  /// leaves re-emitted under the component's thermal model with no electrical efficiency (cells
  /// make no power of infrared). Booked apart, in SrpResult::infrared; the force and everything
  /// else are the sunlight's, as without it. The Earth's light is traced so (docs/earth-radiation.md).
  /// Needs an emissivity on every material (InputError); not with diffuse or thermal rays or
  /// partials (std::invalid_argument).
  bool infraredResponse = false;
  std::uint64_t seed = kDefaultSeed;    // of the diffuse rays: one stream per pixel
  double flux_Wpm2 = kDefaultFlux_Wpm2; // irradiance E
  /// Adaptive refinement of the pixel array: the uniform array's result where anything changes
  /// inside a square, five samples where nothing does (one where its centre's light ends at a flat
  /// facet). Off = Ziebart's uniform array. Used only
  /// with diffuse and thermal rays off, no hit cloud, and fewer outline edges than one per 32 pixels of the
  /// array (not a dense mesh); otherwise the array is uniform.
  bool adaptive = true;
};

/// How a trace runs: none of these change the force, torque or ray counts, except that recording
/// the hit cloud traces the uniform array (a cloud of samples would not be one of pixels).
struct TraceExecution {
  int threads = 0;          // 0 = every core
  bool recordHits = false;  // fill SrpResult::hits
  /// Primary hits on flat triangles, in the uniform array and the adaptive array's 4 x 4 squares,
  /// are counted per triangle and booked once (docs/how-it-works.md): the per-pixel sum
  /// re-associated. false books every pixel's hit itself, which equals it to rounding (the
  /// reference the tally is tested against; slower).
  bool tallyFacets = true;
  /// The adaptive array's 4 x 4 squares that one straight edge of a mesh crosses stand on a sample
  /// at the mean pixel of each side, where each ends at a flat facet or misses (docs/how-it-works.md).
  /// false traces them pixel by pixel, which books the same hits and equals them to rounding
  /// (the reference they are tested against; more rays).
  bool edgeSides = true;
  /// Called from the calling thread with the primary rays done and in all; may be empty.
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
  /// When it turns true, a direction being traced is given up between blocks (TraceCancelled).
  const std::atomic<bool>* cancel = nullptr;
};

/// Thrown by SrpModel::compute when TraceExecution::cancel turned true before it finished.
struct TraceCancelled : std::runtime_error {
  TraceCancelled() : std::runtime_error("the trace was cancelled") {}
};

/// A spacecraft made ready to trace. Reentrant: any number of threads may call compute() on one
/// SrpModel at once, each getting the result a serial call gives, bit for bit. Each call poses
/// an Embree scene of its own, taken from a pool that grows to the number of calls that have run
/// at once (one scene is built per concurrent caller, then kept).
class SrpModel {
 public:
  /// `buildThreads` caps Embree's build threads (0 = every core).
  explicit SrpModel(Spacecraft craft, int buildThreads = 0);
  ~SrpModel();
  SrpModel(const SrpModel&) = delete;
  SrpModel& operator=(const SrpModel&) = delete;

  const Spacecraft& spacecraft() const { return craft_; }

  /// Force and torque for the Sun direction `sun_B`, articulations set for that same Sun. Throws
  /// std::invalid_argument for a Sun that is not a finite unit vector or settings out of range.
  SrpResult compute(const Vec3& sun_B, const TraceSettings& settings, const TraceExecution& execution = {}) const;

  /// Articulations set for `articulationSun_B`, light from `sun_B`: Ziebart's non-nominal
  /// attitude, where arrays track the nominal Sun while the body is perturbed.
  SrpResult compute(const Vec3& sun_B, const Vec3& articulationSun_B, const TraceSettings& settings,
                    const TraceExecution& execution = {}) const;

  /// Many directions (Sun, articulation Sun) at once on `threads` threads (0 = every core),
  /// results in the same order and equal to those of compute(), whatever the thread count.
  /// `progress(done, total)` is called after each direction, one call at a time.
  std::vector<SrpResult> computeAll(const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
                                    int threads = 0,
                                    const std::function<void(std::size_t done, std::size_t total)>& progress = nullptr) const;

  /// The scenes built so far (one per call that has run at the same time as others).
  std::size_t sceneCount() const;

 private:
  struct Impl;
  Spacecraft craft_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pixsrp
