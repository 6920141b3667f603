#pragma once
// Terminal progress bar with rate and ETA; silent when stderr is not a terminal or with --quiet.
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace pixsrp::app {

class ProgressBar {
 public:
  /// `unit` and `scale` label the rate: rays as Mrays/s by default, directions as dirs/s for sweeps.
  explicit ProgressBar(bool quiet, const char* unit = "Mrays/s", double scale = 1e-6)
      : enabled_(!quiet && ::isatty(STDERR_FILENO)), unit_(unit), scale_(scale) {}
  ~ProgressBar() { finish(); }

  void update(std::uint64_t done, std::uint64_t total) {
    if (!enabled_ || total == 0) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 0.5 && done < total) return;  // short runs show nothing
    const double fraction = static_cast<double>(done) / static_cast<double>(total);
    const int filled = static_cast<int>(fraction * 30.0);
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
    std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  %.2f %s  ETA %.0f s ", filled, "##############################", 30 - filled, "",
                 100.0 * fraction, rate * scale_, unit_, eta);
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  const char* unit_;
  double scale_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace pixsrp::app
