#include "cluster.h"

#include <fmt/format.h>

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <cstdlib>
#include <iostream>

#include "pixsrp/error.h"
#ifdef PIXSRP_WITH_MPI
#include "cluster/mpi/mpi_link.h"
#endif

namespace pixsrp::app {
namespace {

std::atomic<int> gStopSignal = 0;
static_assert(std::atomic<int>::is_always_lock_free, "the stop flag is set from a signal handler");

extern "C" void onStopSignal(int signal) { gStopSignal.store(signal); }

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  // The first signal asks for a clean stop; a second one (the handler is reset) ends at once,
  // which the checkpoint survives as well.
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int envInt(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : -1;
}

/// How much of the run the checkpoint at `path` already held, and any torn end it left out.
std::function<void(std::size_t, std::size_t, std::size_t)> resumeReporter(bool quiet, const std::string& path) {
  return [quiet, path](std::size_t saved, std::size_t total, std::size_t discarded) {
    if (quiet) return;
    std::cerr << fmt::format("pixsrp: resuming {}: {} of {} directions already traced{}\n", path, saved, total,
                             discarded ? fmt::format(" ({} torn line{} at its end left out)", discarded, discarded > 1 ? "s" : "") : "");
  };
}

/// The directions each rank traced (nothing when alone).
std::function<void(const std::vector<std::size_t>&)> balanceReporter(bool quiet) {
  return [quiet](const std::vector<std::size_t>& tracedByRank) {
    if (quiet || tracedByRank.size() < 2) return;
    std::string counts;
    for (std::size_t r = 0; r < tracedByRank.size(); ++r) counts += fmt::format("{}rank {}: {}", r ? ", " : "", r, tracedByRank[r]);
    std::cerr << fmt::format("pixsrp: directions traced by {}\n", counts);
  };
}

/// An InputError naming `path` unless its directory exists and may be written.
void requireWritableOutput(const std::string& path, const char* option) {
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent))
    throw InputError(option, 0, fmt::format("cannot write '{}': the directory '{}' does not exist", path, parent.string()));
  if (::access(parent.c_str(), W_OK) != 0) throw InputError(option, 0, fmt::format("cannot write '{}': the directory is not writable", path));
}

}  // namespace

void RunOptions::addTo(CLI::App& cmd) {
  cmd.add_option("--checkpoint", checkpoint, "Save each traced direction to this file as it finishes (crash-safe)");
  cmd.add_flag("--resume", resume, "Continue the run saved in --checkpoint (a new one if the file is not there)");
}

void removeFinishedCheckpoint(const std::string& path) {
  if (path.empty()) return;
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

std::optional<std::pair<int, int>> launcherRankAndSize() {
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, std::pair{"PMIX_RANK", "SLURM_NTASKS"},
                                   std::pair{"PMI_RANK", "PMI_SIZE"}})
    if (envInt(rank) >= 0) return std::make_pair(envInt(rank), envInt(size));
  return std::nullopt;
}

#ifdef PIXSRP_WITH_MPI
struct Cluster::Mpi {
  std::unique_ptr<mpi::Session> session;
};

Cluster::Cluster(int& argc, char**& argv) {
  if (!launcherRankAndSize()) return;
  mpi_ = std::make_unique<Mpi>();
  mpi_->session = mpi::Session::start(argc, argv);
  rank_ = mpi_->session->link().rank();
  size_ = mpi_->session->link().size();
}

RankLink* Cluster::link() { return mpi_ && size_ > 1 ? &mpi_->session->link() : nullptr; }

void Cluster::abortOthers(int status) {
  if (mpi_ && size_ > 1) mpi_->session->abort(status);
}
#else
struct Cluster::Mpi {};

Cluster::Cluster(int&, char**&) {
  const auto launched = launcherRankAndSize();
  if (!launched || launched->second == 1) return;
  rank_ = launched->first;
  throw InputError("pixsrp", 0,
                   "started as one of several MPI ranks, but this pixsrp was built without MPI (PIXSRP_WITH_MPI): "
                   "install libopenmpi-dev and build again");
}

RankLink* Cluster::link() { return nullptr; }

void Cluster::abortOthers(int) {}
#endif

Cluster::~Cluster() = default;

RunControl Cluster::control(const RunOptions& options, const std::string& output, bool quiet) {
  if (options.resume && options.checkpoint.empty()) throw InputError("--resume", 0, "--resume needs --checkpoint FILE");
  if (isRoot()) {
    requireWritableOutput(output, "-o");
    if (!options.checkpoint.empty()) requireWritableOutput(options.checkpoint, "--checkpoint");
  }
  installStopHandlers();
  RunControl c;
  c.checkpointPath = options.checkpoint;
  c.resume = options.resume;
  c.stopSignal = &gStopSignal;
  c.ranks = link();
  c.resumed = resumeReporter(quiet, options.checkpoint);
  c.balance = balanceReporter(quiet);
  return c;
}

}  // namespace pixsrp::app
