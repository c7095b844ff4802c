#include "benchmark/runner/progress_bar.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace rummage {
namespace {

std::string Duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60) : fmt::format("{:02}:{:02}", s / 60, s % 60);
}

}  // namespace

ProgressBar::ProgressBar(std::string label, size_t total, size_t already_done)
    : label_(std::move(label)), total_(total), done_(already_done), start_done_(already_done),
      start_(std::chrono::steady_clock::now()), last_draw_(start_), tty_(::isatty(STDERR_FILENO) != 0) {}

void ProgressBar::Advance(size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += count;
  Draw(false);
}

void ProgressBar::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  Draw(true);
}

void ProgressBar::Draw(bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  const int decile = static_cast<int>(fraction * 10.0);
  if (!final_line) {
    if (tty_ && std::chrono::duration<double>(now - last_draw_).count() < 0.2) return;
    if (!tty_ && decile == last_decile_) return;
  }
  last_draw_ = now;
  last_decile_ = decile;
  const double rate = elapsed > 0.0 ? static_cast<double>(done_ - start_done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : -1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const std::string bar = std::string(static_cast<size_t>(filled), '#') + std::string(static_cast<size_t>(kWidth - filled), '.');
  const std::string line = fmt::format("{} [{}] {}/{} {:5.1f}%  {:.1f}/s  elapsed {}  ETA {}", label_, bar, done_,
                                       total_, 100.0 * fraction, rate, Duration(elapsed), Duration(eta));
  std::fprintf(stderr, tty_ ? "\r%s%s" : "%s%s\n", line.c_str(), final_line && tty_ ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace rummage
