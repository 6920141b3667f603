#pragma once
// The link between the ranks of a distributed run (internal: the MPI link of the command line and
// the tests' in-process ranks implement it; traceDirections uses it).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "pixsrp/cluster/direction_run.h"

namespace pixsrp {

/// One rank's link to the others in a distributed run; pixsrp_mpi has the MPI one. The
/// coordination calls it from one thread only.
class RankLink {
 public:
  virtual ~RankLink() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Sends `message` to rank `to`; returns at once, the bytes are kept until delivered. Messages
  /// from one rank to another arrive in the order they were sent.
  virtual void send(int to, std::vector<std::byte> message) = 0;
  /// A message that has arrived, with the rank it came from; never waits.
  virtual std::optional<std::pair<int, std::vector<std::byte>>> poll() = 0;
  /// Collective: rank 0's `value`, on every rank.
  virtual std::uint64_t broadcast(std::uint64_t value) = 0;
  /// Collective: the smallest of every rank's `value`.
  virtual std::int64_t minimum(std::int64_t value) = 0;
  /// Waits until every message sent has been delivered.
  virtual void flush() = 0;
};

}  // namespace pixsrp
