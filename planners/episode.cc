#include "planners/episode.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <set>

namespace rummage {
namespace {

// Detaches the observer from the world however the episode ends.
class FrameListenerGuard {
 public:
  FrameListenerGuard(World& world, FrameListener* listener) : world_(world) { world_.SetFrameListener(listener); }
  ~FrameListenerGuard() { world_.SetFrameListener(nullptr); }
  FrameListenerGuard(const FrameListenerGuard&) = delete;
  FrameListenerGuard& operator=(const FrameListenerGuard&) = delete;

 private:
  World& world_;
};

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

EpisodeResult RunEpisode(World& world, Policy& policy, SearchBelief& belief, const SearchTask& task, Rng& rng,
                         const EpisodeOptions& options, EpisodeObserver* observer) {
  ThrowIfProblem(options.Problem(), "episode options");
  EpisodeObserver silent;
  EpisodeObserver& watch = observer != nullptr ? *observer : silent;
  const FrameListenerGuard frames(world, &watch);
  SearchContext context(world, belief, task.target_type(), rng,
                        policy.needs_ground_truth() ? options.ground_truth : nullptr);
  context.planning_budget_s = options.planning_budget_s;
  EpisodeResult result;
  bool reported = false, real = false, unstable = false;
  // Per container: whether its latest look missed something in view (a noisy detector); looking again may catch it.
  std::vector<int> missed(static_cast<size_t>(world.num_containers()), 0);
  const auto take_in = [&](const Action& action, const StepResult& step, int container) {
    for (const auto& [kind, n] : step.info.physics_warnings) result.physics_warnings[kind] += n;
    unstable |= step.info.physics_unstable;
    result.arm_planning_s += step.info.arm_planning_s;
    if (!step.ok) {
      watch.OnStep(action, step);
      return;
    }
    result.cost += step.cost;
    result.max_disturbance_m = std::max(result.max_disturbance_m, step.info.disturbance_m);
    result.sim_time = step.info.sim_time;
    result.motion_s += step.info.motion_s;
    missed[static_cast<size_t>(container)] = step.info.missed_detections;
    if (action.kind == Action::Kind::kRemove) belief.MarkRemoved(action.object);
    belief.Apply(step.observation);
    if (task.Reports(step.observation)) {
      reported = true;
      real |= task.ReportsRealTarget(step.observation);
    }
    watch.OnStep(action, step);  // once the belief has taken the step in, so observers can show what it revealed
  };
  const auto look = [&](int c) {
    const Action action = Action::Look(c);
    const StepResult step = world.Step(action);
    ++result.looks;
    take_in(action, step, c);
    return step;
  };

  watch.OnEpisodeStart(context);
  for (int c = 0; c < world.num_containers(); ++c) look(c);
  // A policy that throws (from Reset or Choose) fails its episode, not the program.
  const auto policy_threw = [&](const std::string& what) {
    result.status = EpisodeStatus::kPolicyFailure;
    result.detail = "the policy threw: " + what;
  };
  bool failed = false;
  try {
    policy.Reset(context);
  } catch (const std::exception& e) {
    policy_threw(e.what());
    failed = true;
  } catch (...) {
    policy_threw("something that is not a std::exception");
    failed = true;
  }
  int empty_looks = 0, relooks = 0, refused_in_a_row = 0;
  std::set<int> arm_refused;
  while (!failed && !reported && !unstable) {
    if (static_cast<int>(result.removals.size()) >= options.max_removals) {
      result.status = EpisodeStatus::kBudget;
      break;
    }
    const auto start = std::chrono::steady_clock::now();
    Decision decision;
    try {
      decision = policy.Choose(context);
    } catch (const std::exception& e) {
      policy_threw(e.what());
      break;
    } catch (...) {
      policy_threw("something that is not a std::exception");
      break;
    }
    result.planning_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    watch.OnDecision(context, decision);
    if (decision.status == Decision::Status::kGiveUp) {
      // Before accepting it, look again where a noisy detector last missed something in view.
      int again = -1;
      for (int c = 0; c < world.num_containers() && again < 0; ++c) again = missed[static_cast<size_t>(c)] > 0 ? c : -1;
      if (again >= 0 && relooks < kMaxEmptyLooks) {
        ++relooks;
        look(again);
        continue;
      }
      result.status = EpisodeStatus::kGaveUp;
      result.detail = decision.reason;
      break;
    }
    const Action& action = decision.action;
    const StepResult step = world.Step(action);
    if (!step.ok) {
      take_in(action, step, -1);
      context.last_refusal = step.info.refusal;
      context.last_error = step.info.refusal_text;
      if (action.kind == Action::Kind::kRemove) {
        context.refused_objects.push_back(action.object);
        if (IsArmFailure(step.info.refusal)) arm_refused.insert(action.object);
      }
      ++result.refusals;
      ++result.refusals_by_kind[RefusalName(step.info.refusal)];
      if (++refused_in_a_row >= kMaxRefusals) {
        result.status = EpisodeStatus::kPolicyError;
        result.detail = step.info.refusal_text;
        break;
      }
      continue;
    }
    refused_in_a_row = 0;
    context.last_refusal = Refusal::kNone;
    context.last_error.clear();
    context.refused_objects.clear();
    if (action.kind == Action::Kind::kLook) {
      ++result.looks;
      take_in(action, step, action.container);
      const bool nothing_new = step.observation.objects.empty() && step.observation.free_space.empty();
      empty_looks = nothing_new ? empty_looks + 1 : 0;
      if (empty_looks >= kMaxEmptyLooks) {
        result.status = EpisodeStatus::kStalled;
        result.detail = "looked " + std::to_string(kMaxEmptyLooks) + " times in a row without seeing anything new";
        break;
      }
    } else {
      const SeenObject* seen = belief.Find(action.object);
      const int container = seen != nullptr ? seen->container : 0;  // a world accepts only removals of seen objects
      result.removals.push_back({action.object, container});
      take_in(action, step, container);
    }
  }
  for (const EpisodeResult::Removal& r : result.removals) arm_refused.erase(r.object);
  result.arm_refused_objects = static_cast<int>(arm_refused.size());
  if (unstable) {
    result.status = EpisodeStatus::kPhysicsUnstable;
    result.detail = "the simulation diverged (bad qpos/qvel/qacc) and was reset by the engine";
  } else if (reported) {
    result.status = real ? EpisodeStatus::kFound : EpisodeStatus::kFalseDetection;
  }
  watch.OnEpisodeEnd(result);
  return result;
}

}  // namespace rummage
