// What an episode shows to those who watch it (OMPL's benchmark pre/post-run hooks, as an interface): its start,
// each decision with the belief it was made on, each step's result, its end, and, when the world simulates, every
// physics frame in between (a video recorder renders them; a removal's motion is then visible, not only its end).
// Observers watch; they never change the episode, so a run with observers records what a run without them does.
#pragma once

#include <vector>

#include "env/world.h"
#include "planners/policy.h"

namespace rummage {

struct EpisodeResult;

class EpisodeObserver : public FrameListener {
 public:
  // After the context is made, before the initial looks.
  virtual void OnEpisodeStart(const SearchContext& context) { (void)context; }
  // After the policy decided (context.belief is what it decided on), before the world acts on it.
  virtual void OnDecision(const SearchContext& context, const Decision& decision) { (void)context, (void)decision; }
  // After every step, the initial looks and refused actions included, once the belief has taken it in.
  virtual void OnStep(const Action& action, const StepResult& result) { (void)action, (void)result; }
  void OnPhysicsFrame(const PhysicsFrame& frame) override { (void)frame; }
  virtual void OnEpisodeEnd(const EpisodeResult& result) { (void)result; }
};

// Several observers as one, called in order (null entries are skipped).
class ObserverList final : public EpisodeObserver {
 public:
  explicit ObserverList(std::vector<EpisodeObserver*> observers) : observers_(std::move(observers)) {}
  void OnEpisodeStart(const SearchContext& context) override {
    for (EpisodeObserver* o : observers_) if (o) o->OnEpisodeStart(context);
  }
  void OnDecision(const SearchContext& context, const Decision& decision) override {
    for (EpisodeObserver* o : observers_) if (o) o->OnDecision(context, decision);
  }
  void OnStep(const Action& action, const StepResult& result) override {
    for (EpisodeObserver* o : observers_) if (o) o->OnStep(action, result);
  }
  void OnPhysicsFrame(const PhysicsFrame& frame) override {
    for (EpisodeObserver* o : observers_) if (o) o->OnPhysicsFrame(frame);
  }
  void OnEpisodeEnd(const EpisodeResult& result) override {
    for (EpisodeObserver* o : observers_) if (o) o->OnEpisodeEnd(result);
  }

 private:
  std::vector<EpisodeObserver*> observers_;
};

}  // namespace rummage
