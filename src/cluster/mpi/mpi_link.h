#pragma once
// pixsrp_mpi: a distributed run's ranks over MPI (Debian's OpenMPI), for the command line. Kept
// out of pixsrp::pixsrp so that the library and its users need no MPI.
#include <memory>

#include "pixsrp/cluster/direction_run.h"
#include "cluster/rank_link.h"

namespace pixsrp::mpi {

/// MPI for the life of the process: initialised (MPI_THREAD_FUNNELED: only the thread that
/// started it calls MPI) when the process was started by an MPI launcher, finalised at the end.
class Session {
 public:
  /// MPI_Init_thread. Throws std::runtime_error if MPI cannot give the thread support the run
  /// needs.
  static std::unique_ptr<Session> start(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  RankLink& link();
  /// Ends every rank of the job with `status` (after an error that leaves the others waiting).
  [[noreturn]] void abort(int status);

 private:
  Session();
  class Link;
  std::unique_ptr<Link> link_;
};

}  // namespace pixsrp::mpi
