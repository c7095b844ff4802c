#include "planners/episode.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <set>

namespace rummage {
namespace {

// Why a decision's probabilities cannot be recorded ("" when they can): one per container, each in [0, 1].
std::string BadBelief(const Decision& decision, int containers) {
  for (const auto& [name, p] : {std::pair{"p_target", &decision.p_target}, {"p_the_one", &decision.p_the_one}}) {
    if (p->empty()) continue;
    if (p->size() != static_cast<size_t>(containers)) {
      return fmt::format("has {} values in {} for {} containers", p->size(), name, containers);
    }
    for (size_t c = 0; c < p->size(); ++c) {
      if (!((*p)[c] >= 0.0 && (*p)[c] <= 1.0)) return fmt::format("has {}[{}] = {}, not a probability", name, c, (*p)[c]);
    }
  }
  return "";
}

const EpisodeOptions& Checked(const EpisodeOptions& options) {
  ThrowIfProblem(options.Problem(), "episode options");
  return options;
}

}  // namespace

const char* EpisodeStatusName(EpisodeStatus status) { return NameIn(kEpisodeStatusNames, status); }

bool ParseEpisodeStatus(const std::string& name, EpisodeStatus* status) {
  return ParseIn(kEpisodeStatusNames, name, status);
}

std::optional<OptionProblem> EpisodeOptions::Problem() const {
  if (max_removals < 1) return OptionProblem{"max_removals", "max_removals must be at least 1"};
  if (!(planning_budget_s > 0.0)) return OptionProblem{"planning_budget_s", "planning_budget_s must be positive"};
  return std::nullopt;
}

Episode::Episode(World& world, SearchBelief& belief, const SearchTask& task, Rng& rng, const EpisodeOptions& options,
                 bool give_truth, EpisodeObserver* observer)
    : world_(world),
      belief_(belief),
      task_(task),
      options_(Checked(options)),
      watch_(observer != nullptr ? *observer : silent_),
      context_(world, belief, task.target_type(), rng, give_truth ? options.ground_truth : nullptr),
      missed_(static_cast<size_t>(world.num_containers()), 0) {
  context_.planning_budget_s = options_.planning_budget_s;
  world_.SetFrameListener(&watch_);
  try {
    watch_.OnEpisodeStart(context_);
    for (int c = 0; c < world_.num_containers(); ++c) Look(c);
    CheckEnd();
  } catch (...) {
    world_.SetFrameListener(nullptr);  // no destructor runs for a constructor that throws
    throw;
  }
}

Episode::~Episode() { world_.SetFrameListener(nullptr); }

void Episode::TakeIn(const Action& action, const StepResult& step, int container) {
  for (const auto& [kind, n] : step.info.physics_warnings) result_.physics_warnings[kind] += n;
  unstable_ |= step.info.physics_unstable;
  result_.arm_planning_s += step.info.arm_planning_s;
  if (!step.ok) {
    watch_.OnStep(action, step);
    return;
  }
  result_.cost += step.cost;
  result_.max_disturbance_m = std::max(result_.max_disturbance_m, step.info.disturbance_m);
  result_.sim_time = step.info.sim_time;
  result_.motion_s += step.info.motion_s;
  missed_[static_cast<size_t>(container)] = step.info.missed_detections;
  if (action.kind == Action::Kind::kRemove) belief_.MarkRemoved(action.object);
  belief_.Apply(step.observation);
  if (task_.Reports(step.observation)) {
    reported_ = true;
    real_ |= task_.ReportsRealTarget(step.observation);
  }
  watch_.OnStep(action, step);  // once the belief has taken the step in, so observers can show what it revealed
}

void Episode::Look(int container) {
  const Action action = Action::Look(container);
  last_step_ = world_.Step(action);
  ++result_.looks;
  TakeIn(action, last_step_, container);
}

void Episode::End(EpisodeStatus status, std::string detail) {
  result_.status = status;
  result_.detail = std::move(detail);
  for (const EpisodeResult::Removal& r : result_.removals) arm_refused_.erase(r.object);
  result_.arm_refused_objects = static_cast<int>(arm_refused_.size());
  done_ = true;
  watch_.OnEpisodeEnd(result_);
}

// The ways an episode ends by what its steps did, in the order they win: a diverged simulation, the target
// reported, the removal budget spent.
void Episode::CheckEnd() {
  if (done_) return;
  if (unstable_) {
    End(EpisodeStatus::kPhysicsUnstable, "the simulation diverged (bad qpos/qvel/qacc) and was reset by the engine");
  } else if (reported_) {
    End(real_ ? EpisodeStatus::kFound : EpisodeStatus::kFalseDetection);
  } else if (static_cast<int>(result_.removals.size()) >= options_.max_removals) {
    End(EpisodeStatus::kBudget);
  }
}

void Episode::FailPolicy(const std::string& what) {
  if (!done_) End(EpisodeStatus::kPolicyFailure, "the policy threw: " + what);
}

const StepResult* Episode::Apply(const Decision& decision, double planning_ms) {
  if (done_) return nullptr;
  if (planning_ms >= 0.0) result_.planning_ms.push_back(planning_ms);
  if (const std::string bad = BadBelief(decision, world_.num_containers()); !bad.empty()) {
    End(EpisodeStatus::kPolicyFailure, "the policy's decision " + bad);
    return nullptr;
  }
  watch_.OnDecision(context_, decision);
  if (decision.status == Decision::Status::kGiveUp) {
    // Before accepting it, look again where a noisy detector last missed something in view.
    int again = -1;
    for (int c = 0; c < world_.num_containers() && again < 0; ++c) again = missed_[static_cast<size_t>(c)] > 0 ? c : -1;
    if (again >= 0 && relooks_ < kMaxEmptyLooks) {
      ++relooks_;
      Look(again);
      CheckEnd();
      return &last_step_;
    }
    End(EpisodeStatus::kGaveUp, decision.reason);
    return nullptr;
  }
  const Action& action = decision.action;
  last_step_ = world_.Step(action);
  const StepResult& step = last_step_;
  if (!step.ok) {
    TakeIn(action, step, -1);
    context_.last_refusal = step.info.refusal;
    context_.last_error = step.info.refusal_text;
    if (action.kind == Action::Kind::kRemove) {
      context_.refused_objects.push_back(action.object);
      if (IsArmFailure(step.info.refusal)) arm_refused_.insert(action.object);
    }
    ++result_.refusals;
    ++result_.refusals_by_kind[RefusalName(step.info.refusal)];
    CheckEnd();  // a refused step can still report a diverged simulation, which wins
    if (++refused_in_a_row_ >= kMaxRefusals && !done_) End(EpisodeStatus::kPolicyError, step.info.refusal_text);
    return &last_step_;
  }
  refused_in_a_row_ = 0;
  context_.last_refusal = Refusal::kNone;
  context_.last_error.clear();
  context_.refused_objects.clear();
  if (action.kind == Action::Kind::kLook) {
    ++result_.looks;
    TakeIn(action, step, action.container);
    const bool nothing_new = step.observation.objects.empty() && step.observation.free_space.empty();
    empty_looks_ = nothing_new ? empty_looks_ + 1 : 0;
    CheckEnd();
    if (!done_ && empty_looks_ >= kMaxEmptyLooks) {
      End(EpisodeStatus::kStalled,
          "looked " + std::to_string(kMaxEmptyLooks) + " times in a row without seeing anything new");
    }
  } else {
    const SeenObject* seen = belief_.Find(action.object);
    const int container = seen != nullptr ? seen->container : 0;  // a world accepts only removals of seen objects
    result_.removals.push_back({action.object, container});
    TakeIn(action, step, container);
    CheckEnd();
  }
  return &last_step_;
}

EpisodeResult RunEpisode(World& world, Policy& policy, SearchBelief& belief, const SearchTask& task, Rng& rng,
                         const EpisodeOptions& options, EpisodeObserver* observer) {
  Episode episode(world, belief, task, rng, options, policy.needs_ground_truth(), observer);
  // A policy that throws (from Reset or Choose) fails its episode, not the program.
  const auto guarded = [&](const auto& call) {
    try {
      call();
    } catch (const std::exception& e) {
      episode.FailPolicy(e.what());
    } catch (...) {
      episode.FailPolicy("something that is not a std::exception");
    }
  };
  // Reset once per trial, as a policy is promised, even when the initial looks already ended the episode.
  guarded([&] { policy.Reset(episode.context()); });
  while (!episode.done()) {
    const auto start = std::chrono::steady_clock::now();
    Decision decision;
    bool chose = false;
    guarded([&] {
      decision = policy.Choose(episode.context());
      chose = true;
    });
    if (!chose) break;
    episode.Apply(decision, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return episode.result();
}

}  // namespace rummage
