#pragma once
// Between a rank's coordinating thread and its tracing threads (direction_run.cpp): the direction
// indices handed to this rank, and the results waiting to be passed on.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "pixsrp/sweep/checkpoint.h"

namespace pixsrp::detail {

/// Direction indices for the tracing threads, which wait in next() until one is there or the
/// queue is closed.
class WorkQueue {
 public:
  void push(std::size_t index) {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.push_back(index);
    ready_.notify_one();
  }
  /// No more work; `drop` also forgets what is queued (a run that stops).
  void close(bool drop) {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    if (drop) items_.clear();
    ready_.notify_all();
  }
  std::optional<std::size_t> next() {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    const std::size_t i = items_.front();
    items_.pop_front();
    ++running_;
    return i;
  }
  /// A direction from next() is finished (traced or given up).
  void finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    --running_;
  }
  /// Directions queued or being traced.
  std::size_t load() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.size() + running_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::size_t> items_;
  std::size_t running_ = 0;
  bool closed_ = false;
};

/// Results of the tracing threads for the coordinating thread, which waits on it briefly between
/// its rounds; `done()` marks the tracing threads' end.
class Outbox {
 public:
  void put(std::size_t index, const DirectionValues& values) {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.emplace_back(index, values);
    ready_.notify_one();
  }
  void done() {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
    ready_.notify_one();
  }
  /// Waits up to `timeout` for a result (or the end), then takes what there is; `finished` tells
  /// whether the tracing threads had ended before the results were taken.
  std::vector<std::pair<std::size_t, DirectionValues>> take(std::chrono::milliseconds timeout, bool& finished) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return !items_.empty() || (done_ && !doneTold_); });
    finished = doneTold_ = done_;  // once told, later calls wait their whole timeout
    return std::exchange(items_, {});
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<std::pair<std::size_t, DirectionValues>> items_;
  bool done_ = false, doneTold_ = false;
};

}  // namespace pixsrp::detail
