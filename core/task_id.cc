#include "core/task_id.h"

#include <algorithm>
#include <cctype>

namespace rummage {
namespace {

constexpr size_t kMaxIdLength = 128;

bool IdChar(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; }

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<TaskId> ParseTaskId(const std::string& text) {
  if (text.size() > kMaxIdLength) return std::nullopt;
  const size_t slash = text.find('/');
  const size_t v = text.rfind("-v");
  if (slash == std::string::npos || slash == 0 || v == std::string::npos || v <= slash + 1) return std::nullopt;
  const std::string digits = text.substr(v + 2);
  if (digits.empty() || digits.size() > 6 || digits[0] == '0') return std::nullopt;
  for (char c : digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  }
  for (size_t i = 0; i < v; ++i) {
    if (i != slash && !IdChar(text[i])) return std::nullopt;
  }
  return TaskId{text.substr(0, v), std::stoi(digits)};
}

std::vector<std::string> ClosestIds(const std::string& text, const std::vector<std::string>& known) {
  std::vector<std::pair<size_t, std::string>> scored;
  const std::string probe = text.substr(0, kMaxIdLength);
  for (const std::string& id : known) {
    const size_t d = EditDistance(probe, id);
    if (2 * d <= std::max(probe.size(), id.size())) scored.emplace_back(d, id);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> closest;
  for (size_t i = 0; i < scored.size() && i < 3; ++i) closest.push_back(scored[i].second);
  return closest;
}

}  // namespace rummage
