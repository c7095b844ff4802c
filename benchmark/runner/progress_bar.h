// A progress bar with rate and ETA on stderr, redrawn at most 5 times a second (one line per 10% when stderr is
// not a terminal, so CI logs stay short).
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace rummage {

class ProgressBar {
 public:
  ProgressBar(std::string label, size_t total, size_t already_done);
  void Advance(size_t count = 1);  // thread-safe
  void Finish();

 private:
  void Draw(bool final_line);

  std::string label_;
  size_t total_, done_, start_done_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool tty_;
  int last_decile_ = -1;
  std::mutex mutex_;
};

}  // namespace rummage
