// The task of a search episode, apart from the world's physics (as dm_control separates task from physics): which
// type is sought, and when the episode is over. The one notion of "found" everywhere: a step reports an object of
// the target type. With the domain's truth at hand (the runner has it, a policy never does), the task also tells a
// real find from a noisy detector's false report.
#pragma once

#include "env/domain.h"
#include "env/world.h"

namespace rummage {

class SearchTask {
 public:
  explicit SearchTask(int target_type, const Domain* truth = nullptr) : target_type_(target_type), truth_(truth) {}

  int target_type() const { return target_type_; }
  // Whether the observation reports the target: the episode is done.
  bool Reports(const Observation& observation) const;
  // Whether it reports a real target (true when there is no truth to check against).
  bool ReportsRealTarget(const Observation& observation) const;

 private:
  int target_type_;
  const Domain* truth_;
};

}  // namespace rummage
