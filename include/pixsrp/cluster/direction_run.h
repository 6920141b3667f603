#pragma once
// How a sweep's directions are traced: on this process's threads, or across the ranks of a
// distributed run (an MPI job), with an optional checkpoint, and stoppable by a signal.
//
// A distributed run is coordinated by rank 0. It hands out direction indices one at a time as
// ranks ask for them (each keeps a few more than it has threads, so none waits), which balances
// directions of different cost; it receives every result, appends it to the checkpoint, and
// alone returns the results. Rank 0 traces directions too. Each direction's result does not depend
// on which rank or thread traced it, so the table is the same, bit for bit, for any number of
// ranks and threads.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pixsrp/sweep/checkpoint.h"
#include "pixsrp/trace/srp_model.h"

namespace pixsrp {

/// One rank's link to the others in a distributed run (src/cluster/rank_link.h; pixsrp_mpi has the
/// MPI one). Internal: a user of the library runs on one process, with `ranks` null.
class RankLink;

struct RunControl {
  int threads = 0;             // tracing threads on this rank (0 = every core)
  std::string checkpointPath;  // empty: no checkpoint
  bool resume = false;         // continue the checkpoint at checkpointPath (a new one if there is none)
  /// Non-zero (the signal's number) asks the run to stop: directions being traced are given up,
  /// the checkpoint keeps every one finished. Set from a signal handler; read here.
  const std::atomic<int>* stopSignal = nullptr;
  RankLink* ranks = nullptr;   // null: this process alone
  /// Called on rank 0 once the checkpoint is open, with the directions it already held.
  std::function<void(std::size_t saved, std::size_t total, std::size_t discardedLines)> resumed;
  /// Called on rank 0 at the end (finished or stopped) with the directions each rank traced.
  std::function<void(const std::vector<std::size_t>& tracedByRank)> balance;

  bool isRoot() const;  // this process alone, or rank 0
};

/// Thrown on every rank when a run stopped on a signal before all its directions were traced.
class RunStopped : public std::runtime_error {
 public:
  RunStopped(int signal, std::size_t saved, std::size_t total, std::string checkpoint);
  int signal() const { return signal_; }
  std::size_t saved() const { return saved_; }  // directions in the checkpoint (rank 0)
  std::size_t total() const { return total_; }

 private:
  int signal_;
  std::size_t saved_, total_;
};

/// Thrown on the ranks other than rank 0 when rank 0 could not start the run (its error, an
/// InputError, is reported there): they end without a word of their own.
class PeerFailed : public std::runtime_error {
 public:
  PeerFailed() : std::runtime_error("another rank of the run reported an error") {}
};

/// The fields a checkpoint of this run records: `sweep` (what the caller traces, e.g.
/// "grid step_deg=2.5"), the model file's SHA-256, the settings that change a result, and the
/// directions (their count and the SHA-256 of their vectors' bits).
RunIdentity runIdentity(const std::string& sweep, const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions,
                        const TraceSettings& settings);

/// Traces `directions` (Sun, articulation Sun) under `control`: every rank of a distributed run
/// calls it with the same arguments. Returns every direction's values, in order, on rank 0, and
/// nothing on the other ranks. `progress(done, total)` is called on rank 0 from the calling
/// thread, counting directions resumed from the checkpoint. Throws RunStopped when stopped; for a
/// checkpoint that cannot be used, InputError on rank 0 and PeerFailed on the others.
std::vector<DirectionValues> traceDirections(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions,
                                             const TraceSettings& settings, const RunControl& control, const std::string& sweep,
                                             const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace pixsrp
