#include "benchmark/runner/trial_outcomes.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace rummage {
namespace {

constexpr size_t kMaxReasonLength = 160;  // a reason is one line of a table; an exception's text may be long

// The reasons of one status, most common first (then alphabetically, so reports do not depend on arrival order).
std::vector<std::pair<std::string, int>> Ranked(const std::map<std::string, int>& reasons) {
  std::vector<std::pair<std::string, int>> ranked(reasons.begin(), reasons.end());
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return ranked;
}

}  // namespace

bool EndedBySearch(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kFound:
    case EpisodeStatus::kFalseDetection:
    case EpisodeStatus::kGaveUp:
    case EpisodeStatus::kBudget:
      return true;
    case EpisodeStatus::kNotRun:
    case EpisodeStatus::kStalled:
    case EpisodeStatus::kPolicyError:
    case EpisodeStatus::kPolicyFailure:
    case EpisodeStatus::kPhysicsUnstable:
      return false;
  }
  return false;
}

void TrialOutcomes::Add(const TrialRecord& record) {
  ++trials_;
  const EpisodeStatus status = record.episode.status;
  ++statuses_[status];
  for (const auto& [kind, count] : record.episode.refusals_by_kind) refusals_[kind] += count;
  if (status != EpisodeStatus::kFound) {
    std::string reason = record.episode.detail.empty() ? "no reason given" : record.episode.detail;
    if (reason.size() > kMaxReasonLength) reason = reason.substr(0, kMaxReasonLength - 3) + "...";
    ++reasons_[status][reason];
  }
}

void TrialOutcomes::Add(const TrialOutcomes& other) {
  trials_ += other.trials_;
  for (const auto& [status, n] : other.statuses_) statuses_[status] += n;
  for (const auto& [kind, n] : other.refusals_) refusals_[kind] += n;
  for (const auto& [status, reasons] : other.reasons_) {
    for (const auto& [reason, n] : reasons) reasons_[status][reason] += n;
  }
}

int TrialOutcomes::Count(EpisodeStatus status) const {
  const auto it = statuses_.find(status);
  return it == statuses_.end() ? 0 : it->second;
}

std::string TrialOutcomes::Text() const {
  std::string text;
  for (const auto& [status, name] : kEpisodeStatusNames) {
    const int n = Count(status);
    if (n == 0) continue;
    text += (text.empty() ? "" : ", ") + fmt::format("{} {}", n, name);
    const auto reasons = reasons_.find(status);
    if (reasons != reasons_.end() && !reasons->second.empty()) text += " (" + Ranked(reasons->second).front().first + ")";
  }
  return text.empty() ? "no trials" : text;
}

nlohmann::json TrialOutcomes::ToJson() const {
  nlohmann::json statuses = nlohmann::json::object(), reasons = nlohmann::json::array();
  for (const auto& [status, name] : kEpisodeStatusNames) {
    if (Count(status) > 0) statuses[name] = Count(status);
  }
  for (const auto& [status, name] : kEpisodeStatusNames) {
    const auto it = reasons_.find(status);
    if (it == reasons_.end()) continue;
    int shown = 0;
    for (const auto& [reason, n] : Ranked(it->second)) {
      if (shown++ == kReasonsShown) break;
      reasons.push_back({{"status", name}, {"reason", reason}, {"trials", n}});
    }
  }
  return {{"statuses", statuses}, {"refusals", refusals_}, {"reasons", reasons}};
}

}  // namespace rummage
