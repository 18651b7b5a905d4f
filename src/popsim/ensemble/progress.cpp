#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "popsim/ensemble/progress.hpp"

namespace popsim {
namespace {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

int terminal_width(std::FILE* out) {
  winsize size{};
  if (ioctl(fileno(out), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

}  // namespace

std::string progress_line(const std::string& label, long done, long total, double elapsed_s,
                          int width) {
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : NAN;
  const std::string tail = fmt::format("  {}/{} replicates  {:.1f}/s  ETA {}", done, total, rate,
                                       done >= total ? "0:00" : clock_text(eta));
  const int bar = std::clamp(width - 1 - static_cast<int>(label.size() + tail.size()) - 3, 0, 40);
  if (bar < 5)  // too narrow for a bar: the numbers, cut to the width
    return (label + tail).substr(0, static_cast<std::size_t>(std::max(0, width - 1)));
  const double fraction = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const int filled = static_cast<int>(std::floor(fraction * bar));
  std::string body(static_cast<std::size_t>(bar), ' ');
  std::fill_n(body.begin(), filled, '=');
  if (filled < bar && filled > 0) body[static_cast<std::size_t>(filled - 1)] = '>';
  return label + " [" + body + "]" + tail;
}

Progress::Progress(std::string label, long total, std::FILE* out, int width)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      width_(width > 0 ? width : terminal_width(out)),
      start_(std::chrono::steady_clock::now()),
      ticker_([this] { tick(); }) {}

Progress::~Progress() {
  finish();
}

std::unique_ptr<Progress> Progress::on_terminal(bool quiet, std::string label, long total) {
  if (quiet || !isatty(fileno(stderr))) return nullptr;
  return std::make_unique<Progress>(std::move(label), total, stderr);
}

void Progress::draw() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // \r returns to the line start, \x1b[K clears what a longer previous line left behind.
  fmt::print(out_, "\r{}\x1b[K", progress_line(label_, done(), total_, elapsed, width_));
  std::fflush(out_);
}

void Progress::tick() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    draw();
    wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; });
  }
}

void Progress::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    stopping_ = true;
  }
  wake_.notify_all();
  ticker_.join();
  draw();
  fmt::print(out_, "\n");
  std::fflush(out_);
}

}  // namespace popsim
