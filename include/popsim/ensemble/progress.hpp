// A progress bar on stderr for long ensembles: replicates done, rate, ETA. Shown only on an
// interactive terminal and never with --quiet; everything else sees no progress output at all.
// Thread-safe: workers call advance(), a ticker thread redraws a few times a second.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace popsim {

// The bar's text for `done` of `total` after `elapsed_s` seconds, at most `width` columns:
// "label [=====>     ]  12/64 replicates  3.4/s  ETA 0:15". Pure, for tests.
std::string progress_line(const std::string& label, long done, long total, double elapsed_s,
                          int width);

class Progress {
 public:
  // Draws on `out` (a terminal) for `total` steps; `width` 0 asks the terminal.
  Progress(std::string label, long total, std::FILE* out, int width = 0);
  ~Progress();  // finish()es
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // A bar on stderr, or nullptr when `quiet` or stderr is not a terminal.
  static std::unique_ptr<Progress> on_terminal(bool quiet, std::string label, long total);

  void advance(long steps = 1) { done_.fetch_add(steps, std::memory_order_relaxed); }
  long done() const { return done_.load(std::memory_order_relaxed); }
  // Draws the final state, ends the line and stops the ticker. Idempotent.
  void finish();

 private:
  void draw();
  void tick();

  std::string label_;
  long total_;
  std::FILE* out_;
  int width_;
  std::atomic<long> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool finished_ = false;
  std::thread ticker_;
};

}  // namespace popsim
