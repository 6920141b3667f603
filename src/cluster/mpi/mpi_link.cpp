#include "cluster/mpi/mpi_link.h"

#include <mpi.h>

#include <cstdint>
#include <cstdlib>
#include <deque>
#include <optional>
#include <utility>
#include <vector>
#include <stdexcept>

namespace pixsrp::mpi {
namespace {

constexpr int kTag = 7;  // every message of a run: kinds are told apart by their first byte

}  // namespace

/// The run's messages on a communicator of their own; sends are non-blocking, their buffers kept
/// until MPI is done with them.
class Session::Link final : public RankLink {
 public:
  Link() {
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }
  ~Link() override {
    flush();
    MPI_Comm_free(&comm_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int to, std::vector<std::byte> message) override {
    reap();
    pending_.push_back({std::move(message), MPI_REQUEST_NULL});
    Pending& p = pending_.back();
    MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, kTag, comm_, &p.request);
  }
  std::optional<std::pair<int, std::vector<std::byte>>> poll() override {
    reap();
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTag, comm_, &flag, &status);
    if (!flag) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::vector<std::byte> bytes(static_cast<std::size_t>(count));
    MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, kTag, comm_, MPI_STATUS_IGNORE);
    return std::make_pair(status.MPI_SOURCE, std::move(bytes));
  }
  std::uint64_t broadcast(std::uint64_t value) override {
    MPI_Bcast(&value, 1, MPI_UINT64_T, 0, comm_);
    return value;
  }
  std::int64_t minimum(std::int64_t value) override {
    std::int64_t out = 0;
    MPI_Allreduce(&value, &out, 1, MPI_INT64_T, MPI_MIN, comm_);
    return out;
  }
  void flush() override {
    for (Pending& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
    pending_.clear();
  }

 private:
  struct Pending {
    std::vector<std::byte> bytes;
    MPI_Request request;
  };
  /// Forgets the sends MPI has finished with, oldest first.
  void reap() {
    while (!pending_.empty()) {
      int done = 0;
      MPI_Test(&pending_.front().request, &done, MPI_STATUS_IGNORE);
      if (!done) break;
      pending_.pop_front();
    }
  }
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::deque<Pending> pending_;  // a deque: elements stay where MPI was told they are
};

std::unique_ptr<Session> Session::start(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI does not support MPI_THREAD_FUNNELED, which pixsrp's tracing threads need");
  }
  std::unique_ptr<Session> session(new Session());
  session->link_ = std::make_unique<Link>();
  return session;
}

Session::Session() = default;

Session::~Session() {
  link_.reset();
  MPI_Finalize();
}

RankLink& Session::link() { return *link_; }

void Session::abort(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

}  // namespace pixsrp::mpi
