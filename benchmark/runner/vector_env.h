// Several TrialEnvs stepped at once on threads, with Gymnasium's vector conventions: one action per environment,
// results in environment order, and same-step autoreset (an environment whose episode ended is reset at once; its
// step returns the new episode's first observation, and the ended episode's last one is kept for the caller).
//
// Each environment lives on its own worker thread for its whole life (built, stepped and destroyed there): a MuJoCo
// world renders through the OpenGL context of the thread that made it (env/mujoco/egl_context.h).
//
// Environment i starts at trial i of the evaluation set (or seed + i) and, after each episode, moves n trials on,
// so n environments cover the set without running a trial twice. A trial whose first looks already end it (a noisy
// detector's false report) is passed over, n trials on, so every step meets a running episode.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "benchmark/runner/trial_env.h"

namespace rummage {

class VectorTrialEnv {
 public:
  // Throws InputError for n outside [1, 256].
  VectorTrialEnv(const Suite& suite, const PolicyRegistry& registry, int n);
  ~VectorTrialEnv();
  VectorTrialEnv(const VectorTrialEnv&) = delete;
  VectorTrialEnv& operator=(const VectorTrialEnv&) = delete;
  int size() const { return static_cast<int>(envs_.size()); }
  TrialEnv& env(int i) { return *envs_[static_cast<size_t>(i)]; }

  // Every environment: trial (seed + i) mod the set's size, or trial i without a seed. Runs on the threads.
  void Reset(std::optional<uint64_t> seed = std::nullopt);
  // One action per environment (std::invalid_argument for a wrong count or an action outside the space, before any
  // environment steps). For each environment whose episode ended, final[i] holds its last observation, and the
  // environment has been reset to its next trial.
  struct Stepped {
    std::vector<EnvStepResult> results;
    std::vector<std::optional<EnvObservation>> final;
    std::vector<EpisodeResult> final_results;  // of the ended episodes (default elsewhere)
  };
  Stepped Step(const std::vector<int>& actions);
  // Every environment's observation, on the threads.
  std::vector<EnvObservation> Observe();

 private:
  class Worker;
  // Runs job(i) on worker i for every i, waits for all, then rethrows the first exception (by environment).
  void ForEach(const std::function<void(size_t)>& job);
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<std::unique_ptr<TrialEnv>> envs_;
};

}  // namespace rummage
