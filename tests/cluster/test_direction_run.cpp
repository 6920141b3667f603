// traceDirections: the same values, bit for bit, for one process and for any number of
// ranks; a run stopped by a signal on any rank keeps every finished direction in its checkpoint,
// and resuming it, with any number of ranks, gives the same values again. The ranks here are
// threads of one process joined by an in-memory RankLink, so that the protocol is tested in
// every build (the MPI link itself is tested by tests/cli_mpi.sh under mpirun).
#include <gtest/gtest.h>

#include <unistd.h>

#include <barrier>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "pixsrp/cluster/direction_run.h"
#include "pixsrp/error.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/sweep/sweep.h"
#include "cluster/rank_link.h"

namespace pixsrp::test {
namespace {

namespace fs = std::filesystem;

/// Ranks that are threads of this process: mailboxes for messages, a barrier for collectives.
class ThreadRanks {
 public:
  explicit ThreadRanks(int n) : boxes_(static_cast<std::size_t>(n)), slots_(static_cast<std::size_t>(n)), barrier_(n) {
    for (int r = 0; r < n; ++r) links_.push_back(std::make_unique<Link>(*this, r));
  }
  RankLink& link(int rank) { return *links_[static_cast<std::size_t>(rank)]; }
  int size() const { return static_cast<int>(boxes_.size()); }

 private:
  struct Box {
    std::mutex mutex;
    std::deque<std::pair<int, std::vector<std::byte>>> messages;
  };
  class Link final : public RankLink {
   public:
    Link(ThreadRanks& all, int rank) : all_(all), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return all_.size(); }
    void send(int to, std::vector<std::byte> message) override {
      Box& box = all_.boxes_[static_cast<std::size_t>(to)];
      std::lock_guard<std::mutex> lock(box.mutex);
      box.messages.emplace_back(rank_, std::move(message));
    }
    std::optional<std::pair<int, std::vector<std::byte>>> poll() override {
      Box& box = all_.boxes_[static_cast<std::size_t>(rank_)];
      std::lock_guard<std::mutex> lock(box.mutex);
      if (box.messages.empty()) return std::nullopt;
      auto m = std::move(box.messages.front());
      box.messages.pop_front();
      return m;
    }
    std::uint64_t broadcast(std::uint64_t value) override {
      if (rank_ == 0) all_.slots_[0] = static_cast<std::int64_t>(value);
      all_.barrier_.arrive_and_wait();
      const auto out = static_cast<std::uint64_t>(all_.slots_[0]);
      all_.barrier_.arrive_and_wait();
      return out;
    }
    std::int64_t minimum(std::int64_t value) override {
      all_.slots_[static_cast<std::size_t>(rank_)] = value;
      all_.barrier_.arrive_and_wait();
      std::int64_t out = value;
      for (const std::int64_t v : all_.slots_) out = std::min(out, v);
      all_.barrier_.arrive_and_wait();
      return out;
    }
    void flush() override {}

   private:
    ThreadRanks& all_;
    int rank_;
  };
  std::deque<Box> boxes_;
  std::vector<std::int64_t> slots_;
  std::barrier<> barrier_;
  std::vector<std::unique_ptr<Link>> links_;
};

struct DirectionRun : ::testing::Test {
  Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml");
  std::vector<std::pair<Vec3, Vec3>> directions;
  TraceSettings settings;
  std::string checkpoint = (fs::temp_directory_path() / ("pixsrp_run_" + std::to_string(::getpid()) + "_" +
                                                         ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".ckpt"))
                               .string();
  DirectionRun() {
    for (const SweepDirection& d : latLonGrid(20.0))
      if (std::abs(d.lat_deg) < 90.0) directions.emplace_back(d.sun_B, d.articulationSun_B);
    settings.pitch_m = 0.04;
    settings.partials = true;  // they travel with the values: across ranks, into the checkpoint, back on resume
  }
  ~DirectionRun() override { fs::remove(checkpoint); }

  /// Every rank's outcome of one distributed run.
  struct Outcome {
    std::vector<DirectionValues> values;             // rank 0's
    std::vector<std::exception_ptr> failures;        // by rank
    std::size_t resumedSaved = 0;
  };

  /// traceDirections on `n` ranks (threads); `adjust(rank, c)` adjusts each rank's control, and
  /// `progress` is rank 0's.
  Outcome runOn(int n, const std::function<void(int, RunControl&)>& adjust = {},
                const std::function<void(std::size_t, std::size_t)>& progress = {}) {
    ThreadRanks ranks(n);
    std::vector<std::unique_ptr<SrpModel>> models;
    for (int r = 0; r < n; ++r) models.push_back(std::make_unique<SrpModel>(Spacecraft(craft), 1));
    Outcome out;
    out.failures.resize(static_cast<std::size_t>(n));
    std::vector<std::thread> threads;
    for (int r = 0; r < n; ++r)
      threads.emplace_back([&, r] {
        RunControl c;
        c.threads = 1;
        c.ranks = n > 1 ? &ranks.link(r) : nullptr;
        c.resumed = [&](std::size_t saved, std::size_t, std::size_t) { out.resumedSaved = saved; };
        if (adjust) adjust(r, c);
        try {
          auto v = traceDirections(*models[static_cast<std::size_t>(r)], directions, settings, c, "test", progress);
          if (r == 0) out.values = std::move(v);
        } catch (...) {
          out.failures[static_cast<std::size_t>(r)] = std::current_exception();
        }
      });
    for (auto& t : threads) t.join();
    return out;
  }

  std::vector<SrpResult> reference() const {
    const SrpModel model(Spacecraft(craft), 2);
    // Each direction by both threads, or whole directions per thread: the same bits.
    return model.computeAll(directions, settings, 2);
  }
};

void expectSameBits(const std::vector<DirectionValues>& got, const std::vector<SrpResult>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(std::memcmp(got[i].force_N.data(), want[i].force_N.data(), 3 * sizeof(double)), 0) << "direction " << i;
    EXPECT_EQ(std::memcmp(got[i].accel_mps2.data(), want[i].accel_mps2.data(), 3 * sizeof(double)), 0) << "direction " << i;
    EXPECT_EQ(std::memcmp(got[i].torque_Nm.data(), want[i].torque_Nm.data(), 3 * sizeof(double)), 0) << "direction " << i;
    ASSERT_EQ(got[i].partials.size(), want[i].partials.size());
    ASSERT_FALSE(got[i].partials.empty());
    for (std::size_t k = 0; k < got[i].partials.size(); ++k) {
      EXPECT_EQ(std::memcmp(got[i].partials[k].force_N.data(), want[i].partials[k].force_N.data(), 3 * sizeof(double)), 0) << i << " " << k;
      EXPECT_EQ(std::memcmp(got[i].partials[k].torque_Nm.data(), want[i].partials[k].torque_Nm.data(), 3 * sizeof(double)), 0) << i << " " << k;
      EXPECT_EQ(std::memcmp(got[i].partials[k].thermalForce_N.data(), want[i].partials[k].parts.thermal.force_N.data(), 3 * sizeof(double)), 0);
    }
  }
}

void rethrowAny(const std::vector<std::exception_ptr>& failures) {
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
}

TEST_F(DirectionRun, AnyNumberOfRanksGivesTheSameBits) {
  const auto want = reference();
  for (const int n : {1, 2, 3, 4}) {
    SCOPED_TRACE(n);
    Outcome o = runOn(n);
    rethrowAny(o.failures);
    expectSameBits(o.values, want);
  }
}

TEST_F(DirectionRun, AStopOnAnyRankKeepsWhatIsDoneAndResumingGivesTheSameBits) {
  const auto want = reference();
  for (const auto& [ranks_, stoppedRank_, resumeRanks_] : {std::tuple{1, 0, 1}, std::tuple{3, 0, 2}, std::tuple{3, 2, 1}}) {
    const int ranks = ranks_, stoppedRank = stoppedRank_, resumeRanks = resumeRanks_;  // lambdas capture these
    SCOPED_TRACE(::testing::Message() << ranks << " ranks, rank " << stoppedRank << " signalled, resumed on " << resumeRanks);
    fs::remove(checkpoint);
    std::vector<std::atomic<int>> stop(static_cast<std::size_t>(ranks));
    // Ranks are threads here, so rank 0's progress can signal any rank, ten directions in.
    const Outcome stopped = runOn(
        ranks,
        [&](int r, RunControl& c) {
          c.stopSignal = &stop[static_cast<std::size_t>(r)];
          c.checkpointPath = checkpoint;
        },
        [&](std::size_t done, std::size_t) {
          if (done == 10) stop[static_cast<std::size_t>(stoppedRank)] = SIGTERM;
        });
    std::size_t saved = 0;
    for (int r = 0; r < ranks; ++r) {
      ASSERT_TRUE(stopped.failures[static_cast<std::size_t>(r)]) << "rank " << r << " did not stop";
      try {
        std::rethrow_exception(stopped.failures[static_cast<std::size_t>(r)]);
      } catch (const RunStopped& e) {
        EXPECT_EQ(e.signal(), SIGTERM);
        if (r == 0) saved = e.saved();
      }
    }
    EXPECT_GE(saved, 10u);
    EXPECT_LT(saved, directions.size());
    const Outcome resumed = runOn(resumeRanks, [&](int, RunControl& c) {
      c.checkpointPath = checkpoint;
      c.resume = true;
    });
    rethrowAny(resumed.failures);
    EXPECT_EQ(resumed.resumedSaved, saved);
    expectSameBits(resumed.values, want);
  }
}

TEST_F(DirectionRun, TracingThatFailsEndsEveryRankWithoutWaiting) {
  directions[5].first *= 2.0;  // not a unit vector: every rank's tracing threads refuse it
  const Outcome o = runOn(3);
  for (const auto& failure : o.failures) EXPECT_THROW(std::rethrow_exception(failure), std::invalid_argument);
}

TEST_F(DirectionRun, ACheckpointRank0CannotUseEndsEveryRank) {
  { std::ofstream(checkpoint) << "not a checkpoint\n"; }
  const Outcome o = runOn(3, [&](int, RunControl& c) {
    c.checkpointPath = checkpoint;
    c.resume = true;
  });
  EXPECT_THROW(std::rethrow_exception(o.failures[0]), InputError);
  EXPECT_THROW(std::rethrow_exception(o.failures[1]), PeerFailed);
  EXPECT_THROW(std::rethrow_exception(o.failures[2]), PeerFailed);
}

}  // namespace
}  // namespace pixsrp::test
