// A set of trial indices as a user writes it on the command line: "all", or indices and inclusive ranges separated
// by commas, e.g. "0-3,17".
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace rummage {

class TrialSelection {
 public:
  TrialSelection() = default;  // no trial
  // Throws InputError(source, "", ...) for bad syntax, a reversed range, or a trial beyond the suite's num_trials.
  static TrialSelection Parse(const std::string& text, size_t num_trials, const std::string& source);
  bool Contains(size_t trial) const;
  bool empty() const { return !all_ && ranges_.empty(); }

 private:
  bool all_ = false;
  std::vector<std::pair<size_t, size_t>> ranges_;  // inclusive
};

}  // namespace rummage
