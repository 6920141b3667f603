#pragma once
#include <array>
// The checkpoint of a sweep (`--checkpoint FILE`): the directions traced so far, saved as each one
// finishes, so that a run stopped at any moment can be resumed (`--resume`) into the same table.
//
// The file is text. A header, written whole before any direction (to a temporary name, then
// renamed), says which run it belongs to:
//   # pixsrp checkpoint 1
//   # sweep: grid step_deg=2.5
//   # model_sha256: ...          (and the trace settings, each on its line)
//   # directions: 10585
//   # directions_sha256: ...     (of the Sun and articulation-Sun vectors' bits, in order)
// then one line per traced direction, appended with a single write as it finishes:
//   INDEX FX FY FZ AX AY AZ TX TY TZ CRC
// force [N], acceleration [m/s^2] and torque [N m] as C99 hexadecimal floats (exact), and the
// CRC-32 of the line before it in hex. A model with thermal models or emitters adds its parts'
// force and torque (12 more values); a run with partials (header `partials: N`) adds, for each of
// its N parameters, the derivatives of all of those, in the same order. A run killed mid-write leaves at most one torn last line,
// which the reader recognises by its CRC and leaves out.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pixsrp/trace/srp_result.h"
#include "pixsrp/vec.h"

namespace pixsrp {

/// What a table keeps of one traced direction.
struct DirectionValues {
  Vec3 force_N = Vec3::Zero();
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 torque_Nm = Vec3::Zero();  // about the centre of mass
  // The parts besides reflection (docs/thermal.md), when the model has them.
  bool hasParts = false;
  Vec3 thermalForce_N = Vec3::Zero(), thermalTorque_Nm = Vec3::Zero();
  Vec3 emitterForce_N = Vec3::Zero(), emitterTorque_Nm = Vec3::Zero();
  /// With partials: d/dp of all of the above (hasParts as here), one per parameter
  /// (opticalParameters), no deeper.
  std::vector<DirectionValues> partials{};

  static DirectionValues of(const SrpResult& r) {
    const bool parts = r.thermal || r.emitters;
    DirectionValues v = of(r.force_N, r.accel_mps2, r.torque_Nm, r.parts, parts);
    for (const ParameterPartials& p : r.partials) v.partials.push_back(of(p.force_N, p.accel_mps2, p.torque_Nm, p.parts, parts));
    return v;
  }
  static DirectionValues of(const Vec3& force_N, const Vec3& accel_mps2, const Vec3& torque_Nm, const ForceParts& parts, bool hasParts) {
    DirectionValues v{force_N, accel_mps2, torque_Nm};
    v.hasParts = hasParts;
    v.thermalForce_N = parts.thermal.force_N, v.thermalTorque_Nm = parts.thermal.torque_Nm;
    v.emitterForce_N = parts.emitters.force_N, v.emitterTorque_Nm = parts.emitters.torque_Nm;
    return v;
  }
  /// How many of vectors() a record holds: the total's 3, and the parts' 4 more when there are parts.
  std::size_t vectorCount() const { return hasParts ? 7 : 3; }
  /// The vectors in record order: total force, acceleration, torque, then the parts' force and torque.
  std::array<const Vec3*, 7> vectors() const {
    return {&force_N, &accel_mps2, &torque_Nm, &thermalForce_N, &thermalTorque_Nm, &emitterForce_N, &emitterTorque_Nm};
  }
  std::array<Vec3*, 7> vectors() {
    return {&force_N, &accel_mps2, &torque_Nm, &thermalForce_N, &thermalTorque_Nm, &emitterForce_N, &emitterTorque_Nm};
  }
};

/// What a run is: the fields a checkpoint's header records, in order. A checkpoint resumes only
/// the run whose fields are equal, one by one.
using RunIdentity = std::vector<std::pair<std::string, std::string>>;

/// A checkpoint file's contents, as read.
struct CheckpointContents {
  RunIdentity identity;
  std::vector<std::pair<std::size_t, DirectionValues>> records;  // in file order
  std::size_t validBytes = 0;      // the header and the whole records; what follows is torn or damaged
  std::size_t discardedLines = 0;  // lines after validBytes
};

/// Parses a checkpoint's text (its records hold the partials its `partials` header line counts). Throws InputError naming `fileName` and the line for a header that
/// is not one, or for records that contradict each other. A record whose CRC fails, and all that
/// follows it, is counted in `discardedLines`, not refused: that is where a killed run stopped.
CheckpointContents parseCheckpoint(const std::string& text, const std::string& fileName);

/// An open checkpoint, written by one process (a distributed run's rank 0).
class Checkpoint {
 public:
  /// A new checkpoint for `identity` at `path`; an InputError if the file exists.
  static Checkpoint create(const std::string& path, const RunIdentity& identity);
  /// The checkpoint at `path`, resumed: it must be of `identity` (an InputError names the first
  /// field that differs) and its records must be among `directions`. A torn tail is cut off.
  static Checkpoint resume(const std::string& path, const RunIdentity& identity, std::size_t directions);

  Checkpoint(Checkpoint&& other) noexcept;
  Checkpoint& operator=(Checkpoint&&) = delete;
  ~Checkpoint();

  /// Directions already saved when it was opened, by index; nothing for those still to trace.
  const std::vector<std::optional<DirectionValues>>& saved() const { return saved_; }
  std::size_t savedCount() const { return savedCount_; }
  std::size_t discardedLines() const { return discardedLines_; }

  /// Appends one direction with a single write (it survives the process being killed at once) and
  /// syncs it to the disk at most once a second. Throws std::runtime_error if the write fails.
  void append(std::size_t index, const DirectionValues& values);
  /// Syncs everything appended to the disk.
  void sync();

  const std::string& path() const { return path_; }

 private:
  Checkpoint(std::string path, int fd);
  std::string path_;
  int fd_ = -1;
  double lastSync_s_ = 0.0;
  std::vector<std::optional<DirectionValues>> saved_;
  std::size_t savedCount_ = 0, discardedLines_ = 0;
};

}  // namespace pixsrp
