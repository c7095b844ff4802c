#include "benchmark/runner/trial_selection.h"

#include <cctype>

#include "core/error.h"

namespace rummage {
namespace {

// A whole non-negative decimal number, or false.
bool ParseIndex(const std::string& text, size_t* value) {
  if (text.empty() || text.size() > 18) return false;
  size_t v = 0;
  for (const char ch : text) {
    if (!std::isdigit(static_cast<unsigned char>(ch))) return false;
    v = 10 * v + static_cast<size_t>(ch - '0');
  }
  *value = v;
  return true;
}

}  // namespace

TrialSelection TrialSelection::Parse(const std::string& text, size_t num_trials, const std::string& source) {
  TrialSelection selection;
  if (text == "all") {
    selection.all_ = true;
    return selection;
  }
  const std::string last = num_trials == 0 ? "no trials" : "trials 0-" + std::to_string(num_trials - 1);
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const size_t dash = item.find('-');
    size_t first = 0, second = 0;
    const bool ok = dash == std::string::npos
                        ? ParseIndex(item, &first) && (second = first, true)
                        : ParseIndex(item.substr(0, dash), &first) && ParseIndex(item.substr(dash + 1), &second);
    if (!ok) {
      throw InputError(source, "", "'" + item + "' is not a trial index or range (write e.g. 0-3,17 or all)");
    }
    if (second < first) throw InputError(source, "", "range '" + item + "' runs backwards");
    if (second >= num_trials) {
      throw InputError(source, "", "trial " + std::to_string(second) + " is beyond the suite (" + last + ")");
    }
    selection.ranges_.emplace_back(first, second);
    start = comma + 1;
  }
  return selection;
}

bool TrialSelection::Contains(size_t trial) const {
  if (all_) return true;
  for (const auto& [first, last] : ranges_) {
    if (trial >= first && trial <= last) return true;
  }
  return false;
}

}  // namespace rummage
