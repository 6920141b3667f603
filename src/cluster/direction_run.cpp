#include "pixsrp/cluster/direction_run.h"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <csignal>
#include <deque>
#include <filesystem>
#include <thread>

#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/sweep/sweep.h"
#include "pixsrp/version.h"
#include "cluster/run_messages.h"
#include "cluster/compute_each.h"
#include "cluster/work_queue.h"
#include "support/sha256.h"
#include "cluster/rank_link.h"

namespace pixsrp {

bool RunControl::isRoot() const { return ranks == nullptr || ranks->rank() == 0; }

using detail::MessageKind;
using detail::MessageReader;
using detail::Outbox;
using detail::ReportMessage;
using detail::WorkQueue;

namespace {

std::string signalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return fmt::format("signal {}", signal);
}

}  // namespace

RunStopped::RunStopped(int signal, std::size_t saved, std::size_t total, std::string checkpoint)
    : std::runtime_error(checkpoint.empty()
                             ? fmt::format("stopped by {} with {} of {} directions traced; nothing saved (no --checkpoint)",
                                           signalName(signal), saved, total)
                             : fmt::format("stopped by {}: {} of {} directions are saved in {}; run again with --resume to finish",
                                           signalName(signal), saved, total, checkpoint)),
      signal_(signal),
      saved_(saved),
      total_(total) {}

RunIdentity runIdentity(const std::string& sweep, const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions,
                        const TraceSettings& settings) {
  std::string bits;
  bits.reserve(directions.size() * 6 * sizeof(double));
  for (const auto& [sun, articulation] : directions)
    for (const Vec3* v : {&sun, &articulation}) bits.append(reinterpret_cast<const char*>(v->data()), 3 * sizeof(double));
  const TableMetadata m = metadataFor(model, settings);
  RunIdentity identity{{"pixsrp_version", kVersion},
          {"sweep", sweep},
          {"model_sha256", m.modelSha256.empty() ? "(none: a model not read from a file)" : m.modelSha256},
          {"pitch_m", fmt::format("{}", settings.pitch_m)},
          {"bounces", fmt::format("{}", settings.bounces)},
          {"diffuse_rays", fmt::format("{}", settings.diffuseRays)},
          {"thermal_rays", fmt::format("{}", settings.thermalRays)},
          {"seed", fmt::format("{}", settings.seed)},
          {"flux_Wpm2", fmt::format("{}", settings.flux_Wpm2)},
          {"array", settings.adaptive ? "adaptive" : "uniform"},
          {"directions", fmt::format("{}", directions.size())},
          {"directions_sha256", sha256OfBytes(bits)}};
  // Records with partials are longer: their count is in the header (a run without has no line).
  if (settings.partials) identity.emplace_back("partials", fmt::format("{}", opticalParameters(model.spacecraft()).size()));
  return identity;
}

namespace {

// How long the coordinating thread waits for results between its rounds of messages.
constexpr std::chrono::milliseconds kRound{1};

/// This rank's tracing threads, in a thread of their own, so that the calling thread (the one
/// that talks to the other ranks: MPI_THREAD_FUNNELED) stays free to coordinate.
class TracingTeam {
 public:
  TracingTeam(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
              int threads, bool wholeDirections, WorkQueue& queue, Outbox& outbox, std::atomic<bool>& cancel)
      : queue_(queue), cancel_(cancel) {
    TraceExecution execution;
    execution.threads = threads;
    execution.cancel = &cancel;
    thread_ = std::thread([&, settings, execution, wholeDirections] {
      try {
        detail::computeEach(
            model, directions, settings, execution, [&] { return queue.next(); },
            [&](std::size_t i, const SrpResult* r) {
              if (r) outbox.put(i, DirectionValues::of(*r));
              queue.finished();
            },
            wholeDirections, [&] { queue.close(true); });  // threads waiting for work end too
      } catch (...) {
        failure_ = std::current_exception();
      }
      outbox.done();
    });
  }
  /// Waits for the threads; rethrows what stopped them, if anything did.
  void join() {
    if (thread_.joinable()) thread_.join();
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  }
  ~TracingTeam() {
    if (!thread_.joinable()) return;
    cancel_ = true;  // the coordinator failed: give up what is being traced
    queue_.close(true);
    thread_.join();
  }

 private:
  WorkQueue& queue_;
  std::atomic<bool>& cancel_;
  std::exception_ptr failure_;
  std::thread thread_;
};

/// What each rank traces with: the queue of directions handed to it, the results waiting to be
/// passed on, the flag that gives up what is being traced, and the tracing threads.
struct RankWork {
  RankWork(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings, int threads,
           bool wholeDirections)
      : team(model, directions, settings, threads, wholeDirections, queue, outbox, cancel) {}
  WorkQueue queue;
  Outbox outbox;
  std::atomic<bool> cancel = false;
  TracingTeam team;  // last: it starts tracing at once
};

int threadsOf(const RunControl& control) { return control.threads > 0 ? control.threads : omp_get_max_threads(); }

int signalOf(const RunControl& control) { return control.stopSignal ? control.stopSignal->load() : 0; }

/// Each thread traces whole directions when there are enough of them to go round every thread
/// of every rank several times; otherwise each direction in turn has all the threads.
bool tracesWholeDirections(std::size_t todo, int threads, int ranks) {
  return threads > 1 && todo >= 4 * static_cast<std::size_t>(threads) * static_cast<std::size_t>(ranks);
}

/// Directions kept queued on a rank: enough to keep every tracing thread busy while more are
/// asked for.
std::size_t queueDepth(bool wholeDirections, int threads, bool remote) {
  return (wholeDirections ? static_cast<std::size_t>(threads) : 1) + (remote ? 2 : 1);
}

/// Rank 0 (or the only process): opens the checkpoint, hands out the directions, gathers the
/// results.
std::vector<DirectionValues> coordinate(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions,
                                        const TraceSettings& settings, const RunControl& control, const std::string& sweep,
                                        const std::function<void(std::size_t, std::size_t)>& progress) {
  RankLink* link = control.ranks;
  const std::size_t total = directions.size();
  std::vector<std::optional<DirectionValues>> values(total);
  std::optional<Checkpoint> checkpoint;
  std::exception_ptr openFailure;
  try {
    if (!control.checkpointPath.empty()) {
      const RunIdentity identity = runIdentity(sweep, model, directions, settings);
      if (control.resume && std::filesystem::exists(control.checkpointPath)) {
        checkpoint.emplace(Checkpoint::resume(control.checkpointPath, identity, total));
        values = checkpoint->saved();
        if (control.resumed) control.resumed(checkpoint->savedCount(), total, checkpoint->discardedLines());
      } else {
        checkpoint.emplace(Checkpoint::create(control.checkpointPath, identity));
      }
    }
  } catch (...) {
    openFailure = std::current_exception();
  }
  if (link && link->minimum(openFailure ? 0 : 1) == 0) std::rethrow_exception(openFailure);
  if (openFailure) std::rethrow_exception(openFailure);

  std::deque<std::size_t> todo;
  for (std::size_t i = 0; i < total; ++i)
    if (!values[i]) todo.push_back(i);
  const int ranks = link ? link->size() : 1;
  if (link) link->broadcast(todo.size());
  std::size_t done = total - todo.size();
  if (progress && done > 0) progress(done, total);

  const int threads = threadsOf(control);
  const bool whole = tracesWholeDirections(todo.size(), threads, ranks);
  const std::size_t depth = queueDepth(whole, threads, false);
  RankWork here(model, directions, settings, threads, whole);
  WorkQueue& queue = here.queue;
  Outbox& outbox = here.outbox;
  std::atomic<bool>& cancel = here.cancel;
  TracingTeam& team = here.team;

  std::vector<std::uint64_t> wants(static_cast<std::size_t>(ranks));
  std::vector<std::size_t> tracedBy(static_cast<std::size_t>(ranks));
  int lastReports = 0, stopping = 0;
  std::size_t outstanding = 0;  // handed out, not yet back
  bool ended = false;
  const auto record = [&](std::size_t i, const DirectionValues& v) {
    --outstanding;
    if (values[i]) return;
    values[i] = v;
    if (checkpoint) checkpoint->append(i, v);
    ++done;
    if (progress) progress(done, total);
  };
  for (;;) {
    bool teamDone = false;
    for (const auto& [i, v] : outbox.take(kRound, teamDone)) record(i, v), ++tracedBy[0];
    while (link) {
      const auto message = link->poll();
      if (!message) break;
      MessageReader reader(message->second);
      if (reader.kind() != MessageKind::Report) throw std::logic_error("rank 0 received a message only rank 0 sends");
      const ReportMessage report = detail::decodeReport(reader);
      for (const auto& [i, v] : report.results) record(i, v);
      tracedBy[static_cast<std::size_t>(message->first)] += report.results.size();
      if (report.stopping && !stopping && !ended) stopping = report.stopping;  // after the end: too late to matter
      if (report.last) ++lastReports;
      else wants[static_cast<std::size_t>(message->first)] += report.want;
    }
    if (!stopping && !ended) stopping = signalOf(control);
    if (stopping && !ended) {  // a signal here or on another rank stops every rank
      cancel = true;
      queue.close(true);
      for (int w = 1; w < ranks; ++w) link->send(w, detail::encodeEnd(stopping));
      ended = true;
    }
    if (!ended) {
      while (!todo.empty() && queue.load() < depth) {
        queue.push(todo.front());
        todo.pop_front();
        ++outstanding;
      }
      for (int w = 1; w < ranks && !todo.empty(); ++w) {
        std::vector<std::size_t> given;
        for (auto& want = wants[static_cast<std::size_t>(w)]; want > 0 && !todo.empty(); --want) {
          given.push_back(todo.front());
          todo.pop_front();
          ++outstanding;
        }
        if (!given.empty()) link->send(w, detail::encodeAssign(given));
      }
      if (todo.empty() && outstanding == 0) {
        queue.close(false);
        for (int w = 1; w < ranks; ++w) link->send(w, detail::encodeEnd(0));
        ended = true;
      }
    }
    if (teamDone && !ended) {  // the tracing threads failed
      team.join();
      throw std::logic_error("the tracing threads ended before the run");
    }
    if (ended && teamDone && lastReports == ranks - 1) break;
  }
  team.join();
  if (checkpoint) checkpoint->sync();
  if (link) link->flush();
  if (control.balance) control.balance(tracedBy);
  if (stopping) throw RunStopped(stopping, done, total, control.checkpointPath);
  std::vector<DirectionValues> out;
  out.reserve(total);
  for (const auto& v : values) out.push_back(*v);
  return out;
}

/// The other ranks: trace what rank 0 hands out and send it back.
void work(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
          const RunControl& control) {
  RankLink& link = *control.ranks;
  if (link.minimum(1) == 0) throw PeerFailed();
  const std::size_t todo = link.broadcast(0);
  const int threads = threadsOf(control);
  const bool whole = tracesWholeDirections(todo, threads, link.size());
  const std::size_t depth = queueDepth(whole, threads, true);
  RankWork here(model, directions, settings, threads, whole);
  WorkQueue& queue = here.queue;
  Outbox& outbox = here.outbox;
  std::atomic<bool>& cancel = here.cancel;
  TracingTeam& team = here.team;

  std::size_t asked = 0;
  bool ended = false, stopSent = false;
  int stopping = 0;
  for (;;) {
    bool teamDone = false;
    ReportMessage report;
    report.results = outbox.take(kRound, teamDone);
    if (const int signal = signalOf(control); signal && !stopSent && !ended) {
      cancel = true;
      queue.close(true);
      report.stopping = signal;
      stopSent = true;
    }
    while (const auto message = link.poll()) {
      MessageReader reader(message->second);
      const MessageKind kind = reader.kind();
      if (kind == MessageKind::Assign) {
        const auto given = detail::decodeAssign(reader);
        asked -= std::min(asked, given.size());
        if (!ended && !stopSent)
          for (const std::size_t i : given) queue.push(i);
      } else if (kind == MessageKind::End) {
        ended = true;
        stopping = reader.get<std::int32_t>();
        if (stopping) cancel = true;
        queue.close(stopping != 0);
      } else {
        throw std::logic_error("a rank received a message only rank 0 receives");
      }
    }
    if (teamDone && !ended && !stopSent) {  // the tracing threads failed
      team.join();
      throw std::logic_error("the tracing threads ended before the run");
    }
    if (ended && teamDone) {
      report.last = true;
      link.send(0, detail::encodeReport(report));
      break;
    }
    if (const std::size_t load = queue.load() + asked; !ended && !stopSent && load < depth) {
      report.want = depth - load;
      asked += report.want;
    }
    if (!report.results.empty() || report.want > 0 || report.stopping) link.send(0, detail::encodeReport(report));
  }
  team.join();
  link.flush();
  if (stopping) throw RunStopped(stopping, 0, directions.size(), control.checkpointPath);
}

}  // namespace

std::vector<DirectionValues> traceDirections(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions,
                                             const TraceSettings& settings, const RunControl& control, const std::string& sweep,
                                             const std::function<void(std::size_t, std::size_t)>& progress) {
  if (control.isRoot()) return coordinate(model, directions, settings, control, sweep, progress);
  work(model, directions, settings, control);
  return {};
}

}  // namespace pixsrp
