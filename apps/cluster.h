#pragma once
// Where a sweep command runs (see docs/commands.md, README "Running on a cluster"): alone, or as one rank of an
// MPI job started by mpirun or srun; with a checkpoint; stopped cleanly by SIGINT and SIGTERM.
#include <CLI/CLI.hpp>

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "pixsrp/cluster/direction_run.h"
#include "cluster/rank_link.h"

namespace pixsrp::app {

/// The options of a sweep about how it runs rather than what it computes.
struct RunOptions {
  std::string checkpoint;
  bool resume = false;
  void addTo(CLI::App& cmd);
};

/// Removes the checkpoint of a run whose table is written (nothing for an empty path).
void removeFinishedCheckpoint(const std::string& path);

/// The rank and size an MPI launcher gave this process, from its environment (OpenMPI's
/// OMPI_COMM_WORLD_*, PMIx's and Slurm's PMIX_RANK / SLURM_NTASKS, MPICH's PMI_*); nothing when
/// it was not started by one. The size is -1 when the environment does not tell it.
std::optional<std::pair<int, int>> launcherRankAndSize();

class Cluster {
 public:
  /// Joins the MPI job when started by a launcher (and built with MPI); a build without MPI
  /// started as several ranks refuses with an InputError (seen on every rank, printed by rank 0).
  Cluster(int& argc, char**& argv);
  ~Cluster();

  bool isRoot() const { return rank_ == 0; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Runs `prepare` (reading the model and the options) on every rank and then agrees on the
  /// outcome: if any rank failed, the lowest such rank rethrows its error (it alone reports it)
  /// and the others throw PeerFailed, so that bad input is reported once and every rank ends.
  template <class F>
  auto agree(F&& prepare) -> std::invoke_result_t<F> {
    std::optional<std::invoke_result_t<F>> value;
    std::exception_ptr failure;
    try {
      value.emplace(prepare());
    } catch (...) {
      failure = std::current_exception();
    }
    if (RankLink* l = link()) {
      const std::int64_t first = l->minimum(failure ? rank_ : std::numeric_limits<std::int64_t>::max());
      if (first == rank_) std::rethrow_exception(failure);
      if (first != std::numeric_limits<std::int64_t>::max()) throw PeerFailed();
    } else if (failure) {
      std::rethrow_exception(failure);
    }
    return std::move(*value);
  }

  /// What traceDirections needs for a sweep that writes `output`: the checkpoint options, the
  /// stop flag, the link to the others, and (unless `quiet`) reports on stderr of what a resumed
  /// checkpoint held and of the directions each rank traced. On rank 0 it first checks that the
  /// output's and the checkpoint's directories can be written: an InputError now, not after a
  /// long sweep. Installs the SIGINT and SIGTERM handlers that set the flag.
  RunControl control(const RunOptions& options, const std::string& output, bool quiet);

  /// After an internal error on this rank: the others would wait for it forever, so the whole job
  /// ends (MPI_Abort). Returns when this process is the only one.
  void abortOthers(int status);

 private:
  RankLink* link();
  struct Mpi;
  std::unique_ptr<Mpi> mpi_;
  int rank_ = 0, size_ = 1;
};

}  // namespace pixsrp::app
